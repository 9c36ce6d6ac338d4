#include "subject/process.h"

#include <cstdio>
#include <utility>

namespace stepfis::subject {

namespace {
std::string format(const char* fmt, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}
}  // namespace

ProcessedRecording processRecording(const io::Recording& recording, RecordingSetup setup, const ProcessOptions& options) {
  ProcessedRecording r;
  r.setup = std::move(setup);
  r.warnings = r.setup.warnings;
  const signal::SignalConfig& config = options.signal;
  signal::StepPipeline pipeline(r.sampleRateHz(), r.setup.calibration.value, r.setup.mounting.sensorToBody, config);
  const std::span<const signal::ImuSample> samples = r.setup.samples(recording);
  if (options.keepTraces) r.traces.reserve(samples.size());
  for (const auto& s : samples) {
    signal::ChainOutput o = pipeline.push(s);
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
  for (std::string& w : chainWarnings(recording.stem(), pipeline, config)) r.warnings.push_back(std::move(w));
  return r;
}

std::vector<std::string> chainWarnings(const std::string& stem, const signal::StepPipeline& pipeline,
                                       const signal::SignalConfig& config) {
  std::vector<std::string> out;
  if (pipeline.gapCount() > 0)
    out.push_back(stem + format(": %.0f time gap(s) longer than %.1f sample periods; the velocity and step search restarted after each",
                                pipeline.gapCount(), config.gapPeriods));
  if (pipeline.rejectedLongSteps() > 0)
    out.push_back(stem + format(": %.0f valley-to-valley interval(s) longer than %.2f s were not counted as steps",
                                pipeline.rejectedLongSteps(), config.maxStepTimeS));
  return out;
}

ProcessedRecording processRecording(const io::Recording& recording, const Subject& subject, const ProcessOptions& options) {
  return processRecording(recording, resolveRecording(recording, subject), options);
}

std::vector<signal::StepFeatures> stepsInWalkWindow(std::span<const signal::StepFeatures> steps, const io::TrialInfo& info) {
  std::vector<signal::StepFeatures> out;
  for (const signal::StepFeatures& s : steps) {
    const double mid = 0.5 * (s.tStart + s.tEnd);
    if (info.walkWindowS && (mid < (*info.walkWindowS)[0] || mid > (*info.walkWindowS)[1])) continue;
    out.push_back(s);
  }
  return out;
}

}  // namespace stepfis::subject
