#include "signal/calibrate_recording.h"

#include <stdexcept>
#include <string>

#include "signal/plausibility.h"
#include "signal/process_recording.h"

namespace stepfis::signal {

RecordingCalibration calibrateRecording(const io::Recording& rec, CalibrationTriad triad) {
  const bool accel = triad == CalibrationTriad::Accel;
  const std::string want = accel ? "accel-calibration" : "gyro-calibration";
  if (rec.info.kind != want)
    throw std::runtime_error(rec.jsonPath.string() + ": kind is '" + rec.info.kind + "', but " +
                             (accel ? "accelerometer" : "gyroscope") + " calibration needs a recording of kind '" +
                             want + "'");
  RecordingCalibration out;
  out.sampleRateHz = measuredSampleRate(rec);
  out.warnings = checkRecordingUnits(rec, out.sampleRateHz);
  try {
    if (accel) {
      out.fit = calibrateAccelerometer(rec.samples, out.sampleRateHz);
    } else {
      if (!rec.info.turntableRateDps)
        throw std::runtime_error(rec.jsonPath.string() + ": field 'turntable_rate_dps' is required for gyro calibration");
      out.reference = *rec.info.turntableRateDps;
      out.fit = calibrateGyroscope(rec.samples, out.sampleRateHz, out.reference);
    }
  } catch (const CalibrationError& e) {
    throw std::runtime_error(rec.csvPath.string() + ": " + e.what());
  }
  for (const auto& issue :
       checkCalibrationPlausibility(out.fit.calibration, accel ? SensorTriad::Accel : SensorTriad::Gyro))
    if (issue.severity == Severity::Error)
      throw std::runtime_error(rec.csvPath.string() + ": refusing this calibration: " + issue.message);
  return out;
}

}  // namespace stepfis::signal
