#pragma once
// Applying the sensor error model of Eq. 1-3, y = K T u + b, both ways:
// correct() recovers u = T^-1 K^-1 (y - b) from a raw output (what the chain
// does every sample), distort() makes y from u (simulation and tests).

#include "signal/imu_sample.h"
#include "signal/sensor_calibration.h"

namespace stepfis::signal {

// Row-major 3x3.
using Mat3 = std::array<double, 9>;

// K T of Eq. 2-3 for a triad (angles in degrees in the struct, radians in T).
[[nodiscard]] Mat3 scaleTimesNonorthogonality(const TriadCalibration& c) noexcept;

// y = K T u + b (Eq. 1).
[[nodiscard]] Vec3 distort(const TriadCalibration& c, const Vec3& u) noexcept;

// The inverse model with (K T)^-1 precomputed: two operations per axis per sample.
class TriadCorrector {
 public:
  TriadCorrector() = default;  // identity
  explicit TriadCorrector(const TriadCalibration& c);
  // The inverse model followed by a rotation (row-major; body = rotation * u):
  // one 3x3 product per sample for both.
  TriadCorrector(const TriadCalibration& c, const Mat3& rotation);
  [[nodiscard]] Vec3 correct(const Vec3& y) const noexcept {
    const Vec3 d{y[0] - bias_[0], y[1] - bias_[1], y[2] - bias_[2]};
    return {inv_[0] * d[0] + inv_[1] * d[1] + inv_[2] * d[2], inv_[3] * d[0] + inv_[4] * d[1] + inv_[5] * d[2],
            inv_[6] * d[0] + inv_[7] * d[1] + inv_[8] * d[2]};
  }
  [[nodiscard]] const Mat3& inverse() const noexcept { return inv_; }

 private:
  Mat3 inv_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 bias_{};
};

// Both triads of a sensor module.
struct SensorCorrector {
  SensorCorrector() = default;
  explicit SensorCorrector(const SensorCalibration& c) : accel(c.accel), gyro(c.gyro) {}
  SensorCorrector(const SensorCalibration& c, const Mat3& rotation) : accel(c.accel, rotation), gyro(c.gyro, rotation) {}
  [[nodiscard]] ImuSample correct(const ImuSample& raw) const noexcept {
    return {raw.t, accel.correct(raw.accel), gyro.correct(raw.gyro)};
  }
  TriadCorrector accel;
  TriadCorrector gyro;
};

}  // namespace stepfis::signal
