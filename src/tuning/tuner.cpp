#include "tuning/tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include <nlopt.hpp>

#include "fis/evaluator.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "tuning/algorithms.h"
#include "tuning/law_fit.h"
#include "tuning/trimmed_mean.h"
#include "tuning/tune_options_check.h"
#include "tuning/walk_coverage.h"
#include "tuning/walk_selection.h"
#include "tuning/parallel_runs.h"
#include "tuning/scale_fit.h"

namespace stepfis::tuning {

namespace {

using Clock = std::chrono::steady_clock;

nlopt::algorithm toNlopt(std::string_view name) {
  if (name == "LN_BOBYQA") return nlopt::LN_BOBYQA;
  if (name == "LN_COBYLA") return nlopt::LN_COBYLA;
  if (name == "LN_SBPLX") return nlopt::LN_SBPLX;
  if (name == "LN_NELDERMEAD") return nlopt::LN_NELDERMEAD;
  if (name == "GN_DIRECT_L") return nlopt::GN_DIRECT_L;
  if (name == "GN_CRS2_LM") return nlopt::GN_CRS2_LM;
  if (name == "GN_ISRES") return nlopt::GN_ISRES;
  if (name == "GN_MLSL_LDS") return nlopt::GN_MLSL_LDS;
  throw std::invalid_argument("unknown algorithm '" + std::string(name) + "'; valid algorithms are: " + algorithmNames());
}

bool toNloptIsGlobal(std::string_view name) { return findAlgorithm(name).global; }

std::string reasonOf(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "objective target reached";
    case nlopt::FTOL_REACHED: return "tolerance reached (objective)";
    case nlopt::XTOL_REACHED: return "tolerance reached (parameters)";
    case nlopt::MAXEVAL_REACHED: return "evaluation limit reached";
    case nlopt::MAXTIME_REACHED: return "time limit reached";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    case nlopt::FORCED_STOP: return "cancelled";
    default: return "failure (" + std::to_string(static_cast<int>(r)) + ")";
  }
}

// State shared by the NLopt callback and the rule search.
class Search {
 public:
  // startIndex > 0: begin at the starting model's parameters moved at random
  // (TuneOptions::starts); 0: at the starting model itself.
  Search(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options, ProgressSink& progress,
         int startIndex = 0)
      : options_(options),
        progress_(progress),
        map_(start, options.map),
        objective_(trials, options.objective),
        x_(perturbed(map_, options, startIndex)),
        work_(map_.apply(x_)),
        began_(Clock::now()) {
    best_ = value(x_, work_);
    bestX_ = x_;  // a global algorithm's first point may be worse than the start
    startObjective_ = best_;
  }

  // A search from a given point (the ensemble's fit): `model`
  // has the starting model's structure (its rule table may differ) and `x` is
  // its vector in this map.
  Search(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options, ProgressSink& progress,
         std::vector<double> x, fis::Engine model)
      : options_(options),
        progress_(progress),
        map_(start, options.map),
        objective_(trials, options.objective),
        x_(std::move(x)),
        work_(std::move(model)),
        began_(Clock::now()) {
    map_.applyTo(x_, work_);
    best_ = value(x_, work_);
    bestX_ = x_;  // a global algorithm's first point may be worse than the start
    startObjective_ = best_;
  }

  static std::vector<double> perturbed(const ParameterMap& map, const TuneOptions& options, int startIndex) {
    std::vector<double> x = map.initial();
    if (startIndex == 0) return x;
    const double spread = options.ensemble > 1 ? options.memberSpread : options.startSpread;
    std::mt19937_64 rng(static_cast<std::uint64_t>(options.seed) * 7919u + static_cast<std::uint64_t>(startIndex));
    std::uniform_real_distribution<double> u(-spread, spread);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double lo = map.lowerBounds()[i];
      const double hi = map.upperBounds()[i];
      x[i] = std::clamp(x[i] + u(rng) * (hi - lo), lo, hi);
    }
    return x;
  }

  double value(std::span<const double> x, const fis::Engine& model) {
    return objective_.dataLoss(model) + objective_.pull(x, map_.initial(), map_.lowerBounds(), map_.upperBounds());
  }

  [[nodiscard]] bool outOfBudget() const {
    if (objective_.evaluations() >= options_.maxEvaluations) return true;
    return options_.maxTimeS > 0.0 && elapsed() >= options_.maxTimeS;
  }
  [[nodiscard]] double elapsed() const { return std::chrono::duration<double>(Clock::now() - began_).count(); }

  void report(std::string_view stage, bool force = false) {
    const auto now = Clock::now();
    if (!force && now - lastReport_ < std::chrono::milliseconds(100)) return;
    lastReport_ = now;
    double fraction = static_cast<double>(objective_.evaluations()) / static_cast<double>(options_.maxEvaluations);
    if (options_.maxTimeS > 0.0) fraction = std::max(fraction, elapsed() / options_.maxTimeS);
    std::ostringstream msg;
    msg << stage << ": " << objective_.evaluations() << " evaluations";
    progress_.report(std::min(fraction, 1.0), msg.str(), best_);
  }

  // One NLopt run from the current x, with at most `budget` evaluations.
  void continuous(long budget) {
    if (map_.size() == 0 || budget <= 0) return;
    const auto n = static_cast<unsigned>(map_.size());
    nlopt::opt opt(toNlopt(options_.algorithm), n);
    opt.set_lower_bounds(map_.lowerBounds());
    opt.set_upper_bounds(map_.upperBounds());
    opt.set_maxeval(static_cast<int>(std::min<long>(budget, std::numeric_limits<int>::max())));
    if (options_.maxTimeS > 0.0) opt.set_maxtime(std::max(1e-3, options_.maxTimeS - elapsed()));
    opt.set_ftol_rel(options_.relativeTolerance);
    opt.set_xtol_rel(options_.relativeTolerance);
    // A tenth of each box as the first step; NLopt steps inwards from a bound.
    std::vector<double> step(n);
    for (std::size_t i = 0; i < n; ++i) step[i] = 0.1 * (map_.upperBounds()[i] - map_.lowerBounds()[i]);
    if (!toNloptIsGlobal(options_.algorithm)) opt.set_initial_step(step);
    if (options_.algorithm == "GN_MLSL_LDS") {
      nlopt::opt local(nlopt::LN_BOBYQA, n);
      local.set_ftol_rel(1e-4);
      local.set_maxeval(static_cast<int>(std::max<long>(2 * n + 2, budget / 20)));
      opt.set_local_optimizer(local);
    }
    opt.set_min_objective(&Search::callback, this);
    nlopt::srand(options_.seed);
    std::vector<double> x = x_;
    double f = 0.0;
    // Some algorithms (MLSL's local searches) overrun maxeval; the callback enforces it.
    budgetEnd_ = objective_.evaluations() + budget;
    budgetHit_ = false;
    try {
      stopReason_ = reasonOf(opt.optimize(x, f));
    } catch (const nlopt::forced_stop&) {
      stopReason_ = budgetHit_ ? "evaluation limit reached" : "cancelled";
    } catch (const nlopt::roundoff_limited&) {
      stopReason_ = "roundoff limited";
    }
    // Keep the best point seen, whatever NLopt returned (the global ones may not return it).
    x_ = bestX_.empty() ? x_ : bestX_;
    map_.applyTo(x_, work_);
  }

  // Coordinate descent over the rule table's cells: try each output term in
  // each cell, keep what lowers J. Returns the number of cells changed.
  // Consequents change in place, so each rule keeps its weight (the map's).
  int ruleSweep() {
    std::optional<fis::RuleTable> table = fis::consequentTableOf(work_);
    if (!table) return 0;
    int changes = 0;
    const int outTerms = work_.output.termCount();
    std::size_t violations = options_.monotone ? fis::monotonicityViolations(work_, *table).size() : 0;
    double current = value(x_, work_);
    for (int r = 0; r < table->rows(); ++r) {
      for (int c = 0; c < table->cols(); ++c) {
        const int was = table->at(r, c);
        if (was == fis::kNoRule) continue;
        int bestTerm = was;
        for (int t = 0; t < outTerms; ++t) {
          if (t == was || outOfBudget() || progress_.cancelled()) continue;
          table->set(r, c, t);
          if (options_.monotone && fis::monotonicityViolations(work_, *table).size() > violations) continue;
          fis::setConsequents(work_, *table);
          const double f = value(x_, work_);
          if (f < current - 1e-12 * std::abs(current)) {
            current = f;
            bestTerm = t;
          }
          report("rule search");
        }
        table->set(r, c, bestTerm);
        fis::setConsequents(work_, *table);
        if (bestTerm != was) {
          ++changes;
          if (options_.monotone) violations = fis::monotonicityViolations(work_, *table).size();
        }
      }
    }
    best_ = std::min(best_, current);
    bestX_ = x_;
    return changes;
  }

  ParameterMap& map() { return map_; }
  Objective& objective() { return objective_; }
  fis::Engine& model() { return work_; }
  const std::vector<double>& x() const { return x_; }
  double best() const { return best_; }
  double startObjective() const { return startObjective_; }
  const std::string& stopReason() const { return stopReason_; }
  void setStopReason(std::string r) { stopReason_ = std::move(r); }

 private:
  static double callback(unsigned n, const double* x, double* /*grad: derivative-free*/, void* data) {
    auto* self = static_cast<Search*>(data);
    if (self->progress_.cancelled()) throw nlopt::forced_stop();
    if (self->objective_.evaluations() >= self->budgetEnd_) {
      self->budgetHit_ = true;
      throw nlopt::forced_stop();
    }
    const std::span<const double> xs(x, n);
    self->map_.applyTo(xs, self->work_);
    const double f = self->value(xs, self->work_);
    if (f < self->best_) {
      self->best_ = std::min(f, self->best_);
      self->bestX_.assign(xs.begin(), xs.end());
    }
    self->report("parameters");
    return f;
  }

  const TuneOptions& options_;
  ProgressSink& progress_;
  ParameterMap map_;
  Objective objective_;
  std::vector<double> x_;
  std::vector<double> bestX_;
  fis::Engine work_;
  double best_ = std::numeric_limits<double>::infinity();
  double startObjective_ = 0.0;
  std::string stopReason_ = "nothing to tune";
  Clock::time_point began_;
  Clock::time_point lastReport_{};
  long budgetEnd_ = 0;
  bool budgetHit_ = false;
};

// The NLopt runs alternating with the rule sweeps; returns the cells changed.
int runRounds(Search& search, const TuneOptions& options, ProgressSink& progress) {
  int changes = 0;
  const int rounds = options.searchRules ? options.rounds : 1;
  for (int round = 0; round < rounds; ++round) {
    if (search.outOfBudget() || progress.cancelled()) break;
    const long remaining = options.maxEvaluations - search.objective().evaluations();
    search.continuous(remaining / (rounds - round));
    if (!options.searchRules || progress.cancelled()) continue;
    const int changed = search.ruleSweep();
    changes += changed;
    if (changed == 0 && round > 0) break;  // nothing left to gain from alternating
  }
  return changes;
}

// One finished run of the search (a start, or an ensemble member).
struct Run {
  fis::Engine model;
  std::vector<double> x;
  double objective = 0.0;
  int ruleChanges = 0;
  std::string stopReason;
  long evaluations = 0;
  double startObjective = 0.0;  // J where the run began
};

// The options of one run that stands for an ensemble member on its own (a
// pull-CV fold): no ensemble, and a member's evaluation budget.
TuneOptions memberOptions(const TuneOptions& options) {
  TuneOptions member = options;
  if (options.memberEvaluations > 0) member.maxEvaluations = options.memberEvaluations;
  member.memberEvaluations = 0;
  member.ensemble = 1;
  return member;
}

// One run of the search: from the start (index 0) or a seeded move of it.
Run searchRun(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options, ProgressSink& sink,
              int index) {
  Search search(start, trials, options, sink, index);
  search.report("start", true);
  const int changes = runRounds(search, options, sink);
  fis::Engine model = search.model();
  search.map().applyTo(search.x(), model);
  return Run{std::move(model), search.x(), search.best(), changes, search.stopReason(), search.objective().evaluations(),
             search.startObjective()};
}

// A model's step length at each point.
std::vector<double> predict(const fis::Engine& model, const std::vector<std::pair<double, double>>& points) {
  fis::Evaluator ev(model, fis::AssumeValid{});
  std::vector<double> out;
  out.reserve(points.size());
  for (const auto& [f, g] : points) out.push_back(ev.stepLength(f, g));
  return out;
}

double rms(std::span<const double> a, std::span<const double> b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return a.empty() ? 0.0 : std::sqrt(s / static_cast<double>(a.size()));
}

// The ensemble's surface at the trials' steps and on a grid over them, as one
// trial with a per-step target at each point: the members' median there, or
// their trimmed mean (TuneOptions::ensembleTrim; the median: an
// occasional member from a worse optimum does not drag it; with 8 members the
// mean was 0.68 % long on the demo validation walks where one member was
// 3.5 % long, the median 0.08 %).
TrialData medianSurfaceTrial(const std::vector<Run>& members, const std::vector<std::pair<double, double>>& points,
                           const std::vector<std::vector<double>>& predicted, double trim) {
  TrialData target;
  target.name = "ensemble median";
  target.truth = TruthKind::TrueSteps;
  for (std::size_t p = 0; p < points.size(); ++p) {
    signal::StepFeatures f;
    f.frequencyHz = points[p].first;
    f.strengthG = points[p].second;
    target.steps.push_back(f);
    std::vector<double> at(members.size());
    for (std::size_t m = 0; m < members.size(); ++m) at[m] = predicted[m][p];
    target.targetCm.push_back(trimmedMean(std::move(at), trim));
  }
  target.matchedSteps = target.stepCount();
  return target;
}

// One fit of the ensemble's fit (distill): a continuous search on the squared
// difference from the target, from `member`, its rules kept.
Run fitFromMember(const fis::Engine& start, const TrialData& target, const Run& member, const TuneOptions& options,
                  int threads, ProgressSink& progress) {
  TuneOptions fit = options;
  fit.objective = ObjectiveOptions{};
  fit.objective.threads = threads;
  fit.searchRules = false;
  fit.starts = 1;
  fit.ensemble = 1;
  fit.memberEvaluations = 0;  // the fit has the full budget
  Search search(start, {target}, fit, progress, member.x, member.model);
  search.report("fit to the members' median", true);
  (void)runRounds(search, fit, progress);
  return Run{search.model(), search.x(), 0.0, member.ruleChanges, search.stopReason(), search.objective().evaluations(),
             search.startObjective()};
}

// The indices of the `count` members closest to the target, closest first
// (the lower index first among equals).
std::vector<std::size_t> closestMembers(const std::vector<double>& distance, int count) {
  std::vector<std::size_t> order(distance.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  order.resize(std::min(order.size(), static_cast<std::size_t>(std::max(count, 1))));
  return order;
}

// Fits one model to the members' median surface (TuneOptions::ensemble): a
// continuous search on the squared difference from the member closest to it,
// that member's rules kept; with fitStarts > 1 from that many of the closest
// members, the fit nearest the surface kept. Fills `spread` and `error` (RMS, cm).
Run distill(const fis::Engine& start, const std::vector<TrialData>& trials, const std::vector<Run>& members,
            const TuneOptions& options, ProgressSink& progress, double& spread, double& error) {
  auto points = Objective::gather(trials, ObjectiveOptions{});  // the steps
  const auto grid = Objective::inputGrid(trials, options.distillGrid, 0.0, options.objective.gridCover);
  points.insert(points.end(), grid.begin(), grid.end());
  std::vector<std::vector<double>> predicted;  // members x points
  for (const Run& m : members) predicted.push_back(predict(m.model, points));
  const TrialData target = medianSurfaceTrial(members, points, predicted, options.ensembleTrim);
  std::vector<double> distance(members.size());
  double spreadSum = 0.0;
  for (std::size_t m = 0; m < members.size(); ++m) {
    distance[m] = rms(predicted[m], target.targetCm);
    spreadSum += distance[m] * distance[m];
  }
  spread = std::sqrt(spreadSum / static_cast<double>(members.size()));

  const std::vector<std::size_t> from = closestMembers(distance, options.fitStarts);
  const int fits = static_cast<int>(from.size());
  const int threads = workerCount(options.workers, fits);
  std::vector<std::optional<Run>> fitted(from.size());
  std::vector<double> fitError(from.size(), std::numeric_limits<double>::infinity());
  ParallelProgress shares(progress, 0.0, 1.0, fits);
  runParallel(fits, threads, [&](int k) {
    if (k > 0 && progress.cancelled()) return;
    ProgressSink& sink = fits == 1 ? progress : shares.slot(k, "fit " + std::to_string(k + 1) + "/" + std::to_string(fits) + ": ");
    const auto i = static_cast<std::size_t>(k);
    fitted[i] = fitFromMember(start, target, members[from[i]], options, threads > 1 ? 1 : options.objective.threads, sink);
    fitError[i] = rms(predict(fitted[i]->model, points), target.targetCm);
  });
  const auto best = static_cast<std::size_t>(std::min_element(fitError.begin(), fitError.end()) - fitError.begin());
  error = fitError[best];
  long evaluations = 0;
  for (const auto& f : fitted) evaluations += f ? f->evaluations : 0;
  Run out = std::move(*fitted[best]);
  out.evaluations = evaluations;
  return out;
}

// The pull's cross-validation folds (TuneOptions::pullFolds): each trial
// alone, or each marker length's walks together (the walks without a marker
// length each alone); by trial when there are fewer than two lengths.
std::vector<std::vector<std::size_t>> pullFoldsOf(const std::vector<TrialData>& trials, PullFolds kind) {
  std::vector<std::vector<std::size_t>> folds;
  if (kind == PullFolds::Lengths) folds = lengthGroups(trials);
  if (folds.size() < 2) {
    folds.clear();
    for (std::size_t i = 0; i < trials.size(); ++i) folds.push_back({i});
    return folds;
  }
  std::vector<bool> grouped(trials.size(), false);
  for (const auto& f : folds)
    for (std::size_t i : f) grouped[i] = true;
  for (std::size_t i = 0; i < trials.size(); ++i)
    if (!grouped[i]) folds.push_back({i});
  return folds;
}

// TuneOptions::pullCandidates: each candidate's cross-validated score, the
// left-out fold's data term of J under the model tuned without it, weighted
// by its steps (one member per fold; folds on the worker threads).
std::vector<double> pullScores(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                               ProgressSink& progress) {
  const auto& candidates = options.pullCandidates;
  const std::vector<std::vector<std::size_t>> foldTrials = pullFoldsOf(trials, options.pullFolds);
  const int folds = static_cast<int>(foldTrials.size());
  const int jobs = static_cast<int>(candidates.size()) * folds;
  std::vector<double> loss(static_cast<std::size_t>(jobs), 0.0);
  std::vector<double> weight(static_cast<std::size_t>(folds), 0.0);
  ParallelProgress shares(progress, 0.0, 1.0, jobs);
  const int threads = workerCount(options.workers, jobs);
  runParallel(jobs, threads, [&](int job) {
    if (progress.cancelled()) return;
    const int c = job / folds;
    const auto out = static_cast<std::size_t>(job % folds);
    TuneOptions fold = memberOptions(options);
    fold.pullCandidates.clear();
    fold.objective.pullWeight = candidates[static_cast<std::size_t>(c)];
    fold.workers = 1;
    if (threads > 1) fold.objective.threads = 1;
    std::vector<bool> leftOut(trials.size(), false);
    for (std::size_t i : foldTrials[out]) leftOut[i] = true;
    std::vector<TrialData> train, left;
    for (std::size_t i = 0; i < trials.size(); ++i) (leftOut[i] ? left : train).push_back(trials[i]);
    const TuneResult tuned = tune(start, train, fold, shares.slot(job, "pull CV: "));
    ObjectiveOptions judge = options.objective;
    judge.smoothnessWeight = 0.0;
    judge.anchorWeight = 0.0;
    judge.threads = 1;
    Objective held(left, judge);
    loss[static_cast<std::size_t>(job)] = held.dataLoss(tuned.model);
    double steps = 0.0;
    for (const TrialData& t : left) steps += static_cast<double>(t.stepCount());
    weight[out] = steps;
  });
  std::vector<double> scores(candidates.size(), 0.0);
  double total = 0.0;
  for (double w : weight) total += w;
  for (int job = 0; job < jobs; ++job)
    scores[static_cast<std::size_t>(job / folds)] += loss[static_cast<std::size_t>(job)] * weight[static_cast<std::size_t>(job % folds)] / total;
  return scores;
}

// TuneOptions::pullCandidates: the pull with the lowest leave-one-trial-out
// score (each fold from the unscaled prior, fitting its own scales), then the
// tuning from `start` (already scaled when fitScales) with that pull.
TuneResult tuneWithChosenPull(const fis::Engine& given, const fis::Engine& start, const std::vector<TrialData>& trials,
                              const TuneOptions& options, TuneResult scaled, Clock::time_point began, ProgressSink& progress) {
  SubProgress cvSink(progress, 0.0, 0.5, "");
  std::vector<double> scores = pullScores(given, trials, options, cvSink);
  TuneOptions chosen = options;
  chosen.pullCandidates.clear();
  chosen.fitScales = false;  // the start is already scaled
  const auto best = std::min_element(scores.begin(), scores.end()) - scores.begin();
  chosen.objective.pullWeight = options.pullCandidates[static_cast<std::size_t>(best)];
  SubProgress rest(progress, 0.5, 1.0, "");
  TuneResult out = tune(start, trials, chosen, rest);
  out.lengthScale = scaled.lengthScale;
  out.strengthScale = scaled.strengthScale;
  out.pullWeight = chosen.objective.pullWeight;
  out.pullScores = std::move(scores);
  out.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  return out;
}

// The start as the result, nothing moved (TuneOptions::scalesOnly, lawOnly):
// its J on the trials and a provenance note saying what made it.
TuneResult startAsResult(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                         TuneResult result, Clock::time_point began, const std::string& stopReason) {
  const ParameterMap map(start, options.map);
  Objective j(trials, options.objective);
  result.model = start;
  result.parameters = map.initial();
  result.parameterNames = map.names();
  result.startObjective = j.dataLoss(start);
  result.finalObjective = result.startObjective;
  result.evaluations = j.evaluations();
  result.stopReason = stopReason;
  result.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  return result;
}

// TuneOptions::scalesOnly: the scaled prior as the result, nothing else moved.
TuneResult scaledPriorResult(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                             TuneResult result, Clock::time_point began, ProgressSink& progress) {
  result = startAsResult(start, trials, options, std::move(result), began, "scales only");
  std::ostringstream note;
  note.precision(4);
  note << "scaled by stepfis (step length x " << result.lengthScale << ", strength x " << result.strengthScale << ", J "
       << result.finalObjective << " cm^2) on " << trials.size() << " trial(s)";
  result.model.metadata.provenance =
      start.metadata.provenance.empty() ? note.str() : start.metadata.provenance + "; " + note.str();
  progress.report(1.0, "done: scales fitted", result.finalObjective);
  return result;
}

// TuneOptions::lawFirst, stages 1 and 2: the subject's anchor surface fitted
// on the trials, and the start fitted to it over the trials' operating
// region (its rules searched as the options say). The start itself when the
// anchor cannot be fitted (fewer than 4 steps with a target).
fis::Engine lawCopy(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                    ProgressSink& progress, TuneResult& result) {
  const std::optional<AnchorSurface> law = subjectAnchor(trials, options.objective);
  if (!law) return start;
  TuneOptions fit = options;
  fit.maxEvaluations = std::max(options.maxEvaluations, kLawFitEvaluations);
  fit.ensemble = 1;  // one run (an ensemble of copies: see docs/tuning.md)
  fit.memberEvaluations = 0;
  LawFit copy = fitModelToLaw(start, *law, operatingRegion(trials), fit, progress);
  result.lawDepartureCm = copy.rmsCm;
  result.evaluations = copy.evaluations;  // counted in the run's total
  std::ostringstream note;
  note.precision(3);
  note << "fitted by stepfis to the subject's law (anchor surface, " << law->terms << " terms) over the operating region, RMS "
       << copy.rmsCm << " cm";
  copy.model.metadata.provenance =
      start.metadata.provenance.empty() ? note.str() : start.metadata.provenance + "; " + note.str();
  return copy.model;
}

// TuneOptions::lawFirst: stages 1 and 2 (lawCopy), then, unless lawOnly, the
// usual search (stage 3) from the copy and pulled towards it.
TuneResult tuneFromLaw(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                       TuneResult staged, Clock::time_point began, ProgressSink& progress) {
  SubProgress copySink(progress, 0.0, options.lawOnly ? 1.0 : 0.1, "fit to the subject's law: ");
  const fis::Engine copy = lawCopy(start, trials, options, copySink, staged);
  const long copyEvaluations = staged.evaluations;
  if (options.lawOnly) {
    TuneResult out = startAsResult(copy, trials, options, std::move(staged), began, "law only");
    out.evaluations += copyEvaluations;
    progress.report(1.0, "done: fitted to the subject's law", out.finalObjective);
    return out;
  }
  TuneOptions rest = options;
  rest.lawFirst = false;
  rest.fitScales = false;  // already applied to `start`
  // The law chose the consequents; the pull holds only the terms, so a rule
  // search here would leave the law unrestrained.
  rest.searchRules = rest.monotone = false;
  SubProgress restSink(progress, 0.1, 1.0, "");
  TuneResult out = tune(copy, trials, rest, restSink);
  out.lengthScale = staged.lengthScale;
  out.strengthScale = staged.strengthScale;
  out.lawDepartureCm = staged.lawDepartureCm;
  out.evaluations += copyEvaluations;
  out.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  return out;
}

// A clear error before any work.
void checkTuneInputs(const fis::Engine& given, const std::vector<TrialData>& trials, const TuneOptions& options) {
  if (const auto problem = validateTuneOptions(options, tuneOptionName)) throw std::invalid_argument(problem->message);
  if (trials.empty()) throw TrainingDataError("no trials to tune on");
  const fis::ValidationReport report = fis::validate(given);
  if (!report.ok()) throw std::invalid_argument("the starting model is invalid:\n" + report.summary());
  if (given.inputCount() != 2)
    throw std::invalid_argument("the tuner needs a two-input model (frequency, strength); this one has " +
                                std::to_string(given.inputCount()) + " inputs");
  if (options.searchRules && !fis::consequentTableOf(given))
    throw std::invalid_argument("the rule search needs rules that form a frequency x strength table (plain AND rules, "
                                "one per cell); this model's rules do not");
}

// The `runs` searches (starts, or ensemble members) on options.workers
// threads, sharing the bar up to runs/slots; a run cancelled before it began
// stays empty.
std::vector<std::optional<Run>> searchRuns(const fis::Engine& start, const std::vector<TrialData>& trials,
                                           const TuneOptions& options, ProgressSink& progress, int runs, int slots) {
  const bool isEnsemble = options.ensemble > 1;
  std::vector<std::optional<Run>> finished(static_cast<std::size_t>(runs));
  const int threads = workerCount(options.workers, runs);
  // Runs on several threads each evaluate on one: the cores are taken.
  TuneOptions runOptions = options;
  if (isEnsemble && options.memberEvaluations > 0) runOptions.maxEvaluations = options.memberEvaluations;
  if (threads > 1) runOptions.objective.threads = 1;
  ParallelProgress shares(progress, 0.0, static_cast<double>(runs) / slots, runs);
  const std::string kind = isEnsemble ? "member " : "start ";
  runParallel(runs, threads, [&](int s) {
    if (s > 0 && progress.cancelled()) return;
    ProgressSink& sink =
        runs == 1 ? progress : shares.slot(s, kind + std::to_string(s + 1) + "/" + std::to_string(runs) + ": ");
    finished[static_cast<std::size_t>(s)] = searchRun(start, trials, runOptions, sink, s);
    // A finished run is a full share of the bar, whatever its last report said
    // (an early stop reports less; ParallelProgress forwards a slot's 1.0 at once).
    if (runs > 1) sink.report(1.0, "done", finished[static_cast<std::size_t>(s)]->objective);
  });
  return finished;
}

// The finished runs worth keeping, in start order whichever finished first:
// every ensemble member, or the multi-start's lowest J. `evaluations` gets
// the evaluations of all finished runs.
std::vector<Run> keptRuns(std::vector<std::optional<Run>>& finished, bool isEnsemble, long& evaluations) {
  std::vector<Run> done;
  for (std::optional<Run>& run : finished) {
    if (!run) continue;
    evaluations += run->evaluations;
    if (isEnsemble)
      done.push_back(std::move(*run));
    else if (done.empty() || run->objective < done.front().objective)
      done.assign(1, std::move(*run));
  }
  return done;
}

// The provenance note of a tuned model (appended to the start's).
std::string tunedNote(const TuneOptions& options, const TuneResult& result, std::size_t trialCount) {
  const bool isEnsemble = options.ensemble > 1;
  std::ostringstream note;
  note.precision(4);
  note << "tuned by stepfis (" << options.algorithm << (options.searchRules ? " + rule search" : "")
       << (isEnsemble ? std::string(options.ensembleTrim < 0.5 ? ", fitted to the trimmed mean of " : ", fitted to the median of ") +
                            std::to_string(options.ensemble) + " members"
                      : "")
       << (options.fitScales
               ? ", from the start scaled (step length x " + std::to_string(result.lengthScale).substr(0, 5) +
                     ", strength x " + std::to_string(result.strengthScale).substr(0, 5) + ")"
               : "")
       << ", " << result.evaluations << " evaluations, J " << result.startObjective << " -> " << result.finalObjective
       << " cm^2) on " << trialCount << " trial(s)";
  return note.str();
}

// The usual tuning: multi-start, or an ensemble fitted to its median
// surface, from `start` (the prior, or the prior scaled to the subject).
TuneResult tuneByRuns(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                      TuneResult result, Clock::time_point began, ProgressSink& progress) {
  result.pullWeight = options.objective.pullWeight;
  const bool isEnsemble = options.ensemble > 1;
  const int runs = isEnsemble ? options.ensemble : options.starts;
  const int slots = runs + (isEnsemble ? 1 : 0);  // progress: the ensemble's fit takes one more
  std::vector<std::optional<Run>> finished = searchRuns(start, trials, options, progress, runs, slots);
  const double startObjective = finished.front() ? finished.front()->startObjective : 0.0;
  long evaluations = 0;
  std::vector<Run> done = keptRuns(finished, isEnsemble, evaluations);
  // Multi-start (and a cancelled ensemble) keeps the lowest J found.
  Run best = *std::min_element(done.begin(), done.end(), [](const Run& a, const Run& b) { return a.objective < b.objective; });
  const ParameterMap map(start, options.map);
  if (isEnsemble && done.size() > 1 && !progress.cancelled()) {
    SubProgress sink(progress, static_cast<double>(runs) / slots, 1.0, "");
    best = distill(start, trials, done, options, sink, result.ensembleSpreadCm, result.distillationErrorCm);
    Objective j(trials, options.objective);  // J of the fit on the subject's own trials
    best.objective = j.dataLoss(best.model) + j.pull(best.x, map.initial(), map.lowerBounds(), map.upperBounds());
    evaluations += best.evaluations;
  }
  result.cancelled = progress.cancelled();
  if (result.cancelled) best.stopReason = "cancelled";

  result.model = std::move(best.model);
  result.ruleChanges = best.ruleChanges;
  result.parameters = best.x;
  result.parameterNames = map.names();
  result.startObjective = startObjective;
  result.finalObjective = best.objective;
  result.evaluations = evaluations;
  result.stopReason = best.stopReason;
  result.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  result.projectionError = map.projectionError();
  const fis::ValidationReport check = fis::validate(result.model);
  if (!check.ok()) throw std::logic_error("tuning produced an invalid model (a bug in the parameter map):\n" + check.summary());
  const std::string note = tunedNote(options, result, trials.size());
  result.model.metadata.provenance = start.metadata.provenance.empty() ? note : start.metadata.provenance + "; " + note;
  progress.report(1.0, "done: " + std::to_string(result.evaluations) + " evaluations", result.finalObjective);
  return result;
}

TuneResult tuneStages(const fis::Engine& given, const std::vector<TrialData>& trials, const TuneOptions& options,
                      ProgressSink& progress) {
  if (options.gridOverModel && !options.objective.gridCover) {
    TuneOptions covered = options;
    covered.objective.gridCover = inputBoxOf(given);
    return tuneStages(given, trials, covered, progress);
  }

  TuneResult result;
  const auto began = Clock::now();
  // The search starts from (and is pulled towards) the prior, or the prior
  // scaled to the subject.
  fis::Engine start = given;
  if (options.fitScales) {
    const ScaleFit fit = fitScales(given, trials, options.objective);
    start = scaledModel(given, fit.scales);
    result.lengthScale = fit.scales.length;
    result.strengthScale = fit.scales.strength;
  }
  if (options.scalesOnly) return scaledPriorResult(start, trials, options, result, began, progress);
  if (!options.pullCandidates.empty() && trials.size() >= 2)
    return tuneWithChosenPull(given, start, trials, options, std::move(result), began, progress);
  // After the pull's cross-validation: each fold makes its own law and copy.
  if (options.lawFirst) return tuneFromLaw(start, trials, options, std::move(result), began, progress);
  return tuneByRuns(start, trials, options, std::move(result), began, progress);
}

}  // namespace

TuneResult tune(const fis::Engine& given, const std::vector<TrialData>& trials, const TuneOptions& options,
                ProgressSink& progress) {
  checkTuneInputs(given, trials, options);
  TuneResult result = tuneStages(given, trials, options, progress);
  // Kept with the model, so that a walk it is run on can be placed against them (walk_coverage.h).
  result.model.metadata.tuningWalks = summarizeTuningWalks(trials);
  return result;
}

}  // namespace stepfis::tuning
