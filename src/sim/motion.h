#pragma once
// A rigid motion (position and attitude of the sensor over time) and the
// ideal inertial signals it produces: specific force in g and angular rate in
// deg/s, both in the moving frame. Derivatives are taken numerically (central
// differences, 1 ms) so any smooth motion model can be sampled.

#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "signal/imu_sample.h"

namespace stepfis::sim {

using signal::kStandardGravity;

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();       // world, m (z up)
  Eigen::Matrix3d attitude = Eigen::Matrix3d::Identity();   // world = attitude * frame
};

using Motion = std::function<Pose(double t)>;

// Specific force f = R^T (a + g z_world) / g and angular rate w (R^T dR = [w]x)
// at t = k / rateHz, k = 0 .. count-1.
[[nodiscard]] std::vector<signal::ImuSample> sampleMotion(const Motion& motion, double rateHz, std::size_t count);

// Z-Y-X attitude (yaw about z, then pitch about y, then roll about x), radians.
[[nodiscard]] Eigen::Matrix3d attitudeZyx(double yaw, double pitch, double roll);

}  // namespace stepfis::sim
