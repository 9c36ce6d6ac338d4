#include "subject/resolve.h"

#include <cmath>
#include <cstdio>

#include "signal/calibration_model.h"
#include "signal/sample_rate.h"

namespace stepfis::subject {

namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// Estimated on calibrated samples: the mounting is a property of the
// physical quantities, not of the sensor's errors.
signal::MountingEstimate estimateOnCalibrated(const io::Recording& recording, const signal::SensorCalibration& calibration,
                                              double rateHz) {
  const signal::SensorCorrector corr(calibration);
  std::vector<signal::ImuSample> calibrated;
  calibrated.reserve(recording.samples.size());
  for (const auto& s : recording.samples) calibrated.push_back(corr.correct(s));
  try {
    return signal::estimateMounting(calibrated, rateHz);
  } catch (const std::invalid_argument& e) {
    throw SubjectError(SubjectError::Kind::TooFewSamples, recording.stem() + ": " + e.what());
  }
}

void addMountingWarnings(const io::Recording& recording, const signal::Mounting& m, std::vector<std::string>& out) {
  if (!m.estimate) return;
  out.push_back(recording.stem() +
                format(": no sensor_to_body; mounting estimated (confidence %.2f, %.1f deg from the nearest axis-aligned mounting)",
                       m.estimate->confidence, m.estimate->nearest.angleDeg) +
                " " + m.estimate->nearest.text);
  for (const auto& n : m.estimate->notes) out.push_back(recording.stem() + ": mounting: " + n);
}

}  // namespace

Sourced<double> resolveSampleRate(const io::Recording& recording) {
  if (const auto measured = signal::rateFromTimestamps(recording.samples)) return {*measured, ValueSource::Measured};
  if (recording.info.sampleRateHz && *recording.info.sampleRateHz > 0.0)
    return {*recording.info.sampleRateHz, ValueSource::Nominal};
  throw SubjectError(SubjectError::Kind::NoSampleRate,
                     recording.stem() + ": cannot tell the sample rate (fewer than 3 samples and no sample_rate_hz)");
}

signal::Mounting resolveMounting(const io::Recording& recording, const Subject& subject,
                                 const signal::SensorCalibration& calibration, double rateHz) {
  using signal::MountingSource;
  if (subject.overrides.sensorToBody) return {*subject.overrides.sensorToBody, MountingSource::Option, std::nullopt};
  if (recording.info.sensorToBody) return {*recording.info.sensorToBody, MountingSource::Sidecar, std::nullopt};
  if (subject.profile && subject.profile->sensorToBody)
    return {*subject.profile->sensorToBody, MountingSource::Profile, std::nullopt};
  signal::MountingEstimate e = estimateOnCalibrated(recording, calibration, rateHz);
  const signal::Rotation r = e.sensorToBody;
  return {r, MountingSource::Estimated, std::move(e)};
}

RecordingSetup resolveRecording(const io::Recording& recording, const Subject& subject) {
  RecordingSetup r;
  for (const auto& w : recording.warnings) r.warnings.push_back(w.where + ": " + w.message);
  r.calibration = resolveCalibration(subject);
  r.sampleRateHz = resolveSampleRate(recording);
  const double rate = r.sampleRateHz.value;
  if (recording.info.sampleRateHz && std::abs(rate / *recording.info.sampleRateHz - 1.0) > signal::kRateTolerance)
    r.warnings.push_back(recording.stem() + format(": the chain runs at the measured %.3f Hz, not the nominal %.3f Hz",
                                                   rate, *recording.info.sampleRateHz));
  r.mounting = resolveMounting(recording, subject, r.calibration.value, rate);
  addMountingWarnings(recording, r.mounting, r.warnings);
  return r;
}

}  // namespace stepfis::subject
