// stepfis tune: per-subject tuning of the fuzzy step-length model (NLopt +
// optional rule search), Weinberg's K on the same trials, and the Table-4
// report with leave-one-trial-out cross-validated figures.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "fis/paper_model.h"
#include "io/model_file.h"
#include "io/subject_profile.h"
#include "tuning/algorithms.h"
#include "tuning/cross_validation.h"
#include "tuning/recommended_options.h"
#include "tuning/table_report.h"
#include "tuning/trial_loader.h"
#include "tuning/tuner.h"
#include "tuning/weinberg.h"

namespace stepfis::cli {

namespace {

constexpr const char* kTuneHelp =
    "usage: stepfis tune --profile P [--trials DIR_OR_RECORDING...] [--model START] --out TUNED.json\n"
    "                    [--report R.md|R.json|R.csv] [--algorithm NAME] [--max-evals N] [--max-time S]\n"
    "                    [--seed S] [--free frequency,strength,length] [--fixed-feet] [--min-width F]\n"
    "                    [--recommended] [--rules] [--monotone] [--huber DELTA] [--pull W]\n"
    "                    [--transient-weight W] [--smoothness W] [--starts N] [--ensemble N]\n"
    "                    [--workers N] [--fit-scales] [--scales-only] [--pull-cv W1,W2,...]\n"
    "                    [--no-cv]\n"
    "                    [--update-profile] [--quiet]\n"
    "\n"
    "Tunes the subject's fuzzy step-length model on its trials: the step features are\n"
    "extracted once (with the profile's calibration and mounting), then NLopt moves the\n"
    "term parameters (every candidate valid by construction) to minimise the per-step\n"
    "squared error against true_steps or marker_step_length_cm, or the distance error of\n"
    "trials that only have reference_distance_m. Weinberg's K is fitted on the same trials.\n"
    "\n"
    "  --profile P        the subject profile (its trials, calibration, mounting, model)\n"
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
    "  --min-width F      minimum spacing of neighbouring peaks, fraction of the range (0.02)\n"
    "  --recommended      the options recommended for design walks (docs/tuning.md):\n"
    "                     --rules --monotone --pull 5 --smoothness 3 --transient-weight 0.36\n"
    "                     --ensemble 8; options given beside it override its values\n"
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
    "                     frequencies and (log-spaced) strengths, cm^2 (0)\n"
    "  --starts N         multi-start: tune N times (the start, then N-1 random moves of\n"
    "                     it, seeded by --seed), keep the lowest objective (1)\n"
    "  --ensemble N       tune N members (the start, then N-1 random moves of it by up to\n"
    "                     1 % of each parameter's range), take their median surface and\n"
    "                     fit one model to it (1: off); the result moves much less with\n"
    "                     small changes than one run does\n"
    "  --workers N        threads the members (or starts) run on, each on one; 0: one\n"
    "                     per core (default). The result is the same for any N\n"
    "  --fit-scales       first fit a step-length scale and a strength scale of the\n"
    "                     starting model (a prior, e.g. fis_models/population-prior.json)\n"
    "                     to the trials; tune from, and pull towards, the scaled model\n"
    "  --scales-only      --fit-scales and nothing else: the scaled starting model\n"
    "  --pull-cv LIST     choose the pull among these weights by leave-one-trial-out\n"
    "                     cross-validation on the trials (one member per fold)\n"
    "  --no-cv            skip the leave-one-trial-out cross-validation (it tunes once per trial)\n"
    "  --update-profile   store the fitted Weinberg K in the profile (atomic rewrite)\n"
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

}  // namespace

// Shared with cmd_report.cpp: the trials of a profile or of explicit paths.
std::vector<tuning::TrialData> loadTuningTrials(const io::SubjectProfile& profile, const std::filesystem::path& profileFile,
                                                const std::vector<std::string>& explicitTrials, bool verbose);

std::vector<tuning::TrialData> loadTuningTrials(const io::SubjectProfile& profile, const std::filesystem::path& profileFile,
                                                const std::vector<std::string>& explicitTrials, bool verbose) {
  const std::vector<std::filesystem::path> paths =
      explicitTrials.empty() ? tuning::profileTrials(profile, profileFile) : tuning::expandTrialPaths(explicitTrials);
  const tuning::LoadOptions options = tuning::loadOptionsFor(profile);
  std::vector<tuning::TrialData> trials;
  for (const auto& p : paths) {
    std::vector<std::string> warnings;
    trials.push_back(tuning::loadTrial(p, options, &warnings));
    if (verbose)
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  return trials;
}

int cmdTune(const std::vector<std::string>& argv) {
  const Args args(argv,
                  {"profile", "trials", "model", "out", "report", "algorithm", "max-evals", "max-time", "seed", "free",
                   "min-width", "huber", "pull", "transient-weight", "smoothness", "starts", "ensemble",
                   "workers", "pull-cv"},
                  {"rules", "monotone", "no-cv", "update-profile", "quiet", "fixed-feet", "recommended", "fit-scales",
                   "scales-only"});
  if (args.help()) {
    std::fputs(kTuneHelp, stdout);
    std::printf("\nalgorithms:\n");
    for (const auto& a : tuning::availableAlgorithms())
      std::printf("  %-14.*s %.*s\n", static_cast<int>(a.name.size()), a.name.data(), static_cast<int>(a.description.size()),
                  a.description.data());
    return 0;
  }
  // `--trials a b c` (a shell glob): the first is the option's value, the rest positionals.
  std::vector<std::string> trialArgs = args.all("trials");
  if (!args.positionals().empty() && trialArgs.empty())
    throw UsageError("unexpected argument '" + args.positionals()[0] + "' (recordings to tune on go after --trials)");
  trialArgs.insert(trialArgs.end(), args.positionals().begin(), args.positionals().end());
  const std::filesystem::path profileFile = args.require("profile");
  const std::filesystem::path out = args.require("out");

  const bool recommended = args.flag("recommended");
  tuning::TuneOptions options = recommended ? tuning::recommendedOptions() : tuning::TuneOptions{};
  if (auto a = args.get("algorithm")) {
    try {
      options.algorithm = tuning::findAlgorithm(*a).name;
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--algorithm: ") + e.what());
    }
  }
  if (auto n = args.optionalInteger("max-evals")) {
    if (*n <= 0) throw UsageError("--max-evals must be > 0");
    options.maxEvaluations = *n;
  }
  if (auto t = args.optionalNumber("max-time")) {
    if (!(std::isfinite(*t) && *t > 0)) throw UsageError("--max-time must be a number of seconds > 0");
    options.maxTimeS = *t;
  }
  if (auto s = args.optionalInteger("seed")) {
    if (*s < 0) throw UsageError("--seed must be >= 0");
    options.seed = static_cast<unsigned>(*s);
  }
  if (auto f = args.get("free")) parseFree(*f, options.map);
  options.map.freeFeet = !args.flag("fixed-feet");
  if (auto w = args.optionalNumber("min-width")) {
    if (!(std::isfinite(*w) && *w >= 0 && *w < 0.5)) throw UsageError("--min-width must be in [0, 0.5)");
    options.map.minWidth = *w;
  }
  if (auto h = args.optionalNumber("huber")) {
    if (!(std::isfinite(*h) && *h > 0)) throw UsageError("--huber must be a number of cm > 0");
    options.objective.huberDeltaCm = *h;
  }
  if (auto p = args.optionalNumber("pull")) {
    if (!(std::isfinite(*p) && *p >= 0)) throw UsageError("--pull must be a number >= 0");
    options.objective.pullWeight = *p;
  }
  if (auto w = args.optionalNumber("transient-weight")) {
    if (!(std::isfinite(*w) && *w >= 0 && *w <= 1)) throw UsageError("--transient-weight must be a number in [0, 1]");
    options.objective.transientWeight = *w;
  }
  if (auto m = args.optionalNumber("smoothness")) {
    if (!(std::isfinite(*m) && *m >= 0)) throw UsageError("--smoothness must be a number >= 0");
    options.objective.smoothnessWeight = *m;
  }
  if (auto n = args.optionalInteger("starts")) {
    options.starts = static_cast<int>(std::clamp<long>(*n, -1, tuning::kMaxStarts + 1));
    if (options.starts > 1) options.ensemble = 1;  // replaces --recommended's ensemble (an explicit --ensemble is checked below)
  }
  if (auto n = args.optionalInteger("ensemble")) options.ensemble = static_cast<int>(std::clamp<long>(*n, -1, tuning::kMaxEnsemble + 1));
  if (auto n = args.optionalInteger("workers")) options.workers = static_cast<int>(std::clamp<long>(*n, -1, tuning::kMaxWorkers + 1));
  if (args.flag("rules")) options.searchRules = true;
  if (args.flag("monotone")) options.monotone = true;
  if (args.flag("fit-scales")) options.fitScales = true;
  if (args.flag("scales-only")) options.fitScales = options.scalesOnly = true;
  if (auto list = args.get("pull-cv")) {
    std::stringstream ss(*list);
    std::string item;
    while (std::getline(ss, item, ',')) options.pullCandidates.push_back(parseNumber("--pull-cv", item));
    if (options.pullCandidates.empty()) throw UsageError("--pull-cv needs a comma-separated list of weights");
  }
  if (options.monotone && !options.searchRules) throw UsageError("--monotone constrains the rule search: give --rules too");
  try {
    tuning::checkTuneOptions(options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const bool quiet = args.flag("quiet");

  io::SubjectProfile profile = io::loadProfile(profileFile);
  fis::Engine start;
  std::string startName;
  if (auto m = args.get("model")) {
    start = io::loadModel(*m);
    startName = *m;
  } else if (!profile.model.empty()) {
    const auto path = io::resolveProfilePath(profileFile, profile.model);
    start = io::loadModel(path);
    startName = path.string();
  } else {
    start = fis::paperTargetSubjectModel();
    startName = "built-in paper-structure model";
  }
  if (start.inputCount() != 2)
    throw std::invalid_argument(startName + ": tuning needs a two-input (frequency, strength) model; this one has " +
                                std::to_string(start.inputCount()) + " inputs");

  const std::vector<tuning::TrialData> trials = loadTuningTrials(profile, profileFile, trialArgs, !quiet);
  int steps = 0;
  for (const auto& t : trials) steps += t.stepCount();
  if (!quiet) std::fprintf(stderr, "tuning %s on %zu trial(s), %d detected steps\n", startName.c_str(), trials.size(), steps);

  StderrBar bar(quiet);
  ScopedInterrupt interrupt(bar);
  const bool cv = !args.flag("no-cv") && trials.size() >= 2;
  const double tuneShare = cv ? 1.0 / static_cast<double>(trials.size() + 1) : 1.0;
  tuning::SubProgress tuneProgress(bar, 0.0, tuneShare, "");
  tuning::TuneResult result = tuning::tune(start, trials, options, tuneProgress);
  std::vector<tuning::FoldResult> folds;
  if (cv && !bar.cancelled()) {
    tuning::SubProgress cvProgress(bar, tuneShare, 1.0, "cross-validation ");
    folds = tuning::crossValidate(start, trials, options, cvProgress);
  }
  bar.finish();
  if (bar.cancelled()) {
    std::fprintf(stderr, "stepfis tune: cancelled; nothing written\n");
    return 130;
  }
  const tuning::WeinbergFit weinberg = tuning::fitWeinberg(trials);
  tuning::Table4Report report = tuning::buildReport(result.model, weinberg.k, trials, folds);
  report.title = "Tuning of " + (profile.id.empty() ? profileFile.stem().string() : profile.id);
  {
    std::ostringstream note;
    note << "Tuned with " << options.algorithm << (options.searchRules ? " + rule search" : "")
         << (options.monotone ? " (monotone)" : "")
         << (options.starts > 1 ? ", best of " + std::to_string(options.starts) + " starts" : "")
         << (options.ensemble > 1 ? ", ensemble of " + std::to_string(options.ensemble) + " members" : "")
         << (options.objective.transientWeight != 1.0
                 ? ", transient-step weight " + std::to_string(options.objective.transientWeight).substr(0, 4)
                 : "")
         << (options.objective.pullWeight > 0.0 ? ", pull " + std::to_string(options.objective.pullWeight).substr(0, 4) : "")
         << (options.objective.smoothnessWeight > 0.0
                 ? ", smoothness " + std::to_string(options.objective.smoothnessWeight).substr(0, 4)
                 : "")
         << ", " << result.evaluations << " evaluations in " << result.seconds
         << " s (" << result.stopReason << "); objective " << result.startObjective << " -> " << result.finalObjective
         << " cm^2" << (options.objective.huberDeltaCm ? " (Huber)" : "") << ". Start: " << startName << ".";
    report.notes.push_back(note.str());
    if (result.projectionError > 1e-9)
      report.notes.push_back("The starting model's terms were projected onto the tuner's parametrisation (largest change " +
                             std::to_string(result.projectionError * 100.0) + " % of a range).");
    if (options.fitScales) {
      std::ostringstream e;
      e.precision(4);
      e << "Scaled the starting model first: step length x " << result.lengthScale << ", strength x " << result.strengthScale
        << ".";
      report.notes.push_back(e.str());
    }
    if (!result.pullScores.empty()) {
      std::ostringstream e;
      e.precision(4);
      e << "Pull chosen by leave-one-trial-out: " << result.pullWeight << " (CV data term per candidate:";
      for (std::size_t i = 0; i < result.pullScores.size(); ++i)
        e << ' ' << options.pullCandidates[i] << " -> " << result.pullScores[i] << " cm^2" << (i + 1 < result.pullScores.size() ? "," : ")");
      report.notes.push_back(e.str());
    }
    if (options.ensemble > 1) {
      std::ostringstream e;
      e.precision(3);
      e << "Ensemble of " << options.ensemble << ": the members' surfaces differ from their median by "
        << result.ensembleSpreadCm << " cm RMS; the returned model differs from it by " << result.distillationErrorCm
        << " cm RMS.";
      report.notes.push_back(e.str());
    }
    if (!folds.empty())
      report.notes.push_back("CV: leave-one-trial-out, each fold tuned with the same options on the other trials.");
  }

  result.model.metadata.subject = profile.id;
  io::saveModel(result.model, out);
  if (auto r = args.get("report")) tuning::writeReport(report, *r, tuning::formatFromExtension(*r));
  if (args.flag("update-profile")) {
    profile.weinbergK = weinberg.k;
    io::saveProfile(profile, profileFile);
  }
  std::fputs(tuning::toMarkdown(report).c_str(), stdout);
  std::printf("\nwrote %s%s%s\n", out.string().c_str(), args.get("report") ? (" and " + *args.get("report")).c_str() : "",
              args.flag("update-profile") ? " and updated the profile's weinberg_k" : "");
  return 0;
}

}  // namespace stepfis::cli
