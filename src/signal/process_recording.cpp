#include "signal/process_recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "signal/calibration_model.h"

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

std::optional<Resampled> resampleForChain(std::span<const ImuSample> samples, double measuredRateHz, double gapS) {
  if (std::abs(measuredRateHz / kChainRateHz - 1.0) <= kChainRateTolerance) return std::nullopt;
  return resampleUniform(samples, kChainRateHz, gapS);
}

namespace {

// The rate decision of prepareRecording: the measured rate, and the samples
// resampled to the chain's rate when it is off by more than the tolerance.
void chooseChainRate(const io::Recording& recording, RecordingSetup& r) {
  r.measuredRateHz = measuredSampleRate(recording);
  r.sampleRateHz = r.measuredRateHz;
  std::optional<Resampled> resampled = resampleForChain(recording.samples, r.measuredRateHz);
  if (!resampled) {
    if (recording.info.sampleRateHz && std::abs(r.sampleRateHz / *recording.info.sampleRateHz - 1.0) > 0.01)
      r.warnings.push_back(recording.stem() + format(": the chain runs at the measured %.3f Hz, not the nominal %.3f Hz",
                                                     r.sampleRateHz, *recording.info.sampleRateHz));
    return;
  }
  if (resampled->samples.size() < 3)
    throw std::invalid_argument(recording.stem() + ": too few samples to resample to the chain's 100 Hz");
  r.warnings.push_back(recording.stem() + format(": measured %.3f Hz; resampled to %.0f Hz for the step chain", r.measuredRateHz, kChainRateHz) +
                       (resampled->lowPassed ? " (anti-aliasing low-pass first)" : ""));
  if (!resampled->gaps.empty())
    r.warnings.push_back(recording.stem() + format(": %.0f gap(s) longer than %.3f s left as gaps, not interpolated", static_cast<double>(resampled->gaps.size()), kMaxResampleGapS) +
                         format(" (the first from t = %.3f s to %.3f s)", resampled->gaps.front().tStartS, resampled->gaps.front().tEndS));
  r.sampleRateHz = kChainRateHz;
  r.resampled = std::move(resampled->samples);
}

}  // namespace

RecordingSetup prepareRecording(const io::Recording& recording, const SensorCalibration& calibration,
                                const std::optional<Rotation>& mounting, const std::string& givenLabel) {
  if (!recording.hasGyroscope)
    throw std::invalid_argument(recording.stem() + ": the recording has no gyroscope (an accelerometer-only sensor such as the "
                                "Axivity AX3); the step chain's attitude filter needs one, so steps and PDR cannot run on it");
  RecordingSetup r;
  for (const auto& w : recording.warnings) r.warnings.push_back(w.where + ": " + w.message);
  chooseChainRate(recording, r);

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
    const std::span<const ImuSample> chainSamples = r.samples(recording);
    calibrated.reserve(chainSamples.size());
    for (const auto& s : chainSamples) calibrated.push_back(corr.correct(s));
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
  const std::span<const ImuSample> samples = setup.samples(recording);
  if (options.keepTraces) r.traces.reserve(samples.size());
  for (const auto& s : samples) {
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
