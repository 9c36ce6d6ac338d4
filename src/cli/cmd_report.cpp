// stepfis report: the paper's Table 4 for a model on any trials (e.g. the
// validation walks a tuned model never saw), fuzzy beside Weinberg.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/signal_args.h"
#include "cli/subject_args.h"
#include "cli/tuning_trials.h"
#include "fis/validation.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "io/output_paths.h"
#include "io/subject_profile.h"
#include "tuning/table_report.h"
#include "tuning/trial_loader.h"
#include "tuning/weinberg.h"

namespace stepfis::cli {



namespace {

constexpr const char* kReportHelp =
    "usage: stepfis report --profile P --model M [TRIALS...] [--json|--csv] [--out FILE]\n"
    "                      [--weinberg-k K] [--quiet] [--feature-span S]\n"
    "\n"
    "Estimates every step of the given trials (recordings or folders of recordings;\n"
    "default: the profile's trials) with the fuzzy model M and with Weinberg's\n"
    "L = K (a_max - a_min)^(1/4), and prints the paper's Table 4: reference and estimated\n"
    "step count, mean and standard deviation of step length, reference and estimated\n"
    "distance, totals, and the errors (total distance %, worst per-trial mean step error,\n"
    "per-step RMSE where true_steps exist).\n"
    "\n"
    "  --profile P      calibration and mounting for the signal chain; its weinberg_k\n"
    "  --model M        the fuzzy model (.json or .fis)\n"
    "  --json, --csv    output format (default Markdown)\n"
    "  --out FILE       write there (atomic) instead of stdout\n"
    "  --weinberg-k K   K to use (default: the profile's weinberg_k; if it has none, K is\n"
    "                   fitted on these same trials and the report says so)\n"
    "  --quiet          no warnings from the signal chain on stderr\n";

// What the report says of its K, by where it came from.
std::string weinbergKNote(subject::ValueSource source) {
  switch (source) {
    case subject::ValueSource::Option: return "Weinberg K given on the command line.";
    case subject::ValueSource::Profile: return "Weinberg K from the profile.";
    case subject::ValueSource::Fitted:
      return "The profile has no weinberg_k: K was fitted on these same trials (in-sample, so Weinberg is favoured).";
    default: break;
  }
  return "The profile has no weinberg_k and K could not be fitted on these trials: the default K.";
}

}  // namespace

int cmdReport(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile", "sensor-to-body", "model", "out", "weinberg-k", "feature-span"}, {"json", "csv", "quiet"});
  if (args.help()) {
    std::fputs(kReportHelp, stdout);
    std::fputs(kFeatureSpanHelp, stdout);
    return 0;
  }
  if (args.flag("json") && args.flag("csv")) throw UsageError("give --json or --csv, not both");
  const std::filesystem::path profileFile = args.require("profile");
  const std::string modelPath = args.require("model");
  const subject::Subject who = subjectFromArgs(args);
  const io::SubjectProfile& profile = *who.profile;
  fis::Engine model = io::loadModel(modelPath);
  if (model.inputCount() != 2)
    throw std::invalid_argument(modelPath + ": the report needs a two-input (frequency, strength) model; this one has " +
                                std::to_string(model.inputCount()) + " inputs");
  const fis::ValidationReport check = fis::validate(model);
  if (!check.ok()) throw std::invalid_argument(modelPath + ": the model is invalid:\n" + check.summary());
  if (model.metadata.name.empty()) model.metadata.name = std::filesystem::path(modelPath).filename().string();

  std::vector<std::filesystem::path> inputs = {profileFile, modelPath};
  const signal::SignalConfig chain = signalConfigFor(args, model, modelPath, "report");
  const std::vector<tuning::TrialData> trials = loadTuningTrials(who, args.positionals(), !args.flag("quiet"), inputs, chain);
  if (auto out = args.get("out")) io::refuseOutputsOverInputs(std::vector<std::filesystem::path>{*out}, inputs);
  const subject::Sourced<double> weinberg =
      subject::resolveWeinbergK(who, [&]() -> std::optional<double> {
        try {
          return tuning::fitWeinberg(trials).k;
        } catch (const std::exception&) {
          return std::nullopt;  // no referenced steps: the default K, and the note says so
        }
      });
  const double k = weinberg.value;
  const std::string kNote = weinbergKNote(weinberg.source);
  tuning::Table4Report report = tuning::buildReport(model, k, trials);
  report.title = "Step length estimation, " + (profile.id.empty() ? profileFile.stem().string() : profile.id);
  report.notes.push_back(kNote);
  const tuning::ReportFormat format = args.flag("json")  ? tuning::ReportFormat::Json
                                      : args.flag("csv") ? tuning::ReportFormat::Csv
                                                         : tuning::ReportFormat::Markdown;
  if (auto out = args.get("out")) {
    tuning::writeReport(report, *out, format);
    return 0;
  }
  const std::string text = format == tuning::ReportFormat::Json  ? tuning::toJson(report)
                           : format == tuning::ReportFormat::Csv ? tuning::toCsv(report)
                                                                 : tuning::toMarkdown(report);
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace stepfis::cli
