#include "signal/step_pipeline.h"

#include "signal/stride_autocorrelation.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stepfis::signal {

namespace {

// How many steps of `rhythm` an interval of `duration` holds: rounded down
// from 0.7, not 0.5. The last interval of a walk runs on to the stop, about
// half a step longer than the steps it holds, and a slow step is longer than
// the rhythm, so the count errs towards fewer steps.
int stepsIn(double duration, double rhythm) noexcept {
  return static_cast<int>(std::floor(duration / rhythm + 0.3));
}

void requirePositive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string("signal config: ") + what + " must be positive");
}

StrideSearch strideSearch(double sampleRateHz, const SignalConfig& config) {
  requirePositive(sampleRateHz, "sample rate");  // before StrideAutocorrelation divides by it
  StrideSearch search;
  search.windowS = config.strideWindowS;
  return search;
}

}  // namespace

StepPipeline::StepPipeline(double sampleRateHz, const SensorCalibration& calibration, const Rotation& sensorToBody,
                           const SignalConfig& config)
    : config_(config),
      rate_(sampleRateHz),
      period_(1.0 / sampleRateHz),
      maxDt_(config.gapPeriods / sampleRateHz),
      corrector_(calibration, sensorToBody.m),  // the mounting folded into the calibration's matrix
      lowPass_(butterworthLowPass(config.accelCutoffHz, sampleRateHz)),
      attitude_(config.attitudeCrossoverHz, config.attitudeDamping),
      static_(config.staticThresholdG, config.staticHoldS, config.staticGyroThresholdDps),
      extrema_(config.extremumMinDeltaMps, config.extremumMinIntervalS),
      stride_(sampleRateHz, strideSearch(sampleRateHz, config)),
      span_(config.featureSpan) {
  strideOn_ = config.mergeStrideStepRatio > 0.0 || config.splitStrideStepRatio > 0.0;
  requirePositive(config.staticThresholdG, "staticThresholdG");
  requirePositive(config.velocityLeakTimeConstantS, "velocityLeakTimeConstantS");
  requirePositive(config.maxStepTimeS, "maxStepTimeS");
  requirePositive(config.strengthReferenceRateHz, "strengthReferenceRateHz");
  requirePositive(config.gapPeriods, "gapPeriods");
  if (config.staticHoldS < 0.0 || config.extremumMinDeltaMps < 0.0 || config.extremumMinIntervalS < 0.0)
    throw std::invalid_argument("signal config: hold time and extremum thresholds must not be negative");
  if (config.splitLongStepRatio < 0.0 || (config.splitLongStepRatio > 0.0 && config.splitLongStepRatio <= 1.0) ||
      config.maxStepsPerInterval < 1 || config.maxStepsPerInterval > 6)
    throw std::invalid_argument("signal config: splitLongStepRatio must be 0 (off) or above 1, maxStepsPerInterval 1..6");
  if (!(config.weakValleyMinSwingMps >= 0.0) || !std::isfinite(config.weakValleyMinSwingMps))
    throw std::invalid_argument("signal config: weakValleyMinSwingMps must not be negative");
  if (!(config.limpingAlternationRatio >= 1.0) || !std::isfinite(config.limpingAlternationRatio))
    throw std::invalid_argument("signal config: limpingAlternationRatio must be at least 1");
  if (!(config.mergeShortIntervalRatio >= 0.0 && config.mergeShortIntervalRatio < 1.0) ||
      !(config.mergeValleyDepthRatio >= 0.0 && config.mergeValleyDepthRatio <= 1.0) ||
      !(config.mergeStrideStepRatio >= 0.0 && config.mergeStrideStepRatio <= 1.0) ||
      !(config.splitStrideStepRatio >= 0.0 && config.splitStrideStepRatio <= 4.0) ||
      !(config.strideMinCoefficient >= 0.0 && config.strideMinCoefficient <= 1.0) ||
      !(config.strideWindowS >= 1.0 && config.strideWindowS <= 10.0))
    throw std::invalid_argument(
        "signal config: mergeShortIntervalRatio must be within 0..1 (0: off), mergeValleyDepthRatio, mergeStrideStepRatio "
        "and strideMinCoefficient within 0..1, splitStrideStepRatio within 0..4, strideWindowS within 1..10 s");
  if (!(config.maxSplitIntervalS >= 0.0 && config.maxSplitIntervalS <= 60.0))
    throw std::invalid_argument("signal config: maxSplitIntervalS must be within 0..60 s");
  // The longest interval and one more step: the first interval of a walk is
  // held until the next one closes, and its features are computed then.
  const double longest = std::max(config.maxStepTimeS, config.maxSplitIntervalS);
  const auto ringSize = std::bit_ceil(static_cast<std::uint64_t>(std::ceil((longest + config.maxStepTimeS) * sampleRateHz)) + 4U);
  ringDev_.assign(ringSize, 0.0);
  ringVert_.assign(ringSize, 0.0);
  ringVx_.assign(ringSize, 0.0);
  ringMask_ = ringSize - 1U;
}

void StepPipeline::reset() noexcept {
  stride_.reset();
  lowPass_.reset();
  attitude_.reset();
  static_.reset();
  extrema_.stop();
  lastValley_.reset();
  firstInterval_ = false;
  pending_.reset();
  short_.reset();
  wholeStepsS_ = {};
  recentIntervalsS_ = {};
  splitsInRow_ = 0;
  queueHead_ = queueSize_ = 0;
  span_.reset();
  index_ = 0;
  vx_ = 0.0;
  gaps_ = 0;
  rejectedLong_ = 0;
  splitSteps_ = 0;
}

void StepPipeline::restartSearch(double t, double vx) noexcept {
  // The search starts at a virtual valley: the first peak-valley pair after
  // the start of motion is the first step.
  extrema_.startAtValley(t, vx, index_);
  lastValley_ = VxExtremum{t, vx, false, index_};
  firstInterval_ = true;
  wholeStepsS_ = {};
  recentIntervalsS_ = {};
  splitsInRow_ = 0;
}

// Whether the last three strides each held a long interval followed by a short
// one (long >= limpingAlternationRatio x short): a limping gait, whose long step
// after a short one is one step, not two (SignalConfig::splitJudgedByBothFeet).
// Judged on the intervals as found, so a wrong split cannot hide the pattern.
bool StepPipeline::limpingAlternation() const noexcept {
  const auto& d = recentIntervalsS_;  // d[0] the last interval
  const double r = config_.limpingAlternationRatio;
  return d[5] > 0.0 && d[1] >= r * d[0] && d[3] >= r * d[2] && d[5] >= r * d[4];
}

// The rhythm a long interval is judged by (SignalConfig::splitJudgedByTwoSteps).
double StepPipeline::rhythmS() const noexcept {
  if (config_.splitJudgedByTwoSteps && wholeStepsS_[1] > 0.0) return 0.5 * (wholeStepsS_[0] + wholeStepsS_[1]);
  return lastStepS();
}

StepFeatures StepPipeline::features(const Interval& iv) const noexcept {
  StepFeatures f;
  f.tStart = iv.tStart;
  f.tEnd = iv.tEnd;
  f.frequencyHz = 1.0 / iv.duration();  // Eq. 6
  double sum = 0.0, vmax = ringVert_[iv.iStart & ringMask_], vmin = vmax;
  for (std::uint64_t k = iv.iStart; k < iv.iEnd; ++k) {
    sum += ringDev_[k & ringMask_];
    vmax = std::max(vmax, ringVert_[k & ringMask_]);
    vmin = std::min(vmin, ringVert_[k & ringMask_]);
  }
  f.strengthG = sum * config_.strengthReferenceRateHz / rate_;  // Eq. 7 at the reference rate
  f.verticalMaxG = vmax;
  f.verticalMinG = vmin;
  return f;
}

// The part of iv between two fractions of its duration, as a step (queued).
void StepPipeline::emitPart(const Interval& iv, double fromFrac, double toFrac, bool initiation) noexcept {
  const double n = static_cast<double>(iv.iEnd - iv.iStart);
  Interval part;
  part.tStart = iv.tStart + fromFrac * iv.duration();
  part.tEnd = iv.tStart + toFrac * iv.duration();
  part.iStart = iv.iStart + static_cast<std::uint64_t>(std::llround(fromFrac * n));
  part.iEnd = iv.iStart + static_cast<std::uint64_t>(std::llround(toFrac * n));
  if (part.iEnd <= part.iStart || !(part.duration() > 0.0) || index_ - part.iStart > ringMask_ ||
      queueSize_ == queue_.size()) {
    ++rejectedLong_;
    return;
  }
  queue_[(queueHead_ + queueSize_) % queue_.size()] = ReadyStep{features(part), initiation};
  ++queueSize_;
}

// The next ready step through the feature span (SignalConfig::featureSpan),
// which may hold it for one step.
std::optional<StepFeatures> StepPipeline::popReady(bool* initiation) noexcept {
  if (queueSize_ == 0) return std::nullopt;
  const ReadyStep& r = queue_[queueHead_];
  queueHead_ = (queueHead_ + 1) % queue_.size();
  --queueSize_;
  return span_.push(r.features, r.initiation, initiation);
}

std::optional<StepFeatures> StepPipeline::drain(bool* initiation) noexcept {
  releaseShort();
  flushPending();
  while (queueSize_ > 0)
    if (auto step = popReady(initiation)) return step;
  return span_.flush(initiation);
}

// Whether Vx, between the interval's two valleys, falls by at least
// weakValleyMinSwingMps from a high and then rises by as much again: a
// valley whose swing stayed under extremumMinDeltaMps (the step oscillation
// went on). Only run on an interval being split.
bool StepPipeline::hasWeakValley(const Interval& iv) const noexcept {
  const double delta = config_.weakValleyMinSwingMps;
  double high = ringVx_[iv.iStart & ringMask_], low = high;
  bool falling = false;
  for (std::uint64_t k = iv.iStart + 1; k < iv.iEnd; ++k) {
    const double v = ringVx_[k & ringMask_];
    if (!falling) {
      high = std::max(high, v);
      if (high - v >= delta) {
        falling = true;
        low = v;
      }
    } else {
      low = std::min(low, v);
      if (v - low >= delta) return true;
    }
  }
  return false;
}

void StepPipeline::emitSplit(const Interval& iv, int pieces) noexcept {
  splitSteps_ += pieces - 1;
  // Equal pieces, or pieces as long as the rhythm from the opening valley
  // and the rest, never less, in the last one: an interval that ends a walk
  // runs on to the stop, and that slow-down belongs to its last step. The
  // rhythm when forced (splitPiecesAtRhythm), or when Vx shows no weak
  // valley inside the interval (the oscillation stopped rather than faded).
  const bool atRhythm = config_.splitPiecesAtRhythm ||
                        (config_.splitAtRhythmWithoutWeakValley && lastStepS() * pieces < iv.duration() &&
                         !hasWeakValley(iv));
  const double rhythm = std::min(lastStepS() / iv.duration(), 1.0 / pieces);
  for (int k = 0; k < pieces; ++k) {
    if (atRhythm)
      emitPart(iv, k * rhythm, k + 1 == pieces ? 1.0 : (k + 1) * rhythm);
    else
      emitPart(iv, static_cast<double>(k) / pieces, static_cast<double>(k + 1) / pieces);
  }
}

// The held first interval of a walk, when no next interval will come (the
// wearer stopped, a gap): handed out as it is.
void StepPipeline::flushPending() noexcept {
  if (!pending_) return;
  const Interval first = *pending_;
  pending_.reset();
  emitPart(first, 0.0, 1.0);
}

// A valley-to-valley interval of acceptable length (SignalConfig::splitLongStepRatio).
void StepPipeline::onInterval(const Interval& iv) noexcept {
  const double ratio = config_.splitLongStepRatio;
  if (ratio <= 0.0) {
    emitPart(iv, 0.0, 1.0);
    return;
  }
  // Judged against the same foot's previous interval in a limping gait,
  // else against the last one-step interval.
  const bool limping = config_.splitJudgedByBothFeet && limpingAlternation();
  double judge = limping ? recentIntervalsS_[1] : rhythmS();
  // A weak valley inside (a lost valley's trace): the last step decides.
  if (!limping && config_.splitWeakValleyJudgedByLastStep && iv.duration() >= ratio * lastStepS() &&
      iv.duration() < ratio * judge && hasWeakValley(iv))
    judge = lastStepS();
  // A stale rhythm: when the intervals keep being split, each about as long
  // as the last, the rhythm they are judged by is the wrong one (a short
  // noise interval became the reference), not one valley lost after another.
  const bool stale = config_.splitRhythmRecovers && splitsInRow_ >= 3 && recentIntervalsS_[0] > 0.0 &&
                     iv.duration() < ratio * recentIntervalsS_[0] && recentIntervalsS_[0] < ratio * iv.duration();
  std::copy_backward(recentIntervalsS_.begin(), recentIntervalsS_.end() - 1, recentIntervalsS_.end());
  recentIntervalsS_[0] = iv.duration();
  // The rhythm a long interval is judged by: the last interval that was one
  // step (split pieces do not count, or one wrong split would cascade).
  const auto whole = [&](const Interval& one) {
    emitPart(one, 0.0, 1.0);
    std::copy_backward(wholeStepsS_.begin(), wholeStepsS_.end() - 1, wholeStepsS_.end());
    wholeStepsS_[0] = one.duration();
  };
  if (firstInterval_) {
    firstInterval_ = false;
    pending_ = iv;  // wait for the second step
    return;
  }
  if (pending_) {
    // Gait initiation: the first interval holds the initiation step and, at
    // its end, a step as long as this one.
    const Interval first = *pending_;
    pending_.reset();
    const double next = iv.duration();
    if (first.duration() >= ratio * next) {
      // m steps as long as the next one end it; the rest (at least half a
      // step) is the initiation step.
      const int m = std::clamp(stepsIn(first.duration(), next) - 1, 1, config_.maxStepsPerInterval - 1);
      splitSteps_ += m;
      const double piece = next / first.duration();
      double from = 0.0;
      for (int k = m; k >= 0; --k) {
        const double to = 1.0 - k * piece;
        emitPart(first, from, to, k == m);
        from = to;
      }
    } else {
      emitPart(first, 0.0, 1.0);
    }
    whole(iv);  // this interval is judged by its own length, not split
    return;
  }
  if (lastStepS() > 0.0 && iv.duration() >= ratio * judge && !stale && !oneStrideStep(iv)) {
    const int pieces = std::clamp(stepsIn(iv.duration(), lastStepS()), 2, config_.maxStepsPerInterval);
    emitSplit(iv, pieces);
    ++splitsInRow_;
    return;
  }
  splitsInRow_ = 0;
  whole(iv);
}

// A held short interval, when no next one will come (a stop, a pause, the end).
void StepPipeline::releaseShort() noexcept {
  if (!short_) return;
  const Interval held = *short_;
  short_.reset();
  onInterval(held);
}

// Whether a held short interval and the next are one step
// (SignalConfig::mergeShortIntervalRatio): together not long enough to be
// split, and the valley between them shallow against the pair's outer swings.
bool StepPipeline::oneStepWith(const Interval& held, const Interval& next) const noexcept {
  if (held.duration() + next.duration() >= config_.splitLongStepRatio * rhythmS()) return false;
  const auto peak = [&](const Interval& iv) {
    double p = ringVx_[iv.iStart & ringMask_];
    for (std::uint64_t k = iv.iStart; k <= iv.iEnd; ++k) p = std::max(p, ringVx_[k & ringMask_]);
    return p;
  };
  const double v0 = ringVx_[held.iStart & ringMask_], v1 = ringVx_[held.iEnd & ringMask_], v2 = ringVx_[next.iEnd & ringMask_];
  const double p1 = peak(held), p2 = peak(next);
  const double depth = std::min(p1 - v1, p2 - v1);
  const double swing = std::max(p1 - v0, p2 - v2);
  if (depth < config_.mergeValleyDepthRatio * swing) return true;
  return config_.mergeStrideStepRatio > 0.0 && shorterThanStrideSteps(held, next);
}

// Whether both intervals are shorter than mergeStrideStepRatio x half the
// stride the vertical acceleration's autocorrelation shows (when its peak is
// clear): a dip within one step of a slow gait, not two steps.
bool StepPipeline::shorterThanStrideSteps(const Interval& held, const Interval& next) const noexcept {
  const double step = strideStepS();
  const double limit = config_.mergeStrideStepRatio * step;
  return step > 0.0 && held.duration() < limit && next.duration() < limit;
}

// Half the stride of the vertical acceleration's autocorrelation when its
// peak is clear (SignalConfig::strideMinCoefficient), else 0.
double StepPipeline::strideStepS() const noexcept {
  const StrideEstimate e = stride_.estimate();
  return e.strideS > 0.0 && e.coefficient >= config_.strideMinCoefficient ? 0.5 * e.strideS : 0.0;
}

// An interval the split rules would split that the stride rhythm says is one
// step (SignalConfig::splitStrideStepRatio).
bool StepPipeline::oneStrideStep(const Interval& iv) const noexcept {
  if (config_.splitStrideStepRatio <= 0.0) return false;
  const double step = strideStepS();
  return step > 0.0 && iv.duration() < config_.splitStrideStepRatio * step;
}

// A valley-to-valley interval as found: merged with a held short one before
// it when the two are one step, held itself when short, else judged.
void StepPipeline::onValleyToValley(const Interval& iv) noexcept {
  if (short_) {
    const Interval held = *short_;
    short_.reset();
    if (oneStepWith(held, iv)) {
      onInterval(Interval{held.tStart, iv.tEnd, held.iStart, iv.iEnd});
      return;
    }
    onInterval(held);
  }
  if (config_.mergeShortIntervalRatio > 0.0 && config_.splitLongStepRatio > 0.0 && !firstInterval_ && !pending_ &&
      lastStepS() > 0.0 &&
      (iv.duration() < config_.mergeShortIntervalRatio * rhythmS() ||
       (config_.mergeStrideStepRatio > 0.0 && iv.duration() < config_.mergeStrideStepRatio * strideStepS()))) {
    short_ = iv;
    return;
  }
  onInterval(iv);
}

// The longest valley-to-valley interval that is still steps. With splitting
// on, an interval may hold several steps and last up to twice maxStepTimeS:
// the first of a walk (initiation and at least one more step), or one of at
// most maxStepsPerInterval previous steps (valleys lost in slow steps);
// longer is a pause.
inline double StepPipeline::intervalLimitS() const noexcept {
  double limit = config_.maxStepTimeS;
  if (config_.splitLongStepRatio > 0.0) {
    if (firstInterval_)
      limit = std::max(limit, config_.maxSplitIntervalS);
    else if (lastStepS() > 0.0)
      limit = std::max(limit, std::min(config_.maxSplitIntervalS, config_.maxStepsPerInterval * lastStepS()));
  }
  return limit;
}

// A confirmed valley closes the interval from the previous one: steps when it
// is short enough (and still in the ring), else a pause.
inline void StepPipeline::onValley(const VxExtremum& valley) noexcept {
  if (lastValley_) {
    const double stepTime = valley.t - lastValley_->t;
    const std::uint64_t n = valley.index - lastValley_->index;
    if (stepTime > intervalLimitS() || n == 0 || index_ - lastValley_->index > ringMask_) {
      ++rejectedLong_;
      // Not a step (a pause): what follows starts afresh.
      releaseShort();
      flushPending();
      firstInterval_ = false;
      wholeStepsS_ = {};
      recentIntervalsS_ = {};
    } else {
      onValleyToValley(Interval{lastValley_->t, valley.t, lastValley_->index, valley.index});
    }
  }
  lastValley_ = valley;
}

// Forward velocity, one sample on: the leaky integrator (see SignalConfig).
inline void StepPipeline::integrateVelocity(double forwardG, double dt) noexcept {
  // exp(-dt/tau) for this dt: recomputed when dt moves by more than 1e-4 of
  // itself; time-stamp jitter below that (every sample of a real recording)
  // takes the first-order correction exp(-(dt-dt0)/tau) ~ 1 - (dt-dt0)/tau,
  // off by < 1e-10 relative, instead of an exp call per sample.
  double leak = leak_;
  if (const double d = dt - leakDt_; std::abs(d) > 1e-4 * leakDt_) {
    leakDt_ = dt;
    leak_ = leak = std::exp(-dt / config_.velocityLeakTimeConstantS);
  } else {  // no branch on d == 0 (the jitter's pattern is random): then leak = leak_ exactly
    leak = leak_ * (1.0 - d / config_.velocityLeakTimeConstantS);
  }
  vx_ = leak * vx_ + forwardG * (kStandardGravity * dt);  // one multiply less on the chain to Vx
}

ChainOutput StepPipeline::push(const ImuSample& raw) noexcept {
  ChainOutput out;
  ChainSample& s = out.sample;
  s.t = raw.t;
  // Calibration (Eq. 1-3 inverted) and mounting in one 3x3 product per triad
  // (exact for an axis-aligned mounting: the same products in the same order).
  const ImuSample body = corrector_.correct(raw);
  s.accel = body.accel;
  s.gyro = body.gyro;

  double dt = period_;
  bool gap = false;
  if (index_ > 0) {
    dt = raw.t - tPrev_;
    if (!(dt > 0.0) || dt > maxDt_) {
      gap = true;
      ++gaps_;
      dt = period_;
    }
  }
  tPrev_ = raw.t;

  const Vec3& a = s.accelFiltered = lowPass_.filter(s.accel);
  s.svmG = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);  // Eq. 4
  const double svm2 = config_.staticUsesFilteredSvm
                          ? s.svmG * s.svmG
                          : s.accel[0] * s.accel[0] + s.accel[1] * s.accel[1] + s.accel[2] * s.accel[2];
  s.isStatic = static_.updateSquared(raw.t, svm2, s.gyro[0] * s.gyro[0] + s.gyro[1] * s.gyro[1] + s.gyro[2] * s.gyro[2]);
  const Attitude att = attitude_.update(a, s.gyro, dt);
  s.rollDeg = att.rollDeg;
  s.pitchDeg = att.pitchDeg;

  // Level frame: f_level = Ry(pitch) Rx(roll) f_body.
  const double sr = attitude_.sinRoll(), cr = attitude_.cosRoll();
  const double sp = attitude_.sinPitch(), cp = attitude_.cosPitch();
  const double yz = sr * a[1] + cr * a[2];
  const double forwardG = cp * a[0] + sp * yz;
  s.forwardAccelMps2 = forwardG * kStandardGravity;
  s.verticalAccelG = -sp * a[0] + cp * yz - 1.0;

  // Forward velocity: leaky integrator, reset when static (see SignalConfig).
  const bool hold = gap || (s.isStatic && config_.resetVelocityWhenStatic);
  if (hold) {
    vx_ = 0.0;
    extrema_.stop();
    lastValley_.reset();
    releaseShort();
    flushPending();
  } else {
    integrateVelocity(forwardG, dt);
  }
  s.vxMps = vx_;

  ringDev_[index_ & ringMask_] = std::abs(s.svmG - 1.0);
  ringVert_[index_ & ringMask_] = s.verticalAccelG;
  ringVx_[index_ & ringMask_] = vx_;
  if (strideOn_) stride_.push(s.verticalAccelG);

  if (!hold && !s.isStatic) {
    if (!extrema_.active()) {
      restartSearch(raw.t, vx_);
    } else if (auto e = extrema_.update(raw.t, vx_, index_)) {
      out.extremum = e;
      if (!e->isPeak) onValley(*e);
    }
  }
  out.step = popReady(&out.stepIsInitiation);
  ++index_;
  return out;
}

}  // namespace stepfis::signal
