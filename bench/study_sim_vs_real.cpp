// The simulator against mobgap-lab's real steps (lower-back IMU,
// motion-capture step lengths): for every real step with a true length, a
// simulated person of the same height, mass and sensor height walks straight
// at that step's true length and detected cadence; the same chain
// (tuning::trialFromRecording, as `stepfis tune` and study_mobgap) gives the
// simulated steps' features. Printed per person: the strength ratio sim / real
// at matched (length, cadence), the slopes of ln g on ln L and ln f in both,
// and the step-length laws judged leave-one-walk-out in both (the real walks'
// folds; each real step's simulated twin is in its walk's fold).
//
//   study_sim_vs_real [--dataset DIR] [--steps N] [--min-length-cm L] [--cadence detected|true] [--steady-only]
//   [--steps-csv FILE] [--bounce-cadence-exponent E] [--mid-stance-jitter S] [--free-step-time-cv C] [--fit-gait]
//                     [--design [--design-height-cm H] [--design-seed S] [--time-error SD]]
//
// --bounce-cadence-exponent, --mid-stance-jitter, --free-step-time-cv: the
// twins' gait style (sim::GaitStyle; default the plain pendulum). --fit-gait:
// first the leave-one-person-out fit of that style on a grid (printGaitFit):
// for each person, the style that agrees best with the other people's real
// steps, and how it agrees with this person's.
// --steps: steps of each simulated walk (default 12; the first three and the
// last two, initiation and stopping, are left out of the comparison).
// --min-length-cm: real steps shorter than L left out of everything (the
// shuffles of turns, which a straight twin does not walk).
// --steady-only: only real steps at least three from their bout's start and
// two from its end (no initiation or stopping).
// --cadence: the twin's cadence, the real step's detected frequency (default)
// or 1 / its motion-capture duration. The line "real*" is the real slopes
// with the motion-capture frequency, "sim*" the twins' with their true one.
// --steps-csv: one line per real step with its simulated twin.
// --design: also the population study's design question on one simulated
// person, with the simulator's strength and with a cadence-free one (see
// printDesignWhatIf); --time-error: the ln sd of the step-time error added in
// its third version (default 0.15, the real detector's on steady steps);
// --design-height-cm (170) and --design-seed (9000): the person and its walks.
//
// A program that prints figures for docs/simulator.md, not a benchmark.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <tuple>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "minimum_norm_fit.h"
#include "cli/cli_args.h"
#include "io/recording_reader.h"
#include "signal/mounting.h"
#include "sim/simulate.h"
#include "tuning/anchor_surface.h"
#include "tuning/trial_loader.h"

using namespace stepfis;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Features {
  double f = kNaN, g = kNaN, range = kNaN, lengthCm = kNaN;
};

struct Step {
  int walk = 0;
  bool steady = false;  // at least three true steps from its bout's start and two from its end
  Features real;
  Features sim;                      // the middle steady step of the twin walk
  double simMedianG = kNaN;          // median strength of the twin walk's steady steps
  double trueFrequencyHz = kNaN;     // 1 / the matched true step's duration (motion capture)
  double simTrueFrequencyHz = kNaN;  // the same for the twin's middle steady step
  // 1 / the time between the true mid-steps nearest the detected step's ends:
  // what a detector that finds every mid-stance exactly would give.
  double midFrequencyHz = kNaN, simMidFrequencyHz = kNaN;
};

struct Person {
  std::string id;
  double heightCm = 170.0, massKg = 65.0, sensorHeightCm = 0.0;
  std::vector<std::string> walks;
  std::vector<Step> steps;
};

// Index of the true step a detected step overlaps most; -1 when none.
int matchTrueStep(const std::vector<io::TrueStep>& truth, const signal::StepFeatures& s) {
  int best = -1;
  double bestOverlap = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double o = std::min(truth[k].tEnd, s.tEnd) - std::max(truth[k].tStart, s.tStart);
    if (o > bestOverlap) bestOverlap = o, best = static_cast<int>(k);
  }
  return best;
}

// 1 / the time between the midpoints of the true steps nearest a detected
// step's start and end; NaN when both are the same midpoint.
double midStepFrequencyHz(const std::vector<io::TrueStep>& truth, const signal::StepFeatures& s) {
  const auto nearest = [&](double t) {
    double best = kNaN, bestDistance = 1e9;
    for (const auto& k : truth) {
      const double m = 0.5 * (k.tStart + k.tEnd);
      if (std::abs(m - t) < bestDistance) bestDistance = std::abs(m - t), best = m;
    }
    return best;
  };
  const double a = nearest(s.tStart), b = nearest(s.tEnd);
  return b > a ? 1.0 / (b - a) : kNaN;
}

// Position of true step k in its bout (true steps that follow on without a gap).
std::pair<int, int> boutPosition(const std::vector<io::TrueStep>& truth, int k) {
  int start = k, end = k;
  while (start > 0 && std::abs(truth[static_cast<std::size_t>(start - 1)].tEnd -
                               truth[static_cast<std::size_t>(start)].tStart) < 1e-6)
    --start;
  while (end + 1 < static_cast<int>(truth.size()) &&
         std::abs(truth[static_cast<std::size_t>(end)].tEnd - truth[static_cast<std::size_t>(end + 1)].tStart) < 1e-6)
    ++end;
  return {k - start, end - k};
}

Features featuresOf(const signal::StepFeatures& s, double lengthCm) {
  return {s.frequencyHz, s.strengthG, s.verticalMaxG - s.verticalMinG, lengthCm};
}

std::vector<Person> loadPeople(const fs::path& dataset, double minLengthCm, bool steadyOnly) {
  std::map<std::string, Person> byId;
  for (const fs::path& r : tuning::walkRecordingsIn(dataset)) {
    const std::string stem = r.stem().string();
    Person& p = byId[stem.substr(0, stem.find('-'))];
    p.id = stem.substr(0, stem.find('-'));
    const io::Recording rec = io::readRecording(r);
    p.heightCm = rec.info.subjectHeightCm.value_or(170.0);
    p.massKg = rec.info.subjectMassKg.value_or(65.0);
    p.sensorHeightCm = rec.info.raw.value("sensor_height_cm", 0.0);
    io::SubjectProfile profile;
    profile.id = "mobgap-" + p.id;
    const tuning::TrialData trial = tuning::trialFromRecording(rec, tuning::loadOptionsFor(profile));
    for (std::size_t i = 0; i < trial.steps.size(); ++i) {
      if (std::isnan(trial.targetCm[i])) continue;
      const int k = matchTrueStep(rec.info.trueSteps, trial.steps[i]);
      const auto [fromStart, toEnd] = boutPosition(rec.info.trueSteps, k);
      Step s;
      s.walk = static_cast<int>(p.walks.size());
      s.steady = fromStart >= 3 && toEnd >= 2;
      s.real = featuresOf(trial.steps[i], trial.targetCm[i]);
      const auto& t = rec.info.trueSteps[static_cast<std::size_t>(k)];
      s.trueFrequencyHz = 1.0 / (t.tEnd - t.tStart);
      s.midFrequencyHz = midStepFrequencyHz(rec.info.trueSteps, trial.steps[i]);
      if (s.real.lengthCm >= minLengthCm && (s.steady || !steadyOnly)) p.steps.push_back(s);
    }
    p.walks.push_back(trial.name);
  }
  std::vector<Person> people;
  for (auto& [id, p] : byId) people.push_back(std::move(p));
  return people;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The twin of a real step: a straight walk at its length and cadence.
void simulateTwin(const Person& p, Step& s, int steps, bool trueCadence, const sim::GaitStyle& style,
                  std::uint64_t seed, bool quiet) {
  s.sim = Features{};
  s.simMedianG = s.simTrueFrequencyHz = s.simMidFrequencyHz = kNaN;
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.subject = "sim-" + p.id;
  o.body.heightCm = p.heightCm;
  o.body.massKg = p.massKg;
  o.body.legLengthM = p.sensorHeightCm / 100.0;
  o.stepLengthCm = s.real.lengthCm;
  o.cadenceHz = trueCadence ? s.trueFrequencyHz : s.real.f;
  o.steps = steps;
  o.seed = seed;
  o.gait = style;
  o.mounting = signal::parseSensorToBody("+z,-y,+x");  // as the real sensor; noise, no module errors
  io::Recording rec;
  try {
    rec = sim::simulate(o).recording;
  } catch (const std::invalid_argument& e) {  // a step the simulator cannot walk (a 3 cm shuffle): no twin
    if (!quiet)
      std::printf("%s %s: no twin (%s)\n", p.id.c_str(), p.walks[static_cast<std::size_t>(s.walk)].c_str(), e.what());
    return;
  }
  io::SubjectProfile profile;
  profile.id = o.subject;
  tuning::TrialData trial;
  try {
    trial = tuning::trialFromRecording(rec, tuning::loadOptionsFor(profile), nullptr, o.subject);
  } catch (const tuning::TrainingDataError& e) {
    if (!quiet)
      std::printf("%s %s: the twin of a %.1f cm step at %.2f Hz gives no steps (%s)\n", p.id.c_str(),
                p.walks[static_cast<std::size_t>(s.walk)].c_str(), s.real.lengthCm, s.real.f, e.what());
    return;
  }
  const int n = static_cast<int>(rec.info.trueSteps.size());
  std::vector<double> g;
  for (std::size_t i = 0; i < trial.steps.size(); ++i) {
    if (std::isnan(trial.targetCm[i])) continue;
    const int k = matchTrueStep(rec.info.trueSteps, trial.steps[i]);
    if (k < 3 || k > n - 3) continue;
    g.push_back(trial.steps[i].strengthG);
    if (k != n / 2) continue;
    s.sim = featuresOf(trial.steps[i], trial.targetCm[i]);
    const auto& t = rec.info.trueSteps[static_cast<std::size_t>(k)];
    s.simTrueFrequencyHz = 1.0 / (t.tEnd - t.tStart);
    s.simMidFrequencyHz = midStepFrequencyHz(rec.info.trueSteps, trial.steps[i]);
  }
  if (!g.empty()) s.simMedianG = median(g);
}

// Ordinary least squares with standard errors of the coefficients.
struct Fit {
  Eigen::VectorXd coef, se;
};

Fit ols(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  Fit f;
  f.coef = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = b - a * f.coef;
  const double dof = static_cast<double>(a.rows() - a.cols());
  const double s2 = dof > 0 ? r.squaredNorm() / dof : kNaN;
  const Eigen::MatrixXd cov = (a.transpose() * a).inverse() * s2;
  f.se = cov.diagonal().cwiseSqrt();
  return f;
}

// ln g = a + b ln L + c ln f over the steps (real or simulated features).
Fit strengthSlopes(const std::vector<const Features*>& x) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(x.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 1.0;
    a(r, 1) = std::log(x[i]->lengthCm);
    a(r, 2) = std::log(x[i]->f);
    b(r) = std::log(x[i]->g);
  }
  return ols(a, b);
}

struct Law {
  const char* name;
  std::function<std::vector<double>(const Features&)> basis;
  bool logTarget = false;
};

std::vector<Law> laws() {
  const auto u = [](const Features& s) { return std::pow(s.g, 0.25); };
  return {
      {"constant", [](const Features&) { return std::vector<double>{1.0}; }},
      {"K (amax-amin)^0.25", [](const Features& s) { return std::vector<double>{std::pow(s.range, 0.25)}; }},
      {"K g^0.25", [=](const Features& s) { return std::vector<double>{u(s)}; }},
      {"b0 + b1 g^0.25",
       [=](const Features& s) {
         return std::vector<double>{1.0, u(s)};
       }},
      {"anchor-4 b0+b1u+b2f+b3fu",
       [=](const Features& s) {
         return std::vector<double>{1.0, u(s), s.f, s.f * u(s)};
       }},
      {"ln L = a + b ln g + c ln f",
       [](const Features& s) {
         return std::vector<double>{1.0, std::log(s.g), std::log(s.f)};
       },
       true},
  };
}

// Least squares of the law's coefficients (minimum norm).
Eigen::VectorXd fitLaw(const Law& law, const std::vector<const Features*>& fit) {
  return bench::minimumNormFit(fit, law.basis, [&](const Features& s) { return law.logTarget ? std::log(s.lengthCm) : s.lengthCm; });
}

double predictLaw(const Law& law, const Eigen::VectorXd& c, const Features& s) {
  const auto row = law.basis(s);
  double v = 0.0;
  for (Eigen::Index j = 0; j < c.size(); ++j) v += c(j) * row[static_cast<std::size_t>(j)];
  return law.logTarget ? std::exp(v) : v;
}

// Leave-one-walk-out RMSE (cm) of a law on the real or the simulated features.
double leaveOneWalkOut(const Person& p, const Law& law, bool simulated) {
  const auto feat = [&](const Step& s) -> const Features& { return simulated ? s.sim : s.real; };
  double sq = 0.0;
  int n = 0;
  for (std::size_t w = 0; w < p.walks.size(); ++w) {
    std::vector<const Features*> fit;
    for (const Step& s : p.steps)
      if (s.walk != static_cast<int>(w) && std::isfinite(feat(s).g)) fit.push_back(&feat(s));
    if (fit.empty()) continue;
    const Eigen::VectorXd c = fitLaw(law, fit);
    for (const Step& s : p.steps) {
      if (s.walk != static_cast<int>(w) || !std::isfinite(feat(s).g)) continue;
      const double r = predictLaw(law, c, feat(s)) - feat(s).lengthCm;
      sq += r * r;
      ++n;
    }
  }
  return n ? std::sqrt(sq / n) : kNaN;
}

// Median and 10-90 % of sim / real strength over the steps that pass `keep`.
void printRatio(const char* label, const Person& p, const std::function<bool(const Step&)>& keep) {
  std::vector<double> r;
  for (const Step& s : p.steps)
    if (keep(s) && std::isfinite(s.simMedianG)) r.push_back(s.simMedianG / s.real.g);
  if (r.empty()) return;
  std::sort(r.begin(), r.end());
  const auto q = [&](double f) {
    return r[static_cast<std::size_t>(std::lround(f * static_cast<double>(r.size() - 1)))];
  };
  double lm = 0.0, lv = 0.0;
  for (double x : r) lm += std::log(x);
  lm /= static_cast<double>(r.size());
  for (double x : r) lv += (std::log(x) - lm) * (std::log(x) - lm);
  const double sd = r.size() > 1 ? std::sqrt(lv / static_cast<double>(r.size() - 1)) : 0.0;
  std::printf(
      "  %-8s %3zu steps: sim/real strength median %.2f [10-90 %%: %.2f-%.2f], geometric mean %.2f "
      "(sd of ln %.2f, se of the mean ln %.3f)\n",
      label, r.size(), q(0.5), q(0.1), q(0.9), std::exp(lm), sd, sd / std::sqrt(static_cast<double>(r.size())));
}

// How far the detected step frequency is from the true one, sd of
// ln(detected / true), and its two parts: the detector's (detected against the
// true mid-step to mid-step interval) and the gait's (that interval against the
// matched heel-strike step: neighbouring steps of unequal length in time).
void printFrequencyError(const Person& p) {
  const auto sd = [](const std::vector<double>& v) {
    double m = 0.0, q = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) q += (x - m) * (x - m);
    return v.size() > 1 ? std::sqrt(q / static_cast<double>(v.size() - 1)) : kNaN;
  };
  std::vector<double> real, sim, realDetector, realGait, simDetector, simGait;
  for (const Step& s : p.steps) {
    real.push_back(std::log(s.real.f / s.trueFrequencyHz));
    if (std::isfinite(s.midFrequencyHz)) {
      realDetector.push_back(std::log(s.real.f / s.midFrequencyHz));
      realGait.push_back(std::log(s.midFrequencyHz / s.trueFrequencyHz));
    }
    if (!std::isfinite(s.sim.f)) continue;
    sim.push_back(std::log(s.sim.f / s.simTrueFrequencyHz));
    if (std::isfinite(s.simMidFrequencyHz)) {
      simDetector.push_back(std::log(s.sim.f / s.simMidFrequencyHz));
      simGait.push_back(std::log(s.simMidFrequencyHz / s.simTrueFrequencyHz));
    }
  }
  const auto sdOf = [&](const std::vector<double>& v) { return v.size() > 1 ? sd(v) : kNaN; };
  std::printf(
      "  detected vs true step frequency: sd of ln(detected / true) real %.3f, sim %.3f; detector part (detected / "
      "true mid-step interval) real %.3f, sim %.3f; gait part (mid-step interval / true step) real %.3f, sim %.3f\n",
      sdOf(real), sdOf(sim), sdOf(realDetector), sdOf(simDetector), sdOf(realGait), sdOf(simGait));
}

void printSlopes(const char* label, const std::vector<const Features*>& x) {
  if (x.size() < 5) return;
  const Fit f = strengthSlopes(x);
  std::printf("  %-6s ln g = %+.2f %+.2f (se %.2f) ln L %+.2f (se %.2f) ln f   [%zu steps]\n", label, f.coef(0),
              f.coef(1), f.se(1), f.coef(2), f.se(2), x.size());
}

void report(const Person& p) {
  if (p.steps.empty()) {
    std::printf("\n== %s: no real steps pass the selection\n", p.id.c_str());
    return;
  }
  std::printf("\n== %s: height %.0f cm, mass %.0f kg, sensor %.1f cm; %zu real steps with truth in %zu walks\n",
              p.id.c_str(), p.heightCm, p.massKg, p.sensorHeightCm, p.steps.size(), p.walks.size());
  printRatio("all", p, [](const Step&) { return true; });
  printRatio("steady", p, [](const Step& s) { return s.steady; });
  printRatio("edge", p, [](const Step& s) { return !s.steady; });
  printRatio("L<30", p, [](const Step& s) { return s.real.lengthCm < 30.0; });
  printRatio("L30-50", p, [](const Step& s) { return s.real.lengthCm >= 30.0 && s.real.lengthCm < 50.0; });
  printRatio("L>=50", p, [](const Step& s) { return s.real.lengthCm >= 50.0; });
  std::vector<const Features*> real, sim;
  for (const Step& s : p.steps) {
    real.push_back(&s.real);
    if (std::isfinite(s.sim.g)) sim.push_back(&s.sim);
  }
  printFrequencyError(p);
  printSlopes("real", real);
  std::vector<Features> withTrueF;
  for (const Step& s : p.steps) withTrueF.push_back({s.trueFrequencyHz, s.real.g, s.real.range, s.real.lengthCm});
  std::vector<const Features*> realTrueF;
  for (const Features& f : withTrueF) realTrueF.push_back(&f);
  printSlopes("real*", realTrueF);
  printSlopes("sim", sim);
  std::printf("  leave-one-walk-out RMSE cm (real / sim):\n");
  for (const Law& law : laws())
    std::printf("    %-28s %6.2f / %6.2f\n", law.name, leaveOneWalkOut(p, law, false), leaveOneWalkOut(p, law, true));
}

enum class Source : unsigned char { Real, RealTrueFrequency, Sim, SimTrueFrequency };

// Pooled slopes ln g = a_person + b ln L + c ln f, one intercept per person.
struct PooledSlopes {
  double b = kNaN, bSe = kNaN, c = kNaN, cSe = kNaN;
  std::size_t steps = 0;
};

PooledSlopes pooledSlopes(const std::vector<const Person*>& people, Source source) {
  struct Row {
    int person;
    double lnL, lnF, lnG;
  };
  std::vector<Row> x;
  int np = 0;  // people with steps: one intercept each
  for (const Person* p : people) {
    bool any = false;
    for (const Step& s : p->steps) {
      const bool simulated = source == Source::Sim || source == Source::SimTrueFrequency;
      const Features& f = simulated ? s.sim : s.real;
      const double freq = source == Source::RealTrueFrequency ? s.trueFrequencyHz
                          : source == Source::SimTrueFrequency ? s.simTrueFrequencyHz
                                                               : f.f;
      if (!std::isfinite(f.g)) continue;
      x.push_back({np, std::log(f.lengthCm), std::log(freq), std::log(f.g)});
      any = true;
    }
    np += any;
  }
  if (static_cast<int>(x.size()) < np + 4) return {};
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(x.size()), np + 2);
  Eigen::VectorXd b(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, x[i].person) = 1.0;
    a(r, np) = x[i].lnL;
    a(r, np + 1) = x[i].lnF;
    b(r) = x[i].lnG;
  }
  const Fit f = ols(a, b);
  return {f.coef(np), f.se(np), f.coef(np + 1), f.se(np + 1), x.size()};
}

void printPooledSlopes(const std::vector<Person>& people, Source source) {
  std::vector<const Person*> all;
  for (const Person& p : people) all.push_back(&p);
  const PooledSlopes f = pooledSlopes(all, source);
  const char* label = source == Source::Sim ? "sim" : source == Source::Real ? "real" : source == Source::SimTrueFrequency ? "sim*" : "real*";
  std::printf(
      "  %-6s d ln g / d ln L %+.2f (se %.2f), d ln g / d ln f %+.2f (se %.2f)   [%zu steps, one intercept per "
      "person]\n",
      label, f.b, f.bSe, f.c, f.cSe, f.steps);
}

// Sample sd and its standard error (normal approximation, sd / sqrt(2 (n - 1))).
std::pair<double, double> sdWithError(const std::vector<double>& v) {
  if (v.size() < 3) return {kNaN, kNaN};
  double m = 0.0, q = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) q += (x - m) * (x - m);
  const double sd = std::sqrt(q / static_cast<double>(v.size() - 1));
  return {sd, sd / std::sqrt(2.0 * static_cast<double>(v.size() - 1))};
}

// How well the twins of some people agree with their real steps: the cadence
// slope on the detected cadence (as the tuner sees it) and on the true one,
// the step-timing error split into the detector's and the gait's parts
// (printFrequencyError), and the strength level.
struct Spread {
  double real = kNaN, realSe = kNaN, sim = kNaN, simSe = kNaN;
  [[nodiscard]] double z() const { return (sim - real) / std::hypot(simSe, realSe); }
};

struct Agreement {
  PooledSlopes real, realStar, sim, simStar;
  Spread timing, detector, gait;
  double level = kNaN;  // geometric mean of twin / real strength
  // Distance of sim from real in standard errors: both slopes, both timing parts.
  [[nodiscard]] double misfit() const {
    const double zc = (sim.c - real.c) / std::hypot(sim.cSe, real.cSe);
    const double zs = (simStar.c - realStar.c) / std::hypot(simStar.cSe, realStar.cSe);
    return zc * zc + zs * zs + detector.z() * detector.z() + gait.z() * gait.z();
  }
};

Spread spreadOf(const std::vector<double>& real, const std::vector<double>& sim) {
  Spread s;
  std::tie(s.real, s.realSe) = sdWithError(real);
  std::tie(s.sim, s.simSe) = sdWithError(sim);
  return s;
}

Agreement agreementOf(const std::vector<const Person*>& people) {
  Agreement a;
  a.real = pooledSlopes(people, Source::Real);
  a.realStar = pooledSlopes(people, Source::RealTrueFrequency);
  a.sim = pooledSlopes(people, Source::Sim);
  a.simStar = pooledSlopes(people, Source::SimTrueFrequency);
  std::vector<double> real, sim, realDetector, simDetector, realGait, simGait;
  double lnRatio = 0.0;
  int n = 0;
  for (const Person* p : people)
    for (const Step& s : p->steps) {
      real.push_back(std::log(s.real.f / s.trueFrequencyHz));
      if (std::isfinite(s.midFrequencyHz)) {
        realDetector.push_back(std::log(s.real.f / s.midFrequencyHz));
        realGait.push_back(std::log(s.midFrequencyHz / s.trueFrequencyHz));
      }
      if (std::isfinite(s.sim.f)) sim.push_back(std::log(s.sim.f / s.simTrueFrequencyHz));
      if (std::isfinite(s.sim.f) && std::isfinite(s.simMidFrequencyHz)) {
        simDetector.push_back(std::log(s.sim.f / s.simMidFrequencyHz));
        simGait.push_back(std::log(s.simMidFrequencyHz / s.simTrueFrequencyHz));
      }
      if (std::isfinite(s.simMedianG)) lnRatio += std::log(s.simMedianG / s.real.g), ++n;
    }
  a.timing = spreadOf(real, sim);
  a.detector = spreadOf(realDetector, simDetector);
  a.gait = spreadOf(realGait, simGait);
  a.level = n ? std::exp(lnRatio / n) : kNaN;
  return a;
}

struct TwinSettings {
  int steps = 12;
  bool trueCadence = false;
};

// Every real step's twin walked with this gait style (the same seeds for every style).
void simulateTwins(std::vector<Person>& people, const TwinSettings& t, const sim::GaitStyle& style, bool quiet) {
  std::uint64_t seed = 5000;
  for (Person& p : people)
    for (Step& s : p.steps) simulateTwin(p, s, t.steps, t.trueCadence, style, ++seed, quiet);
}

// The gait styles tried by the fit: bounce cadence exponent 0-2 by 0.125,
// mid-stance jitter 0-0.16 by 0.02, free step-time cv 0 (the simulator's
// 0.025) and 0.05-0.15 by 0.025.
std::vector<sim::GaitStyle> styleGrid() {
  std::vector<sim::GaitStyle> grid;
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 8; ++j)
      for (double cv : {0.0, 0.05, 0.075, 0.1, 0.125, 0.15}) grid.push_back({0.125 * i, 0.02 * j, cv});
  return grid;
}

void printAgreement(const char* label, const sim::GaitStyle& style, const Agreement& a) {
  std::printf(
      "  %-22s e %.3f jitter %.2f time cv %.3f: c real %+.2f (%.2f) sim %+.2f (%.2f); c* real %+.2f (%.2f) sim %+.2f "
      "(%.2f); b real %+.2f sim %+.2f; timing sd real / sim %.3f / %.3f, detector %.3f / %.3f, gait %.3f / %.3f; "
      "level %.2f; misfit %.1f\n",
      label, style.bounceCadenceExponent, style.midStanceJitter, style.freeStepTimeCv, a.real.c, a.real.cSe, a.sim.c,
      a.sim.cSe, a.realStar.c, a.realStar.cSe, a.simStar.c, a.simStar.cSe, a.real.b, a.sim.b, a.timing.real,
      a.timing.sim, a.detector.real, a.detector.sim, a.gait.real, a.gait.sim, a.level, a.misfit());
}

// Leave one person out: the style with the least misfit on the other people,
// then that style's agreement on the person left out, beside the style fitted
// on everyone (in-sample).
void printGaitFit(std::vector<Person>& people, const TwinSettings& t) {
  const std::vector<sim::GaitStyle> grid = styleGrid();
  std::vector<std::vector<Agreement>> byStyle;  // [style][0..n-1: each person alone, n: everyone, n+1+h: all but h]
  const std::size_t n = people.size();
  for (const sim::GaitStyle& style : grid) {
    simulateTwins(people, t, style, true);
    std::vector<Agreement> row;
    std::vector<const Person*> all;
    for (const Person& p : people) row.push_back(agreementOf({&p})), all.push_back(&p);
    row.push_back(agreementOf(all));
    for (std::size_t h = 0; h < n; ++h) {
      std::vector<const Person*> others;
      for (std::size_t k = 0; k < n; ++k)
        if (k != h) others.push_back(&people[k]);
      row.push_back(agreementOf(others));
    }
    byStyle.push_back(std::move(row));
  }
  const auto best = [&](std::size_t column) {
    std::size_t b = 0;
    for (std::size_t i = 1; i < grid.size(); ++i)
      if (byStyle[i][column].misfit() < byStyle[b][column].misfit()) b = i;
    return b;
  };
  std::printf("\ngait style fitted to the real steps (grid: exponent 0-2 by 0.125, jitter 0-0.16 by 0.02, free step-time "
              "cv 0 / 0.05-0.15 by 0.025; misfit = sum of z^2 of the cadence slopes c and c* and the detector and gait "
              "timing sds):\n");
  const std::size_t everyone = best(n);
  printAgreement("fitted on everyone:", grid[everyone], byStyle[everyone][n]);
  for (std::size_t h = 0; h < n; ++h) {
    std::printf(" %s:\n", people[h].id.c_str());
    const std::size_t others = best(n + 1 + h), own = best(h);
    printAgreement("fitted on the others", grid[others], byStyle[others][n + 1 + h]);
    printAgreement("-> held out", grid[others], byStyle[others][h]);
    printAgreement("in-sample (everyone's)", grid[everyone], byStyle[everyone][h]);
    printAgreement("own best", grid[own], byStyle[own][h]);
  }
  printAgreement("pendulum (old):", grid[0], byStyle[0][n]);
}

// The population study's question on one simulated 170 cm person: each law
// fitted on the design walks (30 / 60 / 90 cm x 1.0-2.5 Hz, 20 steps) and
// judged on validation walks (30.5 / 61 / 91.5 cm, 50 steps) and a free walk at
// the natural cadence. Three versions of the same simulated steps: as
// simulated; with the strength made cadence-free at a given length, g (f /
// 1.75 Hz)^-c (c the simulator's own cadence exponent on the design walks), as
// on real steps; and that plus a real-sized error of the detected step time
// (sd `timeErrorSd` in ln; the strength is a sum over the step, so it scales
// with the step time).
struct SimWalk {
  std::string name;
  bool design = false;
  std::vector<Features> steps;
};

std::vector<Features> simulatedSteps(const sim::SimulationOptions& o) {
  const io::Recording rec = sim::simulate(o).recording;
  io::SubjectProfile profile;
  profile.id = o.subject;
  const tuning::TrialData trial = tuning::trialFromRecording(rec, tuning::loadOptionsFor(profile), nullptr, o.subject);
  std::vector<Features> out;
  for (std::size_t i = 0; i < trial.steps.size(); ++i)
    if (std::isfinite(trial.targetCm[i])) out.push_back(featuresOf(trial.steps[i], trial.targetCm[i]));
  return out;
}

std::vector<SimWalk> designAndJudgeWalks(double heightCm, std::uint64_t seed) {
  sim::SimulationOptions base;
  base.body.heightCm = heightCm;
  base.subject = "sim-design";
  base.mounting = signal::parseSensorToBody("+z,-y,+x");
  std::vector<SimWalk> walks;
  char name[64];
  for (double l : {30.0, 60.0, 90.0})
    for (double f : {1.0, 1.5, 2.0, 2.5}) {
      if (l == 90.0 && f == 2.5) continue;  // past the walk-to-run transition, as the population's design
      sim::SimulationOptions o = base;
      o.stepLengthCm = l;
      o.cadenceHz = f;
      o.seed = ++seed;
      std::snprintf(name, sizeof name, "design-%.0fcm-%.1fhz", l, f);
      walks.push_back({name, true, simulatedSteps(o)});
    }
  for (double l : {30.5, 61.0, 91.5}) {
    sim::SimulationOptions o = base;
    o.stepLengthCm = l;
    o.steps = 50;
    o.seed = ++seed;
    std::snprintf(name, sizeof name, "validation-%.1fcm", l);
    walks.push_back({name, false, simulatedSteps(o)});
  }
  sim::SimulationOptions o = base;
  o.kind = io::RecordingKind::Free;
  o.steps = 50;
  o.seed = ++seed;
  walks.push_back({"free-straight", false, simulatedSteps(o)});
  return walks;
}

void printDesignWhatIf(double heightCm, std::uint64_t seed, double timeErrorSd) {
  const std::vector<SimWalk> walks = designAndJudgeWalks(heightCm, seed);
  std::vector<const Features*> design;
  for (const SimWalk& w : walks)
    if (w.design)
      for (const Features& f : w.steps) design.push_back(&f);
  const double c = strengthSlopes(design).coef(2);
  std::printf("\ndesign what-if (%.0f cm, seeds from %llu): the simulator's d ln g / d ln f on its design walks %.2f\n",
              heightCm, static_cast<unsigned long long>(seed), c);
  const char* versions[] = {"as simulated", "strength cadence-free", "cadence-free + step-time error"};
  sim::Random rng(seed, 77);
  for (int v = 0; v < 3; ++v) {
    std::vector<SimWalk> changed = walks;
    for (SimWalk& w : changed)
      for (Features& f : w.steps) {
        if (v >= 1) f.g *= std::pow(f.f / 1.75, -c);
        if (v == 2) {
          const double e = timeErrorSd * rng.normal();
          f.f *= std::exp(e);
          f.g *= std::exp(-e);
        }
      }
    std::vector<const Features*> fit;
    for (const SimWalk& w : changed)
      if (w.design)
        for (const Features& f : w.steps) fit.push_back(&f);
    std::printf(
        "  %s: fitted on %zu design steps; judged: RMSE cm over the judged walks' steps, then each walk's mean error "
        "%%\n",
        versions[v], fit.size());
    const auto judge = [&](const std::string& label, const std::function<double(const Features&)>& estimate) {
      double sq = 0.0;
      int n = 0;
      std::string perWalk;
      for (const SimWalk& w : changed) {
        if (w.design) continue;
        double est = 0.0, truth = 0.0;
        for (const Features& f : w.steps) {
          const double e = estimate(f);
          sq += (e - f.lengthCm) * (e - f.lengthCm);
          ++n;
          est += e;
          truth += f.lengthCm;
        }
        char buf[64];
        std::snprintf(buf, sizeof buf, "  %s %+6.1f", w.name.c_str(), 100.0 * (est / truth - 1.0));
        perWalk += buf;
      }
      std::printf("    %-32s %6.2f %s\n", label.c_str(), std::sqrt(sq / n), perWalk.c_str());
    };
    for (const Law& law : laws()) {
      const Eigen::VectorXd coef = fitLaw(law, fit);
      judge(law.name, [&](const Features& f) { return predictLaw(law, coef, f); });
    }
    std::vector<tuning::AnchorPoint> points;
    for (std::size_t i = 0; i < changed.size(); ++i)
      if (changed[i].design)
        for (const Features& f : changed[i].steps) points.push_back({f.f, f.g, f.lengthCm, 1.0, static_cast<int>(i)});
    if (const auto surface = tuning::fitAnchorSurface(points))
      judge("anchor surface (" + std::to_string(surface->terms) + " terms by LOTO)",
            [&](const Features& f) { return surface->lengthCm(f.f, f.g); });
  }
}

void writeCsv(const std::vector<Person>& people, const std::string& file) {
  std::ofstream out(file);
  out << "person,walk,steady,f_real,f_true,g_real,range_real,L_real_cm,g_sim_median,f_sim,f_sim_true,g_sim,range_sim,"
         "L_sim_cm\n";
  for (const Person& p : people)
    for (const Step& s : p.steps)
      out << p.id << ',' << p.walks[static_cast<std::size_t>(s.walk)] << ',' << s.steady << ',' << s.real.f << ','
          << s.trueFrequencyHz << ',' << s.real.g << ',' << s.real.range << ',' << s.real.lengthCm << ','
          << s.simMedianG << ',' << s.sim.f << ',' << s.simTrueFrequencyHz << ',' << s.sim.g << ',' << s.sim.range
          << ',' << s.sim.lengthCm << '\n';
  if (!out) throw std::runtime_error(file + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) try {
  const cli::Args args(
      std::vector<std::string>(argv + 1, argv + argc),
      {"dataset", "steps", "steps-csv", "min-length-cm", "cadence", "time-error", "design-height-cm", "design-seed",
       "bounce-cadence-exponent", "mid-stance-jitter", "free-step-time-cv"},
      {"help", "steady-only", "design", "fit-gait"});
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals().front() + "'");
  if (args.help()) {
    std::printf(
        "usage: study_sim_vs_real [--dataset DIR] [--steps N] [--min-length-cm L] [--cadence detected|true] "
        "[--steady-only] [--steps-csv FILE] [--bounce-cadence-exponent E] [--mid-stance-jitter S] [--free-step-time-cv C] [--fit-gait] "
        "[--design [--design-height-cm H] [--design-seed S] [--time-error SD]]\n");
    return 0;
  }
  const fs::path dataset =
      args.get("dataset").value_or((fs::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab").string());
  const auto steps = args.optionalInteger("steps").value_or(12);
  if (steps < 8 || steps > 200) throw cli::UsageError("--steps must be in 8..200");
  const double minLengthCm = args.optionalNumber("min-length-cm").value_or(0.0);
  const std::string cadence = args.get("cadence").value_or("detected");
  if (cadence != "detected" && cadence != "true") throw cli::UsageError("--cadence must be 'detected' or 'true'");
  std::vector<Person> people = loadPeople(dataset, minLengthCm, args.flag("steady-only"));
  const TwinSettings twins{static_cast<int>(steps), cadence == "true"};
  sim::GaitStyle style;
  style.bounceCadenceExponent = args.optionalNumber("bounce-cadence-exponent").value_or(0.0);
  style.midStanceJitter = args.optionalNumber("mid-stance-jitter").value_or(0.0);
  style.freeStepTimeCv = args.optionalNumber("free-step-time-cv").value_or(0.0);
  if (args.flag("fit-gait")) printGaitFit(people, twins);
  simulateTwins(people, twins, style, false);
  if (!style.isPendulum())
    std::printf("twins' gait style: bounce cadence exponent %.3f, mid-stance jitter %.3f, step-time cv %.3f\n",
                style.bounceCadenceExponent, style.midStanceJitter, style.freeStepTimeCv);
  for (const Person& p : people) report(p);
  std::printf("\npooled over the people:\n");
  printPooledSlopes(people, Source::Real);
  printPooledSlopes(people, Source::RealTrueFrequency);
  printPooledSlopes(people, Source::Sim);
  printPooledSlopes(people, Source::SimTrueFrequency);
  if (auto f = args.get("steps-csv")) writeCsv(people, *f);
  if (args.flag("design"))
    printDesignWhatIf(args.optionalNumber("design-height-cm").value_or(170.0),
                      static_cast<std::uint64_t>(args.optionalInteger("design-seed").value_or(9000)),
                      args.optionalNumber("time-error").value_or(0.15));
  return 0;
} catch (const cli::UsageError& e) {
  std::fprintf(stderr, "study_sim_vs_real: %s\n", e.what());
  return 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "study_sim_vs_real: %s\n", e.what());
  return 1;
}
