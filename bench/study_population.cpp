// A population study of per-subject tuning: N simulated people
// (sim/population.h), each tuned on their own marker walks, each judged on
// their own free walks through the PDR (as `stepfis pdr` reports it: summed
// step lengths against the sidecar's reference distance). Weinberg's K is
// fitted on the same marker walks; "3-walk" tunes on one marker walk per
// length (tuning::onePerLength, as `stepfis tune --one-per-length`; with
// --three-by-natural-cadence the one nearest the person's natural cadence for
// it, which only the simulator knows).
//
//   study_population [--population development|held-out] [--gait-model pendulum|fitted] [--people N] [--first K]
//                    [--options recommended|default] [--workers W] [--no-three] [--three-by-natural-cadence] [--csv FILE]
//                    [--start MODEL] [--pull W] [--pull-cv W1,W2,...] [--pull-cv-folds trials|lengths] [--scales | --scales-only]
//                    [--smoothness W] [--strength-power P] [--anchor W] [--anchor-reach CELLS] [--free-weights]
//                    [--steps-csv FILE] [--feature-span step|pair|centred] [--no-merge] [--no-stride-split] [--grid-over-model]
//                    [--law-first | --law-first-only] [--law-copy | --law-only]
//                    [--law-fixed-rules] [--law-grid N] [--law-margin M] [--law-evals N] [--law-ensemble N] [--law-csv FILE]
//                    [--extra-length CM]...
//   study_population --fit-prior OUT.json [--population development] [--people N] [--options ...]
//
// --gait-model: how the simulated people walk (sim::GaitModel; default
// pendulum, the populations of earlier sessions; fitted: per-person gait
// styles from ranges fitted to real steps, docs/simulator.md).
// --smoothness, --strength-power, --anchor, --anchor-reach: those objective
// options instead of the recommended ones. --steps-csv: every step of every
// walk (inputs, covered true length, the tuned estimates, the matched true
// step's time and length, the interval between the true mid-steps at the
// step's two valleys, the anchor's estimate) for analysis.
// --feature-span: SignalConfig::featureSpan for every walk (tuning and PDR).
// --no-merge: the chain without its merge of short intervals
// (mergeShortIntervalRatio = mergeStrideStepRatio = 0); --no-stride-split:
// splitStrideStepRatio = 0. Both for the diagnosis in docs/signal-chain.md.
// --extra-length CM (repeatable): the 11-walk tuning (and Weinberg's K) also
// gets marker walks at CM, 20 steps at 1.5 and 2.0 Hz
// (sim::intermediateMarkerWalks); the 3-walk tuning keeps the design lengths.
// --free-weights: the rule weights move too (stepfis tune --free-weights), in
// every tuning and in the law copy.
// The "anchor" columns: the subject's anchor surface alone (tuning::subjectAnchor)
// as the step-length model. --law-copy: also the start fitted to that anchor
// alone over the marker steps' operating region (tuning::fitModelToLaw; rules
// searched as the options say unless --law-fixed-rules), its free-walk errors
// and its departure from the anchor; --law-only: that and no tuning on the steps.
// --law-first: the staged tuning (stepfis tune --law-first); --law-first-only:
// its first two stages (stepfis tune --law-only).
// --start: the model every person's tuning starts from (and is pulled to);
// default the paper-structure model. --fit-prior: one model tuned on all the
// walks (marker and free) of the population's people together, written to OUT.
//
// A program, not a Google Benchmark and not a stepfis command: it is a long
// measurement (minutes) that prints figures for docs/tuning.md, not a speed
// target and not something a user of one subject runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "io/model_file.h"
#include "pdr/run_pdr.h"
#include "signal/step_matching.h"
#include "sim/population.h"
#include "tuning/law_fit.h"
#include "tuning/recommended_options.h"
#include "tuning/trial_loader.h"
#include "tuning/tune_options_check.h"
#include "tuning/tuner.h"
#include "tuning/walk_coverage.h"
#include "tuning/walk_selection.h"
#include "tuning/weinberg.h"

using namespace stepfis;

namespace {

struct Settings {
  sim::PopulationKind population = sim::PopulationKind::HeldOut;
  sim::GaitModel gaitModel = sim::GaitModel::Pendulum;  // how the simulated people walk
  int people = 20;
  int first = 0;
  bool recommended = true;
  int workers = 0;
  bool three = true;
  bool threeByNaturalCadence = false;
  std::string csv;
  std::string start;     // starting model file; empty: the paper-structure model
  std::string fitPrior;  // write a model fitted on the whole population here
  double pull = -1.0;    // < 0: the options' own
  bool scales = false;      // fit the length and strength scales first
  bool scalesOnly = false;  // ... and nothing else
  bool gridOverModel = false;  // the grids cover the start's input ranges too
  std::vector<double> pullCandidates;  // the pull chosen by leave-one-walk-out among these
  double anchor = -1.0;         // < 0: the options' own anchor weight
  double anchorReach = -1.0;    // < 0: the options' own
  double smoothness = -1.0;     // < 0: the options' own smoothness weight
  double strengthPower = -1.0;  // < 0: the options' own smoothness-grid spacing
  signal::SignalConfig chain;  // --feature-span
  std::string stepsCsv;  // every step of every walk: inputs, target, tuned estimates
  bool freeWeights = false;  // the rule weights move too (ParameterMapOptions::freeWeights)
  tuning::PullFolds pullFolds = tuning::PullFolds::Trials;  // what --pull-cv leaves out
  bool lawFirst = false;  // the staged tuning (TuneOptions::lawFirst)
  bool lawFirstOnly = false;  // ... its stages 1 and 2 only (TuneOptions::lawOnly)
  bool lawCopy = false;   // also: the start fitted to the anchor over the region alone (tuning/law_fit.h)
  bool lawOnly = false;   // ... and no tuning on the steps
  bool lawRules = true;   // the law copy searches the consequents too
  int lawGrid = tuning::kLawGrid;
  double lawMargin = tuning::kLawRegionMargin;
  long lawEvals = 3000;
  int lawEnsemble = 1;  // the law copy as an ensemble's median (TuneOptions::ensemble)
  std::string lawCsv;  // the law and its copy on the region's grid and at the free steps
  std::vector<double> extraLengthsCm;  // marker walks between the design lengths, in the 11-walk tuning
};

constexpr const char* kUsage =
    "usage: study_population [--population development|held-out] [--gait-model pendulum|fitted] [--people N] "
               "[--first K] [--options recommended|default] [--workers W] [--no-three] [--three-by-natural-cadence] [--csv FILE] [--start MODEL] "
               "[--pull W] [--pull-cv W1,W2,...] [--pull-cv-folds trials|lengths] [--scales | --scales-only] [--smoothness W] [--strength-power P] "
               "[--anchor W] [--anchor-reach CELLS] [--free-weights] [--steps-csv FILE] [--feature-span step|pair|centred] [--no-merge] [--no-stride-split] [--grid-over-model] [--law-first | --law-first-only] [--law-copy | --law-only] [--law-fixed-rules] "
               "[--law-grid N] [--law-margin M] [--law-evals N] [--law-ensemble N] [--law-csv FILE] [--fit-prior OUT.json] "
               "[--extra-length CM]...\n";

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "study_population: %s\n%s", problem.c_str(), kUsage);
  std::exit(2);
}

// The value of an option (the argument after it); usage() when there is none.
using OptionValue = std::function<std::string()>;

// The population, the runs and the tuning's weights; false: not one of them.
bool parseRunOption(const std::string& a, const OptionValue& value, Settings& s) {
  if (a == "--population") {
    const std::string v = value();
    if (v == "development") s.population = sim::PopulationKind::Development;
    else if (v == "held-out") s.population = sim::PopulationKind::HeldOut;
    else usage("--population is development or held-out, not '" + v + "'");
  } else if (a == "--gait-model") {
    const std::string v = value();
    const auto model = sim::parseGaitModel(v);
    if (!model) usage("--gait-model is one of " + std::string(sim::kGaitModelList) + ", not '" + v + "'");
    s.gaitModel = *model;
  } else if (a == "--people") {
    s.people = std::atoi(value().c_str());
    if (s.people < 1 || s.people > 1000) usage("--people must be in 1..1000");
  } else if (a == "--first") {
    s.first = std::atoi(value().c_str());
    if (s.first < 0) usage("--first must be >= 0");
  } else if (a == "--options") {
    const std::string v = value();
    if (v == "recommended") s.recommended = true;
    else if (v == "default") s.recommended = false;
    else usage("--options is recommended or default, not '" + v + "'");
  } else if (a == "--workers") {
    s.workers = std::atoi(value().c_str());
  } else if (a == "--no-three") {
    s.three = false;
  } else if (a == "--three-by-natural-cadence") {
    s.threeByNaturalCadence = true;
  } else if (a == "--csv") {
    s.csv = value();
  } else if (a == "--anchor-reach") {
    s.anchorReach = std::atof(value().c_str());
  } else if (a == "--anchor") {
    s.anchor = std::atof(value().c_str());
  } else if (a == "--smoothness") {
    s.smoothness = std::atof(value().c_str());
  } else if (a == "--strength-power") {
    s.strengthPower = std::atof(value().c_str());
  } else if (a == "--feature-span") {
    const std::string name = value();
    const auto span = signal::parseStepFeatureSpan(name);
    if (!span) usage("--feature-span is one of " + std::string(signal::kStepFeatureSpanList) + ", not '" + name + "'");
    s.chain.featureSpan = *span;
  } else if (a == "--no-merge") {
    s.chain.mergeShortIntervalRatio = 0.0;
    s.chain.mergeStrideStepRatio = 0.0;
  } else if (a == "--no-stride-split") {
    s.chain.splitStrideStepRatio = 0.0;
  } else if (a == "--steps-csv") {
    s.stepsCsv = value();
  } else if (a == "--free-weights") {
    s.freeWeights = true;
  } else if (a == "--extra-length") {
    const double cm = std::atof(value().c_str());
    if (!(cm >= 20.0 && cm <= 150.0)) usage("--extra-length must be a step length in 20..150 cm");
    s.extraLengthsCm.push_back(cm);
  } else {
    return false;
  }
  return true;
}

// The subject's law: the staged tuning and the law copy; false: not one of them.
bool parseLawOption(const std::string& a, const OptionValue& value, Settings& s) {
  if (a == "--law-first") {
    s.lawFirst = true;
  } else if (a == "--law-first-only") {
    s.lawFirst = s.lawFirstOnly = true;
  } else if (a == "--law-copy") {
    s.lawCopy = true;
  } else if (a == "--law-only") {
    s.lawCopy = s.lawOnly = true;
  } else if (a == "--law-fixed-rules") {
    s.lawRules = false;
  } else if (a == "--law-grid") {
    s.lawGrid = std::atoi(value().c_str());
  } else if (a == "--law-margin") {
    s.lawMargin = std::atof(value().c_str());
  } else if (a == "--law-csv") {
    s.lawCsv = value();
  } else if (a == "--law-ensemble") {
    s.lawEnsemble = std::atoi(value().c_str());
  } else if (a == "--law-evals") {
    s.lawEvals = std::atol(value().c_str());
  } else {
    return false;
  }
  return true;
}

// The start, its scales and the pull towards it; false: not one of them.
bool parseStartOption(const std::string& a, const OptionValue& value, Settings& s) {
  if (a == "--start") {
    s.start = value();
  } else if (a == "--fit-prior") {
    s.fitPrior = value();
  } else if (a == "--scales") {
    s.scales = true;
  } else if (a == "--scales-only") {
    s.scales = s.scalesOnly = true;
  } else if (a == "--grid-over-model") {
    s.gridOverModel = true;
  } else if (a == "--pull-cv") {
    std::vector<double> candidates;
    try {
      candidates = tuning::parseWeightList(value());
    } catch (const std::invalid_argument& e) {
      usage(std::string("--pull-cv: ") + e.what());
    }
    s.pullCandidates.insert(s.pullCandidates.end(), candidates.begin(), candidates.end());
  } else if (a == "--pull-cv-folds") {
    const std::string v = value();
    const auto kind = tuning::parsePullFolds(v);
    if (!kind) usage("--pull-cv-folds is trials or lengths, not '" + v + "'");
    s.pullFolds = *kind;
  } else if (a == "--pull") {
    s.pull = std::atof(value().c_str());
  } else {
    return false;
  }
  return true;
}

// The settings of the command line; usage() (exit 2) at the first bad argument.
Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const OptionValue value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (!parseRunOption(a, value, s) && !parseLawOption(a, value, s) && !parseStartOption(a, value, s))
      usage("unknown argument '" + a + "'");
  }
  return s;
}

struct Walk {
  sim::PlannedWalk plan;
  io::Recording recording;
  tuning::TrialData trial;
  signal::SignalConfig chain;  // the chain the trial's steps came from, and the PDR's
};

std::vector<Walk> simulateWalks(const std::vector<sim::PlannedWalk>& plans, const signal::SignalConfig& chain) {
  std::vector<Walk> out;
  tuning::LoadOptions load;
  load.signal = chain;
  for (const sim::PlannedWalk& p : plans) {
    Walk w{p, sim::simulate(p.options).recording, {}, chain};
    w.trial = tuning::trialFromRecording(w.recording, load, nullptr, p.name);
    out.push_back(std::move(w));
  }
  return out;
}

// Signed PDR distance error (%) of each free walk under a step-length model.
std::vector<double> freeErrors(const std::vector<Walk>& free, const pdr::StepLengthModel& model) {
  std::vector<double> out;
  pdr::PdrOptions po;
  po.keepHeadingTrace = false;
  for (const Walk& w : free) {
    po.signal = w.chain;
    const pdr::PdrResult r = pdr::runPdr(w.recording, subject::Subject{}, model, po);
    out.push_back(100.0 * *r.distanceErrorM / *r.referenceDistanceM);
  }
  return out;
}

// The free walks' errors with the anchor surface fitted on `trials` as the
// step-length model (empty when it cannot be fitted).
std::vector<double> anchorErrors(const std::vector<Walk>& free, const std::vector<tuning::TrialData>& trials,
                                 const tuning::TuneOptions& options) {
  const auto anchor = tuning::subjectAnchor(trials, options.objective);
  if (!anchor) return {};
  return freeErrors(free, pdr::StepLengthModel::custom(
                              [a = *anchor](const signal::StepFeatures& s) { return a.lengthCm(s.frequencyHz, s.strengthG); },
                              "anchor surface"));
}

double meanAbs(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += std::abs(x);
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : s / static_cast<double>(v.size());
}

// The 3-walk tuning's walks, by the rule `stepfis tune --one-per-length` and
// the workbench use (tuning::onePerLength: the cadence rising with the
// length), or with --three-by-natural-cadence by the simulator's knowledge of
// the person's natural cadence for each length, which a user does not have.
std::vector<tuning::TrialData> threeWalks(const sim::Person& person, const std::vector<Walk>& markers, bool byNaturalCadence) {
  if (!byNaturalCadence) {
    std::vector<tuning::TrialData> all;
    for (const Walk& w : markers) all.push_back(w.trial);
    std::vector<tuning::TrialData> out;
    for (std::size_t i : tuning::onePerLength(all)) out.push_back(all[i]);
    return out;
  }
  std::vector<tuning::TrialData> out;
  for (double len : {30.0, 60.0, 90.0}) {
    const double natural = sim::naturalCadenceHz(person.body, len / 100.0);
    const Walk* best = nullptr;
    for (const Walk& w : markers)
      if (w.plan.markerStepLengthCm == len &&
          (!best || std::abs(w.plan.cadenceHz - natural) < std::abs(best->plan.cadenceHz - natural)))
        best = &w;
    out.push_back(best->trial);
  }
  return out;
}

tuning::TuneOptions optionsFor(const Settings& s) {
  tuning::TuneOptions options = s.recommended ? tuning::recommendedOptions() : tuning::TuneOptions{};
  options.workers = s.workers;
  if (s.pull >= 0.0) options.objective.pullWeight = s.pull;
  if (s.strengthPower >= 0.0) options.objective.smoothnessStrengthPower = s.strengthPower;
  if (s.anchor >= 0.0) options.objective.anchorWeight = s.anchor;
  if (s.anchorReach > 0.0) options.objective.anchorReachCells = s.anchorReach;
  if (s.smoothness >= 0.0) options.objective.smoothnessWeight = s.smoothness;
  options.fitScales = s.scales;
  options.scalesOnly = s.scalesOnly;
  options.pullCandidates = s.pullCandidates;
  options.gridOverModel = s.gridOverModel;
  options.pullFolds = s.pullFolds;
  options.lawFirst = s.lawFirst;
  options.lawOnly = s.lawFirstOnly;
  options.map.freeWeights = s.freeWeights;
  return options;
}

fis::Engine startModel(const Settings& s) { return s.start.empty() ? fis::paperTargetSubjectModel() : io::loadModel(s.start); }

// One model on every walk of the population's people (the prior).
int fitPrior(const Settings& s) {
  std::vector<tuning::TrialData> all;
  for (int i = s.first; i < s.first + s.people; ++i) {
    const sim::Person person = sim::drawPerson(s.population, i, s.gaitModel);
    for (const auto& plans : {sim::markerWalks(person), sim::freeWalks(person)})
      for (Walk& w : simulateWalks(plans, s.chain)) {
        w.trial.name = person.id + "/" + w.trial.name;
        all.push_back(std::move(w.trial));
      }
  }
  tuning::TuneOptions options = optionsFor(s);
  options.maxEvaluations = 4000;
  options.ensemble = 1;  // thousands of steps from many people: one run does not scatter as on 220
  tuning::NullProgress quiet;
  const auto began = std::chrono::steady_clock::now();
  tuning::TuneResult r = tuning::tune(startModel(s), all, options, quiet);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  char note[512];
  std::snprintf(note, sizeof note,
                "Population prior: tuned (%s options, from %s) on all %zu walks (11 marker walks and 2 free walks each) of "
                "simulated people %d..%d of the %s population (sim::drawPerson, bench/study_population --fit-prior); "
                "one run (no ensemble), J %.3g -> %.3g cm^2, %ld evaluations, %.0f s.",
                s.recommended ? "recommended" : "default", s.start.empty() ? "the paper-structure model" : s.start.c_str(),
                all.size(), s.first + 1, s.first + s.people, sim::populationName(s.population), r.startObjective,
                r.finalObjective, r.evaluations, secs);
  r.model.metadata.name = "population-prior";
  r.model.metadata.subject.clear();
  r.model.metadata.notes = note;
  io::saveModel(r.model, s.fitPrior);
  std::printf("%s\nwrote %s\n", note, s.fitPrior.c_str());
  return 0;
}

struct PersonResult {
  sim::Person person;
  std::vector<double> fuzzy, weinberg, fuzzyThree;  // per free walk, signed %
  std::vector<double> anchor, anchorThree;  // the subject's anchor surface (tuning/anchor_surface.h) alone
  std::vector<double> lawCopy;  // the start fitted to the anchor alone (--law-copy)
  std::vector<tuning::CoverageKind> freeCoverage;  // each free walk against the 11-walk model's tuning walks
  double lawRms = NAN, lawMax = NAN;
  double k = 0.0;
  double seconds = 0.0;
  double lengthScale = 1.0, strengthScale = 1.0, pull = 0.0;
  std::string stepRows;  // --steps-csv lines
  std::string lawRows;   // --law-csv lines
};

// The true timing around a detected step: its matched true step (duration,
// length) and the interval between the mid-points of the true steps holding
// its two ends (what the step would last if its valleys sat exactly at
// mid-step); NaN where a true step is missing.
struct TrueTiming {
  double stepS = NAN, lengthCm = NAN, midIntervalS = NAN;
};

TrueTiming trueTiming(const signal::StepFeatures& st, const std::vector<signal::TrueStep>& truth, int matched) {
  TrueTiming out;
  if (matched >= 0) {
    out.stepS = truth[matched].tEnd - truth[matched].tStart;
    out.lengthCm = truth[matched].lengthCm;
  }
  const auto holding = [&](double t) -> const signal::TrueStep* {
    for (const signal::TrueStep& s : truth)
      if (t >= s.tStart && t < s.tEnd) return &s;
    return nullptr;
  };
  const signal::TrueStep* a = holding(st.tStart);
  const signal::TrueStep* b = holding(st.tEnd);
  if (a && b) out.midIntervalS = 0.5 * (b->tStart + b->tEnd) - 0.5 * (a->tStart + a->tEnd);
  return out;
}

// CSV lines: every step of the walks with its inputs, target and the tuned
// models' estimates (the three-walk model's column empty without it).
std::string stepRows(const sim::Person& person, const std::vector<Walk>& walks, const std::vector<Walk>& markers,
                     const fis::Engine& model, const fis::Engine* three, double k,
                     const std::vector<tuning::TrialData>& threeTrials) {
  fis::Evaluator eval(model);
  std::vector<tuning::TrialData> design;
  for (const Walk& w : markers) design.push_back(w.trial);
  const auto anchor = tuning::subjectAnchor(design, tuning::recommendedOptions().objective);
  std::optional<fis::Evaluator> eval3;
  if (three) eval3.emplace(*three);
  std::string out;
  char buf[320];
  for (const Walk& w : walks) {
    const std::vector<int> matched = signal::matchStepsToTruth(w.trial.steps, w.recording.info.trueSteps);
    for (std::size_t i = 0; i < w.trial.steps.size(); ++i) {
      const signal::StepFeatures& st = w.trial.steps[i];
      const double target = i < w.trial.targetCm.size() ? w.trial.targetCm[i] : NAN;
      const double in[2] = {st.frequencyHz, st.strengthG};
      const double l3 = eval3 ? eval3->evaluate(in) : NAN;
      const bool inThree = std::any_of(threeTrials.begin(), threeTrials.end(),
                                       [&](const tuning::TrialData& t) { return t.name == w.trial.name; });
      const TrueTiming tt = trueTiming(st, w.recording.info.trueSteps, matched[i]);
      std::snprintf(buf, sizeof buf, "%s,%s,%d,%d,%zu,%zu,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.4f,%d,%.4f,%.4f,%.4f,%.4f\n",
                    person.id.c_str(), w.plan.name.c_str(), w.plan.marker ? 1 : 0, inThree ? 1 : 0, i, w.trial.steps.size(),
                    st.frequencyHz, st.strengthG, st.weinbergFeature(), target, eval.evaluate(in), l3, k * st.weinbergFeature(),
                    w.trial.trueStepCount, tt.stepS, tt.lengthCm, tt.midIntervalS, anchor ? anchor->lengthCm(in[0], in[1]) : NAN);
      out += buf;
    }
  }
  return out;
}

// --law-copy: the start fitted to the subject's anchor surface over the
// marker steps' operating region alone; its free-walk errors and its
// departure from the anchor (RMS, max over the region's grid).
void lawCopy(PersonResult& r, const fis::Engine& start, const std::vector<tuning::TrialData>& design,
             const std::vector<Walk>& free, const tuning::TuneOptions& options, const Settings& s) {
  const auto anchor = tuning::subjectAnchor(design, options.objective);
  if (!anchor) return;
  tuning::TuneOptions fit = options;
  fit.searchRules = s.lawRules && options.searchRules;
  fit.monotone = fit.searchRules && options.monotone;
  fit.maxEvaluations = s.lawEvals;
  fit.ensemble = s.lawEnsemble;
  tuning::NullProgress quiet;
  const tuning::LawRegion region = tuning::operatingRegion(design, s.lawMargin);
  const tuning::LawFit copy = tuning::fitModelToLaw(start, *anchor, region, fit, quiet, s.lawGrid);
  r.lawCopy = freeErrors(free, pdr::StepLengthModel::fuzzy(copy.model, "law copy"));
  r.lawRms = copy.rmsCm;
  r.lawMax = copy.maxCm;
  if (s.lawCsv.empty()) return;
  // Every grid point of the region and every free-walk step: the law and the copy there.
  fis::Evaluator ev(copy.model);
  char buf[200];
  for (const auto& [f, g] : tuning::regionGrid(region, s.lawGrid)) {
    std::snprintf(buf, sizeof buf, "%s,grid,%.4f,%.4f,%.3f,%.3f\n", r.person.id.c_str(), f, g, anchor->lengthCm(f, g),
                  ev.stepLength(f, g));
    r.lawRows += buf;
  }
  for (const Walk& w : free)
    for (const signal::StepFeatures& st : w.trial.steps) {
      std::snprintf(buf, sizeof buf, "%s,%s,%.4f,%.4f,%.3f,%.3f\n", r.person.id.c_str(), w.plan.name.c_str(), st.frequencyHz,
                    st.strengthG, anchor->lengthCm(st.frequencyHz, st.strengthG), ev.stepLength(st.frequencyHz, st.strengthG));
      r.lawRows += buf;
    }
}

PersonResult study(const sim::Person& person, const Settings& s) {
  PersonResult r{person, {}, {}, {}, {}, {}, {}, {}, NAN, NAN, 0.0, 0.0, 1.0, 1.0, 0.0, {}, {}};
  const std::vector<Walk> markers = simulateWalks(sim::markerWalks(person), s.chain);
  const std::vector<Walk> free = simulateWalks(sim::freeWalks(person), s.chain);
  std::vector<tuning::TrialData> design;
  for (const Walk& w : markers) design.push_back(w.trial);
  for (std::size_t k = 0; k < s.extraLengthsCm.size(); ++k)
    for (const Walk& w : simulateWalks(sim::intermediateMarkerWalks(person, s.extraLengthsCm[k], static_cast<int>(k)), s.chain))
      design.push_back(w.trial);
  const tuning::TuneOptions options = optionsFor(s);
  const fis::Engine start = startModel(s);
  tuning::NullProgress quiet;
  if (s.lawCopy) lawCopy(r, start, design, free, options, s);
  r.k = tuning::fitWeinberg(design).k;
  r.weinberg = freeErrors(free, pdr::StepLengthModel::weinberg(r.k, "Weinberg"));
  r.anchor = anchorErrors(free, design, options);
  if (s.lawOnly) return r;
  const auto began = std::chrono::steady_clock::now();
  const tuning::TuneResult tuned = tuning::tune(start, design, options, quiet);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  r.fuzzy = freeErrors(free, pdr::StepLengthModel::fuzzy(tuned.model, "tuned"));
  for (const Walk& w : free) r.freeCoverage.push_back(tuning::walkCoverage(tuned.model.metadata.tuningWalks, w.trial.steps).kind);
  r.lengthScale = tuned.lengthScale;
  r.strengthScale = tuned.strengthScale;
  r.pull = tuned.pullWeight;
  const std::vector<tuning::TrialData> threeTrials = threeWalks(person, markers, s.threeByNaturalCadence);
  if (s.three) {
    const tuning::TuneResult three = tuning::tune(start, threeTrials, options, quiet);
    r.fuzzyThree = freeErrors(free, pdr::StepLengthModel::fuzzy(three.model, "tuned on 3 walks"));
    r.anchorThree = anchorErrors(free, threeTrials, options);
    if (!s.stepsCsv.empty())
      r.stepRows = stepRows(person, markers, markers, tuned.model, &three.model, r.k, threeTrials) +
                   stepRows(person, free, markers, tuned.model, &three.model, r.k, threeTrials);
  } else if (!s.stepsCsv.empty()) {
    r.stepRows = stepRows(person, markers, markers, tuned.model, nullptr, r.k, threeTrials) +
                   stepRows(person, free, markers, tuned.model, nullptr, r.k, threeTrials);
  }
  return r;
}

std::string list(const std::vector<double>& v) {
  std::string out;
  char buf[32];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%s%+.2f", out.empty() ? "" : " / ", x);
    out += buf;
  }
  return out.empty() ? "-" : out;
}

// The free walks by where they lie against the tuning walks (tuning::walkCoverage), with their mean |error|.
void coverageSummary(const std::vector<PersonResult>& results) {
  std::map<tuning::CoverageKind, std::pair<int, double>> byKind;
  for (const PersonResult& r : results)
    for (std::size_t i = 0; i < r.freeCoverage.size() && i < r.fuzzy.size(); ++i) {
      auto& [count, sum] = byKind[r.freeCoverage[i]];
      ++count;
      sum += std::abs(r.fuzzy[i]);
    }
  if (byKind.empty()) return;
  std::string line;
  for (const auto& [kind, cs] : byKind) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s %d (mean |error| %.2f %%)", line.empty() ? "" : ", ",
                  std::string(tuning::coverageKindName(kind)).c_str(), cs.first, cs.second / cs.first);
    line += buf;
  }
  std::printf("- free walks against the 11-walk model's tuning walks: %s\n", line.c_str());
}

void summary(const std::vector<PersonResult>& results, const Settings& s) {
  const auto n = static_cast<double>(results.size());
  double fl = 0, w = 0, three = 0, secs = 0, an = 0, anThree = 0;
  int flIn = 0, wIn = 0, threeIn = 0, ahead = 0, anIn = 0, anThreeIn = 0;
  for (const PersonResult& r : results) {
    fl += meanAbs(r.fuzzy);
    w += meanAbs(r.weinberg);
    secs += r.seconds;
    flIn += meanAbs(r.fuzzy) <= 1.4;
    an += meanAbs(r.anchor);
    anIn += meanAbs(r.anchor) <= 1.4;
    anThree += meanAbs(r.anchorThree);
    anThreeIn += meanAbs(r.anchorThree) <= 2.0;
    wIn += meanAbs(r.weinberg) <= 1.4;
    ahead += meanAbs(r.fuzzy) < meanAbs(r.weinberg);
    if (s.three) {
      three += meanAbs(r.fuzzyThree);
      threeIn += meanAbs(r.fuzzyThree) <= 2.0;
    }
  }
  std::printf("\n%s population (gait model %s, feature span %s), people %d..%d, options %s%s%s, start %s:\n",
              sim::populationName(s.population), sim::gaitModelName(s.gaitModel),
              signal::stepFeatureSpanName(s.chain.featureSpan), s.first + 1,
              s.first + s.people, s.recommended ? "recommended" : "default", s.scalesOnly ? " + scales only" : (s.scales ? " + scales" : ""),
              s.pull >= 0.0 ? (", pull " + std::to_string(s.pull)).c_str() : "",
              s.start.empty() ? "paper-structure model" : s.start.c_str());
  for (double cm : s.extraLengthsCm)
    std::printf("- the 11-walk tuning and Weinberg's K also on marker walks at %g cm (1.5 and 2.0 Hz)\n", cm);
  std::printf("- fuzzy (11 marker walks): mean |free-walk distance error| %.2f %%, <= 1.4 %% for %d / %zu (%.0f %%)\n", fl / n,
              flIn, results.size(), 100.0 * flIn / n);
  std::printf("- Weinberg, K fitted on the same walks: mean %.2f %%, <= 1.4 %% for %d / %zu; fuzzy ahead for %d / %zu\n", w / n,
              wIn, results.size(), ahead, results.size());
  if (s.three)
    std::printf("- fuzzy (3 marker walks): mean %.2f %%, <= 2 %% for %d / %zu (%.0f %%)\n", three / n, threeIn, results.size(),
                100.0 * threeIn / n);
  std::printf("- the anchor surface alone (11 marker walks): mean %.2f %%, <= 1.4 %% for %d / %zu\n", an / n, anIn,
              results.size());
  coverageSummary(results);
  if (s.three)
    std::printf("- the anchor surface alone (3 marker walks): mean %.2f %%, <= 2 %% for %d / %zu\n", anThree / n, anThreeIn,
                results.size());
  if (s.lawCopy) {
    double lc = 0, rmsSum = 0, maxWorst = 0, gap = 0;
    int lcIn = 0;
    for (const PersonResult& r : results) {
      lc += meanAbs(r.lawCopy);
      lcIn += meanAbs(r.lawCopy) <= 1.4;
      rmsSum += r.lawRms;
      maxWorst = std::max(maxWorst, r.lawMax);
      gap += std::abs(meanAbs(r.lawCopy) - meanAbs(r.anchor));
    }
    std::printf("- the start fitted to the anchor alone (law copy): mean %.2f %%, <= 1.4 %% for %d / %zu; "
                "fuzzy - anchor over the region: RMS %.2f cm (mean over people), max %.2f cm (worst person); "
                "mean |copy - anchor| of the per-person error %.2f points\n",
                lc / n, lcIn, results.size(), rmsSum / n, maxWorst, gap / n);
  }
  std::printf("- tuning time (11 walks) mean %.2f s\n", secs / n);
}

}  // namespace

int main(int argc, char** argv) {
  const Settings s = parse(argc, argv);
  // A bad setting is refused before anything runs (not once per person).
  if (const auto problem = tuning::validateTuneOptions(optionsFor(s))) usage(problem->message);
  if (!s.fitPrior.empty()) return fitPrior(s);
  std::vector<PersonResult> results;
  std::printf("| person | height cm | sensor height cm | free step cm | cadence Hz | K | fuzzy free err %% | Weinberg %% | "
              "fuzzy 3-walk %% | anchor %% | anchor 3-walk %% | law copy %% | copy - anchor RMS / max cm | scales s / c | pull | tune s |\n"
              "|---|---:|---:|---:|---:|---:|---|---|---|---|---|---|---|---|---:|---:|\n");
  for (int i = s.first; i < s.first + s.people; ++i) {
    const sim::Person person = sim::drawPerson(s.population, i, s.gaitModel);
    PersonResult r;
    try {
      r = study(person, s);
    } catch (const std::exception& e) {  // counted as a failure, the study goes on
      std::printf("| %s | failed: %s |\n", person.id.c_str(), e.what());
      r.person = person;
      r.fuzzy = r.weinberg = r.fuzzyThree = r.anchor = r.anchorThree = {std::numeric_limits<double>::infinity()};
    }
    std::printf("| %s | %.1f | %.1f | %.1f | %.2f | %.2f | %s | %s | %s | %s | %s | %s | %.2f / %.2f | %.3f / %.3f | %.3g | %.2f |\n",
                person.id.c_str(), person.body.heightCm, 100.0 * person.body.legM(), 100.0 * person.freeStepLengthM,
                person.freeCadenceHz, r.k, list(r.fuzzy).c_str(), list(r.weinberg).c_str(), list(r.fuzzyThree).c_str(),
                list(r.anchor).c_str(), list(r.anchorThree).c_str(), list(r.lawCopy).c_str(), r.lawRms, r.lawMax,
                r.lengthScale, r.strengthScale,
                r.pull, r.seconds);
    std::fflush(stdout);
    results.push_back(r);
  }
  summary(results, s);
  if (!s.stepsCsv.empty()) {
    std::ofstream steps(s.stepsCsv);
    steps << "person,walk,marker,three,step,steps,frequency_hz,strength_g,weinberg_feature,target_cm,fuzzy_cm,fuzzy3_cm,"
             "weinberg_cm,true_steps,true_step_s,true_length_cm,true_mid_interval_s,anchor_cm\n";
    for (const PersonResult& r : results) steps << r.stepRows;
  }
  if (!s.lawCsv.empty()) {
    std::ofstream law(s.lawCsv);
    law << "person,where,frequency_hz,strength_g,law_cm,copy_cm\n";
    for (const PersonResult& r : results) law << r.lawRows;
  }
  if (!s.csv.empty()) {
    std::ofstream csv(s.csv);
    csv << "person,height_cm,sensor_height_cm,free_step_cm,cadence_hz,k,walk,fuzzy_pct,weinberg_pct,fuzzy3_pct\n";
    for (const PersonResult& r : results)
      for (std::size_t w = 0; w < r.fuzzy.size(); ++w)
        csv << r.person.id << ',' << r.person.body.heightCm << ',' << 100.0 * r.person.body.legM() << ','
            << 100.0 * r.person.freeStepLengthM << ',' << r.person.freeCadenceHz << ',' << r.k << ',' << w << ','
            << r.fuzzy[w] << ',' << r.weinberg[w] << ',' << (w < r.fuzzyThree.size() ? r.fuzzyThree[w] : NAN) << '\n';
  }
  return 0;
}
