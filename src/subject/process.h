#pragma once
// A recording of a subject through the step-detection chain: the one road
// from a recording to its steps, for the CLI, the workbench and the tuner.
// The streaming StepPipeline run over the samples, with the setup resolved
// by subject::resolveRecording.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "io/recording.h"
#include "signal/signal_config.h"
#include "signal/step_pipeline.h"
#include "subject/resolve.h"
#include "subject/subject.h"

namespace stepfis::subject {

struct ProcessOptions {
  signal::SignalConfig signal;
  bool keepTraces = false;  // keep every ChainSample (plots); costs ~150 bytes a sample
};

struct ProcessedRecording {
  RecordingSetup setup;  // calibration, mounting, rate and their sources
  std::vector<signal::StepFeatures> steps;
  std::vector<std::size_t> initiationSteps;  // indices into steps: walks' initiation steps
  std::vector<signal::VxExtremum> extrema;   // every confirmed peak and valley
  std::vector<signal::ChainSample> traces;   // per sample, when ProcessOptions::keepTraces
  std::vector<std::string> warnings;         // the setup's, then the chain's (gaps, long intervals)

  [[nodiscard]] double sampleRateHz() const noexcept { return setup.sampleRateHz.value; }
  [[nodiscard]] const signal::Mounting& mounting() const noexcept { return setup.mounting; }
};

// Runs the chain with a setup already resolved.
[[nodiscard]] ProcessedRecording processRecording(const io::Recording& recording, RecordingSetup setup,
                                                  const ProcessOptions& options = {});
// Resolves, then runs. Throws SubjectError.
[[nodiscard]] ProcessedRecording processRecording(const io::Recording& recording, const Subject& subject,
                                                  const ProcessOptions& options = {});

// What the chain noticed over a run (time gaps, intervals too long for a step).
[[nodiscard]] std::vector<std::string> chainWarnings(const std::string& stem, const signal::StepPipeline& pipeline,
                                                     const signal::SignalConfig& config);

// The steps whose middle lies inside the sidecar's walk_window_s (all of them without one).
[[nodiscard]] std::vector<signal::StepFeatures> stepsInWalkWindow(std::span<const signal::StepFeatures> steps,
                                                                  const io::TrialInfo& info);

}  // namespace stepfis::subject
