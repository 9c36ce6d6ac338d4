#pragma once
// The waist of a walking person as a rigid motion, from a gait plan and a
// course: an inverted-pendulum pelvis (lowest in double support by the
// plan's drop, at leg length in mid-stance), forward speed fastest at heel
// strike and slowest in mid-stance, lateral sway and pelvic rotation (yaw) and
// obliquity (roll) at half the step frequency, tilt (pitch) at the step
// frequency, heel-strike transients, a little postural sway when standing, and
// the sensor on the back of the waist (a lever arm behind the pelvis centre).
// The plan's gait style (GaitStyle) sets the drop's cadence factor and where
// mid-stance falls in each step (the bounce, tilt and speed dip follow it).
// Pose frames are the body frame (x forward, y left, z up).

#include "sim/course.h"
#include "sim/gait_plan.h"
#include "sim/motion.h"
#include "sim/random.h"

namespace stepfis::sim {

struct WalkerOptions {
  double sensorBehindPelvisM = 0.10;  // lever arm: the sensor sits on the back of the waist
  double heelStrikeWidthS = 0.015;    // sd of the transient (Gaussian position bump)
  double posturalSwayM = 0.002;       // standing sway amplitude
  double turnEaseM = 0.6;             // the heading follows the course averaged over this distance
  // Gait initiation from standing (the anticipatory postural adjustment): at
  // the start of the first step the pelvis rolls and turns towards the swing
  // side and back, a smooth bump of these amplitudes over this time. Real
  // lower-back recordings (mobgap-lab test5, standing starts) show 19-89 deg/s
  // of pelvic rotation before the first heel strike; the walker otherwise
  // starts its rotations from zero and stayed below 15 deg/s.
  double initiationS = 0.35;
  double initiationRollDeg = 2.5;
  double initiationYawDeg = 2.0;
};

class Walker {
 public:
  Walker(GaitPlan plan, Course course, SubjectBody body, WalkerOptions options, Random& rng);

  [[nodiscard]] Pose poseAt(double t) const;
  [[nodiscard]] const GaitPlan& plan() const noexcept { return plan_; }
  [[nodiscard]] const Course& course() const noexcept { return course_; }
  // Arc length walked at t (m).
  [[nodiscard]] double distanceAt(double t) const;

 private:
  GaitPlan plan_;
  Course course_;
  SubjectBody body_;
  WalkerOptions options_;
  double swayPhase_[6]{};
  double swayFreq_[6]{};
  std::size_t stepIndex(double t) const;
};

}  // namespace stepfis::sim
