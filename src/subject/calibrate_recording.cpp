#include "subject/calibrate_recording.h"

#include <stdexcept>
#include <string>

#include "subject/resolve.h"

namespace stepfis::subject {

void checkCalibrationKind(const io::Recording& rec, CalibrationTriad triad) {
  const bool accel = triad == CalibrationTriad::Accel;
  const io::RecordingKind want = accel ? io::RecordingKind::AccelCalibration : io::RecordingKind::GyroCalibration;
  if (rec.info.kind != want)
    throw std::runtime_error(rec.jsonPath.string() + ": kind is '" + std::string(io::recordingKindName(rec.info.kind)) +
                             "', but " + (accel ? "accelerometer" : "gyroscope") +
                             " calibration needs a recording of kind '" + std::string(io::recordingKindName(want)) + "'");
}

RecordingCalibration calibrateRecording(const io::Recording& rec, CalibrationTriad triad) {
  const bool accel = triad == CalibrationTriad::Accel;
  checkCalibrationKind(rec, triad);
  RecordingCalibration out;
  out.sampleRateHz = resolveSampleRate(rec).value;
  try {
    if (accel) {
      out.fit = signal::calibrateAccelerometer(rec.samples, out.sampleRateHz);
    } else {
      if (!rec.info.turntableRateDps)
        throw std::runtime_error(rec.jsonPath.string() + ": field 'turntable_rate_dps' is required for gyro calibration");
      out.reference = *rec.info.turntableRateDps;
      out.fit = signal::calibrateGyroscope(rec.samples, out.sampleRateHz, out.reference);
    }
  } catch (const signal::CalibrationError& e) {
    throw std::runtime_error(rec.csvPath.string() + ": " + e.what());
  }
  return out;
}

}  // namespace stepfis::subject
