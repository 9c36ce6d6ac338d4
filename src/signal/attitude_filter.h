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
// with respect to the local level frame, degrees.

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
  [[nodiscard]] double rollRateBiasDps() const noexcept { return biasRoll_; }
  [[nodiscard]] double pitchRateBiasDps() const noexcept { return biasPitch_; }

 private:
  double kp_ = 0.0, ki_ = 0.0;  // 1/s, 1/s^2
  Attitude att_;
  double biasRoll_ = 0.0, biasPitch_ = 0.0;
  double sr_ = 0.0, cr_ = 1.0, sp_ = 0.0, cp_ = 1.0;
  bool primed_ = false;
  unsigned sinceExactTrig_ = 0;  // updates since the last exact sin/cos
  void updateTrig() noexcept;
  void advanceTrig(double dRollRad, double dPitchRad, bool pitchClamped) noexcept;
};

}  // namespace stepfis::signal
