// stepfis inspect RECORDING [--json]: what a recording is, and what is wrong with it.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/subject_args.h"
#include "io/import/read_any.h"
#include "io/recording_reader.h"
#include "signal/mounting.h"
#include "signal/sample_rate.h"
#include "subject/resolve.h"

namespace stepfis::cli {

namespace {

constexpr const char* kInspectHelp =
    "usage: stepfis inspect RECORDING [--profile P] [--sensor-to-body AXES] [--json]\n"
    "\n"
    "Reads a recording (a stepfis-trial/1 .csv, .json or stem, or any vendor file\n"
    "`stepfis import` reads: docs/import/) (RECORDING is the .csv, the .json or the\n"
    "stem) and prints the sidecar summary, sample count, duration, sample rate\n"
    "(nominal, and measured from t as 1 / the median time step), the mounting as\n"
    "steps/pdr/tune resolve it (--sensor-to-body, else the sidecar's, else the\n"
    "profile's, else estimated with its quality) and every warning the reader and\n"
    "the mounting found (gaps, saturation, a rate off nominal, ...). A recording that\n"
    "breaks the format is refused with the file, line or field and what is wrong\n"
    "(exit 1). --json prints the same as one JSON object.\n";

std::string fmtRate(double hz) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", hz);
  return buf;
}

std::string vec(const signal::Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%+.3f %+.3f %+.3f]", v[0], v[1], v[2]);
  return buf;
}

}  // namespace

namespace {

nlohmann::json estimateJson(const signal::MountingEstimate& e) {
  // The two cues forward is decided from; far apart = an unreliable forward (forward_quality says so too).
  const double cuesApartDeg = signal::angleBetweenDeg(e.accelForwardInSensor, e.gyroForwardInSensor);
  return {{"source", "estimated"},
          {"nearest_axis_aligned", e.nearest.text},
          {"nearest_axis_aligned_deg", e.nearest.angleDeg},
          {"residual_euler_deg", {{"roll", e.nearest.residualEulerDeg[0]}, {"pitch", e.nearest.residualEulerDeg[1]}, {"yaw", e.nearest.residualEulerDeg[2]}}},
          {"up_in_sensor", e.upInSensor},
          {"forward_in_sensor", e.forwardInSensor},
          {"forward_cues", {{"accelerometer", e.accelForwardInSensor}, {"gyroscope", e.gyroForwardInSensor}, {"apart_deg", cuesApartDeg}}},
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
}

std::string estimateText(const signal::MountingEstimate& e) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "estimated (no sensor_to_body given): nearest axis-aligned %s, %.1f deg from the estimate\n"
                "  the estimate from %s: roll %.1f, pitch %.1f, yaw %.1f deg\n"
                "  up in sensor axes %s, forward %s (cues: accelerometer %s, gyroscope %s)\n"
                "  gravity from %s; %.0f s of walking at %.2f steps/s\n"
                "  quality: gravity %.2f, forward %.2f, sign %.2f; confidence %.2f",
                e.nearest.text.c_str(), e.nearest.angleDeg, e.nearest.text.c_str(), e.nearest.residualEulerDeg[0],
                e.nearest.residualEulerDeg[1], e.nearest.residualEulerDeg[2], vec(e.upInSensor).c_str(),
                vec(e.forwardInSensor).c_str(), vec(e.accelForwardInSensor).c_str(), vec(e.gyroForwardInSensor).c_str(),
                e.gravitySource.c_str(), e.walkingSeconds, e.stepFrequencyHz, e.gravityQuality, e.forwardQuality,
                e.signQuality, e.confidence);
  std::string text = buf;
  for (const auto& note : e.notes) text += "\n  note: " + note;
  return text;
}

// The mounting for the JSON and for the text, and the warnings resolving it added.
struct InspectedMounting {
  nlohmann::json json;
  std::string text;
  std::vector<std::string> setupWarnings;
};

// The mounting exactly as `steps`, `pdr` and `tune` resolve it.
InspectedMounting inspectMounting(const io::Recording& rec, const subject::Subject& who) {
  const auto& info = rec.info;
  InspectedMounting out;
  if (io::isCalibration(info.kind) && !info.sensorToBody && !who.overrides.sensorToBody) {
    out.json = {{"source", "none"}, {"reason", "calibration recording"}};
    out.text = "not given, not estimated (a " + std::string(io::recordingKindName(info.kind)) +
               " recording: poses and rotations, no gait)";
    return out;
  }
  try {
    const subject::RecordingSetup setup = subject::resolveRecording(rec, who);
    const signal::Mounting& m = setup.mounting;
    const std::string source(signal::mountingSourceName(m.source));
    if (m.estimate) {
      out.json = estimateJson(*m.estimate);
      out.text = estimateText(*m.estimate);
      // stdout may be the JSON; a mounting not to be trusted is said on stderr too.
      if (m.lowConfidence())
        std::fprintf(stderr, "stepfis inspect: warning: %s\n", signal::lowMountingConfidenceWarning(*m.estimate).c_str());
    } else {
      out.json = {{"source", source}, {"sensor_to_body", m.text()}};
      out.text = m.text() + " (from the " + source + ")";
    }
    out.setupWarnings.assign(setup.warnings.begin() + static_cast<std::ptrdiff_t>(rec.warnings.size()), setup.warnings.end());
  } catch (const std::invalid_argument& e) {
    out.json = {{"source", "unknown"}, {"error", e.what()}};
    out.text = std::string("unknown: ") + e.what();
  }
  return out;
}

// The figures measured from the samples themselves.
struct SampleFigures {
  std::size_t n;
  double duration;
  std::optional<double> measuredRate;
};

SampleFigures sampleFigures(const io::Recording& rec) {
  const std::size_t n = rec.samples.size();
  return {n, n > 1 ? rec.samples.back().t - rec.samples.front().t : 0.0, signal::rateFromTimestamps(rec.samples)};
}

nlohmann::json inspectJson(const io::Recording& rec, const SampleFigures& s, const InspectedMounting& mounting) {
  const auto& info = rec.info;
  nlohmann::json j;
  j["csv"] = rec.csvPath.string();
  j["json"] = rec.jsonPath.string();
  j["sidecar"] = info.raw;
  j["samples"] = s.n;
  j["duration_s"] = s.duration;
  j["nominal_rate_hz"] = info.sampleRateHz ? nlohmann::json(*info.sampleRateHz) : nlohmann::json(nullptr);
  j["measured_rate_hz"] = s.measuredRate ? nlohmann::json(*s.measuredRate) : nlohmann::json(nullptr);
  j["has_magnetometer"] = rec.hasMagnetometer;
  j["has_gyroscope"] = rec.hasGyroscope;
  j["mounting"] = mounting.json;
  nlohmann::json w = nlohmann::json::array();
  for (const auto& x : rec.warnings) w.push_back({{"where", x.where}, {"message", x.message}});
  for (const auto& x : mounting.setupWarnings) w.push_back({{"where", rec.stem()}, {"message", x}});
  j["warnings"] = w;
  return j;
}

// The sidecar's summary: only the fields it has.
void printSidecarSummary(const io::TrialInfo& info) {
  std::printf("subject:   %s\n", info.subject.c_str());
  std::printf("kind:      %s\n", std::string(io::recordingKindName(info.kind)).c_str());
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
}

void printInspectText(const io::Recording& rec, const SampleFigures& s, const InspectedMounting& mounting) {
  const auto& info = rec.info;
  std::printf("recording %s (+ %s)\n", rec.csvPath.string().c_str(), rec.jsonPath.filename().string().c_str());
  printSidecarSummary(info);
  std::printf("samples:   %zu%s%s\n", s.n, rec.hasMagnetometer ? " (with magnetometer)" : "",
              rec.hasGyroscope ? "" : " (accelerometer only: no gyroscope; steps and pdr cannot run)");
  std::printf("duration:  %.3f s\n", s.duration);
  const std::string measuredText = s.measuredRate ? fmtRate(*s.measuredRate) + " Hz measured from t" : "not measurable from t";
  if (info.sampleRateHz)
    std::printf("rate:      %s Hz nominal, %s\n", fmtRate(*info.sampleRateHz).c_str(), measuredText.c_str());
  else
    std::printf("rate:      %s (no sample_rate_hz in the sidecar)\n", measuredText.c_str());
  std::printf("mounting:  %s\n", mounting.text.c_str());
  std::printf("warnings:  %zu\n", rec.warnings.size() + mounting.setupWarnings.size());
  for (const auto& w : rec.warnings) std::printf("  %s: %s\n", w.where.c_str(), w.message.c_str());
  for (const auto& w : mounting.setupWarnings) std::printf("  %s\n", w.c_str());
}

}  // namespace

int cmdInspect(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile", "sensor-to-body"}, {"json"});
  if (args.help()) {
    std::fputs(kInspectHelp, stdout);
    return 0;
  }
  args.expectPositionals({"RECORDING"});
  const subject::Subject who = subjectFromArgs(args);
  const io::Recording rec = io::readAnyRecording(args.positionals()[0]);
  const SampleFigures figures = sampleFigures(rec);
  const InspectedMounting mounting = inspectMounting(rec, who);

  if (args.flag("json")) {
    std::printf("%s\n", inspectJson(rec, figures, mounting).dump(2).c_str());
    return 0;
  }
  printInspectText(rec, figures, mounting);
  return 0;
}

}  // namespace stepfis::cli
