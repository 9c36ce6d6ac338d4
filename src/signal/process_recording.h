#pragma once
// Batch processing: the streaming StepPipeline run over a recording, with
// the mounting taken from the caller, the sidecar, or estimated.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/recording.h"
#include "signal/mounting.h"
#include "signal/resample.h"
#include "signal/sensor_calibration.h"
#include "signal/signal_config.h"
#include "signal/step_pipeline.h"

namespace stepfis::signal {

struct ProcessOptions {
  bool keepTraces = false;  // keep every ChainSample (plots); costs ~150 bytes a sample
};

struct ProcessResult {
  std::vector<StepFeatures> steps;
  std::vector<std::size_t> initiationSteps;  // indices into steps: walks' initiation steps (ChainOutput::stepIsInitiation)
  std::vector<VxExtremum> extrema;   // every confirmed peak and valley
  std::vector<ChainSample> traces;   // per sample, when ProcessOptions::keepTraces
  double sampleRateHz = 0.0;         // the rate the chain ran at
  Rotation sensorToBody;             // the mounting used
  std::string mountingSource;        // "caller", "sidecar" or "estimated"
  std::optional<MountingEstimate> mountingEstimate;  // when estimated
  std::vector<std::string> warnings; // the reader's, plus the chain's (gaps, rate, mounting)
};

// The actual sample rate: from the median time step (robust to a few gaps);
// falls back to the sidecar's sample_rate_hz. Throws std::invalid_argument
// when neither gives a positive rate.
[[nodiscard]] double measuredSampleRate(const io::Recording& recording);

// The rate the chain runs at (Eq. 7 sums 100 Hz samples; the filters and
// thresholds were tuned there) and how far a recording's measured rate may be
// from it before it is resampled.
inline constexpr double kChainRateHz = 100.0;
inline constexpr double kChainRateTolerance = 0.01;  // 1 %: 99-101 Hz run as they are

// The chain's samples for a recording measured at measuredRateHz: nullopt
// when the rate is within kChainRateTolerance of kChainRateHz (the
// recording's own samples are used, unchanged), else the samples resampled to
// kChainRateHz (resampleUniform; gaps longer than gapS are not bridged).
[[nodiscard]] std::optional<Resampled> resampleForChain(std::span<const ImuSample> samples, double measuredRateHz,
                                                        double gapS = kMaxResampleGapS);

// What every batch run over a recording decides first, the same way for the
// step chain and the PDR: the rate the chain runs at (the measured one, or
// kChainRateHz after resampling), the samples it runs on, the mounting
// (given, else the sidecar's sensor_to_body, else estimated on the
// calibrated samples) and the warnings so far (the reader's, rate, mounting).
// Throws std::invalid_argument for a recording without a gyroscope (the
// attitude filter needs one).
struct RecordingSetup {
  double sampleRateHz = 0.0;
  double measuredRateHz = 0.0;                   // the recording's own rate
  std::optional<std::vector<ImuSample>> resampled;  // set when the chain runs on resampled samples
  // The samples the chain runs on: the resampled ones, else the recording's.
  [[nodiscard]] std::span<const ImuSample> samples(const io::Recording& recording) const {
    return resampled ? std::span<const ImuSample>(*resampled) : std::span<const ImuSample>(recording.samples);
  }
  Rotation sensorToBody;
  std::string mountingSource;  // givenLabel, "sidecar" or "estimated"
  std::optional<MountingEstimate> mountingEstimate;  // when estimated
  std::vector<std::string> warnings;
};
[[nodiscard]] RecordingSetup prepareRecording(const io::Recording& recording, const SensorCalibration& calibration,
                                              const std::optional<Rotation>& mounting,
                                              const std::string& givenLabel = "caller");

// mounting: when given it is used; otherwise the sidecar's sensor_to_body,
// otherwise estimateMounting() on the calibrated samples (reported in the
// result). Throws std::invalid_argument (too few samples, no rate) or
// MountingError (bad sensor_to_body).
[[nodiscard]] ProcessResult processRecording(const io::Recording& recording, const SensorCalibration& calibration,
                                             const std::optional<Rotation>& mounting = std::nullopt,
                                             const SignalConfig& config = {}, const ProcessOptions& options = {});

}  // namespace stepfis::signal
