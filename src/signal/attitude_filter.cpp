#include "signal/attitude_filter.h"

#include "signal/fast_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stepfis::signal {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kRad = std::numbers::pi / 180.0;

double wrap180(double a) noexcept {
  if (a > 180.0) return a - 360.0;
  if (a < -180.0) return a + 360.0;
  return a;
}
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

// Small per-sample angle steps: rotate the stored sines and cosines (no libm
// call); large steps, a clamped pitch, and every 1024th update (rounding
// drift) take the exact path.
[[gnu::always_inline]] inline void AttitudeFilter::advanceTrig(double dRollRad, double dPitchRad, bool pitchClamped) noexcept {
  if (pitchClamped || ++sinceExactTrig_ >= 1024U || !(std::abs(dRollRad) <= kRotateSinCosMaxStepRad) ||
      !(std::abs(dPitchRad) <= kRotateSinCosMaxStepRad)) {
    updateTrig();
    return;
  }
  rotateSinCos(sr_, cr_, dRollRad);
  rotateSinCos(sp_, cp_, dPitchRad);
}

Attitude AttitudeFilter::update(const Vec3& accelG, const Vec3& gyroDps, double dt) noexcept {
  // The accelerometer's angles as attitudeFromAccel, with the fast atan2 (per sample).
  const double yz = std::sqrt(accelG[1] * accelG[1] + accelG[2] * accelG[2]);
  const Attitude meas{fastAtan2(accelG[1], accelG[2]) * kDeg, fastAtan2(-accelG[0], yz) * kDeg};
  if (!primed_) {
    att_ = meas;
    biasRoll_ = biasPitch_ = 0.0;
    primed_ = true;
    updateTrig();
    return att_;
  }
  // Z-Y-X Euler kinematics: roll' = p + (q sin r + r cos r) tan p, pitch' = q cos r - r sin r.
  const double sr = sr_, cr = cr_, sp = sp_;
  const double cp = std::max(cp_, 1e-3);
  const double rollRate = gyroDps[0] + (gyroDps[1] * sr + gyroDps[2] * cr) * (sp / cp);
  const double pitchRate = gyroDps[1] * cr - gyroDps[2] * sr;

  const double eRoll = wrap180(meas.rollDeg - att_.rollDeg);
  const double ePitch = meas.pitchDeg - att_.pitchDeg;
  biasRoll_ += ki_ * eRoll * dt;
  biasPitch_ += ki_ * ePitch * dt;
  const double dRoll = (rollRate + kp_ * eRoll + biasRoll_) * dt;
  const double pitchUnclamped = att_.pitchDeg + (pitchRate + kp_ * ePitch + biasPitch_) * dt;
  const double pitch = std::clamp(pitchUnclamped, -90.0, 90.0);
  const double dPitch = pitch - att_.pitchDeg;
  att_.rollDeg = wrap180(att_.rollDeg + dRoll);  // sin/cos do not see the 360 deg wrap
  att_.pitchDeg = pitch;
  advanceTrig(dRoll * kRad, dPitch * kRad, pitch != pitchUnclamped);
  return att_;
}

void AttitudeFilter::updateTrig() noexcept {
  sinceExactTrig_ = 0;
  sr_ = std::sin(att_.rollDeg * kRad);
  cr_ = std::cos(att_.rollDeg * kRad);
  sp_ = std::sin(att_.pitchDeg * kRad);
  cp_ = std::cos(att_.pitchDeg * kRad);
}

}  // namespace stepfis::signal
