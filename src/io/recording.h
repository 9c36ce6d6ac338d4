#pragma once
// A trial recording in the stepfis-trial/1 format (../shared/FORMATS.md):
// <stem>.csv (samples) + <stem>.json (sidecar). Values are raw sensor
// outputs in sensor axes; calibration and mounting are applied by signal/.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/recording_kind.h"
#include "signal/imu_sample.h"
#include "signal/mounting.h"
#include "signal/true_step.h"

namespace stepfis::io {

inline constexpr std::string_view kTrialFormat = "stepfis-trial/1";

using TrueStep = signal::TrueStep;

// What the reader found and did not "fix": gaps, saturation, rate off nominal...
struct RecordingWarning {
  std::string where;    // "file.csv:123" or "file.json: field 'x'"
  std::string message;
};

// The sidecar's known fields, typed. `raw` keeps the whole JSON object so that
// unknown fields survive a rewrite.
struct TrialInfo {
  std::string subject;
  RecordingKind kind = RecordingKind::Free;
  std::optional<double> sampleRateHz;
  std::string accelUnit = "g";      // g | m/s^2 (samples are converted to g on read)
  std::string gyroUnit = "deg/s";   // deg/s | rad/s (converted to deg/s on read)
  std::optional<signal::Rotation> sensorToBody;  // parsed from e.g. "+z,-y,+x"; nullopt: not given
  std::optional<double> markerStepLengthCm;
  std::optional<double> cadenceHz;
  std::optional<int> referenceStepCount;
  std::optional<double> referenceDistanceM;
  bool closedLoop = false;
  std::optional<std::array<double, 2>> walkWindowS;
  std::vector<TrueStep> trueSteps;
  std::optional<bool> trueStepsComplete;
  std::optional<double> turntableRateDps;
  std::optional<double> subjectHeightCm;
  std::optional<double> subjectMassKg;
  std::string notes;
  std::string source;
  nlohmann::json raw = nlohmann::json::object();
};

struct Recording {
  std::filesystem::path csvPath;
  std::filesystem::path jsonPath;
  TrialInfo info;
  std::vector<signal::ImuSample> samples;  // raw sensor axes; accel in g, gyro in deg/s
  // False for an accelerometer-only sensor (e.g. Axivity AX3): gyro is then
  // zero and means nothing; the sidecar says "gyroscope": false and the CSV
  // has no gx, gy, gz columns.
  bool hasGyroscope = true;
  bool hasMagnetometer = false;
  std::vector<signal::Vec3> magnetometer;  // one per sample when hasMagnetometer (unit as in the file)
  std::vector<RecordingWarning> warnings;

  [[nodiscard]] std::string stem() const { return csvPath.stem().string(); }
};

}  // namespace stepfis::io
