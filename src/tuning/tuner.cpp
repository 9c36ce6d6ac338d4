#include "tuning/tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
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
#include "tuning/tune_options_check.h"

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
  int ruleSweep() {
    std::optional<fis::RuleTable> table = fis::ruleTableOf(work_);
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
          fis::setRuleTable(work_, *table);
          const double f = value(x_, work_);
          if (f < current - 1e-12 * std::abs(current)) {
            current = f;
            bestTerm = t;
          }
          report("rule search");
        }
        table->set(r, c, bestTerm);
        fis::setRuleTable(work_, *table);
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
};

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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The ensemble's surface at the trials' steps and on a grid over them, as one
// trial with a per-step target at each point: the members' median there (an
// occasional member from a worse optimum does not drag it; with 8 members the
// mean was 0.68 % long on the demo validation walks where one member was
// 3.5 % long, the median 0.08 %).
TrialData medianSurfaceTrial(const std::vector<Run>& members, const std::vector<std::pair<double, double>>& points,
                           const std::vector<std::vector<double>>& predicted) {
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
    target.targetCm.push_back(median(at));
  }
  target.matchedSteps = target.stepCount();
  return target;
}

// Fits one model to the members' median surface (TuneOptions::ensemble): a
// continuous search on the squared difference, from the member closest to it,
// that member's rules kept. Fills `spread` and `error` (RMS, cm).
Run distill(const fis::Engine& start, const std::vector<TrialData>& trials, const std::vector<Run>& members,
            const TuneOptions& options, ProgressSink& progress, double& spread, double& error) {
  auto points = Objective::gather(trials, ObjectiveOptions{});  // the steps
  const auto grid = Objective::inputGrid(trials, options.distillGrid);
  points.insert(points.end(), grid.begin(), grid.end());
  std::vector<std::vector<double>> predicted;  // members x points
  for (const Run& m : members) predicted.push_back(predict(m.model, points));
  const TrialData target = medianSurfaceTrial(members, points, predicted);
  std::vector<double> distance(members.size());
  double spreadSum = 0.0;
  for (std::size_t m = 0; m < members.size(); ++m) {
    distance[m] = rms(predicted[m], target.targetCm);
    spreadSum += distance[m] * distance[m];
  }
  spread = std::sqrt(spreadSum / static_cast<double>(members.size()));
  const auto closest = static_cast<std::size_t>(std::min_element(distance.begin(), distance.end()) - distance.begin());

  TuneOptions fit = options;
  fit.objective = ObjectiveOptions{};
  fit.objective.threads = options.objective.threads;
  fit.searchRules = false;
  fit.starts = 1;
  fit.ensemble = 1;
  Search search(start, {target}, fit, progress, members[closest].x, members[closest].model);
  search.report("fit to the members' median", true);
  (void)runRounds(search, fit, progress);
  Run out{search.model(), search.x(), 0.0, members[closest].ruleChanges, search.stopReason(), search.objective().evaluations()};
  error = rms(predict(out.model, points), target.targetCm);
  return out;
}

}  // namespace

TuneResult tune(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                ProgressSink& progress) {
  // A clear error before any work.
  if (const auto problem = validateTuneOptions(options, tuneOptionName)) throw std::invalid_argument(problem->message);
  if (trials.empty()) throw TrainingDataError("no trials to tune on");
  const fis::ValidationReport report = fis::validate(start);
  if (!report.ok()) throw std::invalid_argument("the starting model is invalid:\n" + report.summary());
  if (start.inputCount() != 2)
    throw std::invalid_argument("the tuner needs a two-input model (frequency, strength); this one has " +
                                std::to_string(start.inputCount()) + " inputs");
  if (options.searchRules && !fis::ruleTableOf(start))
    throw std::invalid_argument("the rule search needs rules that form a frequency x strength table (plain AND rules, weight 1, "
                                "one per cell); this model's rules do not");

  TuneResult result;
  const auto began = Clock::now();
  std::deque<SubProgress> sinks;  // outlive the searches that report to them
  const bool isEnsemble = options.ensemble > 1;
  const int runs = isEnsemble ? options.ensemble : options.starts;
  const int slots = runs + (isEnsemble ? 1 : 0);  // progress: the ensemble's fit takes one more
  const auto subSink = [&](int s, const std::string& prefix) -> ProgressSink& {
    if (slots == 1) return progress;
    return sinks.emplace_back(progress, static_cast<double>(s) / slots, static_cast<double>(s + 1) / slots, prefix);
  };
  std::vector<Run> done;
  long evaluations = 0;
  double startObjective = 0.0;
  for (int s = 0; s < runs; ++s) {
    if (s > 0 && progress.cancelled()) break;
    ProgressSink& sink =
        subSink(s, (isEnsemble ? "member " : "start ") + std::to_string(s + 1) + "/" + std::to_string(runs) + ": ");
    Search search(start, trials, options, sink, s);
    if (s == 0) startObjective = search.startObjective();
    search.report("start", true);
    const int changes = runRounds(search, options, sink);
    evaluations += search.objective().evaluations();
    fis::Engine model = search.model();
    search.map().applyTo(search.x(), model);
    Run run{std::move(model), search.x(), search.best(), changes, search.stopReason(), search.objective().evaluations()};
    if (isEnsemble)
      done.push_back(std::move(run));
    else if (done.empty() || run.objective < done.front().objective)
      done.assign(1, std::move(run));
  }
  // Multi-start (and a cancelled ensemble) keeps the lowest J found.
  Run best = *std::min_element(done.begin(), done.end(), [](const Run& a, const Run& b) { return a.objective < b.objective; });
  const ParameterMap map(start, options.map);
  if (isEnsemble && done.size() > 1 && !progress.cancelled()) {
    ProgressSink& sink = subSink(runs, "");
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
  std::ostringstream note;
  note.precision(4);
  note << "tuned by stepfis (" << options.algorithm << (options.searchRules ? " + rule search" : "")
       << (isEnsemble ? ", fitted to the median of " + std::to_string(options.ensemble) + " members" : "") << ", "
       << result.evaluations << " evaluations, J " << result.startObjective << " -> " << result.finalObjective
       << " cm^2) on " << trials.size() << " trial(s)";
  result.model.metadata.provenance =
      start.metadata.provenance.empty() ? note.str() : start.metadata.provenance + "; " + note.str();
  progress.report(1.0, "done: " + std::to_string(result.evaluations) + " evaluations", result.finalObjective);
  return result;
}

}  // namespace stepfis::tuning
