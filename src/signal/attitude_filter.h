#pragma once
// Roll and pitch by a second-order complementary filter (section 3.4):
// the accelerometer's angles through a low-pass and the gyro's integrated
// Euler rates through a high-pass, both with the crossover frequency w.
// Second order: a proportional and an integral correction,
//   e = angle_acc - angle,  bias += w^2 e dt,  angle += (rate + 2 zeta w e + bias) dt,
// so the accelerometer path is (2 zeta w s + w^2)/(s^2 + 2 zeta w s + w^2),
// the gyro path s^2/(...), and a constant gyro bias is learned (no
// steady-state tilt error), which a first-order filter cannot do.
// Angles: Z-Y-X Euler angles of the body frame (x forward, y left, z up)
// with respect to the local level frame, degrees (the state is kept in
// radians: no unit conversion on the per-sample dependency chain).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "signal/fast_math.h"
#include "signal/imu_sample.h"

namespace stepfis::signal {

struct Attitude {
  double rollDeg = 0.0;
  double pitchDeg = 0.0;
};

// Roll and pitch of a specific force alone (valid at rest): roll =
// atan2(ay, az), pitch = atan2(-ax, sqrt(ay^2 + az^2)).
[[nodiscard]] Attitude attitudeFromAccel(const Vec3& accelG) noexcept;

class AttitudeFilter {
 public:
  AttitudeFilter() = default;
  AttitudeFilter(double crossoverHz, double damping);

  // accel in g (body frame, low-passed), gyro in deg/s (body frame), dt in s.
  // The first call initialises from the accelerometer.
  Attitude update(const Vec3& accelG, const Vec3& gyroDps, double dt) noexcept;
  void reset() noexcept { primed_ = false; }
  [[nodiscard]] const Attitude& attitude() const noexcept { return att_; }
  // Sines and cosines of the current roll and pitch (computed once per update;
  // the next update's Euler kinematics and the caller's level frame reuse them).
  [[nodiscard]] double sinRoll() const noexcept { return sr_; }
  [[nodiscard]] double cosRoll() const noexcept { return cr_; }
  [[nodiscard]] double sinPitch() const noexcept { return sp_; }
  [[nodiscard]] double cosPitch() const noexcept { return cp_; }
  // The learned gyro bias on the Euler rates, deg/s.
  [[nodiscard]] double rollRateBiasDps() const noexcept;
  [[nodiscard]] double pitchRateBiasDps() const noexcept;

 private:
  double kp_ = 0.0, ki_ = 0.0;  // 1/s, 1/s^2
  Attitude att_;                // degrees, as handed out
  // The state in radians (the per-sample path has no unit conversion on its
  // dependency chain): angles, rad, and the learned rate biases, rad/s.
  double roll_ = 0.0, pitch_ = 0.0;
  double biasRoll_ = 0.0, biasPitch_ = 0.0;
  double sr_ = 0.0, cr_ = 1.0, sp_ = 0.0, cp_ = 1.0;
  bool primed_ = false;
  unsigned sinceExactTrig_ = 0;  // updates since the last exact sin/cos
  void updateTrig() noexcept;
  void advanceTrig(double dRollRad, double dPitchRad, bool pitchClamped) noexcept;
};

namespace detail {
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kPi = std::numbers::pi;
[[nodiscard]] inline double wrapPi(double a) noexcept {
  if (a > kPi) return a - 2.0 * kPi;
  if (a < -kPi) return a + 2.0 * kPi;
  return a;
}
}  // namespace detail

// Small per-sample angle steps: rotate the stored sines and cosines (no libm
// call); large steps, a clamped pitch, and every 1024th update (rounding
// drift) take the exact path.
inline void AttitudeFilter::advanceTrig(double dRollRad, double dPitchRad, bool pitchClamped) noexcept {
  if (pitchClamped || ++sinceExactTrig_ >= 1024U || !(std::abs(dRollRad) <= kRotateSinCosMaxStepRad) ||
      !(std::abs(dPitchRad) <= kRotateSinCosMaxStepRad)) {
    updateTrig();
    return;
  }
  rotateSinCos(sr_, cr_, dRollRad);
  rotateSinCos(sp_, cp_, dPitchRad);
}

// Inline (the chain's hot path, one call per sample): the call and the round
// trip of its arguments through memory were measurable (3-5 %).
inline Attitude AttitudeFilter::update(const Vec3& accelG, const Vec3& gyroDps, double dt) noexcept {
  // The accelerometer's angles as attitudeFromAccel, with the fast atan2 (per sample).
  const double measRoll = fastAtan2(accelG[1], accelG[2]);
  const double measPitch = fastAtan2SqrtX(-accelG[0], accelG[1] * accelG[1] + accelG[2] * accelG[2]);
  if (!primed_) {
    roll_ = measRoll;
    pitch_ = measPitch;
    biasRoll_ = biasPitch_ = 0.0;
    primed_ = true;
    updateTrig();
    att_ = {roll_ * detail::kRadToDeg, pitch_ * detail::kRadToDeg};
    return att_;
  }
  // Z-Y-X Euler kinematics: roll' = p + (q sin r + r cos r) tan p, pitch' = q cos r - r sin r.
  const double sr = sr_, cr = cr_, sp = sp_;
  const double cp = std::max(cp_, 1e-3);
  const double gx = gyroDps[0] * detail::kDegToRad, gy = gyroDps[1] * detail::kDegToRad,
               gz = gyroDps[2] * detail::kDegToRad;
  const double rollRate = gx + (gy * sr + gz * cr) * (sp / cp);
  const double pitchRate = gy * cr - gz * sr;

  // e = meas - angle, bias += ki e dt, angle += (rate + kp e + bias) dt, with
  // the new bias: the step is dt (rate + old bias) + dt (kp + ki dt) e. The
  // part that does not wait for this sample's accelerometer angle is summed
  // first, so the angle is one multiply-add away from the step.
  const double gain = dt * (kp_ + ki_ * dt);
  const double eRoll = detail::wrapPi(measRoll - roll_);
  const double ePitch = measPitch - pitch_;
  const double dRoll = dt * (rollRate + biasRoll_) + gain * eRoll;
  const double dPitchFree = dt * (pitchRate + biasPitch_) - gain * pitch_;
  double dPitch = dPitchFree + gain * measPitch;
  biasRoll_ += ki_ * dt * eRoll;
  biasPitch_ += ki_ * dt * ePitch;
  const double pitchUnclamped = pitch_ + dPitch;
  constexpr double kHalfPi = detail::kPi / 2.0;
  const bool clamped = !(std::abs(pitchUnclamped) <= kHalfPi);  // NaN too: the exact path
  if (clamped) {
    const double pitch = std::clamp(pitchUnclamped, -kHalfPi, kHalfPi);
    dPitch = pitch - pitch_;
    pitch_ = pitch;
  } else {
    pitch_ = pitchUnclamped;
  }
  roll_ = detail::wrapPi(roll_ + dRoll);  // sin/cos do not see the 2 pi wrap
  advanceTrig(dRoll, dPitch, clamped);
  att_ = {roll_ * detail::kRadToDeg, pitch_ * detail::kRadToDeg};
  return att_;
}

}  // namespace stepfis::signal
