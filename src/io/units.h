#pragma once
// The unit conversions every reader applies: samples are held in g and deg/s.

#include <numbers>

namespace stepfis::io {

inline constexpr double kStandardGravityMps2 = 9.80665;              // m/s^2 per g
inline constexpr double kGPerMps2 = 1.0 / kStandardGravityMps2;      // multiply m/s^2 by this
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;       // multiply rad/s by this

}  // namespace stepfis::io
