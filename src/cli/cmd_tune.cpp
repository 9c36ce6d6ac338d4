// stepfis tune: per-subject tuning of the fuzzy step-length model (NLopt +
// optional rule search), Weinberg's K on the same trials, and the Table-4
// report with leave-one-trial-out cross-validated figures.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/signal_args.h"
#include "cli/subject_args.h"
#include "cli/tuning_trials.h"
#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "io/output_paths.h"
#include "io/recording_reader.h"
#include "io/subject_profile.h"
#include "subject/model_feature_span.h"
#include "tuning/algorithms.h"
#include "tuning/cross_validation.h"
#include "tuning/recommended_options.h"
#include "tuning/table_report.h"
#include "tuning/trial_loader.h"
#include "tuning/tune_options_check.h"
#include "tuning/tuner.h"
#include "tuning/walk_selection.h"
#include "tuning/weinberg.h"

namespace stepfis::cli {

namespace {

constexpr const char* kTuneHelp =
    "usage: stepfis tune --profile P [--trials DIR_OR_RECORDING...] [--model START] --out TUNED.json\n"
    "                    [--sensor-to-body AXES]\n"
    "                    [--report R.md|R.json|R.csv] [--algorithm NAME] [--max-evals N] [--max-time S]\n"
    "                    [--seed S] [--free frequency,strength,length] [--fixed-feet] [--min-width F]\n"
    "                    [--recommended] [--rules] [--monotone] [--huber DELTA] [--pull W]\n"
    "                    [--transient-weight W] [--smoothness W] [--strength-power P] [--anchor W]\n"
    "                    [--starts N] [--ensemble N] [--member-evals N] [--ensemble-trim F]\n"
    "                    [--fit-starts N] [--workers N]\n"
    "                    [--fit-scales] [--scales-only] [--pull-cv W1,W2,...]\n"
    "                    [--pull-cv-folds trials|lengths] [--grid-over-model] [--law-first] [--law-only]\n"
    "                    [--free-weights] [--feature-span step|pair|centred]\n"
    "                    [--no-cv] [--one-per-length]\n"
    "                    [--update-profile] [--quiet]\n"
    "\n"
    "Tunes the subject's fuzzy step-length model on its trials: the step features are\n"
    "extracted once (with the profile's calibration and mounting), then NLopt moves the\n"
    "term parameters (every candidate valid by construction) to minimise the per-step\n"
    "squared error against true_steps or marker_step_length_cm, or the distance error of\n"
    "trials that only have reference_distance_m. Weinberg's K is fitted on the same trials.\n"
    "\n"
    "  --profile P        the subject profile (its trials, calibration, mounting, model)\n"
    "  --sensor-to-body S mounting for every trial, e.g. +z,-y,+x (overrides sidecars and profile)\n"
    "  --trials X         recordings or folders of recordings to tune on instead of the\n"
    "                     profile's list (repeatable)\n"
    "  --model START      the starting model (default: the profile's model, else the\n"
    "                     built-in paper-structure model)\n"
    "  --out TUNED.json   where the tuned model goes (atomic write)\n"
    "  --report R         Table-4 report, format by extension (.md, .json, .csv)\n"
    "  --algorithm NAME   NLopt algorithm (default LN_BOBYQA): see the list below\n"
    "  --max-evals N      objective evaluations in all (default 3000)\n"
    "  --max-time S       wall-clock limit for one tuning, seconds (default: none)\n"
    "  --seed S           seed of the stochastic algorithms (default 1)\n"
    "  --free LIST        variables whose terms move: any of frequency, strength, length\n"
    "                     (default all three; 'none' tunes only the rules)\n"
    "  --fixed-feet       move only the peaks (terms stay a Ruspini partition)\n"
    "  --free-weights     also move each rule's weight, in [{min-weight}, 1] (the factor on its\n"
    "                     firing strength): one more degree of freedom per table cell\n"
    "  --min-width F      minimum spacing of neighbouring peaks, fraction of the range (0.02)\n"
    "  --recommended      the options recommended for design walks (docs/tuning.md):\n"
    "{recommended}; options given beside it override its values\n"
    "                     (--starts N replaces its ensemble)\n"
    "  --rules            also search the rule consequents (alternating with NLopt)\n"
    "  --monotone         rule search keeps length non-decreasing in strength and\n"
    "                     non-increasing in frequency\n"
    "  --huber DELTA      Huber loss with DELTA cm instead of the squared error\n"
    "  --pull W           L2 pull of weight W (cm^2) towards the starting model\n"
    "  --transient-weight W  weight in [0, 1] of each trial's first 2 and last detected\n"
    "                     step (gait initiation and termination) in the per-step loss (1)\n"
    "  --smoothness W     weight W of the surface's roughness: the mean squared second\n"
    "                     difference of the step length on a 12 x 12 grid over the steps'\n"
    "                     frequencies and strengths (spaced by --strength-power), cm^2 (0)\n"
    "  --strength-power P  space the smoothness grid's strengths evenly in g^P (0: in\n"
    "                     log g); a surface linear along the grid has no roughness (0)\n"
    "  --anchor W         weight W of the surface's mean squared departure, on that grid,\n"
    "                     from the subject's own simple model (length linear in g^0.25,\n"
    "                     frequency and their product, terms chosen by leave-one-trial-\n"
    "                     out, fitted on the same steps), grid points weighted by their\n"
    "                     distance from the steps: it holds the gaps between walks, cm^2 (0)\n"
    "  --grid-over-model  the smoothness, anchor and ensemble grids cover the starting\n"
    "                     model's input ranges as well as the steps' (a walk unlike\n"
    "                     the tuning walks then lies where the anchor holds the surface)\n"
    "  --starts N         multi-start: tune N times (the start, then N-1 random moves of\n"
    "                     it, seeded by --seed), keep the lowest objective (1)\n"
    "  --ensemble N       tune N members (the start, then N-1 random moves of it by up to\n"
    "                     1 % of each parameter's range), take their median surface and\n"
    "                     fit one model to it (1: off); the result moves much less with\n"
    "                     small changes than one run does\n"
    "  --member-evals N   each ensemble member's evaluation budget (default: --max-evals,\n"
    "                     which the fit to the median keeps); members stopped early\n"
    "                     scatter less between the design lengths\n"
    "  --ensemble-trim F  combine the members by their mean with the fraction F dropped\n"
    "                     at each end, at every point (0: the mean; 0.5, default: the median)\n"
    "  --fit-starts N     fit the one model from the N members closest to the ensemble's\n"
    "                     surface and keep the fit nearest it (1)\n"
    "  --workers N        threads the members (or starts) run on, each on one; 0: one\n"
    "                     per core (default). The result is the same for any N\n"
    "  --fit-scales       first fit a step-length scale and a strength scale of the\n"
    "                     starting model (a prior, e.g. fis_models/population-prior.json)\n"
    "                     to the trials; tune from, and pull towards, the scaled model\n"
    "  --scales-only      --fit-scales and nothing else: the scaled starting model\n"
    "  --pull-cv LIST     choose the pull among these weights by leave-one-trial-out\n"
    "                     cross-validation on the trials (one member per fold)\n"
    "  --pull-cv-folds K  what --pull-cv leaves out: 'trials' (one at a time, default)\n"
    "                     or 'lengths' (each marker length's walks together)\n"
    "  --law-first        staged: fit the subject's simple model (as --anchor) on the\n"
    "                     trials, fit the starting model to it over the region the\n"
    "                     steps occupy, then tune from that copy and pull towards it\n"
    "  --law-only         --law-first's first two stages: the copy is the result\n"
    "  --no-cv            skip the leave-one-trial-out cross-validation (it tunes once per trial)\n"
    "  --update-profile   store the fitted Weinberg K in the profile (atomic rewrite)\n"
    "  --one-per-length   tune on one marker walk per design length only (3-walk tuning;\n"
    "                     the cadence rising with the length: the shortest length's\n"
    "                     slowest walk, the longest's fastest, as the workbench's\n"
    "                     '3 walks' choice)\n"
    "  --quiet            no progress bar\n"
    "\n"
    "Nothing is written unless everything succeeded; Ctrl-C stops and writes nothing.\n";

std::atomic<tuning::ProgressSink*> gInterruptTarget{nullptr};

extern "C" void onInterrupt(int) {
  if (tuning::ProgressSink* sink = gInterruptTarget.load()) sink->requestCancel();
}

// A one-line bar on stderr (redrawn on a terminal, a line per 10 % otherwise).
class StderrBar final : public tuning::ProgressSink {
 public:
  explicit StderrBar(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void report(double fraction, std::string_view message, double objective) override {
    if (quiet_) return;
    const int pct = static_cast<int>(std::lround(fraction * 100.0));
    if (!tty_) {
      if (pct / 10 == lastDecile_) return;
      lastDecile_ = pct / 10;
    }
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(std::clamp(filled, 0, kWidth)), '#');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "%s[%s] %3d%%  %.*s  J=%.3g cm^2%s", tty_ ? "\r\033[K" : "", bar.c_str(), pct,
                 static_cast<int>(std::min<std::size_t>(message.size(), 70)), message.data(), objective, tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  void finish() const {
    if (!quiet_ && tty_) std::fputc('\n', stderr);
  }

 private:
  bool quiet_;
  bool tty_;
  int lastDecile_ = -1;
};

struct ScopedInterrupt {
  explicit ScopedInterrupt(tuning::ProgressSink& sink) {
    gInterruptTarget.store(&sink);
    previous = std::signal(SIGINT, onInterrupt);
  }
  ~ScopedInterrupt() {
    std::signal(SIGINT, previous);
    gInterruptTarget.store(nullptr);
  }
  ScopedInterrupt(const ScopedInterrupt&) = delete;
  ScopedInterrupt& operator=(const ScopedInterrupt&) = delete;
  void (*previous)(int) = SIG_DFL;
};

// recommendedOptions() as command-line options, indented under --recommended.
std::string recommendedHelpLines() {
  constexpr std::size_t kIndent = 21;
  constexpr std::size_t kWidth = 88;
  const std::string words = tuning::joinSettings(tuning::recommendedSettings(), tuning::cliOptionName, " ");
  std::string out(kIndent, ' ');
  std::size_t lineStart = 0;
  std::stringstream ss(words);
  std::string word;
  bool first = true;
  while (ss >> word) {
    // An option and its value stay on one line.
    const bool value = word.rfind("--", 0) != 0;
    if (!first && !value && out.size() - lineStart + 1 + word.size() > kWidth) {
      out += "\n" + std::string(kIndent, ' ');
      lineStart = out.size() - kIndent;
    } else if (!first) {
      out += ' ';
    }
    out += word;
    first = false;
  }
  return out;
}

// Out-of-range values stay out of range (validateTuneOptions reports them).
int clampToInt(long n) { return static_cast<int>(std::clamp<long>(n, INT_MIN, INT_MAX)); }

void parseFree(const std::string& text, tuning::ParameterMapOptions& map) {
  map.freeInputs = {false, false};
  map.freeOutput = false;
  if (text == "none") return;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "frequency") map.freeInputs[0] = true;
    else if (item == "strength") map.freeInputs[1] = true;
    else if (item == "length" || item == "step_length") map.freeOutput = true;
    else throw UsageError("--free: unknown variable '" + item + "'; use frequency, strength, length (comma-separated) or none");
  }
}

// The trials `--one-per-length` keeps (tuning::onePerLength, the panel's rule).
std::vector<tuning::TrialData> onePerLengthOf(std::vector<tuning::TrialData> trials, bool quiet) {
  const std::vector<std::size_t> keep = tuning::onePerLength(trials);
  if (keep.size() < 2)
    throw std::invalid_argument("--one-per-length: the trials hold " + std::to_string(keep.size()) +
                                " marker length(s); one walk per length needs at least 2 lengths to tune on");
  std::vector<tuning::TrialData> chosen;
  for (std::size_t i : keep) {
    if (!quiet) std::fprintf(stderr, "one per length: %s\n", trials[i].name.c_str());
    chosen.push_back(std::move(trials[i]));
  }
  return chosen;
}

void printTuneHelp() {
  std::string help = kTuneHelp;
  const std::string marker = "{recommended}";
  help.replace(help.find(marker), marker.size(), recommendedHelpLines());
  const std::string weightMarker = "{min-weight}";
  char floor[32];
  std::snprintf(floor, sizeof floor, "%g", tuning::kMinRuleWeight);
  help.replace(help.find(weightMarker), weightMarker.size(), floor);
  std::fputs(help.c_str(), stdout);
  std::fputs(kFeatureSpanHelp, stdout);
  std::printf("\nalgorithms:\n");
  for (const auto& a : tuning::availableAlgorithms())
    std::printf("  %-14.*s %.*s\n", static_cast<int>(a.name.size()), a.name.data(), static_cast<int>(a.description.size()),
                a.description.data());
}

// The options the flags give (over --recommended's when it is given), checked.
tuning::TuneOptions tuneOptionsFromArgs(const Args& args) {
  tuning::TuneOptions options = args.flag("recommended") ? tuning::recommendedOptions() : tuning::TuneOptions{};
  if (auto a = args.get("algorithm")) {
    try {
      options.algorithm = tuning::findAlgorithm(*a).name;
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--algorithm: ") + e.what());
    }
  }
  if (auto n = args.optionalInteger("max-evals")) options.maxEvaluations = *n;
  if (auto t = args.optionalNumber("max-time")) options.maxTimeS = *t;
  // A negative seed becomes UINT_MAX, above kSeedLimits, and is reported as out of range.
  if (auto s = args.optionalInteger("seed")) options.seed = static_cast<unsigned>(std::clamp<long>(*s, -1, UINT_MAX));
  if (auto f = args.get("free")) parseFree(*f, options.map);
  options.map.freeFeet = !args.flag("fixed-feet");
  if (args.flag("free-weights")) options.map.freeWeights = true;
  if (auto w = args.optionalNumber("min-width")) options.map.minWidth = *w;
  if (auto h = args.optionalNumber("huber")) options.objective.huberDeltaCm = *h;
  if (auto p = args.optionalNumber("pull")) options.objective.pullWeight = *p;
  if (auto w = args.optionalNumber("transient-weight")) options.objective.transientWeight = *w;
  if (auto m = args.optionalNumber("smoothness")) options.objective.smoothnessWeight = *m;
  if (auto m = args.optionalNumber("strength-power")) options.objective.smoothnessStrengthPower = *m;
  if (auto m = args.optionalNumber("anchor")) options.objective.anchorWeight = *m;
  if (auto n = args.optionalInteger("starts")) {
    options.starts = clampToInt(*n);
    if (options.starts > 1) options.ensemble = 1;  // replaces --recommended's ensemble (an explicit --ensemble is checked below)
  }
  if (auto n = args.optionalInteger("ensemble")) options.ensemble = clampToInt(*n);
  if (auto n = args.optionalInteger("member-evals")) options.memberEvaluations = *n;
  if (auto t = args.optionalNumber("ensemble-trim")) options.ensembleTrim = *t;
  if (auto n = args.optionalInteger("fit-starts")) options.fitStarts = clampToInt(*n);
  if (auto n = args.optionalInteger("workers")) options.workers = clampToInt(*n);
  if (args.flag("rules")) options.searchRules = true;
  if (args.flag("monotone")) options.monotone = true;
  if (args.flag("fit-scales")) options.fitScales = true;
  if (args.flag("scales-only")) options.fitScales = options.scalesOnly = true;
  if (args.flag("grid-over-model")) options.gridOverModel = true;
  if (auto folds = args.get("pull-cv-folds")) {
    const auto kind = tuning::parsePullFolds(*folds);
    if (!kind) throw UsageError("--pull-cv-folds is 'trials' or 'lengths', not '" + *folds + "'");
    options.pullFolds = *kind;
  }
  if (args.flag("law-first")) options.lawFirst = true;
  if (args.flag("law-only")) options.lawFirst = options.lawOnly = true;
  if (auto list = args.get("pull-cv")) {
    try {
      options.pullCandidates = tuning::parseWeightList(*list);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--pull-cv: ") + e.what());
    }
    if (options.pullCandidates.empty()) throw UsageError("--pull-cv needs a comma-separated list of weights");
  }
  if (const auto problem = tuning::validateTuneOptions(options)) throw UsageError(problem->message);
  return options;
}

// The report's notes on how the model was tuned.
std::vector<std::string> tuningNotes(const tuning::TuneOptions& options, const tuning::TuneResult& result, bool crossValidated,
                                     const std::string& startName) {
  std::vector<std::string> notes;
  std::ostringstream note;
  note << "Tuned with " << options.algorithm << (options.searchRules ? " + rule search" : "")
       << (options.monotone ? " (monotone)" : "")
       << (options.starts > 1 ? ", best of " + std::to_string(options.starts) + " starts" : "")
       << (options.ensemble > 1 ? ", ensemble of " + std::to_string(options.ensemble) + " members" : "")
       << (options.memberEvaluations > 0 ? " (" + std::to_string(options.memberEvaluations) + " evaluations each)" : "")
       << (options.ensembleTrim < 0.5 ? ", trimmed mean " + std::to_string(options.ensembleTrim).substr(0, 5) : "")
       << (options.fitStarts > 1 ? ", fit from " + std::to_string(options.fitStarts) + " members" : "")
       << (options.objective.transientWeight != 1.0
               ? ", transient-step weight " + std::to_string(options.objective.transientWeight).substr(0, 4)
               : "")
       << (!result.pullScores.empty()         ? ", pull " + std::to_string(result.pullWeight).substr(0, 4) + " (chosen, below)"
           : options.objective.pullWeight > 0.0 ? ", pull " + std::to_string(options.objective.pullWeight).substr(0, 4)
                                                : "")
       << (options.objective.smoothnessWeight > 0.0
               ? ", smoothness " + std::to_string(options.objective.smoothnessWeight).substr(0, 4)
               : "")
       << (options.gridOverModel ? ", grids over the model's input ranges" : "")
       << (options.map.freeWeights ? ", rule weights free" : "")
       << ", " << result.evaluations << " evaluations in " << result.seconds
       << " s (" << result.stopReason << "); objective " << result.startObjective << " -> " << result.finalObjective
       << " cm^2" << (options.objective.huberDeltaCm ? " (Huber)" : "") << ". Start: " << startName << ".";
  notes.push_back(note.str());
  if (result.projectionError > 1e-9)
    notes.push_back("The starting model's terms were projected onto the tuner's parametrisation (largest change " +
                           std::to_string(result.projectionError * 100.0) + " % of a range).");
  if (options.fitScales) {
    std::ostringstream e;
    e.precision(4);
    e << "Scaled the starting model first: step length x " << result.lengthScale << ", strength x " << result.strengthScale
      << ".";
    notes.push_back(e.str());
  }
  if (options.lawFirst) {
    std::ostringstream e;
    e.precision(3);
    e << "Fitted to the subject's own law first (anchor surface over the steps' region; the copy differs from it by "
      << result.lawDepartureCm << " cm RMS)" << (options.lawOnly ? "; the copy is the model." : ", then tuned from the copy.");
    notes.push_back(e.str());
  }
  if (!result.pullScores.empty()) {
    std::ostringstream e;
    e.precision(4);
    e << "Pull chosen by " << (options.pullFolds == tuning::PullFolds::Lengths ? "leave-one-length-out" : "leave-one-trial-out")
      << ": " << result.pullWeight << " (CV data term per candidate:";
    for (std::size_t i = 0; i < result.pullScores.size(); ++i)
      e << ' ' << options.pullCandidates[i] << " -> " << result.pullScores[i] << " cm^2" << (i + 1 < result.pullScores.size() ? "," : ")");
    notes.push_back(e.str());
  }
  if (options.ensemble > 1) {
    std::ostringstream e;
    e.precision(3);
    const char* centre = options.ensembleTrim < 0.5 ? "trimmed mean" : "median";
    e << "Ensemble of " << options.ensemble << ": the members' surfaces differ from their " << centre << " by "
      << result.ensembleSpreadCm << " cm RMS; the returned model differs from it by " << result.distillationErrorCm
      << " cm RMS.";
    notes.push_back(e.str());
  }
  if (crossValidated)
    notes.push_back("CV: leave-one-trial-out, each fold tuned with the same options on the other trials.");
  return notes;
}

}  // namespace

namespace {

// `--trials a b c` (a shell glob): the first is the option's value, the rest positionals.
std::vector<std::string> trialArguments(const Args& args) {
  std::vector<std::string> trialArgs = args.all("trials");
  if (!args.positionals().empty() && trialArgs.empty())
    throw UsageError("unexpected argument '" + args.positionals()[0] + "' (recordings to tune on go after --trials)");
  trialArgs.insert(trialArgs.end(), args.positionals().begin(), args.positionals().end());
  return trialArgs;
}

struct StartModel {
  fis::Engine engine;
  std::string name;  // the file, or the built-in model's description
};

// The model tuning starts from; its file (if any) joins the inputs no output may overwrite.
StartModel startModelOf(const subject::Subject& who, std::vector<std::filesystem::path>& inputs) {
  subject::ModelChoice startChoice = subject::resolveModel(who);
  if (!startChoice.file.empty()) inputs.push_back(startChoice.file);
  StartModel start{std::move(startChoice.engine),
                   startChoice.file.empty() ? std::string("built-in paper-structure model") : startChoice.file.string()};
  if (start.engine.inputCount() != 2)
    throw std::invalid_argument(start.name + ": tuning needs a two-input (frequency, strength) model; this one has " +
                                std::to_string(start.engine.inputCount()) + " inputs");
  return start;
}

struct TuneRun {
  tuning::TuneResult result;
  std::vector<tuning::FoldResult> folds;
  bool cancelled = false;
};

// The tuning, then (unless cancelled) its leave-one-trial-out cross-validation,
// sharing one progress bar (which Ctrl-C cancels).
TuneRun tuneAndCrossValidate(const fis::Engine& start, const std::vector<tuning::TrialData>& trials,
                             const tuning::TuneOptions& options, bool cv, StderrBar& bar) {
  const double tuneShare = cv ? 1.0 / static_cast<double>(trials.size() + 1) : 1.0;
  tuning::SubProgress tuneProgress(bar, 0.0, tuneShare, "");
  TuneRun run{tuning::tune(start, trials, options, tuneProgress), {}, false};
  if (cv && !bar.cancelled()) {
    tuning::SubProgress cvProgress(bar, tuneShare, 1.0, "cross-validation ");
    run.folds = tuning::crossValidate(start, trials, options, cvProgress);
  }
  bar.finish();
  run.cancelled = bar.cancelled();
  return run;
}

}  // namespace

int cmdTune(const std::vector<std::string>& argv) {
  const Args args(argv,
                  {"profile", "sensor-to-body", "trials", "model", "out", "report", "algorithm", "max-evals", "member-evals", "ensemble-trim", "fit-starts", "max-time", "seed", "free",
                   "min-width", "huber", "pull", "transient-weight", "smoothness", "strength-power", "anchor", "starts", "ensemble",
                   "workers", "pull-cv", "pull-cv-folds", "feature-span"},
                  {"rules", "monotone", "no-cv", "update-profile", "quiet", "fixed-feet", "recommended", "fit-scales",
                   "scales-only", "one-per-length", "grid-over-model", "law-first", "law-only", "free-weights"});
  if (args.help()) {
    printTuneHelp();
    return 0;
  }
  const std::vector<std::string> trialArgs = trialArguments(args);
  const std::filesystem::path profileFile = args.require("profile");
  const std::filesystem::path out = args.require("out");

  const tuning::TuneOptions options = tuneOptionsFromArgs(args);
  const bool quiet = args.flag("quiet");

  const subject::Subject who = subjectFromArgs(args);
  io::SubjectProfile profile = *who.profile;
  const bool updateProfile = args.flag("update-profile");
  std::vector<std::filesystem::path> inputs;
  if (!updateProfile) inputs.push_back(profileFile);  // else it is an output, checked against the others
  const StartModel start = startModelOf(who, inputs);

  const signal::SignalConfig chain = signalConfigFor(args, start.engine, start.name, "tune");
  std::vector<tuning::TrialData> trials = loadTuningTrials(who, trialArgs, !quiet, inputs, chain);
  if (args.flag("one-per-length")) trials = onePerLengthOf(std::move(trials), quiet);
  std::vector<std::filesystem::path> outputs = {out};
  if (auto r = args.get("report")) outputs.emplace_back(*r);
  if (updateProfile) outputs.push_back(profileFile);
  io::refuseOutputsOverInputs(outputs, inputs);
  int steps = 0;
  for (const auto& t : trials) steps += t.stepCount();
  if (!quiet) std::fprintf(stderr, "tuning %s on %zu trial(s), %d detected steps\n", start.name.c_str(), trials.size(), steps);

  const bool cv = !args.flag("no-cv") && trials.size() >= 2;
  // Ctrl-C stays caught while the outputs are written: a late one cancels nothing, the batch completes.
  StderrBar bar(quiet);
  ScopedInterrupt interrupt(bar);
  TuneRun run = tuneAndCrossValidate(start.engine, trials, options, cv, bar);
  if (run.cancelled) {
    std::fprintf(stderr, "stepfis tune: cancelled; nothing written\n");
    return 130;
  }
  tuning::TuneResult& result = run.result;
  const tuning::WeinbergFit weinberg = tuning::fitWeinberg(trials);
  tuning::Table4Report report = tuning::buildReport(result.model, weinberg.k, trials, run.folds);
  report.title = "Tuning of " + (profile.id.empty() ? profileFile.stem().string() : profile.id);
  for (std::string& note : tuningNotes(options, result, !run.folds.empty(), start.name)) report.notes.push_back(std::move(note));

  // Every output's text first, then all files or none.
  result.model.metadata.subject = profile.id;
  subject::recordFeatureSpan(result.model, chain.featureSpan);  // what steps, pdr and the workbench then run it with
  io::OutputBatch batch;
  batch.add(out, io::modelText(result.model, out));
  if (auto r = args.get("report")) batch.add(*r, tuning::reportText(report, tuning::formatFromExtension(*r)));
  if (updateProfile) {
    profile.weinbergK = weinberg.k;
    batch.add(profileFile, io::profileText(profile, profileFile));
  }
  batch.commit();
  std::fputs(tuning::toMarkdown(report).c_str(), stdout);
  std::printf("\nwrote %s%s%s\n", out.string().c_str(), args.get("report") ? (" and " + *args.get("report")).c_str() : "",
              args.flag("update-profile") ? " and updated the profile's weinberg_k" : "");
  return 0;
}

}  // namespace stepfis::cli
