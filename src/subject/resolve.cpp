#include "subject/resolve.h"

#include <cmath>
#include <cstdio>

#include "signal/calibration_model.h"
#include "signal/plausibility.h"
#include "signal/resample.h"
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
signal::MountingEstimate estimateOnCalibrated(const io::Recording& recording, std::span<const signal::ImuSample> samples,
                                              const signal::SensorCalibration& calibration, double rateHz) {
  const signal::SensorCorrector corr(calibration);
  std::vector<signal::ImuSample> calibrated;
  calibrated.reserve(samples.size());
  for (const auto& s : samples) calibrated.push_back(corr.correct(s));
  try {
    return signal::estimateMounting(calibrated, rateHz);
  } catch (const std::invalid_argument& e) {
    throw SubjectError(SubjectError::Kind::NoMountingEstimate,
                       recording.stem() + ": the mounting cannot be estimated (" + e.what() +
                           "); give it: sensor_to_body in the sidecar or the subject profile, or --sensor-to-body AXES");
  }
}

void addMountingWarnings(const io::Recording& recording, const signal::Mounting& m, std::vector<std::string>& out) {
  if (!m.estimate) return;
  out.push_back(recording.stem() +
                format(": no sensor_to_body; mounting estimated (confidence %.2f, %.1f deg from the nearest axis-aligned mounting)",
                       m.estimate->confidence, m.estimate->nearest.angleDeg) +
                " " + m.estimate->nearest.text);
  for (const auto& n : m.estimate->notes) out.push_back(recording.stem() + ": mounting: " + n);
  if (m.lowConfidence()) out.push_back(recording.stem() + ": " + signal::lowMountingConfidenceWarning(*m.estimate));
}

// The chain's rate and samples: the measured rate when it is within 1 % of
// 100 Hz, else the samples resampled to 100 Hz (gaps kept as gaps).
void chooseChainRate(const io::Recording& recording, RecordingSetup& r) {
  r.sampleRateHz = resolveSampleRate(recording);
  r.measuredRateHz = r.sampleRateHz.value;
  std::optional<signal::Resampled> resampled = signal::resampleForChain(recording.samples, r.measuredRateHz);
  if (!resampled) {
    if (recording.info.sampleRateHz && std::abs(r.measuredRateHz / *recording.info.sampleRateHz - 1.0) > signal::kRateTolerance)
      r.warnings.push_back(recording.stem() + format(": the chain runs at the measured %.3f Hz, not the nominal %.3f Hz",
                                                     r.measuredRateHz, *recording.info.sampleRateHz));
    return;
  }
  if (resampled->samples.size() < 3)
    throw SubjectError(SubjectError::Kind::TooFewSamples, recording.stem() + ": too few samples to resample to the chain's 100 Hz");
  r.warnings.push_back(recording.stem() + format(": measured %.3f Hz; resampled to %.0f Hz for the step chain", r.measuredRateHz,
                                                 signal::kChainRateHz) +
                       (resampled->lowPassed ? " (anti-aliasing low-pass first)" : ""));
  if (!resampled->gaps.empty())
    r.warnings.push_back(recording.stem() +
                         format(": %.0f gap(s) longer than %.3f s left as gaps, not interpolated",
                                static_cast<double>(resampled->gaps.size()), signal::kMaxResampleGapS) +
                         format(" (the first from t = %.3f s to %.3f s)", resampled->gaps.front().tStartS,
                                resampled->gaps.front().tEndS));
  r.sampleRateHz = {signal::kChainRateHz, ValueSource::Resampled};
  r.resampled = std::move(resampled->samples);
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
                                 std::span<const signal::ImuSample> samples, const signal::SensorCalibration& calibration,
                                 double rateHz) {
  using signal::MountingSource;
  if (subject.overrides.sensorToBody) return {*subject.overrides.sensorToBody, MountingSource::Option, std::nullopt};
  if (recording.info.sensorToBody) return {*recording.info.sensorToBody, MountingSource::Sidecar, std::nullopt};
  if (subject.profile && subject.profile->sensorToBody)
    return {*subject.profile->sensorToBody, MountingSource::Profile, std::nullopt};
  signal::MountingEstimate e = estimateOnCalibrated(recording, samples, calibration, rateHz);
  const signal::Rotation r = e.sensorToBody;
  return {r, MountingSource::Estimated, std::move(e)};
}

std::vector<std::string> checkRecordingUnits(const io::Recording& recording, double rateHz) {
  const signal::DeclaredUnits declared{
      recording.info.accelUnit == "m/s^2" ? signal::AccelUnit::MetersPerSecond2 : signal::AccelUnit::G,
      recording.info.gyroUnit == "rad/s" ? signal::GyroUnit::RadiansPerSecond : signal::GyroUnit::DegreesPerSecond};
  std::vector<std::string> warnings;
  for (const auto& issue : signal::checkUnitPlausibility(recording.samples, rateHz, declared)) {
    if (issue.severity == signal::Severity::Error)
      throw SubjectError(SubjectError::Kind::ImplausibleUnits, recording.stem() + ": " + issue.message);
    warnings.push_back(recording.stem() + ": " + issue.message);
  }
  return warnings;
}

RecordingSetup resolveRecording(const io::Recording& recording, const Subject& subject) {
  if (!recording.hasGyroscope)
    throw SubjectError(SubjectError::Kind::NoGyroscope,
                       recording.stem() + ": the recording has no gyroscope (an accelerometer-only sensor such as the "
                                          "Axivity AX3); the step chain's attitude filter needs one, so steps and PDR cannot run on it");
  RecordingSetup r;
  for (const auto& w : recording.warnings) r.warnings.push_back(w.where + ": " + w.message);
  r.calibration = resolveCalibration(subject);
  chooseChainRate(recording, r);
  for (auto& w : checkRecordingUnits(recording, r.measuredRateHz)) r.warnings.push_back(std::move(w));
  r.mounting = resolveMounting(recording, subject, r.samples(recording), r.calibration.value, r.sampleRateHz.value);
  addMountingWarnings(recording, r.mounting, r.warnings);
  return r;
}

}  // namespace stepfis::subject
