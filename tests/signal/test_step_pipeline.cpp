// The streaming chain on synthetic signals with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "signal/butterworth.h"
#include "signal/attitude_filter.h"
#include "signal/extremum_detector.h"
#include "signal/static_detector.h"
#include "signal/step_pipeline.h"
#include "signal/stride_autocorrelation.h"

using namespace stepfis::signal;
constexpr double kPi = std::numbers::pi;

namespace {

// Steady-state gain of the low-pass for a sine of frequency f: the output's
// projection on sine and cosine over the last 10 s of a 20 s run (whole cycles).
double gainAt(double f, double fs) {
  LowPass3 lp(butterworthLowPass(5.0, fs));
  const int n = static_cast<int>(std::round(20.0 * fs));
  double ps = 0.0, pc = 0.0;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const double ph = 2 * kPi * f * k / fs;
    const double y = lp.filter({std::sin(ph), 0, 0})[0];
    if (k >= n / 2) {
      ps += y * std::sin(ph);
      pc += y * std::cos(ph);
      ++m;
    }
  }
  return 2.0 / m * std::hypot(ps, pc);
}

// A synthetic walker in the body frame: quiet standing, then `steps` steps at
// `cadence` Hz (forward velocity oscillating by +-dv about a mean, vertical
// acceleration +-av g), then quiet standing.
std::vector<ImuSample> walk(double fs, int steps, double cadence, double dv = 0.1, double av = 0.3, double quietS = 3.0,
                            unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noiseA(0.0, 0.003), noiseG(0.0, 0.3);
  std::vector<ImuSample> out;
  const double walkS = steps / cadence;
  const double total = 2 * quietS + walkS;
  for (int k = 0; k < static_cast<int>(total * fs); ++k) {
    const double t = k / fs;
    const double tw = t - quietS;
    double ax = 0.0, az = 1.0;
    if (tw >= 0.0 && tw < walkS) {
      const double w = 2 * kPi * cadence;
      ax = dv * w * std::cos(w * tw) / kStandardGravity;  // d/dt of dv sin(w t), in g
      az = 1.0 + av * std::sin(w * tw);
    }
    out.push_back({t, {ax + noiseA(rng), noiseA(rng), az + noiseA(rng)}, {noiseG(rng), noiseG(rng), noiseG(rng)}});
  }
  return out;
}

// The index of the longest step (the first of equal ones).
std::size_t longestStep(const std::vector<StepFeatures>& steps) {
  std::size_t longest = 0;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i].tEnd - steps[i].tStart > steps[longest].tEnd - steps[longest].tStart) longest = i;
  return longest;
}

std::vector<StepFeatures> run(const std::vector<ImuSample>& samples, double fs, const SignalConfig& cfg = {}) {
  StepPipeline p(fs, {}, Rotation::identity(), cfg);
  std::vector<StepFeatures> steps;
  for (const auto& s : samples)
    if (auto o = p.push(s); o.step) steps.push_back(*o.step);
  return steps;
}

}  // namespace

TEST(Butterworth, UnitDcGainAndMinus3dBAtCutoffForAnyRate) {
  for (double fs : {50.0, 100.0, 200.0, 1000.0}) {
    EXPECT_NEAR(gainAt(0.2, fs), 1.0, 1e-3) << fs;
    EXPECT_NEAR(gainAt(5.0, fs), std::sqrt(0.5), 0.01) << fs;  // pre-warped: exact at the cutoff
    EXPECT_LT(gainAt(20.0, fs), 0.07) << fs;                    // -40 dB/decade
  }
  EXPECT_THROW((void)butterworthLowPass(5.0, 10.0), std::invalid_argument);
}

TEST(Butterworth, StartsAtTheFirstSampleWithoutRinging) {
  LowPass3 lp(butterworthLowPass(5.0, 100.0));
  for (int k = 0; k < 50; ++k) EXPECT_NEAR(lp.filter({0.0, 0.0, 1.0})[2], 1.0, 1e-12);
}

TEST(AttitudeFilter, ConvergesToTiltAndLearnsAGyroBias) {
  const double roll = 10.0 * kPi / 180.0, pitch = -20.0 * kPi / 180.0;
  const Vec3 f{-std::sin(pitch), std::cos(pitch) * std::sin(roll), std::cos(pitch) * std::cos(roll)};
  AttitudeFilter cf(0.1, std::sqrt(0.5));
  (void)cf.update({0, 0, 1}, {0, 0, 0}, 0.01);  // starts level
  Attitude a;
  for (int k = 0; k < 6000; ++k) a = cf.update(f, {2.0, -1.5, 0.0}, 0.01);  // 60 s with a 2 deg/s bias
  EXPECT_NEAR(a.rollDeg, 10.0, 0.05);
  EXPECT_NEAR(a.pitchDeg, -20.0, 0.05);
  // The integral term cancels the bias as it appears on the Euler rates:
  // roll' = p + q sin(roll) tan(pitch), pitch' = q cos(roll) (r = 0).
  EXPECT_NEAR(cf.rollRateBiasDps(), -(2.0 - 1.5 * std::sin(roll) * std::tan(pitch)), 0.01);
  EXPECT_NEAR(cf.pitchRateBiasDps(), 1.5 * std::cos(roll), 0.01);
}

TEST(AttitudeFilter, FollowsFastRotationByTheGyro) {
  AttitudeFilter cf(0.1, std::sqrt(0.5));
  (void)cf.update({0, 0, 1}, {0, 0, 0}, 0.01);
  Attitude a;
  // Roll at 150 deg/s for 0.2 s while the accelerometer still says level
  // (a disturbed accelerometer): far above 0.1 Hz the gyro path dominates.
  for (int k = 0; k < 20; ++k) a = cf.update({0, 0, 1}, {150.0, 0, 0}, 0.01);
  EXPECT_GT(a.rollDeg, 27.0);
  EXPECT_LT(a.rollDeg, 30.0);
}

TEST(StaticDetector, HoldsTheMovingFlag) {
  StaticDetector d(0.1, 1.0);
  EXPECT_TRUE(d.update(0.0, 1.0));   // starts static
  EXPECT_FALSE(d.update(0.1, 1.2));  // |SVM - 1| > 0.1: moving
  EXPECT_FALSE(d.update(0.9, 1.0));  // still within the hold
  EXPECT_TRUE(d.update(1.1, 1.0));   // 1 s quiet: static
  StaticDetector g(0.1, 1.0, 15.0);
  (void)g.update(0.0, 1.0, 0.0);
  EXPECT_FALSE(g.update(0.1, 1.0, 20.0 * 20.0));  // turning at 20 deg/s is not static
}

TEST(ExtremumDetector, NeedsBothThresholds) {
  ExtremumDetector d(0.05, 0.15);
  d.startAtValley(0.0, 0.0, 0);
  // Ripples of 0.04 m/s peak to peak never make an extremum.
  int found = 0;
  for (int k = 1; k < 100; ++k)
    if (d.update(k * 0.01, 0.02 * std::sin(k * 0.5), static_cast<std::uint64_t>(k))) ++found;
  EXPECT_EQ(found, 0);
  // A 0.2 m/s swing 0.1 s after the start is too early, then accepted once 0.15 s have passed.
  ExtremumDetector e(0.05, 0.15);
  e.startAtValley(0.0, 0.0, 0);
  EXPECT_FALSE(e.update(0.05, 0.2, 1));
  EXPECT_FALSE(e.update(0.10, 0.0, 2));  // fell by 0.2, but only 0.10 s since the start
  const auto p = e.update(0.16, 0.0, 3);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->isPeak);
  EXPECT_DOUBLE_EQ(p->t, 0.05);
}

TEST(StepPipeline, CountsSyntheticStepsWithTheirFrequency) {
  for (double cadence : {1.0, 1.8, 2.5}) {
    const auto steps = run(walk(100.0, 30, cadence), 100.0);
    EXPECT_LE(std::abs(static_cast<int>(steps.size()) - 30), 1) << cadence << " Hz: " << steps.size();
    ASSERT_GT(steps.size(), 10U);
    for (std::size_t i = 2; i + 2 < steps.size(); ++i) {
      EXPECT_NEAR(steps[i].frequencyHz, cadence, 0.03 * cadence) << i;  // Eq. 6
      // Eq. 5's range: the vertical acceleration swings +-0.3 g (less the low-pass' loss).
      EXPECT_NEAR(steps[i].verticalMaxG - steps[i].verticalMinG, 0.6, 0.05) << i;
    }
  }
}

TEST(StepPipeline, StrengthIsExpressedAtTheReferenceRate) {
  // Eq. 7 sums per sample; at 200 Hz twice the samples, so the 100 Hz
  // reference scaling must make the two agree.
  const auto a = run(walk(100.0, 20, 1.6), 100.0);
  const auto b = run(walk(200.0, 20, 1.6), 200.0);
  ASSERT_GT(a.size(), 10U);
  ASSERT_GT(b.size(), 10U);
  const double sa = a[8].strengthG, sb = b[8].strengthG;
  // |0.3 sin| summed over one step at 100 Hz: 0.3 * (2/pi) * 100 / 1.6 = 11.9 g.
  EXPECT_NEAR(sa, 0.3 * 2.0 / kPi * 100.0 / 1.6, 1.0);
  EXPECT_NEAR(sa, sb, 0.03 * sa);
}

TEST(StepPipeline, NoStepsWhileStandingAndVelocityResets) {
  const auto quiet = walk(100.0, 0, 1.0, 0.1, 0.3, 10.0);
  StepPipeline p(100.0);
  int steps = 0;
  ChainOutput last;
  for (const auto& s : quiet) {
    last = p.push(s);
    if (last.step) ++steps;
  }
  EXPECT_EQ(steps, 0);
  EXPECT_TRUE(last.sample.isStatic);
  EXPECT_EQ(last.sample.vxMps, 0.0);
}

TEST(StepPipeline, AppliesCalibrationAndMounting) {
  // The same walk seen by a sensor mounted "+z,-y,+x" (body x = sensor z,
  // body z = sensor x) with a biased, scaled accelerometer.
  SensorCalibration cal;
  cal.accel.scale = {1.02, 0.98, 1.01};
  cal.accel.bias = {0.03, -0.02, 0.01};
  const Rotation mount = Rotation::fromRows({0, 0, 1}, {0, -1, 0}, {1, 0, 0});
  auto body = walk(100.0, 20, 1.5);
  std::vector<ImuSample> raw;
  for (auto s : body) {
    const Vec3 sensorA{s.accel[2], -s.accel[1], s.accel[0]};  // sensor = mount^T body
    s.accel = distort(cal.accel, sensorA);
    s.gyro = {s.gyro[2], -s.gyro[1], s.gyro[0]};
    raw.push_back(s);
  }
  StepPipeline p(100.0, cal, mount);
  int steps = 0;
  double maxErr = 0.0;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const auto o = p.push(raw[k]);
    for (int i = 0; i < 3; ++i) maxErr = std::max(maxErr, std::abs(o.sample.accel[i] - body[k].accel[i]));
    if (o.step) ++steps;
  }
  EXPECT_LT(maxErr, 1e-12);
  EXPECT_LE(std::abs(steps - 20), 1);
}

TEST(StepPipeline, RestartsAfterAGap) {
  auto s = walk(100.0, 20, 1.5);
  for (std::size_t k = s.size() / 2; k < s.size(); ++k) s[k].t += 2.0;  // a 2 s hole mid-walk
  StepPipeline p(100.0);
  for (const auto& x : s) (void)p.push(x);
  EXPECT_EQ(p.gapCount(), 1);
}

namespace {

// A walk whose forward velocity is v(t) = ramp(t) + dv sin(w t): steps at
// `cadence`, with the oscillation held at a peak (muteAt, walk time, must be
// one) for muteWidth (an interval that lost its valley; width 0: none), and
// an optional initiation
// of `leadS` before the oscillation in which the wearer moves (vertical
// acceleration) and speeds up without a valley.
std::vector<ImuSample> walkWithGaps(double fs, int steps, double cadence, double muteAt, double muteWidth,
                                    double leadS = 0.0, double muteDipMps = 0.0) {
  const double quietS = 3.0, dv = 0.15, av = 0.3, w = 2 * kPi * cadence;
  const double walkS = steps / cadence;
  std::vector<ImuSample> out;
  const auto velocity = [&](double t) {
    const double tl = t - quietS;  // time since the start of motion
    if (tl < 0.0) return 0.0;
    const double ramp = tl < leadS ? 0.3 * 0.5 * (1.0 - std::cos(kPi * tl / leadS)) : 0.3;
    const double tw = tl - leadS;
    if (tw < 0.0 || tw >= walkS) return ramp;
    // The oscillation holds still at its peak for muteWidth from muteAt (no
    // jump in velocity or acceleration), so that valley-to-valley interval
    // lasts one step plus muteWidth.
    double phaseT = tw;
    // muteDipMps: a smooth dip of the velocity while it holds (a weak valley).
    double dip = 0.0;
    if (muteWidth > 0.0 && tw > muteAt) {
      if (tw < muteAt + muteWidth) {
        phaseT = muteAt;
        dip = muteDipMps * 0.5 * (1.0 - std::cos(2.0 * kPi * (tw - muteAt) / muteWidth));
      } else {
        phaseT = tw - muteWidth;
      }
    }
    return ramp + dv * std::sin(w * phaseT) - dip;
  };
  const double total = 2 * quietS + leadS + walkS;
  for (int k = 0; k < static_cast<int>(total * fs); ++k) {
    const double t = k / fs, tl = t - quietS;
    const double ax = (velocity(t + 0.5 / fs) - velocity(t - 0.5 / fs)) * fs / kStandardGravity;
    const bool moving = tl >= 0.0 && tl < leadS + walkS;
    const double az = moving ? 1.0 + av * std::sin(w * (tl - leadS)) : 1.0;
    out.push_back({t, {ax, 0.0, az}, {0.0, 0.0, 0.0}});
  }
  return out;
}

}  // namespace

TEST(StepPipeline, SplitsAnIntervalThatLostAValley) {
  // 30 steps at 1.5 Hz; Vx holds at the peak at 9.5 s (walk time) for one
  // step: one valley-to-valley interval of two steps, 1.33 s.
  const auto s = walkWithGaps(100.0, 30, 1.5, 9.5, 1.0 / 1.5);
  SignalConfig paper;
  paper.splitLongStepRatio = 0.0;
  const auto plain = run(s, 100.0, paper);
  const auto split = run(s, 100.0);
  ASSERT_GT(plain.size(), 20U);
  EXPECT_EQ(split.size(), plain.size() + 1) << "the paper's chain: " << plain.size();
  const std::size_t longest = longestStep(plain);
  const double t = plain[longest].tEnd - plain[longest].tStart;
  EXPECT_NEAR(t, 2.0 / 1.5, 0.1);
  // In time order and contiguous: two equal halves tile the long interval,
  // with features from their own samples.
  for (std::size_t i = 1; i < split.size(); ++i) EXPECT_NEAR(split[i].tStart, split[i - 1].tEnd, 1e-9) << i;
  for (std::size_t i = longest; i < longest + 2; ++i) {
    EXPECT_NEAR(split[i].tEnd - split[i].tStart, t / 2.0, 1e-9) << i;
    EXPECT_GT(split[i].strengthG, 0.0) << i;
  }
  EXPECT_NEAR(split[longest].tStart, plain[longest].tStart, 1e-9);
  EXPECT_NEAR(split[longest + 1].tEnd, plain[longest].tEnd, 1e-9);
}

TEST(StepPipeline, ALongIntervalKeepsTheRhythmAndItsLastPieceTakesTheRest) {
  // Vx holds at its peak for 1.2 steps: an interval of 2.2 steps, split into
  // floor(2.2 + 0.3) = 2. With SignalConfig::splitPiecesAtRhythm the first
  // piece is one step and the second 1.2 steps (where a walk's end would put
  // its slow-down); equal pieces give 1.1 and 1.1. The default
  // (splitAtRhythmWithoutWeakValley) finds no dip of Vx inside the interval
  // and keeps the rhythm too.
  const auto s = walkWithGaps(100.0, 30, 1.5, 9.5, 1.2 / 1.5);
  SignalConfig paper;
  paper.splitLongStepRatio = 0.0;
  SignalConfig atRhythm;
  atRhythm.splitPiecesAtRhythm = true;
  SignalConfig equal;
  equal.splitAtRhythmWithoutWeakValley = false;
  const auto plain = run(s, 100.0, paper);
  const auto split = run(s, 100.0, atRhythm);
  const auto halves = run(s, 100.0, equal);
  const auto byDefault = run(s, 100.0);
  ASSERT_EQ(split.size(), plain.size() + 1);
  ASSERT_EQ(halves.size(), split.size());
  ASSERT_EQ(byDefault.size(), split.size());
  for (std::size_t i = 0; i < split.size(); ++i) {
    EXPECT_EQ(byDefault[i].tEnd, split[i].tEnd) << i;
    EXPECT_EQ(byDefault[i].strengthG, split[i].strengthG) << i;
  }
  const std::size_t longest = longestStep(plain);
  ASSERT_GT(longest, 0U);
  const double t = plain[longest].tEnd - plain[longest].tStart;
  EXPECT_NEAR(t, 2.2 / 1.5, 0.05);
  const double rhythm = split[longest - 1].tEnd - split[longest - 1].tStart;
  EXPECT_NEAR(rhythm, 1.0 / 1.5, 0.03);
  EXPECT_NEAR(split[longest].tEnd - split[longest].tStart, rhythm, 1e-9);
  EXPECT_NEAR(split[longest + 1].tEnd - split[longest + 1].tStart, t - rhythm, 1e-9);
  EXPECT_NEAR(halves[longest].tEnd - halves[longest].tStart, t / 2.0, 1e-9);
  EXPECT_NEAR(split[longest + 1].tEnd, plain[longest].tEnd, 1e-9);

  // 1.6 steps, still split in two: the last piece would be shorter than the
  // rhythm, so the pieces are equal with the rhythm option too.
  const auto s16 = walkWithGaps(100.0, 30, 1.5, 9.5, 0.6 / 1.5);
  const auto plain16 = run(s16, 100.0, paper);
  const auto split16 = run(s16, 100.0, atRhythm);
  ASSERT_EQ(split16.size(), plain16.size() + 1);
  const std::size_t l16 = longestStep(plain16);
  const double t16 = plain16[l16].tEnd - plain16[l16].tStart;
  EXPECT_NEAR(t16, 1.6 / 1.5, 0.05);
  for (std::size_t i = l16; i < l16 + 2; ++i) EXPECT_NEAR(split16[i].tEnd - split16[i].tStart, t16 / 2.0, 1e-9) << i;
}

TEST(StepPipeline, ALongIntervalWithAWeakValleyIsSplitEqually) {
  // The same 2.2-step interval, but Vx dips while it holds: the true velocity
  // falls by 0.07 m/s and rises again, which leaves a dip of Vx too small for
  // the extremum detector (0.05 m/s each way; no extra valley: the paper's
  // chain still sees one long interval) but above weakValleyMinSwingMps. The
  // oscillation went on, so the default splits it into equal pieces.
  const auto s = walkWithGaps(100.0, 30, 1.5, 9.5, 1.2 / 1.5, 0.0, 0.07);
  SignalConfig paper;
  paper.splitLongStepRatio = 0.0;
  SignalConfig atRhythm;
  atRhythm.splitPiecesAtRhythm = true;
  const auto plain = run(s, 100.0, paper);
  const auto split = run(s, 100.0);
  const auto forced = run(s, 100.0, atRhythm);
  ASSERT_EQ(split.size(), plain.size() + 1);
  ASSERT_EQ(forced.size(), split.size());
  const std::size_t longest = longestStep(plain);
  const double t = plain[longest].tEnd - plain[longest].tStart;
  EXPECT_NEAR(t, 2.2 / 1.5, 0.05);
  for (std::size_t i = longest; i < longest + 2; ++i) EXPECT_NEAR(split[i].tEnd - split[i].tStart, t / 2.0, 1e-9) << i;
  // Forced rhythm pieces differ here: the weak valley is what decided.
  EXPECT_LT(forced[longest].tEnd - forced[longest].tStart, t / 2.0 - 0.03);

  // A threshold above the dip's size: no weak valley, the rhythm again.
  SignalConfig coarse;
  coarse.weakValleyMinSwingMps = 0.2;
  const auto rhythmAgain = run(s, 100.0, coarse);
  ASSERT_EQ(rhythmAgain.size(), forced.size());
  EXPECT_EQ(rhythmAgain[longest].tEnd, forced[longest].tEnd);
}

TEST(StepPipeline, CountsTheInitiationStepOfAWalkFromStanding) {
  // 1 s of initiation (moving, speeding up, no valley) before 20 steps at
  // 1.5 Hz: the first interval lasts 1 s + 3/4 step, about 2.4 steps of the
  // rhythm after it, and ends in steps as long as the next one.
  const auto s = walkWithGaps(100.0, 20, 1.5, 0.0, 0.0, 1.0);
  SignalConfig paper;
  paper.splitLongStepRatio = 0.0;
  const auto plain = run(s, 100.0, paper);
  const auto split = run(s, 100.0);
  ASSERT_GT(plain.size(), 10U);
  EXPECT_GT(plain[0].tEnd - plain[0].tStart, 1.5 / 1.5);  // one long first interval
  EXPECT_EQ(split.size(), plain.size() + 1);
  EXPECT_NEAR(split[0].tStart, plain[0].tStart, 1e-9);
  EXPECT_NEAR(split[1].tEnd, plain[0].tEnd, 1e-9);
  EXPECT_NEAR(split[1].tEnd - split[1].tStart, split[2].tEnd - split[2].tStart, 1e-9);  // as long as the next
  for (std::size_t i = 1; i < split.size(); ++i) EXPECT_NEAR(split[i].tStart, split[i - 1].tEnd, 1e-9) << i;
}

TEST(StepPipeline, RefusesABadSplitConfiguration) {
  SignalConfig c;
  c.splitLongStepRatio = 0.8;
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.splitLongStepRatio = 1.5;
  c.maxStepsPerInterval = 0;
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.maxStepsPerInterval = 4;
  c.weakValleyMinSwingMps = -0.01;
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.weakValleyMinSwingMps = 0.02;
  c.mergeShortIntervalRatio = 1.0;  // every interval would be held
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.mergeShortIntervalRatio = 0.8;
  c.mergeValleyDepthRatio = -0.1;
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.mergeValleyDepthRatio = 0.3;
  c.mergeStrideStepRatio = 1.2;  // every interval of a regular gait would be held
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.mergeStrideStepRatio = 0.8;
  c.strideMinCoefficient = 1.5;
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.strideMinCoefficient = 0.35;
  c.strideWindowS = 0.0;
  EXPECT_THROW(StepPipeline(100.0, {}, Rotation::identity(), c), std::invalid_argument);
  c.strideWindowS = 4.0;
  EXPECT_NO_THROW(StepPipeline(100.0, {}, Rotation::identity(), c));
}

TEST(StepPipeline, MarksTheInitiationStepAndDrainsWhatItHolds) {
  // The walk ends without standing still; drain() hands out whatever the
  // chain still holds (nothing here) and never an initiation step twice.
  auto s = walkWithGaps(100.0, 20, 1.5, 0.0, 0.0, 1.0);
  s.resize(static_cast<std::size_t>((3.0 + 1.0 + 20 / 1.5) * 100.0));  // cut at the end of the walk
  StepPipeline p(100.0);
  std::vector<StepFeatures> steps;
  std::vector<std::size_t> initiation;
  for (const auto& x : s)
    if (const auto o = p.push(x); o.step) {
      if (o.stepIsInitiation) initiation.push_back(steps.size());
      steps.push_back(*o.step);
    }
  bool init = false;
  while (const auto f = p.drain(&init)) {
    EXPECT_FALSE(init);
    steps.push_back(*f);
  }
  ASSERT_EQ(initiation.size(), 1U);
  EXPECT_EQ(initiation[0], 0U);  // the first step of the walk, and only that one
  EXPECT_GE(steps.size(), 19U);
  EXPECT_FALSE(p.drain().has_value());
  // Cut after the first valley of the oscillation (4.5 s) but before the
  // second closes an interval: the first interval is held, then drained.
  StepPipeline q(100.0);
  int seen = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(4.9 * 100.0); ++k) seen += q.push(s[k]).step ? 1 : 0;
  int drained = 0;
  while (q.drain()) ++drained;
  EXPECT_EQ(seen, 0);
  EXPECT_EQ(drained, 1);
}

TEST(StepPipeline, TheFeatureSpanKeepsEveryStepAndItsTimes) {
  // Steps out of the centred stride come one step later, the last at drain();
  // the count and the valley times are those of the per-step chain.
  const auto samples = walk(100.0, 24, 1.7);
  const auto all = [&](StepFeatureSpan span) {
    SignalConfig cfg;
    cfg.featureSpan = span;
    StepPipeline p(100.0, {}, Rotation::identity(), cfg);
    std::vector<StepFeatures> steps;
    for (const auto& x : samples)
      if (auto o = p.push(x); o.step) steps.push_back(*o.step);
    while (const auto f = p.drain()) steps.push_back(*f);
    return steps;
  };
  const auto plain = all(StepFeatureSpan::Step);
  ASSERT_GT(plain.size(), 20U);
  for (StepFeatureSpan span : {StepFeatureSpan::PreviousPair, StepFeatureSpan::CentredStride}) {
    const auto spanned = all(span);
    ASSERT_EQ(spanned.size(), plain.size()) << stepFeatureSpanName(span);
    for (std::size_t i = 0; i < plain.size(); ++i) {
      EXPECT_EQ(spanned[i].tStart, plain[i].tStart) << i;
      EXPECT_EQ(spanned[i].tEnd, plain[i].tEnd) << i;
      if (i >= 2 && i + 2 < plain.size()) {
        EXPECT_NEAR(spanned[i].frequencyHz, 1.7, 0.03 * 1.7) << i;
      }
    }
  }
}

TEST(StrideAutocorrelation, FindsTheStrideOfAnAsymmetricGait) {
  // Steps of 0.6 and 0.5 s alternating (stride 1.1 s), the second foot's
  // vertical swing half as large: the stride, not the step, is the peak.
  StrideAutocorrelation acf(100.0);
  EXPECT_EQ(acf.estimate().strideS, 0.0);  // nothing before a window and the longest lag
  for (int k = 0; k < 1200; ++k) {
    const double phase = std::fmod(k / 100.0, 1.1);
    const bool first = phase < 0.6;
    const double local = first ? phase / 0.6 : (phase - 0.6) / 0.5;
    acf.push((first ? 0.3 : 0.15) * std::sin(2.0 * std::numbers::pi * local));
  }
  const StrideEstimate e = acf.estimate();
  EXPECT_NEAR(e.strideS, 1.1, 0.041);  // one lag at 25 Hz
  EXPECT_GT(e.coefficient, 0.8);
}

TEST(StrideAutocorrelation, NoClearStrideInNoise) {
  StrideAutocorrelation acf(100.0);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int k = 0; k < 1500; ++k) acf.push(noise(rng));
  EXPECT_LT(acf.estimate().coefficient, 0.35);  // below SignalConfig::strideMinCoefficient
}
