#pragma once
// Whether a recording's numbers can be what its sidecar says they are: the
// quiet periods of an accelerometer read about 1 g (gravity) whatever the
// motion, and a body-worn gyroscope stays well inside +-2000 deg/s. Data in
// m/s^2 declared as g (or deg/s declared as rad/s) fail these checks loudly
// instead of giving plausible-looking wrong step counts. Pure functions.

#include <span>
#include <string>
#include <vector>

#include "signal/imu_sample.h"
#include "signal/sensor_calibration.h"

namespace stepfis::signal {

enum class AccelUnit { G, MetersPerSecond2 };
enum class GyroUnit { DegreesPerSecond, RadiansPerSecond };

struct DeclaredUnits {
  AccelUnit accel = AccelUnit::G;
  GyroUnit gyro = GyroUnit::DegreesPerSecond;
};

enum class Severity { Warning, Error };

struct PlausibilityIssue {
  Severity severity = Severity::Warning;
  std::string message;
};

// samples: converted to g and deg/s by the reader as `declared` says.
// Errors: gravity at rest ~9.8 (or ~0.1) times 1 g, gyro beyond any body-worn
// sensor; warnings: gravity otherwise far from 1 g, a gyro too quiet for the motion.
[[nodiscard]] std::vector<PlausibilityIssue> checkUnitPlausibility(std::span<const ImuSample> samples, double sampleRateHz,
                                                                   DeclaredUnits declared);

enum class SensorTriad { Accel, Gyro };

// A fitted calibration (Eq. 1-3) a real sensor can have: scale factors near 1
// (MEMS parts are within a few per cent), finite biases and small angles.
[[nodiscard]] std::vector<PlausibilityIssue> checkCalibrationPlausibility(const TriadCalibration& calibration,
                                                                          SensorTriad triad);

}  // namespace stepfis::signal
