#pragma once
// The streaming step-detection chain (sections 3.4 and 4.1): one raw sample
// in, its intermediate signals and zero or one step out. The firmware's
// shape; processRecording() runs it over a file.
//
//   raw (sensor axes) -> calibration (Eq. 1-3, inverted) -> mounting (sensor -> body)
//   -> 5 Hz low-pass on accel -> SVM (Eq. 4) -> static flag
//   -> roll/pitch (2nd-order complementary filter) -> forward and vertical
//      acceleration in the local level frame -> Vx (leaky, reset when static)
//   -> peaks and valleys of Vx -> a step per valley-peak-valley, with
//      frequency (Eq. 6), strength (Eq. 7) and the vertical range (Eq. 5);
//      an interval much longer than the gait's rhythm (gait initiation, a
//      valley lost in a turn) is split (SignalConfig::splitLongStepRatio).
//
// A push returns at most one step. The first interval of a walk is held
// until the next one is known; when an interval is split, its steps come out
// on consecutive samples (a few ms apart: steps are >= 0.15 s apart).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "signal/attitude_filter.h"
#include "signal/butterworth.h"
#include "signal/calibration_model.h"
#include "signal/extremum_detector.h"
#include "signal/imu_sample.h"
#include "signal/mounting.h"
#include "signal/sensor_calibration.h"
#include "signal/signal_config.h"
#include "signal/static_detector.h"
#include "signal/step_feature_span.h"
#include "signal/step_features.h"
#include "signal/stride_autocorrelation.h"

namespace stepfis::signal {

// The intermediate signals of one sample (for plots, heading, debugging).
struct ChainSample {
  double t = 0.0;              // s
  Vec3 accel{};                // g, calibrated, body frame
  Vec3 gyro{};                 // deg/s, calibrated, body frame (the PDR heading integrates this)
  Vec3 accelFiltered{};        // g, after the 5 Hz low-pass
  double svmG = 0.0;           // Eq. 4 on the filtered accel, g (Eq. 7 sums it; the static test reads the unfiltered one)
  double rollDeg = 0.0;        // complementary filter
  double pitchDeg = 0.0;
  bool isStatic = true;
  double forwardAccelMps2 = 0.0;  // local level frame, gravity removed
  double verticalAccelG = 0.0;    // local level frame, minus 1 g
  double vxMps = 0.0;             // forward velocity (drift-controlled)
};

struct ChainOutput {
  ChainSample sample;
  std::optional<VxExtremum> extremum;  // a peak or valley confirmed by this sample
  std::optional<StepFeatures> step;    // a step completed by this sample
  // The step is a walk's initiation step, split off the first interval after
  // the start of motion (SignalConfig::splitLongStepRatio): its features are
  // atypical (the body only speeds up), so a length model may leave it out
  // of its training.
  bool stepIsInitiation = false;
};

class StepPipeline {
 public:
  // sampleRateHz: the actual rate (filter coefficients, Eq. 7 scaling).
  // Throws std::invalid_argument for a bad rate or configuration.
  StepPipeline(double sampleRateHz, const SensorCalibration& calibration = {},
               const Rotation& sensorToBody = Rotation::identity(), const SignalConfig& config = {});

  // One raw sample (sensor axes; accel g, gyro deg/s). Time must increase;
  // a non-increasing or too long time step is treated as a gap (restart).
  ChainOutput push(const ImuSample& raw) noexcept;

  // At the end of a stream: the steps still held (the first interval of a
  // walk that had no second, split steps not yet handed out), one per call,
  // until none is left. initiation, when given, is set as ChainOutput's.
  std::optional<StepFeatures> drain(bool* initiation = nullptr) noexcept;

  void reset() noexcept;
  [[nodiscard]] const SignalConfig& config() const noexcept { return config_; }
  [[nodiscard]] double sampleRateHz() const noexcept { return rate_; }
  [[nodiscard]] std::uint64_t samplesSeen() const noexcept { return index_; }
  [[nodiscard]] int gapCount() const noexcept { return gaps_; }
  [[nodiscard]] int rejectedLongSteps() const noexcept { return rejectedLong_; }
  // Steps added by splitting long intervals (SignalConfig::splitLongStepRatio).
  [[nodiscard]] int splitSteps() const noexcept { return splitSteps_; }

 private:
  struct Interval {
    double tStart = 0.0, tEnd = 0.0;
    std::uint64_t iStart = 0, iEnd = 0;  // sample indices of the two valleys
    [[nodiscard]] double duration() const noexcept { return tEnd - tStart; }
  };
  void restartSearch(double t, double vx) noexcept;
  [[nodiscard]] bool limpingAlternation() const noexcept;
  [[nodiscard]] double rhythmS() const noexcept;
  // The last whole step's duration; 0: none yet since the walk (re)started.
  [[nodiscard]] double lastStepS() const noexcept { return wholeStepsS_[0]; }
  void onInterval(const Interval& iv) noexcept;
  void onValleyToValley(const Interval& iv) noexcept;
  // Per-sample pieces of push(), defined inline in the .cpp (only push calls them).
  [[nodiscard]] inline double intervalLimitS() const noexcept;
  inline void onValley(const VxExtremum& valley) noexcept;
  inline void integrateVelocity(double forwardG, double dt) noexcept;
  [[nodiscard]] bool oneStepWith(const Interval& held, const Interval& next) const noexcept;
  [[nodiscard]] bool shorterThanStrideSteps(const Interval& held, const Interval& next) const noexcept;
  [[nodiscard]] double strideStepS() const noexcept;
  [[nodiscard]] bool oneStrideStep(const Interval& iv) const noexcept;
  void releaseShort() noexcept;
  void flushPending() noexcept;
  void emitSplit(const Interval& iv, int pieces) noexcept;
  void emitPart(const Interval& iv, double fromFrac, double toFrac, bool initiation = false) noexcept;
  std::optional<StepFeatures> popReady(bool* initiation) noexcept;
  [[nodiscard]] StepFeatures features(const Interval& iv) const noexcept;
  [[nodiscard]] bool hasWeakValley(const Interval& iv) const noexcept;

  SignalConfig config_;
  double rate_;
  double period_;
  double maxDt_;
  SensorCorrector corrector_;  // calibration and mounting in one map
  LowPass3 lowPass_;
  AttitudeFilter attitude_;
  StaticDetector static_;
  ExtremumDetector extrema_;
  // The stride rhythm (SignalConfig::mergeStrideStepRatio, splitStrideStepRatio).
  StrideAutocorrelation stride_;
  bool strideOn_ = false;

  // Per-sample |SVM - 1| and vertical acceleration for the features of the
  // step in progress; a power-of-two ring longer than the longest step.
  std::vector<double> ringDev_, ringVert_, ringVx_;
  std::uint64_t ringMask_ = 0;

  std::uint64_t index_ = 0;
  double tPrev_ = 0.0;
  double vx_ = 0.0;
  double leakDt_ = -1.0, leak_ = 1.0;  // exp(-dt/tau) cached for the last dt
  std::optional<VxExtremum> lastValley_;
  bool firstInterval_ = false;      // the next interval is the first after a (re)start
  std::optional<Interval> pending_; // the first interval of a walk, held for the split
  std::optional<Interval> short_;   // a short interval held until the next one (SignalConfig::mergeShortIntervalRatio)
  // The last whole (unsplit) intervals handed out, newest first; 0: none.
  std::array<double, 2> wholeStepsS_{};
  // The last valley-to-valley intervals as found (before any split), newest
  // first; 0: none. For the alternation of a limping gait.
  std::array<double, 6> recentIntervalsS_{};
  int splitsInRow_ = 0;             // intervals split since the last whole one
  struct ReadyStep {
    StepFeatures features;
    bool initiation = false;
  };
  std::array<ReadyStep, 8> queue_{};  // steps ready to hand out, one per push
  std::size_t queueHead_ = 0, queueSize_ = 0;
  StepSpanFilter span_;  // SignalConfig::featureSpan, after the queue
  int gaps_ = 0;
  int rejectedLong_ = 0;
  int splitSteps_ = 0;
};

}  // namespace stepfis::signal
