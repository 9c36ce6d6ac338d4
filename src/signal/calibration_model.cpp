#include "signal/calibration_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stepfis::signal {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

Mat3 scaleTimesNonorthogonality(const TriadCalibration& c) noexcept {
  const double ax = c.nonorthogonalDeg[0] * kDegToRad;
  const double ay = c.nonorthogonalDeg[1] * kDegToRad;
  const double az = c.nonorthogonalDeg[2] * kDegToRad;
  // T = [1 0 0; az 1 0; -ay ax 1] (Eq. 3); K = diag(scale) (Eq. 2) scales the rows.
  const Vec3& k = c.scale;
  return {k[0], 0.0, 0.0, k[1] * az, k[1], 0.0, -k[2] * ay, k[2] * ax, k[2]};
}

Vec3 distort(const TriadCalibration& c, const Vec3& u) noexcept {
  const Mat3 m = scaleTimesNonorthogonality(c);
  return {m[0] * u[0] + c.bias[0], m[3] * u[0] + m[4] * u[1] + c.bias[1],
          m[6] * u[0] + m[7] * u[1] + m[8] * u[2] + c.bias[2]};
}

TriadCorrector::TriadCorrector(const TriadCalibration& c) : bias_(c.bias) {
  const Mat3 m = scaleTimesNonorthogonality(c);
  if (!(m[0] != 0.0 && m[4] != 0.0 && m[8] != 0.0) || !std::isfinite(m[0] * m[4] * m[8]))
    throw std::invalid_argument("sensor calibration: scale factors must be finite and non-zero");
  // Lower-triangular inverse by forward substitution.
  const double i00 = 1.0 / m[0];
  const double i11 = 1.0 / m[4];
  const double i22 = 1.0 / m[8];
  const double i10 = -m[3] * i00 * i11;
  const double i21 = -m[7] * i11 * i22;
  const double i20 = -(m[6] * i00 + m[7] * i10) * i22;
  inv_ = {i00, 0.0, 0.0, i10, i11, 0.0, i20, i21, i22};
}

TriadCorrector::TriadCorrector(const TriadCalibration& c, const Mat3& r) : TriadCorrector(c) {
  const Mat3 k = inv_;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inv_[3 * i + j] = r[3 * i] * k[j] + r[3 * i + 1] * k[3 + j] + r[3 * i + 2] * k[6 + j];
}

}  // namespace stepfis::signal
