// stepfis steps RECORDING: the step-detection chain over a recording, one row
// per step with its features and its length by the fuzzy model and by
// Weinberg's Eq. 5. The chain knows nothing of fuzzy logic; this command joins them.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/coverage_output.h"
#include "cli/signal_args.h"
#include "cli/subject_args.h"
#include "fis/evaluator.h"
#include "io/import/read_any.h"
#include "io/recording_reader.h"
#include "signal/mounting.h"
#include "subject/process.h"
#include "subject/subject.h"

namespace stepfis::cli {

namespace {

constexpr const char* kStepsHelp =
    "usage: stepfis steps RECORDING [--profile PROFILE] [--model MODEL] [--weinberg-k K]\n"
    "                     [--sensor-to-body AXES] [--json] [--feature-span step|pair|centred]\n"
    "\n"
    "Runs the step-detection chain (calibration, 5 Hz low-pass, complementary\n"
    "filter, static detection, forward velocity, peaks and valleys; see\n"
    "docs/signal-chain.md) over RECORDING (a stepfis trial, or any vendor file\n"
    "`stepfis import` reads, with its defaults) and prints one row per step: start and\n"
    "end (s, valleys of the forward velocity), frequency (Eq. 6), strength (Eq. 7,\n"
    "at 100 Hz), Weinberg's feature (a_max - a_min)^(1/4) (Eq. 5), the fuzzy\n"
    "model's step length and Weinberg's, then totals (and the sidecar's reference\n"
    "count and distance when it has them).\n"
    "\n"
    "  --profile P        subject profile: sensor calibration, mounting (when the\n"
    "                     recording has no sensor_to_body), model and Weinberg K\n"
    "  --model M          fuzzy model (.json or .fis); default: the profile's, else\n"
    "                     the built-in paper-target-subject model\n"
    "  --weinberg-k K     Weinberg's K in cm per g^(1/4); default: the profile's,\n"
    "                     else 69 (fitted on the mobgap-lab test5 walks)\n"
    "  --sensor-to-body S mounting, e.g. +z,-y,+x (overrides sidecar and profile)\n"
    "  --json             one JSON object: step_count, distance_m,\n"
    "                     weinberg_distance_m, mounting, warnings, steps[...]\n";

// One detected step with its length by both models.
struct StepRow {
  signal::StepFeatures f;
  double lengthCm, weinbergCm;
};

struct StepTable {
  std::vector<StepRow> rows;
  double distance = 0.0, weinbergDistance = 0.0;  // m
};

StepTable stepLengths(const std::vector<signal::StepFeatures>& steps, fis::Evaluator& fuzzy, double weinbergK) {
  StepTable table;
  for (const auto& s : steps) {
    const StepRow r{s, fuzzy.stepLength(s.frequencyHz, s.strengthG), weinbergK * s.weinbergFeature()};
    table.distance += r.lengthCm / 100.0;
    table.weinbergDistance += r.weinbergCm / 100.0;
    table.rows.push_back(r);
  }
  return table;
}

// What both outputs report: the recording, the models and the chain's result.
struct StepsReport {
  const io::Recording& rec;
  const subject::ModelChoice& model;
  double weinbergK;
  std::string weinbergSource;
  const subject::ProcessedRecording& result;
  std::string mountingText, mountingSource;
  const StepTable& table;
  std::optional<tuning::WalkCoverage> coverage;  // where the walk lies against the model's tuning walks

  [[nodiscard]] const signal::SensorCalibration& calibration() const { return result.setup.calibration.value; }
};

nlohmann::json stepRowsJson(const std::vector<StepRow>& rows) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& r : rows)
    steps.push_back({{"t_start", r.f.tStart},
                     {"t_end", r.f.tEnd},
                     {"frequency_hz", r.f.frequencyHz},
                     {"strength_g", r.f.strengthG},
                     {"vertical_max_g", r.f.verticalMaxG},
                     {"vertical_min_g", r.f.verticalMinG},
                     {"weinberg_feature", r.f.weinbergFeature()},
                     {"length_cm", r.lengthCm},
                     {"weinberg_length_cm", r.weinbergCm}});
  return steps;
}

nlohmann::json mountingJson(const StepsReport& report) {
  const signal::Mounting& mounting = report.result.mounting();
  nlohmann::json mount = {{"source", report.mountingSource}, {"sensor_to_body", report.mountingText}};
  if (mounting.estimate) {
    mount["confidence"] = mounting.estimate->confidence;
    mount["nearest_axis_aligned_deg"] = mounting.estimate->nearest.angleDeg;
    mount["low_confidence"] = mounting.lowConfidence();
    // stdout is the JSON; a mounting not to be trusted is said on stderr too.
    if (mounting.lowConfidence())
      std::fprintf(stderr, "stepfis steps: warning: %s\n", signal::lowMountingConfidenceWarning(*mounting.estimate).c_str());
  }
  return mount;
}

nlohmann::json stepsJson(const StepsReport& report) {
  const nlohmann::json steps = stepRowsJson(report.table.rows);
  const nlohmann::json mount = mountingJson(report);
  const signal::SensorCalibration& calibration = report.calibration();
  const io::Recording& rec = report.rec;
  nlohmann::json j = {{"recording", rec.csvPath.string()},
                      {"model", report.model.file.empty() ? report.model.label() : report.model.file.string()},
                      {"sample_rate_hz", report.result.sampleRateHz()},
                      {"step_count", report.table.rows.size()},
                      {"distance_m", report.table.distance},
                      {"weinberg_distance_m", report.table.weinbergDistance},
                      {"weinberg_k_cm", report.weinbergK},
                      {"weinberg_k_source", report.weinbergSource},
                      {"calibrated", !calibration.accel.isIdentity() || !calibration.gyro.isIdentity()},
                      {"mounting", mount},
                      {"warnings", report.result.warnings},
                      {"steps", steps}};
  if (rec.info.referenceStepCount) j["reference_step_count"] = *rec.info.referenceStepCount;
  if (rec.info.referenceDistanceM) j["reference_distance_m"] = *rec.info.referenceDistanceM;
  if (report.coverage) j["tuning_coverage"] = coverageJson(*report.coverage);
  return j;
}

void printStepsText(const StepsReport& report) {
  const io::Recording& rec = report.rec;
  const StepTable& table = report.table;
  const signal::SensorCalibration& calibration = report.calibration();
  for (const auto& w : report.result.warnings) std::fprintf(stderr, "stepfis steps: warning: %s\n", w.c_str());
  std::printf("%s: %.1f Hz, mounting %s (%s), model %s, Weinberg K %.2f cm (%s)%s\n", rec.stem().c_str(),
              report.result.sampleRateHz(), report.mountingText.c_str(), report.mountingSource.c_str(), report.model.label().c_str(),
              report.weinbergK, report.weinbergSource.c_str(),
              calibration.accel.isIdentity() && calibration.gyro.isIdentity() ? ", uncalibrated" : "");
  std::printf("%5s %8s %8s %8s %10s %9s %10s %10s\n", "step", "t_start", "t_end", "freq_Hz", "strength_g", "weinberg",
              "length_cm", "weinb_cm");
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    std::printf("%5zu %8.2f %8.2f %8.3f %10.2f %9.4f %10.1f %10.1f\n", i + 1, r.f.tStart, r.f.tEnd, r.f.frequencyHz,
                r.f.strengthG, r.f.weinbergFeature(), r.lengthCm, r.weinbergCm);
  }
  std::printf("steps %zu, distance %.2f m (fuzzy), %.2f m (Weinberg)", table.rows.size(), table.distance, table.weinbergDistance);
  if (rec.info.referenceStepCount) std::printf("; reference %d steps", *rec.info.referenceStepCount);
  if (rec.info.referenceDistanceM) std::printf(", %.2f m", *rec.info.referenceDistanceM);
  std::printf("\n");
  if (report.coverage) std::printf("tuning walks: %s\n", tuning::coverageText(*report.coverage).c_str());
}

}  // namespace

int cmdSteps(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile", "model", "weinberg-k", "sensor-to-body", "feature-span"}, {"json"});
  if (args.help()) {
    std::fputs(kStepsHelp, stdout);
    std::fputs(kFeatureSpanHelp, stdout);
    return 0;
  }
  args.expectPositionals({"RECORDING"});

  const subject::Subject who = subjectFromArgs(args);
  const io::Recording rec = io::readAnyRecording(args.positionals()[0]);
  const subject::ModelChoice model = subject::resolveModel(who);
  fis::Evaluator fuzzy(model.engine);
  const subject::Sourced<double> weinberg = subject::resolveWeinbergK(who);

  const signal::SignalConfig chain = signalConfigFor(args, model, "steps");
  const subject::ProcessedRecording result = subject::processRecording(rec, who, subject::ProcessOptions{chain});
  const signal::Mounting& mounting = result.mounting();
  const StepTable table = stepLengths(result.steps, fuzzy, weinberg.value);
  const StepsReport report{rec,
                           model,
                           weinberg.value,
                           std::string(subject::valueSourceName(weinberg.source)),
                           result,
                           mounting.text(),
                           std::string(signal::mountingSourceName(mounting.source)),
                           table,
                           coverageOf(model.engine.metadata.tuningWalks, result.steps, rec.info)};

  if (args.flag("json")) {
    std::printf("%s\n", stepsJson(report).dump(2).c_str());
    return 0;
  }
  printStepsText(report);
  return 0;
}

}  // namespace stepfis::cli
