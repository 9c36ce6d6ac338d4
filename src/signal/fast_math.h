#pragma once
// Trigonometry for the per-sample chain, where libm's atan2 and sincos were
// 40 % of the time (perf on bench_signal). Both are accurate far below the
// signal's own noise (an accelerometer angle is good to ~0.05 deg):
//  - fastAtan2: odd polynomial of degree 19 for atan on [0, 1] (least-squares
//    fit at Chebyshev nodes, made with Octave for this project), octant
//    reduction; max error 1.8e-9 rad (1.0e-7 deg), checked in test_fast_math.
//  - rotateSinCos: sin/cos of a + d from those of a by the angle-addition
//    formulas with Taylor series of sin d and cos d to d^7 / d^8 (error below
//    1e-16 for |d| <= 0.1 rad, the caller falls back to std::sin/cos beyond).

#include <cmath>
#include <numbers>

namespace stepfis::signal {

// atan2(y, x) in radians, (-pi, pi]; atan2(0, 0) = 0 like std::atan2(+0, +0).
[[nodiscard]] inline double fastAtan2(double y, double x) noexcept {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = ax > ay ? ax : ay;
  if (!(hi > 0.0)) return hi == 0.0 ? 0.0 : std::atan2(y, x);  // zero vector, or NaN through libm
  const double lo = ax > ay ? ay : ax;
  const double z = lo / hi, s = z * z;
  double p = -0.0017437011305229903;
  p = p * s + 0.010680719386711389;
  p = p * s - 0.030717508793097922;
  p = p * s + 0.057463557735357301;
  p = p * s - 0.083720639412934089;
  p = p * s + 0.10940198962753782;
  p = p * s - 0.14261573679806236;
  p = p * s + 0.19998230640327019;
  p = p * s - 0.33333282295509781;
  p = p * s + 0.9999999975460202;
  double a = z * p;
  if (ay > ax) a = std::numbers::pi / 2.0 - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

// Largest step rotateSinCos takes; beyond it the caller recomputes exactly.
inline constexpr double kRotateSinCosMaxStepRad = 0.1;

// (s, c) = (sin a, cos a) -> (sin(a + d), cos(a + d)) for |d| <= kRotateSinCosMaxStepRad.
inline void rotateSinCos(double& s, double& c, double d) noexcept {
  const double d2 = d * d;
  // Horner forms of d - d^3/3! + d^5/5! - d^7/7! and 1 - d^2/2! + ... + d^8/8!
  // (reciprocals as constants: a division per term would cost more than libm).
  constexpr double k6 = 1.0 / 6.0, k20 = 1.0 / 20.0, k42 = 1.0 / 42.0;
  constexpr double k12 = 1.0 / 12.0, k30 = 1.0 / 30.0, k56 = 1.0 / 56.0;
  const double sd = d * (1.0 - d2 * k6 * (1.0 - d2 * k20 * (1.0 - d2 * k42)));
  const double cd = 1.0 - d2 * 0.5 * (1.0 - d2 * k12 * (1.0 - d2 * k30 * (1.0 - d2 * k56)));
  const double sn = s * cd + c * sd;
  c = c * cd - s * sd;
  s = sn;
}

}  // namespace stepfis::signal
