#pragma once
// Batch processing: the streaming StepPipeline run over a recording, with
// the mounting taken from the caller, the sidecar, or estimated.

#include <optional>
#include <string>
#include <vector>

#include "io/recording.h"
#include "signal/mounting.h"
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

// The unit plausibility checks (signal/plausibility.h) on a recording's
// samples at rateHz: an error throws std::invalid_argument naming the
// recording; warnings come back as text. Run by prepareRecording and by
// calibrateRecording.
[[nodiscard]] std::vector<std::string> checkRecordingUnits(const io::Recording& recording, double rateHz);

// What every batch run over a recording decides first, the same way for the
// step chain and the PDR: the rate the chain runs at, the mounting (given,
// else the sidecar's sensor_to_body, else estimated on the calibrated
// samples) and the warnings so far (the reader's, rate, units, mounting).
struct RecordingSetup {
  double sampleRateHz = 0.0;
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
