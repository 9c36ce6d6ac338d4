// The per-sample fast path of the chain's front end against plain reference
// code: fastAtan2SqrtX against libm, the complementary filter (radians,
// Estrin polynomials, rearranged update) against a textbook implementation in
// degrees with libm's atan2/sin/cos, and the calibration with the mounting
// folded in against calibration followed by the rotation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "signal/attitude_filter.h"
#include "signal/calibration_model.h"
#include "signal/fast_math.h"
#include "signal/mounting.h"

using namespace stepfis::signal;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Section 3.4's second-order complementary filter written the direct way:
// degrees, libm, the equations in the order the header states them.
struct ReferenceFilter {
  double kp, ki;
  double roll = 0.0, pitch = 0.0, biasRoll = 0.0, biasPitch = 0.0;
  bool primed = false;
  ReferenceFilter(double crossoverHz, double damping) {
    const double w = 2.0 * std::numbers::pi * crossoverHz;
    kp = 2.0 * damping * w;
    ki = w * w;
  }
  static double wrap(double a) { return a > 180.0 ? a - 360.0 : (a < -180.0 ? a + 360.0 : a); }
  void update(const Vec3& a, const Vec3& g, double dt) {
    const double mRoll = std::atan2(a[1], a[2]) * kDeg;
    const double mPitch = std::atan2(-a[0], std::sqrt(a[1] * a[1] + a[2] * a[2])) * kDeg;
    if (!primed) {
      roll = mRoll;
      pitch = mPitch;
      primed = true;
      return;
    }
    const double r = roll / kDeg, p = pitch / kDeg;
    const double rollRate = g[0] + (g[1] * std::sin(r) + g[2] * std::cos(r)) * (std::sin(p) / std::max(std::cos(p), 1e-3));
    const double pitchRate = g[1] * std::cos(r) - g[2] * std::sin(r);
    const double eRoll = wrap(mRoll - roll), ePitch = mPitch - pitch;
    biasRoll += ki * eRoll * dt;
    biasPitch += ki * ePitch * dt;
    roll = wrap(roll + (rollRate + kp * eRoll + biasRoll) * dt);
    pitch = std::clamp(pitch + (pitchRate + kp * ePitch + biasPitch) * dt, -90.0, 90.0);
  }
};

}  // namespace

TEST(FastAtan2SqrtX, MatchesLibmToTwoNanoradians) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng), x = u(rng), x2 = x * x;
    worst = std::max(worst, std::abs(fastAtan2SqrtX(y, x2) - std::atan2(y, std::sqrt(x2))));
  }
  for (double y : {-1.0, -0.5, 0.0, 0.5, 1.0})
    for (double x2 : {0.25, 1.0, 4.0}) worst = std::max(worst, std::abs(fastAtan2SqrtX(y, x2) - std::atan2(y, std::sqrt(x2))));
  EXPECT_LT(worst, 2e-9);
  EXPECT_EQ(fastAtan2SqrtX(0.0, 0.0), 0.0);
  EXPECT_NEAR(fastAtan2SqrtX(1.0, 0.0), std::numbers::pi / 2.0, 1e-15);
  EXPECT_NEAR(fastAtan2SqrtX(-1.0, 0.0), -std::numbers::pi / 2.0, 1e-15);
  EXPECT_TRUE(std::isnan(fastAtan2SqrtX(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(fastAtan2SqrtX(1.0, std::nan(""))));
}

TEST(FastAtan2, SignComesFromYWithoutABranchOnIt) {
  // copysign: the sign of y, also for the quadrants left of the y axis.
  EXPECT_NEAR(fastAtan2(-1e-3, 1.0), std::atan2(-1e-3, 1.0), 2e-9);
  EXPECT_NEAR(fastAtan2(-1e-3, -1.0), std::atan2(-1e-3, -1.0), 1e-9);
  EXPECT_NEAR(fastAtan2(1e-3, -1.0), std::atan2(1e-3, -1.0), 1e-9);
  EXPECT_EQ(fastAtan2(-0.0, 1.0), 0.0);  // -0 == 0
}

// Runs both filters over n samples of accel(k), gyro(k) with time-stamp
// jitter; the worst angle and bias differences, and how often the reference
// sat at the +-90 deg pitch clamp.
struct Comparison {
  double worstAngleDeg = 0.0, worstBiasDps = 0.0;
  int clampedSamples = 0;
};
template <typename Accel, typename Gyro>
Comparison compareFilters(int n, Accel accel, Gyro gyro) {
  AttitudeFilter fast(0.1, std::numbers::sqrt2 / 2.0);
  ReferenceFilter ref(0.1, std::numbers::sqrt2 / 2.0);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> jitter(-2e-5, 2e-5);
  Comparison c;
  for (int k = 0; k < n; ++k) {
    const Vec3 a = accel(k), g = gyro(k);
    const double dt = 0.01 + jitter(rng);
    const Attitude out = fast.update(a, g, dt);
    ref.update(a, g, dt);
    if (std::abs(ref.pitch) >= 90.0) ++c.clampedSamples;
    c.worstAngleDeg = std::max({c.worstAngleDeg, std::abs(ReferenceFilter::wrap(out.rollDeg - ref.roll)),
                                std::abs(out.pitchDeg - ref.pitch)});
    c.worstBiasDps = std::max({c.worstBiasDps, std::abs(fast.rollRateBiasDps() - ref.biasRoll),
                               std::abs(fast.pitchRateBiasDps() - ref.biasPitch)});
  }
  return c;
}

// fastAtan2's 1.8e-9 rad (1e-7 deg) is the only approximation that does not
// round away; the filter passes it at a gain of about 1.
TEST(AttitudeFilterFastPath, FollowsTheTextbookFilterThroughAWalkAndTheRollWrap) {
  std::mt19937 rng(31);
  std::normal_distribution<double> noise(0.0, 0.01);
  // A walker-like swing, gyro biases, and a fast roll through +-180 deg.
  const auto accel = [&](int k) {
    const double t = k / 100.0;
    return Vec3{0.1 * std::sin(11.0 * t) + noise(rng), 0.05 * std::cos(5.0 * t) + noise(rng),
                1.0 + 0.2 * std::sin(11.0 * t) + noise(rng)};
  };
  const auto gyro = [](int k) {
    const double t = k / 100.0;
    return Vec3{(k > 3000 && k < 3300 ? 400.0 : 3.0 * std::sin(t)) + 0.7, 20.0 * std::cos(5.0 * t) - 0.4, 1.5};
  };
  const Comparison c = compareFilters(8000, accel, gyro);
  EXPECT_LT(c.worstAngleDeg, 1e-7);
  EXPECT_LT(c.worstBiasDps, 1e-7);
}

TEST(AttitudeFilterFastPath, FollowsTheTextbookFilterIntoThePitchClamp) {
  // Pitch driven past +90 deg by the gyro and pulled back by the
  // accelerometer. Roll stays 0 (no lateral signal): at the clamp the Euler
  // kinematics are singular (tan 90 deg), and any roll signal there is
  // amplified a thousandfold in both filters alike.
  const auto accel = [](int k) { return Vec3{-0.2 * std::sin(k / 50.0), 0.0, 1.0}; };
  const auto gyro = [](int k) { return Vec3{0.0, k > 500 && k < 700 ? 900.0 : 2.0, 0.0}; };
  const Comparison c = compareFilters(3000, accel, gyro);
  EXPECT_GT(c.clampedSamples, 0) << "the run should reach the pitch clamp";
  EXPECT_LT(c.worstAngleDeg, 1e-7);
  EXPECT_LT(c.worstBiasDps, 1e-7);
}

TEST(CalibrationWithMounting, EqualsCalibrationThenRotation) {
  TriadCalibration c;
  c.scale = {0.9968, 0.9991, 1.0025};
  c.bias = {0.05, 0.0006, 0.0019};
  c.nonorthogonalDeg = {-0.02, 0.0004, -0.05};
  const TriadCorrector plain(c);
  const Rotation axisAligned = parseSensorToBody("+z,-y,+x");
  const double a = 0.3, b = -0.2;  // a general rotation: Rz(a) Rx(b)
  const Rotation general = Rotation::fromRows({std::cos(a), -std::sin(a) * std::cos(b), std::sin(a) * std::sin(b)},
                                              {std::sin(a), std::cos(a) * std::cos(b), -std::cos(a) * std::sin(b)},
                                              {0.0, std::sin(b), std::cos(b)});
  const TriadCorrector foldedAxis(c, axisAligned.m), foldedGeneral(c, general.m);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worstGeneral = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 y{u(rng), u(rng), u(rng)};
    const Vec3 twoSteps = axisAligned.apply(plain.correct(y)), oneStep = foldedAxis.correct(y);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(oneStep[k], twoSteps[k]);  // the same products: bit-identical
    const Vec3 g2 = general.apply(plain.correct(y)), g1 = foldedGeneral.correct(y);
    for (int k = 0; k < 3; ++k) worstGeneral = std::max(worstGeneral, std::abs(g1[k] - g2[k]));
  }
  EXPECT_LT(worstGeneral, 1e-14);
}
