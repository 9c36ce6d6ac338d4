#include "sim/walker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stepfis::sim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double smoothstep(double x) { return x * x * (3.0 - 2.0 * x); }
double smoothstepIntegral(double x) { return x * x * x - 0.5 * x * x * x * x; }

// Per-step phase state: step n runs from heel strike n-1 to heel strike n.
struct Phase {
  std::size_t step = 0;  // 0-based index into plan.steps
  double phi = 0.0;      // 0..1 within the step
  double w = 0.0;        // smoothstep(phi): the blend from node n-1 to node n
};

double blend(double a, double b, double w) { return a + (b - a) * w; }

}  // namespace

Walker::Walker(GaitPlan plan, Course course, SubjectBody body, WalkerOptions options, Random& rng)
    : plan_(std::move(plan)), course_(std::move(course)), body_(body), options_(options) {
  for (int i = 0; i < 6; ++i) {
    swayPhase_[i] = rng.uniform(0.0, 2.0 * kPi);
    swayFreq_[i] = rng.uniform(0.15, 0.6);
  }
}

std::size_t Walker::stepIndex(double t) const {
  const auto it = std::upper_bound(plan_.steps.begin(), plan_.steps.end(), t,
                                   [](double x, const PlannedStep& s) { return x < s.tStart; });
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - plan_.steps.begin()) - 1));
}

double Walker::distanceAt(double t) const {
  if (t <= plan_.walkStart()) return 0.0;
  if (t >= plan_.walkEnd()) return plan_.distanceM;
  const std::size_t n = stepIndex(t);
  const PlannedStep& st = plan_.steps[n];
  const double T = st.tEnd - st.tStart;
  const double phi = (t - st.tStart) / T;
  // Forward travel per unit phase u(phi) = a + (b - a) smoothstep(phi) + m (1 - cos 2 pi phi):
  // a, b the heel-strike speeds (times T), m chosen so that the step covers its length.
  // The dip m (1 - cos) follows the step's mid-stance (stanceWarp): slowest where the pelvis is highest.
  const double a = plan_.nodes[n].speedMps * T, b = plan_.nodes[n + 1].speedMps * T;
  const double m = st.lengthM - 0.5 * (a + b);
  const double psi = stanceWarp(phi, st.midStanceShift);
  return st.sStart + a * phi + (b - a) * smoothstepIntegral(phi) + m * (psi - std::sin(2.0 * kPi * psi) / (2.0 * kPi));
}

Pose Walker::poseAt(double t) const {
  const double leg = body_.legM();
  double z = leg, lateral = 0.0, forwardOffset = 0.0, yaw = 0.0, roll = 0.0, pitch = 0.0;

  if (t > plan_.walkStart() && t < plan_.walkEnd()) {
    const std::size_t n = stepIndex(t);
    const PlannedStep& st = plan_.steps[n];
    const double phi = (t - st.tStart) / (st.tEnd - st.tStart);
    const double w = smoothstep(phi);
    const double psi = stanceWarp(phi, st.midStanceShift);
    const HeelStrikeNode& p = plan_.nodes[n];
    const HeelStrikeNode& q = plan_.nodes[n + 1];
    // Inverted pendulum: at leg length in mid-stance, lowest at heel strike.
    z = leg - blend(p.dropM, q.dropM, w) * 0.5 * (1.0 + std::cos(2.0 * kPi * psi));
    // Half the step frequency: the pelvis moves over the stance leg, rotates
    // with the swing leg, drops on the swing side.
    const double stride = kPi * (static_cast<double>(n) + phi);
    lateral = blend(p.swayM, q.swayM, w) * std::sin(stride);
    yaw = blend(p.yawDeg, q.yawDeg, w) * kDeg * std::cos(stride);
    roll = blend(p.rollDeg, q.rollDeg, w) * kDeg * std::sin(stride - 0.4);
    // Once per step: the pelvis tilts forward as the body rolls over the stance leg.
    pitch = blend(p.pitchDeg, q.pitchDeg, w) * kDeg * std::sin(2.0 * kPi * psi);
  }
  // Gait initiation: the weight shift before the first toe-off rolls and
  // turns the pelvis (a smooth bump: no jump in angle or rate).
  if (const double u = (t - plan_.walkStart()) / options_.initiationS; u > 0.0 && u < 1.0) {
    const double bump = 0.5 * (1.0 - std::cos(2.0 * kPi * u));
    roll -= options_.initiationRollDeg * kDeg * bump;
    yaw -= options_.initiationYawDeg * kDeg * bump;
  }
  // Heel-strike transients: a quick dip of the pelvis (vertical spike up)
  // and a braking jolt, as position bumps (the velocity returns to zero).
  const double sigma = options_.heelStrikeWidthS;
  for (std::size_t k = 1; k < plan_.nodes.size(); ++k) {
    const double dt = t - plan_.nodes[k].t;
    if (std::abs(dt) > 6.0 * sigma) continue;
    const double g = std::exp(-0.5 * dt * dt / (sigma * sigma));
    const double d = plan_.nodes[k].impactG * kStandardGravity * sigma * sigma;  // bump giving that peak
    z -= d * g;
    forwardOffset += 0.6 * d * g;
    lateral += ((k % 2 == 0) ? 0.3 : -0.3) * d * g;
  }
  // Postural sway (always; it is what is left when standing).
  const double a = options_.posturalSwayM;
  forwardOffset += a * std::sin(2.0 * kPi * swayFreq_[0] * t + swayPhase_[0]);
  lateral += a * std::sin(2.0 * kPi * swayFreq_[1] * t + swayPhase_[1]);
  roll += 0.15 * kDeg * std::sin(2.0 * kPi * swayFreq_[2] * t + swayPhase_[2]);
  pitch += 0.15 * kDeg * std::sin(2.0 * kPi * swayFreq_[3] * t + swayPhase_[3]);
  yaw += 0.1 * kDeg * std::sin(2.0 * kPi * swayFreq_[4] * t + swayPhase_[4]);

  const double walked = distanceAt(t);
  const CoursePose cp = course_.at(walked);
  // The body's heading eases into and out of turns (no jump in yaw rate).
  const double heading = course_.smoothedHeading(walked, options_.turnEaseM);
  const double c = std::cos(heading), s = std::sin(heading);
  Pose pose;
  pose.attitude = attitudeZyx(heading + yaw, pitch, roll);
  const Eigen::Vector3d pelvis(cp.x + forwardOffset * c - lateral * s, cp.y + forwardOffset * s + lateral * c, z);
  pose.position = pelvis + pose.attitude * Eigen::Vector3d(-options_.sensorBehindPelvisM, 0.0, 0.0);
  return pose;
}

}  // namespace stepfis::sim
