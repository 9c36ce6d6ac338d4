#include "signal/attitude_filter.h"

#include "signal/fast_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stepfis::signal {

namespace {
constexpr double kDeg = detail::kRadToDeg;
}  // namespace

Attitude attitudeFromAccel(const Vec3& a) noexcept {
  return {std::atan2(a[1], a[2]) * kDeg, std::atan2(-a[0], std::sqrt(a[1] * a[1] + a[2] * a[2])) * kDeg};
}

AttitudeFilter::AttitudeFilter(double crossoverHz, double damping) {
  if (!(crossoverHz > 0.0) || !(damping > 0.0))
    throw std::invalid_argument("attitude filter: crossover and damping must be positive");
  const double w = 2.0 * std::numbers::pi * crossoverHz;
  kp_ = 2.0 * damping * w;
  ki_ = w * w;
}

double AttitudeFilter::rollRateBiasDps() const noexcept { return biasRoll_ * kDeg; }
double AttitudeFilter::pitchRateBiasDps() const noexcept { return biasPitch_ * kDeg; }

void AttitudeFilter::updateTrig() noexcept {
  sinceExactTrig_ = 0;
  sr_ = std::sin(roll_);
  cr_ = std::cos(roll_);
  sp_ = std::sin(pitch_);
  cp_ = std::cos(pitch_);
}

}  // namespace stepfis::signal
