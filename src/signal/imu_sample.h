#pragma once
// One inertial sample as the signal chain consumes it.

#include <array>

namespace stepfis::signal {

using Vec3 = std::array<double, 3>;

// The one definition of g in the project: samples are held in g.
inline constexpr double kStandardGravity = 9.80665;  // m/s^2 per g

struct ImuSample {
  double t = 0.0;     // s
  Vec3 accel{};       // g, specific force (at rest, upright: z = +1 g)
  Vec3 gyro{};        // deg/s, right-hand rule about each axis
};

}  // namespace stepfis::signal
