#pragma once
// The whole PDR of the paper as a stream (section 4, Figure 1): one raw
// sample in; the step-detection chain (signal::StepPipeline), the gyro bias
// from quiet standing, the heading (Eq. 8), each step's length and heading
// and the walker's position out. The firmware's shape; runPdr() runs it over
// a recording.
//
// Frame of the track: x along the initial heading (the mean heading of the
// first steps), y to its left; heading counter-clockwise (left) positive.
// Until the initial heading is known (the first initialHeadingSteps steps)
// steps come out in the provisional frame of the heading at the start of the
// walk; the step that fixes the initial heading re-expresses the earlier ones
// (PdrOutput::realigned) so track() is always in the final frame.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pdr/gyro_bias.h"
#include "pdr/heading.h"
#include "pdr/pdr_config.h"
#include "pdr/step_length.h"
#include "signal/step_pipeline.h"

namespace stepfis::pdr {

struct PdrStep {
  signal::StepFeatures features;
  double lengthCm = 0.0;
  double headingDeg = 0.0;  // mean heading over the step (the pelvic swing averaged out)
  double x = 0.0, y = 0.0;  // m, position at the end of the step
  bool gyroSaturated = false;  // the gyro clipped during this step: its heading is not trustworthy
};

struct PdrOutput {
  signal::ChainOutput chain;
  double headingDeg = 0.0;     // this sample's heading (provisional frame until initialised)
  bool gyroSaturated = false;  // this sample
  std::optional<PdrStep> step;
  bool realigned = false;      // this step fixed the initial heading; track() was rotated
};

enum class BiasSource : unsigned char {
  None,           // no sample yet
  StaticStart,    // estimated from quiet standing before the walk
  Assumed,        // no quiet standing of minStaticS before the walk: the chain's calibration alone (no further correction)
};

class PdrTracker {
 public:
  // Throws std::invalid_argument for a bad rate or configuration.
  PdrTracker(double sampleRateHz, StepLengthModel model, const signal::SensorCalibration& calibration = {},
             const signal::Rotation& sensorToBody = signal::Rotation::identity(), const signal::SignalConfig& signalConfig = {},
             const PdrConfig& config = {});

  PdrOutput push(const signal::ImuSample& raw);
  // At the end of a stream: adds the steps the chain still holds to track(),
  // and fixes the initial heading if the walk had fewer steps than
  // initialHeadingSteps (and says so in warnings()).
  void finish();

  [[nodiscard]] const std::vector<PdrStep>& track() const noexcept { return track_; }
  [[nodiscard]] double distanceM() const noexcept { return distance_; }
  [[nodiscard]] double x() const noexcept { return x_; }
  [[nodiscard]] double y() const noexcept { return y_; }
  [[nodiscard]] bool headingInitialised() const noexcept { return initialised_; }
  // Initial heading in the provisional frame (deg); what the track subtracts.
  [[nodiscard]] double initialHeadingDeg() const noexcept { return h0_; }
  // Spread (max - min) of the first steps' headings, deg.
  [[nodiscard]] double initialHeadingRangeDeg() const noexcept { return h0Range_; }
  [[nodiscard]] int initialHeadingStepCount() const noexcept { return h0Steps_; }
  [[nodiscard]] BiasSource biasSource() const noexcept { return biasSource_; }
  [[nodiscard]] const GyroBias& bias() const noexcept { return bias_; }
  [[nodiscard]] double longestStaticS() const noexcept { return biasEstimator_.longestStaticS(); }
  [[nodiscard]] std::uint64_t saturatedSamples() const noexcept { return saturated_; }
  [[nodiscard]] int saturatedSteps() const noexcept { return saturatedSteps_; }
  [[nodiscard]] double firstSaturationT() const noexcept { return firstSaturationT_; }
  [[nodiscard]] const signal::StepPipeline& pipeline() const noexcept { return pipeline_; }
  [[nodiscard]] StepLengthModel& model() noexcept { return model_; }
  [[nodiscard]] const PdrConfig& config() const noexcept { return config_; }
  // Everything the caller must be told: bias not estimated, saturation,
  // a start that was not straight, heading gaps. Empty when all is well.
  [[nodiscard]] std::vector<std::string> warnings() const;

 private:
  bool detectSaturation(const signal::ImuSample& raw) noexcept;
  void initialiseHeading(int steps);
  // newest: index of the newest sample in the heading ring.
  PdrStep makeStep(const signal::StepFeatures& f, std::uint64_t newest);

  signal::StepPipeline pipeline_;
  StepLengthModel model_;
  PdrConfig config_;
  double rate_;
  StaticBiasEstimator biasEstimator_;
  HeadingIntegrator heading_;
  GyroBias bias_;
  BiasSource biasSource_ = BiasSource::None;
  bool walking_ = false;  // the first moving sample has been seen
  bool walkStarted_ = false;  // the first step has been detected: the bias is frozen

  // Recent heading and saturation per sample, for the step means; a
  // power-of-two ring longer than the longest step plus the detection delay.
  struct Recent {
    double t = 0.0;
    double headingDeg = 0.0;
    bool saturated = false;
  };
  std::vector<Recent> recent_;
  std::uint64_t recentMask_ = 0;
  std::uint64_t index_ = 0;

  // Saturation: per-axis flat-run detector.
  signal::Vec3 lastRaw_{};
  int flatRun_[3] = {0, 0, 0};
  std::uint64_t saturated_ = 0;
  int saturatedSteps_ = 0;
  double firstSaturationT_ = -1.0;

  std::vector<PdrStep> track_;
  double distance_ = 0.0;
  double x_ = 0.0, y_ = 0.0;
  bool initialised_ = false;
  double h0_ = 0.0, h0Range_ = 0.0;
  int h0Steps_ = 0;
};

}  // namespace stepfis::pdr
