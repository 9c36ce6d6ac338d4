#include "pdr/pdr_tracker.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace stepfis::pdr {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[320];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}
}  // namespace

PdrTracker::PdrTracker(double sampleRateHz, StepLengthModel model, const signal::SensorCalibration& calibration,
                       const signal::Rotation& sensorToBody, const signal::SignalConfig& signalConfig, const PdrConfig& config)
    : pipeline_(sampleRateHz, calibration, sensorToBody, signalConfig),
      model_(std::move(model)),
      config_(config),
      rate_(sampleRateHz),
      biasEstimator_(sampleRateHz, config.minStaticS, config.staticTrimS),
      heading_(config.gapPeriods / sampleRateHz) {
  if (config.initialHeadingSteps < 1) throw std::invalid_argument("pdr config: initialHeadingSteps must be at least 1");
  if (config.gyroRangeDps && !(*config.gyroRangeDps > 0.0)) throw std::invalid_argument("pdr config: gyroRangeDps must be positive");
  if (config.flatRunSamples < 2) throw std::invalid_argument("pdr config: flatRunSamples must be at least 2");
  // Room for the longest step, plus the time it takes the chain to confirm its
  // closing valley; the chain holds a walk's first step until the second one
  // closes (SignalConfig::splitLongStepRatio), hence two of them.
  const double span = 2.0 * signalConfig.maxStepTimeS + 2.0;
  const auto size = std::bit_ceil(static_cast<std::uint64_t>(std::ceil(span * sampleRateHz)) + 4U);
  recent_.assign(size, Recent{});
  recentMask_ = size - 1U;
}

bool PdrTracker::detectSaturation(const signal::ImuSample& raw) noexcept {
  bool sat = false;
  for (std::size_t i = 0; i < 3; ++i) {
    const double v = raw.gyro[i];
    if (config_.gyroRangeDps && std::abs(v) >= *config_.gyroRangeDps * 0.995) sat = true;
    if (index_ > 0 && v == lastRaw_[i] && std::abs(v) >= config_.flatRunMinDps) {
      ++flatRun_[i];
    } else {
      flatRun_[i] = 1;
    }
    if (flatRun_[i] >= config_.flatRunSamples) sat = true;
    lastRaw_[i] = v;
  }
  if (sat) {
    if (saturated_ == 0) firstSaturationT_ = raw.t;
    ++saturated_;
  }
  return sat;
}

PdrOutput PdrTracker::push(const signal::ImuSample& raw) {
  PdrOutput out;
  out.chain = pipeline_.push(raw);
  const signal::ChainSample& s = out.chain.sample;
  out.gyroSaturated = detectSaturation(raw);

  // The bias: from the last quiet standing of minStaticS that ends before the
  // first step; the heading starts from 0 where that standing ends.
  if (!walkStarted_ && biasEstimator_.update(s.t, s.isStatic, s.gyro)) {
    bias_ = biasEstimator_.bias();
    biasSource_ = BiasSource::StaticStart;
    heading_.resetTo(0.0);
  }
  const signal::Vec3 w{s.gyro[0] - bias_.biasDps[0], s.gyro[1] - bias_.biasDps[1], s.gyro[2] - bias_.biasDps[2]};
  const double h = heading_.update(s.t, headingRateDps(w, s.rollDeg, s.pitchDeg));  // Eq. 8
  recent_[index_ & recentMask_] = Recent{s.t, h, out.gyroSaturated};
  out.headingDeg = h - h0_;

  if (out.chain.step) {
    if (!walkStarted_) {
      walkStarted_ = true;
      if (biasSource_ != BiasSource::StaticStart) biasSource_ = BiasSource::Assumed;
    }
    out.step = makeStep(*out.chain.step, index_);
    if (!initialised_ && static_cast<int>(track_.size()) >= config_.initialHeadingSteps) {
      initialiseHeading(config_.initialHeadingSteps);
      out.step = track_.back();
      out.realigned = true;
    }
  }
  ++index_;
  return out;
}

PdrStep PdrTracker::makeStep(const signal::StepFeatures& f, std::uint64_t newest) {
  PdrStep st;
  st.features = f;
  // Mean heading over the step (the pelvic yaw swing averages out over it).
  double sum = 0.0;
  std::uint64_t n = 0;
  for (std::uint64_t back = 0; back <= recentMask_ && back <= newest; ++back) {
    const Recent& r = recent_[(newest - back) & recentMask_];
    if (r.t < f.tStart) break;
    if (r.t <= f.tEnd) {
      sum += r.headingDeg;
      ++n;
      st.gyroSaturated = st.gyroSaturated || r.saturated;
    }
  }
  st.headingDeg = (n > 0 ? sum / static_cast<double>(n) : recent_[newest & recentMask_].headingDeg) - h0_;
  if (st.gyroSaturated) ++saturatedSteps_;
  const double len = model_.lengthCm(f);
  st.lengthCm = std::isfinite(len) ? len : 0.0;
  distance_ += st.lengthCm / 100.0;
  x_ += st.lengthCm / 100.0 * std::cos(st.headingDeg * kRad);
  y_ += st.lengthCm / 100.0 * std::sin(st.headingDeg * kRad);
  st.x = x_;
  st.y = y_;
  track_.push_back(st);
  return st;
}

void PdrTracker::initialiseHeading(int steps) {
  const auto n = static_cast<std::size_t>(std::min<int>(steps, static_cast<int>(track_.size())));
  if (n == 0) return;
  double sum = 0.0, lo = track_[0].headingDeg, hi = lo;
  for (std::size_t k = 0; k < n; ++k) {
    sum += track_[k].headingDeg;
    lo = std::min(lo, track_[k].headingDeg);
    hi = std::max(hi, track_[k].headingDeg);
  }
  h0_ = sum / static_cast<double>(n);
  h0Range_ = hi - lo;
  h0Steps_ = static_cast<int>(n);
  initialised_ = true;
  // Re-express the provisional steps in the final frame.
  x_ = y_ = 0.0;
  for (PdrStep& st : track_) {
    st.headingDeg -= h0_;
    x_ += st.lengthCm / 100.0 * std::cos(st.headingDeg * kRad);
    y_ += st.lengthCm / 100.0 * std::sin(st.headingDeg * kRad);
    st.x = x_;
    st.y = y_;
  }
}

void PdrTracker::finish() {
  // A stream that ends while walking: the steps the chain still holds (a first
  // step waiting for its second, split steps not yet handed out).
  if (index_ > 0) {
    while (const auto f = pipeline_.drain()) {
      if (!walkStarted_) {
        walkStarted_ = true;
        if (biasSource_ != BiasSource::StaticStart) biasSource_ = BiasSource::Assumed;
      }
      makeStep(*f, index_ - 1U);
    }
  }
  if (!initialised_ && !track_.empty()) initialiseHeading(static_cast<int>(track_.size()));
}

std::vector<std::string> PdrTracker::warnings() const {
  std::vector<std::string> w;
  if (biasSource_ == BiasSource::Assumed)
    w.push_back(format("no quiet standing of at least %.1f s before the walk (longest static run %.2f s): the gyro bias could not "
                       "be estimated; assumed no bias beyond the calibration's (residual 0 deg/s), so heading drift is not removed",
                       config_.minStaticS, biasEstimator_.longestStaticS()));
  if (saturated_ > 0)
    w.push_back(format("gyro saturated in %.0f samples (first at t = %.2f s), %.0f step(s) flagged: the heading change "
                       "during them is too small in magnitude and every position after them is unreliable",
                       static_cast<double>(saturated_), firstSaturationT_, static_cast<double>(saturatedSteps_)) +
                (saturatedSteps_ > 0 ? "" : " (none during a step)"));
  if (initialised_ && h0Range_ > config_.straightRangeDeg)
    w.push_back(format("the walk does not start straight: the first %.0f steps' headings span %.1f deg (more than %.1f deg); "
                       "the initial heading (their mean) is uncertain by about that much",
                       h0Steps_, h0Range_, config_.straightRangeDeg));
  if (initialised_ && h0Steps_ < config_.initialHeadingSteps)
    w.push_back(format("only %.0f step(s): the initial heading is the mean of %.0f step(s), not %.0f", h0Steps_, h0Steps_,
                       config_.initialHeadingSteps));
  if (heading_.gapCount() > 0)
    w.push_back(format("the heading was not integrated across %.0f time gap(s) (%.3f s in all): any turn in them is missing",
                       heading_.gapCount(), heading_.gapSeconds()));
  if (model_.outOfRangeSteps() > 0)
    w.push_back(format("%.0f step(s) outside the model's input ranges (input clamped or no rule fired): their lengths are the "
                       "model's edge or fallback values",
                       model_.outOfRangeSteps()));
  return w;
}

}  // namespace stepfis::pdr
