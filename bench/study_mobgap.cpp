// A study of step-length laws on the real per-step lengths of mobgap-lab
// (lower-back IMU, motion-capture step lengths, three people, two or three
// walks each). Per person: the steps with a true length (as `stepfis tune`
// sees them: the same chain, the same matching), their spread per walk,
// Weinberg's residual within and between walks, and each law fitted and
// judged leave-one-walk-out (the same folds as `stepfis tune`'s
// cross-validation). Every cross-validated error is split into its per-walk
// bias and its scatter about it: MSE = mean over steps of the walk's mean
// residual squared + the walk's variance about that mean.
//
//   study_mobgap [--dataset DIR] [--report TUNE_REPORT.json]... [--steps-csv FILE] [--bootstrap N]
//   study_mobgap --choose-among DIR
//
// --report: a `stepfis tune --report R.json` of one of the people; its
// cross-validated fuzzy and Weinberg estimates are split the same way.
// --steps-csv: every step with a true length (inputs, target, law estimates).
// --bootstrap N: steps resampled within the person N times (default 2000):
// the 5-95 % interval of each law's CV RMSE minus Weinberg's. Steps of one
// walk are not independent, so the interval is optimistic.
//
// --choose-among DIR: DIR holds `stepfis tune --report` files named
// SETTING-PERSON.json (model files and others are ignored); for each person
// held out, the setting with the lowest mean cross-validated fuzzy / Weinberg
// RMSE ratio on the other people, judged on the person held out, beside the
// setting that person does best with (the in-sample choice).
//
// A program that prints figures for docs/tuning.md, not a benchmark.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "minimum_norm_fit.h"
#include "cli/cli_args.h"
#include "io/atomic_file.h"
#include "io/json_fields.h"
#include "tuning/anchor_surface.h"
#include "tuning/trial_loader.h"

using namespace stepfis;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One detected step that has a true length.
struct Step {
  int trial = 0;
  double frequencyHz = 0.0;
  double strengthG = 0.0;
  double rangeG = 0.0;  // vertical a_max - a_min (Weinberg's input before the 4th root)
  double targetCm = 0.0;
  std::map<std::string, double> reported;  // estimates from a tune report, by name
};

struct Person {
  std::string id;
  std::vector<std::string> trials;
  std::vector<Step> steps;
};

// A law linear in its coefficients, in L or in ln L.
struct Law {
  std::string name;
  std::string formula;
  std::function<std::vector<double>(const Step&)> basis;
  bool logTarget = false;
};

std::vector<Law> laws() {
  const auto u = [](const Step& s) { return std::pow(s.strengthG, 0.25); };
  const auto w = [](const Step& s) { return std::pow(s.rangeG, 0.25); };
  return {
      {"constant", "c", [](const Step&) { return std::vector<double>{1.0}; }, false},
      {"weinberg", "K (amax-amin)^0.25", [=](const Step& s) { return std::vector<double>{w(s)}; }, false},
      {"weinberg+offset", "b0 + b1 (amax-amin)^0.25", [=](const Step& s) { return std::vector<double>{1.0, w(s)}; }, false},
      {"strength^0.25", "K g^0.25", [=](const Step& s) { return std::vector<double>{u(s)}; }, false},
      {"strength^0.25+offset", "b0 + b1 g^0.25", [=](const Step& s) { return std::vector<double>{1.0, u(s)}; }, false},
      {"anchor-4", "b0 + b1 u + b2 f + b3 f u",
       [=](const Step& s) { return std::vector<double>{1.0, u(s), s.frequencyHz, s.frequencyHz * u(s)}; }, false},
      {"pendulum-range", "c sqrt(amax-amin) / f",
       [](const Step& s) { return std::vector<double>{std::sqrt(s.rangeG) / s.frequencyHz}; }, false},
      {"pendulum-strength", "c sqrt(g / f)",
       [](const Step& s) { return std::vector<double>{std::sqrt(s.strengthG / s.frequencyHz)}; }, false},
      {"log-range", "ln L = a + b ln(amax-amin) + c ln f",
       [](const Step& s) { return std::vector<double>{1.0, std::log(s.rangeG), std::log(s.frequencyHz)}; }, true},
      {"log-strength", "ln L = a + b ln g + c ln f",
       [](const Step& s) { return std::vector<double>{1.0, std::log(s.strengthG), std::log(s.frequencyHz)}; }, true},
  };
}

// Least squares of the law's coefficients on `fit`.
Eigen::VectorXd fitLaw(const Law& law, const std::vector<const Step*>& fit) {
  return bench::minimumNormFit(fit, law.basis, [&](const Step& s) { return law.logTarget ? std::log(s.targetCm) : s.targetCm; });
}

// The law fitted on `fit`; its estimates for `judge` (cm).
std::vector<double> fitAndPredict(const Law& law, const std::vector<const Step*>& fit, const std::vector<const Step*>& judge) {
  const Eigen::VectorXd c = fitLaw(law, fit);
  std::vector<double> out;
  for (const Step* s : judge) {
    const auto row = law.basis(*s);
    double v = 0.0;
    for (Eigen::Index j = 0; j < c.size(); ++j) v += c(j) * row[static_cast<std::size_t>(j)];
    out.push_back(law.logTarget ? std::exp(v) : v);
  }
  return out;
}

// The project's anchor surface (its own choice of 2-4 terms) fitted on `fit`.
std::vector<double> anchorPredict(const std::vector<const Step*>& fit, const std::vector<const Step*>& judge) {
  std::vector<tuning::AnchorPoint> points;
  for (const Step* s : fit) points.push_back({s->frequencyHz, s->strengthG, s->targetCm, 1.0, s->trial});
  const auto surface = tuning::fitAnchorSurface(points);
  std::vector<double> out;
  for (const Step* s : judge) out.push_back(surface ? surface->lengthCm(s->frequencyHz, s->strengthG) : kNaN);
  return out;
}

using Predictor = std::function<std::vector<double>(const std::vector<const Step*>&, const std::vector<const Step*>&)>;

// Leave-one-walk-out estimates, one per step of the person (in step order).
std::vector<double> leaveOneWalkOut(const Person& p, const Predictor& predict) {
  std::vector<double> est(p.steps.size(), kNaN);
  for (std::size_t t = 0; t < p.trials.size(); ++t) {
    std::vector<const Step*> fit, judge;
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      if (p.steps[i].trial == static_cast<int>(t)) {
        judge.push_back(&p.steps[i]);
        at.push_back(i);
      } else {
        fit.push_back(&p.steps[i]);
      }
    }
    if (fit.empty() || judge.empty()) continue;
    const auto e = predict(fit, judge);
    for (std::size_t j = 0; j < at.size(); ++j) est[at[j]] = e[j];
  }
  return est;
}

std::vector<double> inSample(const Person& p, const Predictor& predict) {
  std::vector<const Step*> all;
  for (const Step& s : p.steps) all.push_back(&s);
  return predict(all, all);
}

// RMSE and its split into per-walk bias and scatter about it (cm).
struct Split {
  double rmse = kNaN, bias = kNaN, scatter = kNaN;
  int steps = 0;  // steps judged (a fold the law cannot fit judges none)
  std::vector<double> walkBias;  // mean residual per walk
  std::vector<double> walkRmse;
};

Split split(const Person& p, const std::vector<double>& est) {
  Split s;
  const std::size_t walks = p.trials.size();
  std::vector<double> sum(walks, 0.0), sq(walks, 0.0);
  std::vector<int> n(walks, 0);
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    if (!std::isfinite(est[i])) continue;
    const double r = est[i] - p.steps[i].targetCm;
    const auto t = static_cast<std::size_t>(p.steps[i].trial);
    sum[t] += r;
    sq[t] += r * r;
    ++n[t];
  }
  double total = 0.0, biasPart = 0.0;
  int count = 0;
  for (std::size_t t = 0; t < walks; ++t) {
    const double mean = n[t] ? sum[t] / n[t] : kNaN;
    s.walkBias.push_back(mean);
    s.walkRmse.push_back(n[t] ? std::sqrt(sq[t] / n[t]) : kNaN);
    if (!n[t]) continue;
    total += sq[t];
    biasPart += n[t] * mean * mean;
    count += n[t];
  }
  s.steps = count;
  if (count == 0) return s;
  s.rmse = std::sqrt(total / count);
  s.bias = std::sqrt(biasPart / count);
  s.scatter = std::sqrt(std::max(0.0, total - biasPart) / count);
  return s;
}

// 5 and 95 % of (RMSE of a) - (RMSE of b) over steps resampled with replacement.
std::pair<double, double> bootstrapDifference(const Person& p, const std::vector<double>& a, const std::vector<double>& b,
                                              int reps) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, p.steps.size() - 1);
  std::vector<double> diffs;
  for (int r = 0; r < reps; ++r) {
    double sa = 0.0, sb = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      const std::size_t j = pick(rng);
      if (!std::isfinite(a[j]) || !std::isfinite(b[j])) continue;  // a fold the law cannot fit
      const double ra = a[j] - p.steps[j].targetCm, rb = b[j] - p.steps[j].targetCm;
      sa += ra * ra;
      sb += rb * rb;
      ++n;
    }
    if (n > 0) diffs.push_back(std::sqrt(sa / n) - std::sqrt(sb / n));
  }
  if (diffs.empty()) return {kNaN, kNaN};
  std::sort(diffs.begin(), diffs.end());
  const auto q = [&](double f) { return diffs[static_cast<std::size_t>(f * static_cast<double>(diffs.size() - 1))]; };
  return {q(0.05), q(0.95)};
}

struct Settings {
  fs::path dataset = fs::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab";
  std::vector<std::string> reports;
  std::string stepsCsv;
  int bootstrap = 2000;
  std::string chooseAmong;
  bool help = false;
};

constexpr const char* kUsage =
    "usage: study_mobgap [--dataset DIR] [--report TUNE_REPORT.json]... [--steps-csv FILE] [--bootstrap N]\n"
    "       study_mobgap --choose-among DIR\n";

// Throws cli::UsageError naming the option.
Settings parse(int argc, char** argv) {
  const cli::Args args(std::vector<std::string>(argv + 1, argv + argc),
                       {"dataset", "report", "steps-csv", "bootstrap", "choose-among"}, {"help"});
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals().front() + "'");
  Settings s;
  s.help = args.help();
  if (auto d = args.get("dataset")) s.dataset = *d;
  s.reports = args.all("report");
  if (auto f = args.get("steps-csv")) s.stepsCsv = *f;
  if (auto d = args.get("choose-among")) s.chooseAmong = *d;
  if (auto n = args.optionalInteger("bootstrap")) {
    if (*n < 1 || *n > 1000000) throw cli::UsageError("--bootstrap must be in 1..1000000");
    s.bootstrap = static_cast<int>(*n);
  }
  return s;
}

// The people of the dataset: recordings grouped by the stem's first field.
std::vector<Person> loadPeople(const fs::path& dataset) {
  std::map<std::string, std::vector<fs::path>> byId;
  for (const fs::path& r : tuning::walkRecordingsIn(dataset)) {
    const std::string stem = r.stem().string();
    byId[stem.substr(0, stem.find('-'))].push_back(r);
  }
  std::vector<Person> people;
  for (const auto& [id, recordings] : byId) {
    io::SubjectProfile profile;
    profile.id = "mobgap-" + id;
    const tuning::LoadOptions options = tuning::loadOptionsFor(profile);
    Person p;
    p.id = id;
    for (const fs::path& r : recordings) {
      const tuning::TrialData trial = tuning::loadTrial(r, options);
      for (std::size_t i = 0; i < trial.steps.size(); ++i) {
        if (std::isnan(trial.targetCm[i])) continue;
        const auto& f = trial.steps[i];
        p.steps.push_back({static_cast<int>(p.trials.size()), f.frequencyHz, f.strengthG, f.verticalMaxG - f.verticalMinG,
                           trial.targetCm[i], {}});
        p.steps.back().reported["detected_index"] = static_cast<double>(i);
      }
      p.trials.push_back(trial.name);
    }
    people.push_back(std::move(p));
  }
  return people;
}

// Adds a tune report's cross-validated estimates to the steps of its person.
void addReport(std::vector<Person>& people, const std::string& file) {
  const auto j = io::parseJsonText(io::readTextFile(file), file);
  for (const auto& t : j.at("trials")) {
    const std::string name = t.at("trial").get<std::string>();
    for (Person& p : people) {
      const auto it = std::find(p.trials.begin(), p.trials.end(), name);
      if (it == p.trials.end()) continue;
      const int trial = static_cast<int>(it - p.trials.begin());
      for (const char* key : {"cv_fuzzy", "cv_weinberg"}) {
        const auto lengths = t.at(key).at("lengths_cm").get<std::vector<double>>();
        for (Step& s : p.steps) {
          if (s.trial != trial) continue;
          const auto i = static_cast<std::size_t>(s.reported["detected_index"]);
          if (i >= lengths.size())
            throw std::runtime_error(file + ": trial '" + name + "' has fewer steps than this chain detects");
          s.reported[key] = lengths[i];
        }
      }
    }
  }
}

void printSpread(const Person& p) {
  std::printf("\n== %s: %zu steps with truth in %zu walks\n", p.id.c_str(), p.steps.size(), p.trials.size());
  std::printf("%-22s %5s %18s %18s %18s %22s\n", "walk", "steps", "f Hz mean/sd", "g mean/sd", "amax-amin mean/sd",
              "true cm mean/sd [min,max]");
  for (std::size_t t = 0; t < p.trials.size(); ++t) {
    std::vector<const Step*> w;
    for (const Step& s : p.steps)
      if (s.trial == static_cast<int>(t)) w.push_back(&s);
    const auto stat = [&](auto get) {
      double m = 0.0, v = 0.0;
      for (const Step* s : w) m += get(*s);
      m /= static_cast<double>(w.size());
      for (const Step* s : w) v += (get(*s) - m) * (get(*s) - m);
      return std::pair{m, w.size() > 1 ? std::sqrt(v / static_cast<double>(w.size() - 1)) : 0.0};
    };
    const auto [fm, fs_] = stat([](const Step& s) { return s.frequencyHz; });
    const auto [gm, gs] = stat([](const Step& s) { return s.strengthG; });
    const auto [rm, rs] = stat([](const Step& s) { return s.rangeG; });
    const auto [lm, ls] = stat([](const Step& s) { return s.targetCm; });
    double lo = 1e9, hi = -1e9;
    for (const Step* s : w) lo = std::min(lo, s->targetCm), hi = std::max(hi, s->targetCm);
    std::printf("%-22s %5zu %9.2f / %-6.2f %9.2f / %-6.2f %9.3f / %-6.3f %7.1f / %-4.1f [%5.1f, %5.1f]\n",
                p.trials[t].c_str(), w.size(), fm, fs_, gm, gs, rm, rs, lm, ls, lo, hi);
  }
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

// What each fold asks: the held-out walk's steps against the box (2nd-98th
// percentile of frequency and strength) of the steps it is fitted on, the box
// the tuner's smoothness and anchor grids span.
void printFolds(const Person& p) {
  for (std::size_t t = 0; t < p.trials.size(); ++t) {
    std::vector<double> f, g;
    for (const Step& s : p.steps)
      if (s.trial != static_cast<int>(t)) f.push_back(s.frequencyHz), g.push_back(s.strengthG);
    if (f.size() < 2) continue;
    const double f0 = quantile(f, 0.02), f1 = quantile(f, 0.98), g0 = quantile(g, 0.02), g1 = quantile(g, 0.98);
    int outside = 0, lowG = 0, n = 0;
    for (const Step& s : p.steps) {
      if (s.trial != static_cast<int>(t)) continue;
      ++n;
      const bool out = s.frequencyHz < f0 || s.frequencyHz > f1 || s.strengthG < g0 || s.strengthG > g1;
      outside += out;
      lowG += s.strengthG < g0;
    }
    std::printf("fold leaving out %-20s fitted on %3zu steps (f %.2f-%.2f Hz, g %.2f-%.2f): %d of %d held-out steps "
                "outside that box (%d below its strength)\n",
                p.trials[t].c_str(), f.size(), f0, f1, g0, g1, outside, n, lowG);
  }
}

void printSplit(const char* name, const char* kind, const Split& s) {
  std::printf("  %-22s %-8s RMSE %6.2f = bias %6.2f (+) scatter %6.2f   per walk: bias", name, kind, s.rmse, s.bias,
              s.scatter);
  for (double b : s.walkBias) std::printf(" %+6.2f", b);
  std::printf("  rmse");
  for (double r : s.walkRmse) std::printf(" %6.2f", r);
  std::printf("\n");
}

// The law chosen on the other people (lowest mean CV RMSE / Weinberg's CV
// RMSE), judged on the person held out, beside that person's own best.
// Ties go to the law listed first (the simpler one).
void printLeaveOnePersonOut(const std::map<std::string, std::map<std::string, double>>& cv,
                            const std::vector<std::string>& order) {
  const auto& wb = cv.at("weinberg");
  std::printf("\nleave-one-person-out choice of the law (criterion: mean CV RMSE / Weinberg's CV RMSE on the others)\n");
  for (const auto& [held, wbHeld] : wb) {
    std::string chosen, best;
    double chosenScore = 1e300, bestRmse = 1e300;
    for (const std::string& law : order) {
      const auto& byPerson = cv.at(law);
      double score = 0.0;
      for (const auto& [person, rmse] : byPerson)
        if (person != held) score += std::isfinite(rmse) ? rmse / wb.at(person) : 1e300;
      if (score < chosenScore - 1e-9) chosenScore = score, chosen = law;  // equal fits of one family: the first
      const double own = byPerson.at(held);
      if (std::isfinite(own) && own < bestRmse) bestRmse = own, best = law;
    }
    std::printf("  held out %-6s chosen %-22s CV %6.2f (Weinberg %6.2f)   its own best: %-22s %6.2f\n", held.c_str(),
                chosen.c_str(), cv.at(chosen).at(held), wbHeld, best.c_str(), bestRmse);
  }
}

using CvByLaw = std::map<std::string, std::map<std::string, double>>;  // law -> person -> CV RMSE

// One law's line: its CV RMSE split into between and within walks, the
// 5-95 % bootstrap interval of its difference to Weinberg's, its in-sample RMSE.
void reportLaw(const Person& p, const std::string& name, const std::string& formula, const std::vector<double>& cv,
               const std::vector<double>& fitted, const std::vector<double>& wbCv, int bootstrap, CvByLaw& cvRmse) {
  const Split s = split(p, cv);
  const auto [lo, hi] = bootstrapDifference(p, cv, wbCv, bootstrap);
  std::printf("%-22s %-36s CV %6.2f (bias %5.2f, scatter %5.2f) vs Weinberg [%+5.2f, %+5.2f]", name.c_str(),
              formula.c_str(), s.rmse, s.bias, s.scatter, lo, hi);
  std::printf("  in-sample %5.2f", split(p, fitted).rmse);
  if (s.steps < static_cast<int>(p.steps.size())) std::printf("  (only %d steps: a fold cannot be fitted)", s.steps);
  std::printf("\n");
  cvRmse[name][p.id] = s.steps == static_cast<int>(p.steps.size()) ? s.rmse : kNaN;
}

// Every law's leave-one-walk-out estimates, then the anchor's (last), each
// reported; a law's line is followed by its coefficients on all walks.
std::vector<std::vector<double>> reportLaws(const Person& p, const std::vector<double>& wbCv, int bootstrap,
                                            CvByLaw& cvRmse) {
  std::vector<std::vector<double>> cvAll;
  for (const Law& law : laws()) {
    const Predictor pr = [&](const auto& f, const auto& j) { return fitAndPredict(law, f, j); };
    cvAll.push_back(leaveOneWalkOut(p, pr));
    const auto fitted = inSample(p, pr);
    reportLaw(p, law.name, law.formula, cvAll.back(), fitted, wbCv, bootstrap, cvRmse);
    std::vector<const Step*> all;
    for (const Step& s : p.steps) all.push_back(&s);
    const Eigen::VectorXd c = fitLaw(law, all);
    std::printf("%24s coefficients on all walks:", "");
    for (Eigen::Index j = 0; j < c.size(); ++j) std::printf(" %.3f", c(j));
    std::printf("\n");
  }
  cvAll.push_back(leaveOneWalkOut(p, anchorPredict));
  const auto anchorFitted = inSample(p, anchorPredict);
  reportLaw(p, "anchor-chosen", "tuning::fitAnchorSurface (2-4 terms)", cvAll.back(), anchorFitted, wbCv, bootstrap,
            cvRmse);
  return cvAll;
}

// The per-walk splits of Weinberg's and the anchor's CV errors, and of the
// tune reports' (when added), with the reports' difference to Weinberg's.
void printWalkSplits(const Person& p, const std::vector<double>& wbCv, const std::vector<double>& anchorCv,
                     int bootstrap) {
  std::printf("per-walk split of the CV errors (walks in the order above)\n");
  printSplit("weinberg", "CV", split(p, wbCv));
  printSplit("anchor-chosen", "CV", split(p, anchorCv));
  for (const char* key : {"cv_fuzzy", "cv_weinberg"}) {
    if (!p.steps.front().reported.contains(key)) continue;
    std::vector<double> est;
    for (const Step& s : p.steps) est.push_back(s.reported.at(key));
    printSplit(key, "report", split(p, est));
    const auto [lo, hi] = bootstrapDifference(p, est, wbCv, bootstrap);
    std::printf("  %s minus this program's Weinberg CV: 5-95 %% [%+5.2f, %+5.2f] cm\n", key, lo, hi);
  }
}

// One row per step: where it sits, its target, and every law's CV estimate.
void writeSteps(std::ofstream& csv, const Person& p, const std::vector<std::vector<double>>& cvAll) {
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const Step& s = p.steps[i];
    csv << p.id << "," << p.trials[static_cast<std::size_t>(s.trial)] << "," << s.frequencyHz << "," << s.strengthG
        << "," << s.rangeG << "," << s.targetCm;
    for (const auto& e : cvAll) csv << "," << e[i];
    csv << "\n";
  }
}

// One person's study: the spread and folds, Weinberg in-sample and
// leave-one-walk-out, every law against it; the steps to `csv` when open.
void studyPerson(const Person& p, int bootstrap, std::ofstream& csv, CvByLaw& cvRmse) {
  printSpread(p);
  printFolds(p);
  const Predictor weinberg = [&](const auto& f, const auto& j) { return fitAndPredict(laws()[1], f, j); };
  const auto wbAll = inSample(p, weinberg);
  const Split wbIn = split(p, wbAll);
  std::printf("Weinberg fitted on all walks: residual RMSE %.2f = between walks %.2f (+) within walks %.2f cm\n",
              wbIn.rmse, wbIn.bias, wbIn.scatter);
  const auto wbCv = leaveOneWalkOut(p, weinberg);
  std::printf("laws, leave-one-walk-out (bootstrap: 5-95 %% of CV RMSE minus Weinberg's, %d resamplings of steps)\n",
              bootstrap);
  cvRmse["weinberg"][p.id] = split(p, wbCv).rmse;
  const std::vector<std::vector<double>> cvAll = reportLaws(p, wbCv, bootstrap, cvRmse);
  printWalkSplits(p, wbCv, cvAll.back(), bootstrap);
  if (csv.is_open()) writeSteps(csv, p, cvAll);  // a default-constructed stream tests true
}

}  // namespace

struct CvFigures {
  double first = kNaN;   // CV fuzzy per-step RMSE (cm)
  double second = kNaN;  // CV Weinberg per-step RMSE (cm)
  int steps = 0;
};
using SettingsTable = std::map<std::string, std::map<std::string, CvFigures>>;

// Per setting, per person: the CV figures of the tune reports in `dir`.
SettingsTable readSettings(const fs::path& dir) {
  SettingsTable out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string stem = entry.path().stem().string();
    const std::size_t dash = stem.rfind('-');
    if (entry.path().extension() != ".json" || dash == std::string::npos) continue;
    const auto j = io::parseJsonText(io::readTextFile(entry.path()), entry.path().string());
    if (!j.contains("cv_fuzzy")) continue;  // a model, not a report
    out[stem.substr(0, dash)][stem.substr(dash + 1)] = {j.at("cv_fuzzy").at("per_step_rmse_cm").get<double>(),
                                                        j.at("cv_weinberg").at("per_step_rmse_cm").get<double>(),
                                                        j.at("cv_fuzzy").at("per_step_count").get<int>()};
  }
  return out;
}

// For each person held out: the setting with the lowest score num/den summed
// over the other people, judged on the one held out.
template <class Score>
void printChoice(const SettingsTable& table, const std::set<std::string>& people, const char* criterion, Score score) {
  std::printf("\nleave-one-person-out choice, lowest %s on the other people\n", criterion);
  for (const std::string& held : people) {
    std::string chosen, best;
    double chosenScore = 1e300, bestRatio = 1e300;
    for (const auto& [setting, byPerson] : table) {
      if (byPerson.size() != people.size()) continue;  // every person measured
      double num = 0.0, den = 0.0;
      for (const auto& [person, v] : byPerson)
        if (person != held) score(v, num, den);
      if (num / den < chosenScore) chosenScore = num / den, chosen = setting;
      const auto& own = byPerson.at(held);
      if (own.first / own.second < bestRatio) bestRatio = own.first / own.second, best = setting;
    }
    const auto& c = table.at(chosen).at(held);
    const auto& b = table.at(best).at(held);
    std::printf("  held out %-6s chosen %-20s fuzzy %6.2f / Weinberg %6.2f   its own best: %-20s %6.2f / %6.2f\n",
                held.c_str(), chosen.c_str(), c.first, c.second, best.c_str(), b.first, b.second);
  }
}

int chooseSettings(const fs::path& dir) {
  const auto table = readSettings(dir);
  std::set<std::string> people;
  for (const auto& [setting, byPerson] : table)
    for (const auto& [person, v] : byPerson) people.insert(person);
  std::printf("%-22s", "setting (fuzzy/Weinberg)");
  for (const std::string& p : people) std::printf(" %17s", p.c_str());
  std::printf("  ahead\n");
  for (const auto& [setting, byPerson] : table) {
    std::printf("%-22s", setting.c_str());
    int ahead = 0;
    for (const std::string& p : people) {
      const auto it = byPerson.find(p);
      if (it == byPerson.end()) std::printf(" %17s", "-");
      else std::printf(" %7.2f / %7.2f", it->second.first, it->second.second), ahead += it->second.first <= it->second.second;
    }
    std::printf("  %d\n", ahead);
  }
  printChoice(table, people, "mean of the fuzzy/Weinberg CV RMSE ratios", [](const CvFigures& v, double& num, double& den) {
    num += v.first / v.second;
    den += 1.0;
  });
  printChoice(table, people, "the pooled fuzzy/Weinberg CV MSE (every step alike)",
              [](const CvFigures& v, double& num, double& den) {
                num += v.steps * v.first * v.first;
                den += v.steps * v.second * v.second;
              });
  return 0;
}

int main(int argc, char** argv) {
  Settings settings;
  try {
    settings = parse(argc, argv);
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "study_mobgap: %s\n%s", e.what(), kUsage);
    return 2;
  }
  if (settings.help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!settings.chooseAmong.empty()) {
    try {
      return chooseSettings(settings.chooseAmong);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "study_mobgap: %s\n", e.what());
      return 1;
    }
  }
  std::vector<Person> people;
  try {
    people = loadPeople(settings.dataset);
    for (const std::string& r : settings.reports) addReport(people, r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study_mobgap: %s\n", e.what());
    return 1;
  }
  std::ofstream csv;
  if (!settings.stepsCsv.empty()) {
    csv.open(settings.stepsCsv);
    if (!csv) {
      std::fprintf(stderr, "study_mobgap: cannot write %s\n", settings.stepsCsv.c_str());
      return 1;
    }
    csv << "person,trial,frequency_hz,strength_g,range_g,target_cm";
    for (const Law& law : laws()) csv << ",cv_" << law.name;
    csv << ",cv_anchor-chosen\n";
  }
  CvByLaw cvRmse;
  for (const Person& p : people) studyPerson(p, settings.bootstrap, csv, cvRmse);
  std::vector<std::string> order;
  for (const Law& law : laws()) order.push_back(law.name);
  order.push_back("anchor-chosen");
  printLeaveOnePersonOut(cvRmse, order);
  return 0;
}
