#pragma once
// A calibration recording through the estimator (sections 3.2-3.3): checks its
// kind, takes the turntable rate from the sidecar, measures the sample rate
// and fits the triad. What `stepfis calibrate` and the workbench's
// calibration panel both run.

#include <string>
#include <vector>

#include <string>
#include <vector>

#include "io/recording.h"
#include "signal/calibration_fit.h"

namespace stepfis::subject {

enum class CalibrationTriad { Accel, Gyro };

struct RecordingCalibration {
  signal::CalibrationFit fit;
  double sampleRateHz = 0.0;  // measured from the time column
  double reference = 1.0;     // |u| the fit aims at: 1 g, or the turntable rate in deg/s
  std::vector<std::string> warnings;  // unit plausibility (checkRecordingUnits)
};

// Throws std::runtime_error naming the file when the recording is not of the
// triad's kind (accel-calibration, gyro-calibration).
void checkCalibrationKind(const io::Recording& recording, CalibrationTriad triad);

// Throws std::runtime_error naming the file: a recording of another kind, a gyro
// recording without `turntable_rate_dps`, data whose units are implausible, a fit
// that fails (CalibrationError's text) or one no real sensor has (plausibility.h).
[[nodiscard]] RecordingCalibration calibrateRecording(const io::Recording& recording, CalibrationTriad triad);

}  // namespace stepfis::subject
