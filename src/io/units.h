#pragma once
// The unit conversions every reader applies: samples are held in g and deg/s.

#include <numbers>

#include "signal/imu_sample.h"

namespace stepfis::io {

inline constexpr double kGPerMps2 = 1.0 / signal::kStandardGravity;  // multiply m/s^2 by this
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;       // multiply rad/s by this

}  // namespace stepfis::io
