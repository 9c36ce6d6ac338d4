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
#include "cli/default_model.h"
#include "fis/evaluator.h"
#include "io/model_file.h"
#include "io/recording_reader.h"
#include "io/subject_profile.h"
#include "signal/mounting.h"
#include "signal/process_recording.h"

namespace stepfis::cli {

namespace {

namespace fs = std::filesystem;

// Weinberg's K when neither --weinberg-k nor the profile gives one, in cm per
// g^(1/4): the least-squares K over the mobgap-lab test5 walks (3 adults,
// lower-back sensor, motion-capture step lengths) through this chain, on the
// 37 detected steps matched to a true step: K = sum(L f) / sum(f^2) = 69.2
// with f = (a_max - a_min)^(1/4). A subject's own K (from `stepfis tune`) is
// always better; this is only a sensible start.
constexpr double kDefaultWeinbergKCm = 69.0;

constexpr const char* kStepsHelp =
    "usage: stepfis steps RECORDING [--profile PROFILE] [--model MODEL] [--weinberg-k K]\n"
    "                     [--sensor-to-body AXES] [--json]\n"
    "\n"
    "Runs the step-detection chain (calibration, 5 Hz low-pass, complementary\n"
    "filter, static detection, forward velocity, peaks and valleys; see\n"
    "docs/signal-chain.md) over RECORDING and prints one row per step: start and\n"
    "end (s, valleys of the forward velocity), frequency (Eq. 6), strength (Eq. 7,\n"
    "at 100 Hz), Weinberg's feature (a_max - a_min)^(1/4) (Eq. 5), the fuzzy\n"
    "model's step length and Weinberg's, then totals (and the sidecar's reference\n"
    "count and distance when it has them).\n"
    "\n"
    "  --profile P        subject profile: sensor calibration, mounting (when the\n"
    "                     recording has no sensor_to_body), model and Weinberg K\n"
    "  --model M          fuzzy model (.json or .fis); default: the profile's, else\n"
    "                     fis_models/paper-target-subject.json beside the program\n"
    "  --weinberg-k K     Weinberg's K in cm per g^(1/4); default: the profile's,\n"
    "                     else 69 (fitted on the mobgap-lab test5 walks)\n"
    "  --sensor-to-body S mounting, e.g. +z,-y,+x (overrides sidecar and profile)\n"
    "  --json             one JSON object: step_count, distance_m,\n"
    "                     weinberg_distance_m, mounting, warnings, steps[...]\n";

}  // namespace

int cmdSteps(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile", "model", "weinberg-k", "sensor-to-body"}, {"json"});
  if (args.help()) {
    std::fputs(kStepsHelp, stdout);
    return 0;
  }
  args.expectPositionals({"RECORDING"});

  std::optional<io::SubjectProfile> profile;
  fs::path profilePath;
  if (auto p = args.get("profile")) {
    profilePath = *p;
    profile = io::loadProfile(profilePath);
  }
  const io::Recording rec = io::readRecording(args.positionals()[0]);

  // Model: --model, else the profile's, else the shipped paper model.
  fs::path modelPath;
  if (auto m = args.get("model")) {
    modelPath = *m;
  } else if (profile && !profile->model.empty()) {
    modelPath = io::resolveProfilePath(profilePath, profile->model);
  } else if (auto d = defaultModelPath()) {
    modelPath = *d;
  } else {
    throw std::runtime_error("no model given and fis_models/paper-target-subject.json not found beside the program; use --model");
  }
  fis::Evaluator fuzzy(io::loadModel(modelPath));

  double weinbergK = kDefaultWeinbergKCm;
  std::string weinbergSource = "default";
  if (auto k = args.optionalNumber("weinberg-k")) {
    if (!(*k > 0.0) || !std::isfinite(*k)) throw UsageError("--weinberg-k must be a positive number");
    weinbergK = *k;
    weinbergSource = "option";
  } else if (profile && profile->weinbergK) {
    weinbergK = *profile->weinbergK;
    weinbergSource = "profile";
  }

  // Mounting: --sensor-to-body, else the sidecar's, else the profile's, else estimated.
  std::optional<signal::Rotation> mounting;
  std::string mountingText;
  try {
    if (auto s = args.get("sensor-to-body")) {
      mounting = signal::parseSensorToBody(*s);
      mountingText = *s;
    } else if (!rec.info.sensorToBody && profile && profile->sensorToBody) {
      mounting = signal::parseSensorToBody(*profile->sensorToBody);
      mountingText = *profile->sensorToBody;
    }
  } catch (const signal::MountingError& e) {
    throw UsageError(std::string("sensor_to_body: ") + e.what());
  }
  const signal::SensorCalibration calibration = profile ? profile->calibration : signal::SensorCalibration{};
  const signal::ProcessResult result = signal::processRecording(rec, calibration, mounting, {});
  std::string mountingSource = result.mountingSource;
  if (result.mountingSource == "sidecar") mountingText = *rec.info.sensorToBody;
  if (result.mountingSource == "caller") mountingSource = args.get("sensor-to-body") ? "option" : "profile";
  if (result.mountingEstimate) mountingText = result.mountingEstimate->nearest.text;

  struct Row {
    signal::StepFeatures f;
    double lengthCm, weinbergCm;
  };
  std::vector<Row> rows;
  double distance = 0.0, weinbergDistance = 0.0;
  for (const auto& s : result.steps) {
    const Row r{s, fuzzy.stepLength(s.frequencyHz, s.strengthG), weinbergK * s.weinbergFeature()};
    distance += r.lengthCm / 100.0;
    weinbergDistance += r.weinbergCm / 100.0;
    rows.push_back(r);
  }

  if (args.flag("json")) {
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
    nlohmann::json mount = {{"source", mountingSource}, {"sensor_to_body", mountingText}};
    if (result.mountingEstimate) {
      mount["confidence"] = result.mountingEstimate->confidence;
      mount["nearest_axis_aligned_deg"] = result.mountingEstimate->nearest.angleDeg;
    }
    nlohmann::json j = {{"recording", rec.csvPath.string()},
                        {"model", modelPath.string()},
                        {"sample_rate_hz", result.sampleRateHz},
                        {"step_count", rows.size()},
                        {"distance_m", distance},
                        {"weinberg_distance_m", weinbergDistance},
                        {"weinberg_k_cm", weinbergK},
                        {"weinberg_k_source", weinbergSource},
                        {"calibrated", !calibration.accel.isIdentity() || !calibration.gyro.isIdentity()},
                        {"mounting", mount},
                        {"warnings", result.warnings},
                        {"steps", steps}};
    if (rec.info.referenceStepCount) j["reference_step_count"] = *rec.info.referenceStepCount;
    if (rec.info.referenceDistanceM) j["reference_distance_m"] = *rec.info.referenceDistanceM;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }

  for (const auto& w : result.warnings) std::fprintf(stderr, "stepfis steps: warning: %s\n", w.c_str());
  std::printf("%s: %.1f Hz, mounting %s (%s), model %s, Weinberg K %.2f cm (%s)%s\n", rec.stem().c_str(),
              result.sampleRateHz, mountingText.c_str(), mountingSource.c_str(), modelPath.filename().string().c_str(),
              weinbergK, weinbergSource.c_str(),
              calibration.accel.isIdentity() && calibration.gyro.isIdentity() ? ", uncalibrated" : "");
  std::printf("%5s %8s %8s %8s %10s %9s %10s %10s\n", "step", "t_start", "t_end", "freq_Hz", "strength_g", "weinberg",
              "length_cm", "weinb_cm");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    std::printf("%5zu %8.2f %8.2f %8.3f %10.2f %9.4f %10.1f %10.1f\n", i + 1, r.f.tStart, r.f.tEnd, r.f.frequencyHz,
                r.f.strengthG, r.f.weinbergFeature(), r.lengthCm, r.weinbergCm);
  }
  std::printf("steps %zu, distance %.2f m (fuzzy), %.2f m (Weinberg)", rows.size(), distance, weinbergDistance);
  if (rec.info.referenceStepCount) std::printf("; reference %d steps", *rec.info.referenceStepCount);
  if (rec.info.referenceDistanceM) std::printf(", %.2f m", *rec.info.referenceDistanceM);
  std::printf("\n");
  return 0;
}

}  // namespace stepfis::cli
