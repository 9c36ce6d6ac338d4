#include "signal/process_recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "signal/calibration_model.h"
#include "signal/plausibility.h"

namespace stepfis::signal {

namespace {
std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}
}  // namespace

double measuredSampleRate(const io::Recording& recording) {
  const auto& s = recording.samples;
  if (s.size() >= 3) {
    std::vector<double> dt;
    dt.reserve(s.size() - 1);
    for (std::size_t k = 1; k < s.size(); ++k) dt.push_back(s[k].t - s[k - 1].t);
    auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
    std::nth_element(dt.begin(), mid, dt.end());
    if (*mid > 0.0 && std::isfinite(*mid)) return 1.0 / *mid;
  }
  if (recording.info.sampleRateHz && *recording.info.sampleRateHz > 0.0) return *recording.info.sampleRateHz;
  throw std::invalid_argument(recording.stem() + ": cannot tell the sample rate (fewer than 3 samples and no sample_rate_hz)");
}

std::vector<std::string> checkRecordingUnits(const io::Recording& recording, double rateHz) {
  const DeclaredUnits declared{recording.info.accelUnit == "m/s^2" ? AccelUnit::MetersPerSecond2 : AccelUnit::G,
                               recording.info.gyroUnit == "rad/s" ? GyroUnit::RadiansPerSecond : GyroUnit::DegreesPerSecond};
  std::vector<std::string> warnings;
  for (const auto& issue : checkUnitPlausibility(recording.samples, rateHz, declared)) {
    if (issue.severity == Severity::Error) throw std::invalid_argument(recording.stem() + ": " + issue.message);
    warnings.push_back(recording.stem() + ": " + issue.message);
  }
  return warnings;
}

RecordingSetup prepareRecording(const io::Recording& recording, const SensorCalibration& calibration,
                                const std::optional<Rotation>& mounting, const std::string& givenLabel) {
  RecordingSetup r;
  for (const auto& w : recording.warnings) r.warnings.push_back(w.where + ": " + w.message);
  r.sampleRateHz = measuredSampleRate(recording);
  if (recording.info.sampleRateHz && std::abs(r.sampleRateHz / *recording.info.sampleRateHz - 1.0) > 0.01)
    r.warnings.push_back(recording.stem() + format(": the chain runs at the measured %.3f Hz, not the nominal %.3f Hz",
                                                   r.sampleRateHz, *recording.info.sampleRateHz));
  for (auto& w : checkRecordingUnits(recording, r.sampleRateHz)) r.warnings.push_back(std::move(w));

  if (mounting) {
    r.sensorToBody = *mounting;
    r.mountingSource = givenLabel;
  } else if (recording.info.sensorToBody) {
    r.sensorToBody = parseSensorToBody(*recording.info.sensorToBody);
    r.mountingSource = "sidecar";
  } else {
    // Estimate on calibrated samples: the mounting is a property of the
    // physical quantities, not of the sensor's errors.
    const SensorCorrector corr(calibration);
    std::vector<ImuSample> calibrated;
    calibrated.reserve(recording.samples.size());
    for (const auto& s : recording.samples) calibrated.push_back(corr.correct(s));
    r.mountingEstimate = estimateMounting(calibrated, r.sampleRateHz);
    r.sensorToBody = r.mountingEstimate->sensorToBody;
    r.mountingSource = "estimated";
    r.warnings.push_back(recording.stem() + format(": no sensor_to_body; mounting estimated (confidence %.2f, %.1f deg from the nearest axis-aligned mounting)",
                                                   r.mountingEstimate->confidence, r.mountingEstimate->nearest.angleDeg) +
                         " " + r.mountingEstimate->nearest.text);
    for (const auto& n : r.mountingEstimate->notes) r.warnings.push_back(recording.stem() + ": mounting: " + n);
  }
  return r;
}

ProcessResult processRecording(const io::Recording& recording, const SensorCalibration& calibration,
                               const std::optional<Rotation>& mounting, const SignalConfig& config,
                               const ProcessOptions& options) {
  RecordingSetup setup = prepareRecording(recording, calibration, mounting);
  ProcessResult r;
  r.sampleRateHz = setup.sampleRateHz;
  r.sensorToBody = setup.sensorToBody;
  r.mountingSource = std::move(setup.mountingSource);
  r.mountingEstimate = std::move(setup.mountingEstimate);
  r.warnings = std::move(setup.warnings);

  StepPipeline pipeline(r.sampleRateHz, calibration, r.sensorToBody, config);
  if (options.keepTraces) r.traces.reserve(recording.samples.size());
  for (const auto& s : recording.samples) {
    ChainOutput o = pipeline.push(s);
    if (o.extremum) r.extrema.push_back(*o.extremum);
    if (o.step) {
      if (o.stepIsInitiation) r.initiationSteps.push_back(r.steps.size());
      r.steps.push_back(*o.step);
    }
    if (options.keepTraces) r.traces.push_back(o.sample);
  }
  // A recording that ends while walking: the steps the chain still holds.
  bool initiation = false;
  while (const auto step = pipeline.drain(&initiation)) {
    if (initiation) r.initiationSteps.push_back(r.steps.size());
    r.steps.push_back(*step);
  }
  if (pipeline.gapCount() > 0)
    r.warnings.push_back(recording.stem() + format(": %.0f time gap(s) longer than %.1f sample periods; the velocity and step search restarted after each",
                                                   pipeline.gapCount(), config.gapPeriods));
  if (pipeline.rejectedLongSteps() > 0)
    r.warnings.push_back(recording.stem() + format(": %.0f valley-to-valley interval(s) longer than %.2f s were not counted as steps",
                                                   pipeline.rejectedLongSteps(), config.maxStepTimeS));
  return r;
}

}  // namespace stepfis::signal
