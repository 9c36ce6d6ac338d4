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
// The chain is bound by the latency of one sample's dependency chain (accel ->
// angle -> sines -> level-frame acceleration -> Vx), not by the number of
// operations, so the polynomials are evaluated by Estrin's scheme (products of
// s^2, s^4, s^8 side by side) rather than Horner's (one long serial chain).

#include <cmath>
#include <numbers>

namespace stepfis::signal {

namespace detail {
// atan(z) / z as a polynomial in s = z^2, for 0 <= z <= 1 (Estrin's scheme:
// a dependency chain of 5 multiply-adds instead of Horner's 10).
[[nodiscard]] inline double atanOverZ(double s) noexcept {
  constexpr double c0 = 0.9999999975460202, c1 = -0.33333282295509781, c2 = 0.19998230640327019,
                   c3 = -0.14261573679806236, c4 = 0.10940198962753782, c5 = -0.083720639412934089,
                   c6 = 0.057463557735357301, c7 = -0.030717508793097922, c8 = 0.010680719386711389,
                   c9 = -0.0017437011305229903;
  const double s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const double q0 = c0 + c1 * s, q1 = c2 + c3 * s, q2 = c4 + c5 * s, q3 = c6 + c7 * s, q4 = c8 + c9 * s;
  return ((q0 + q1 * s2) + q4 * s8) + (q2 + q3 * s2) * s4;
}
}  // namespace detail

// atan2(y, x) in radians, [-pi, pi], the sign of y's like std::atan2's (y = -0
// gives -0 or -pi); atan2(+-0, 0) = 0.
[[nodiscard]] inline double fastAtan2(double y, double x) noexcept {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = ax > ay ? ax : ay;
  if (!(hi > 0.0)) return hi == 0.0 ? 0.0 : std::atan2(y, x);  // zero vector, or NaN through libm
  const double lo = ax > ay ? ay : ax;
  const double z = lo / hi;
  double a = z * detail::atanOverZ(z * z);
  if (ay > ax) a = std::numbers::pi / 2.0 - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return std::copysign(a, y);  // no branch on the sign (the lateral axis's sign flips at random)
}

// atan2(y, sqrt(x2)) for x2 >= 0, in radians, [-pi/2, pi/2] (a pitch from the
// squared norm of the other two axes). Same polynomial as fastAtan2, but the
// division comes first and the square root runs beside the polynomial instead
// of before the division: one sqrt-then-divide shorter on the chain.
[[nodiscard]] inline double fastAtan2SqrtX(double y, double x2) noexcept {
  const double y2 = y * y;
  const double hi = y2 > x2 ? y2 : x2;
  if (!(hi > 0.0)) return hi == 0.0 ? 0.0 : std::atan2(y, std::sqrt(x2));  // zero vector, or NaN through libm
  const double lo = y2 > x2 ? x2 : y2;
  const double s = lo / hi;
  double a = std::sqrt(s) * detail::atanOverZ(s);
  if (y2 > x2) a = std::numbers::pi / 2.0 - a;
  return std::copysign(a, y);
}

// Largest step rotateSinCos takes; beyond it the caller recomputes exactly.
inline constexpr double kRotateSinCosMaxStepRad = 0.1;

// (s, c) = (sin a, cos a) -> (sin(a + d), cos(a + d)) for |d| <= kRotateSinCosMaxStepRad.
inline void rotateSinCos(double& s, double& c, double d) noexcept {
  // d - d^3/3! + d^5/5! - d^7/7! and 1 - d^2/2! + ... + d^8/8!, Estrin's
  // scheme in d^2 and d^4 (reciprocals as constants: a division per term
  // would cost more than libm).
  constexpr double k6 = 1.0 / 6.0, k120 = 1.0 / 120.0, k5040 = 1.0 / 5040.0;
  constexpr double k24 = 1.0 / 24.0, k720 = 1.0 / 720.0, k40320 = 1.0 / 40320.0;
  const double d2 = d * d, d4 = d2 * d2;
  const double sd = d * ((1.0 - d2 * k6) + d4 * (k120 - d2 * k5040));
  const double cd = (1.0 - d2 * 0.5) + d4 * ((k24 - d2 * k720) + d4 * k40320);
  const double sn = s * cd + c * sd;
  c = c * cd - s * sd;
  s = sn;
}

}  // namespace stepfis::signal
