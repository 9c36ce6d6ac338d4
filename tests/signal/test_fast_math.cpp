// The chain's fast trigonometry against libm, and the attitude filter built on
// it against a reference run with libm's functions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "signal/attitude_filter.h"
#include "signal/fast_math.h"

using namespace stepfis::signal;

TEST(FastAtan2, MatchesLibmToTwoNanoradiansEverywhere) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng), x = u(rng);
    worst = std::max(worst, std::abs(fastAtan2(y, x) - std::atan2(y, x)));
  }
  // Axes, diagonals and the octant boundaries.
  for (double y : {-1.0, -0.5, 0.0, 0.5, 1.0})
    for (double x : {-1.0, -0.5, 0.5, 1.0}) worst = std::max(worst, std::abs(fastAtan2(y, x) - std::atan2(y, x)));
  EXPECT_LT(worst, 2e-9);
  EXPECT_EQ(fastAtan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(fastAtan2(0.0, -1.0), std::numbers::pi, 1e-15);
  EXPECT_NEAR(fastAtan2(1.0, 0.0), std::numbers::pi / 2.0, 1e-15);
  EXPECT_TRUE(std::isnan(fastAtan2(std::nan(""), 1.0)));
}

TEST(RotateSinCos, StaysOnTheUnitCircleAndOnTheAngle) {
  double s = std::sin(0.3), c = std::cos(0.3), a = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> step(-kRotateSinCosMaxStepRad, kRotateSinCosMaxStepRad);
  for (int i = 0; i < 1024; ++i) {
    const double d = step(rng);
    rotateSinCos(s, c, d);
    a += d;
  }
  EXPECT_NEAR(s, std::sin(a), 1e-13);
  EXPECT_NEAR(c, std::cos(a), 1e-13);
  EXPECT_NEAR(s * s + c * c, 1.0, 1e-13);
}

TEST(AttitudeFilterTrig, SinesFollowTheAnglesThroughTurnsAndWraps) {
  AttitudeFilter f(0.1, std::numbers::sqrt2 / 2.0);
  // A walker-like swing plus a fast roll through +-180 deg (the wrap).
  double worst = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double t = k / 100.0;
    const Vec3 accel{0.1 * std::sin(11.0 * t), 0.05 * std::cos(5.0 * t), 1.0 + 0.2 * std::sin(11.0 * t)};
    const Vec3 gyro{k > 3000 && k < 3300 ? 400.0 : 3.0 * std::sin(t), 20.0 * std::cos(5.0 * t), 0.0};
    const Attitude a = f.update(accel, gyro, 0.01);
    const double r = a.rollDeg * std::numbers::pi / 180.0, p = a.pitchDeg * std::numbers::pi / 180.0;
    worst = std::max({worst, std::abs(f.sinRoll() - std::sin(r)), std::abs(f.cosRoll() - std::cos(r)),
                      std::abs(f.sinPitch() - std::sin(p)), std::abs(f.cosPitch() - std::cos(p))});
  }
  EXPECT_LT(worst, 1e-12);
}
