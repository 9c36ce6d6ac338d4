// stepfis inspect RECORDING [--json]: what a recording is, and what is wrong with it.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "io/recording_reader.h"
#include "signal/mounting.h"

namespace stepfis::cli {

namespace {

constexpr const char* kInspectHelp =
    "usage: stepfis inspect RECORDING [--json]\n"
    "\n"
    "Reads a stepfis-trial/1 recording (RECORDING is the .csv, the .json or the\n"
    "stem) and prints the sidecar summary, sample count, duration, sample rate\n"
    "(nominal and measured from t), the mounting (the sidecar's sensor_to_body, or\n"
    "the estimate with its quality when the sidecar has none) and every warning the\n"
    "reader found (gaps, saturation, a rate off nominal, ...). A recording that\n"
    "breaks the format is refused with the file, line or field and what is wrong\n"
    "(exit 1). --json prints the same as one JSON object.\n";

std::string vec(const signal::Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%+.3f %+.3f %+.3f]", v[0], v[1], v[2]);
  return buf;
}

}  // namespace

int cmdInspect(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {"json"});
  if (args.help()) {
    std::fputs(kInspectHelp, stdout);
    return 0;
  }
  args.expectPositionals({"RECORDING"});
  const io::Recording rec = io::readRecording(args.positionals()[0]);
  const auto& info = rec.info;
  const std::size_t n = rec.samples.size();
  const double duration = n > 1 ? rec.samples.back().t - rec.samples.front().t : 0.0;
  const double measuredRate = n > 1 && duration > 0.0 ? static_cast<double>(n - 1) / duration : 0.0;
  const double rate = info.sampleRateHz.value_or(measuredRate);

  nlohmann::json mounting;
  std::string mountingText;
  std::optional<std::string> mountingWarning;  // a low-confidence estimate
  const bool calibrationKind = info.kind == "accel-calibration" || info.kind == "gyro-calibration";
  if (calibrationKind && !info.sensorToBody) {
    mounting = {{"source", "none"}, {"reason", "calibration recording"}};
    mountingText = "not given, not estimated (a " + info.kind + " recording: poses and rotations, no gait)";
  } else {
    try {
      const signal::MountingChoice m = signal::chooseMounting(info.sensorToBody, rec.samples, rate);
      if (!m.estimated) {
        mounting = {{"source", "sidecar"}, {"sensor_to_body", *info.sensorToBody}};
        mountingText = *info.sensorToBody + " (from the sidecar)";
      } else {
        const auto& e = *m.estimate;
        // The two cues forward is the mean of; far apart = an unreliable forward (forward_quality says so too).
        const double cuesApartDeg = signal::angleBetweenDeg(e.accelForwardInSensor, e.gyroForwardInSensor);
        mounting = {{"source", "estimated"},
                    {"nearest_axis_aligned", e.nearest.text},
                    {"nearest_axis_aligned_deg", e.nearest.angleDeg},
                    {"residual_euler_deg", {{"roll", e.nearest.residualEulerDeg[0]}, {"pitch", e.nearest.residualEulerDeg[1]}, {"yaw", e.nearest.residualEulerDeg[2]}}},
                    {"up_in_sensor", e.upInSensor},
                    {"forward_in_sensor", e.forwardInSensor},
                    {"forward_cues", {{"accelerometer", e.accelForwardInSensor},
                                      {"gyroscope", e.gyroForwardInSensor},
                                      {"apart_deg", cuesApartDeg}}},
                    {"step_axis", {{"in_sensor", e.stepAxisInSensor}, {"polarization", e.stepAxisPolarization}}},
                    {"forward_rule", signal::forwardRuleName(e.forwardRule)},
                    {"low_confidence", signal::isLowMountingConfidence(e)},
                    {"euler_zyx_deg", {{"roll", e.eulerDeg[0]}, {"pitch", e.eulerDeg[1]}, {"yaw", e.eulerDeg[2]}}},
                    {"gravity_source", e.gravitySource},
                    {"walking_s", e.walkingSeconds},
                    {"quiet_s", e.quietSeconds},
                    {"step_frequency_hz", e.stepFrequencyHz},
                    {"gravity_quality", e.gravityQuality},
                    {"forward_quality", e.forwardQuality},
                    {"sign_quality", e.signQuality},
                    {"confidence", e.confidence},
                    {"notes", e.notes}};
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "estimated (no sensor_to_body in the sidecar): nearest axis-aligned %s, %.1f deg from the estimate\n"
                      "  the estimate from %s: roll %.1f, pitch %.1f, yaw %.1f deg\n"
                      "  up in sensor axes %s, forward %s (cues: accelerometer %s, gyroscope %s)\n"
                      "  gravity from %s; %.0f s of walking at %.2f steps/s\n"
                      "  quality: gravity %.2f, forward %.2f, sign %.2f; confidence %.2f",
                      e.nearest.text.c_str(), e.nearest.angleDeg, e.nearest.text.c_str(), e.nearest.residualEulerDeg[0],
                      e.nearest.residualEulerDeg[1], e.nearest.residualEulerDeg[2], vec(e.upInSensor).c_str(),
                      vec(e.forwardInSensor).c_str(), vec(e.accelForwardInSensor).c_str(),
                      vec(e.gyroForwardInSensor).c_str(), e.gravitySource.c_str(), e.walkingSeconds,
                      e.stepFrequencyHz, e.gravityQuality, e.forwardQuality, e.signQuality, e.confidence);
        mountingText = buf;
        for (const auto& note : e.notes) mountingText += "\n  note: " + note;
        if (signal::isLowMountingConfidence(e)) mountingWarning = signal::lowMountingConfidenceWarning(e);
      }
    } catch (const std::invalid_argument& e) {
      mounting = {{"source", "unknown"}, {"error", e.what()}};
      mountingText = std::string("unknown: ") + e.what();
    }
  }

  if (args.flag("json")) {
    nlohmann::json j;
    j["csv"] = rec.csvPath.string();
    j["json"] = rec.jsonPath.string();
    j["sidecar"] = info.raw;
    j["samples"] = n;
    j["duration_s"] = duration;
    j["nominal_rate_hz"] = info.sampleRateHz ? nlohmann::json(*info.sampleRateHz) : nlohmann::json(nullptr);
    j["measured_rate_hz"] = measuredRate;
    j["has_magnetometer"] = rec.hasMagnetometer;
    j["mounting"] = mounting;
    nlohmann::json w = nlohmann::json::array();
    for (const auto& x : rec.warnings) w.push_back({{"where", x.where}, {"message", x.message}});
    if (mountingWarning) w.push_back({{"where", "mounting"}, {"message", *mountingWarning}});
    j["warnings"] = w;
    if (mountingWarning) std::fprintf(stderr, "stepfis inspect: warning: %s\n", mountingWarning->c_str());
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("recording %s (+ %s)\n", rec.csvPath.string().c_str(), rec.jsonPath.filename().string().c_str());
  std::printf("subject:   %s\n", info.subject.c_str());
  std::printf("kind:      %s\n", info.kind.c_str());
  if (info.markerStepLengthCm) std::printf("markers:   %.1f cm steps\n", *info.markerStepLengthCm);
  if (info.cadenceHz) std::printf("cadence:   %.3g Hz (imposed)\n", *info.cadenceHz);
  if (info.referenceStepCount) std::printf("reference: %d steps\n", *info.referenceStepCount);
  if (info.referenceDistanceM) std::printf("distance:  %.3f m%s\n", *info.referenceDistanceM, info.closedLoop ? " (closed loop)" : "");
  if (info.walkWindowS) std::printf("walk:      %.2f .. %.2f s\n", (*info.walkWindowS)[0], (*info.walkWindowS)[1]);
  if (!info.trueSteps.empty())
    std::printf("truth:     %zu steps%s\n", info.trueSteps.size(),
                info.trueStepsComplete ? (*info.trueStepsComplete ? " (complete)" : " (some bouts only)") : "");
  if (info.turntableRateDps) std::printf("turntable: %.6g deg/s\n", *info.turntableRateDps);
  if (info.subjectHeightCm || info.subjectMassKg)
    std::printf("subject:   %s cm, %s kg\n", info.subjectHeightCm ? std::to_string(std::lround(*info.subjectHeightCm)).c_str() : "-",
                info.subjectMassKg ? std::to_string(std::lround(*info.subjectMassKg)).c_str() : "-");
  if (!info.source.empty()) std::printf("source:    %s\n", info.source.c_str());
  if (!info.notes.empty()) std::printf("notes:     %s\n", info.notes.c_str());
  std::printf("samples:   %zu%s\n", n, rec.hasMagnetometer ? " (with magnetometer)" : "");
  std::printf("duration:  %.3f s\n", duration);
  if (info.sampleRateHz)
    std::printf("rate:      %.6g Hz nominal, %.6g Hz measured from t\n", *info.sampleRateHz, measuredRate);
  else
    std::printf("rate:      %.6g Hz measured from t (no sample_rate_hz in the sidecar)\n", measuredRate);
  std::printf("mounting:  %s\n", mountingText.c_str());
  std::printf("warnings:  %zu\n", rec.warnings.size() + (mountingWarning ? 1 : 0));
  for (const auto& w : rec.warnings) std::printf("  %s: %s\n", w.where.c_str(), w.message.c_str());
  if (mountingWarning) {
    std::printf("  mounting: %s\n", mountingWarning->c_str());
    std::fprintf(stderr, "stepfis inspect: warning: %s\n", mountingWarning->c_str());
  }
  return 0;
}

}  // namespace stepfis::cli
