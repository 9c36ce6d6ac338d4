#pragma once
// The step plan of a walk: when each step starts and ends, how long it is,
// and the gait's amplitudes at each heel strike (nodes between which the
// walker blends smoothly). Gait initiation (the first three steps shorter and
// slower, from standing) and stopping (the last two) are part of the plan.

#include <cstdint>
#include <vector>

#include "sim/course.h"
#include "sim/random.h"

namespace stepfis::sim {

struct SubjectBody {
  double heightCm = 170.0;
  double massKg = 65.0;
  // Pendulum length: the height of the waist sensor above the ground, as in
  // Zijlstra and Hof's model; 0: 0.6 x height (mobgap-lab's sensors sit at
  // 0.58-0.62 of body height).
  double legLengthM = 0.0;
  [[nodiscard]] double legM() const noexcept { return legLengthM > 0.0 ? legLengthM : 0.006 * heightCm; }
};

// How a person's gait departs from the plain inverted pendulum; the defaults
// are the pendulum (the simulator of sessions 1-9, the demo subject).
struct GaitStyle {
  // At a fixed step length the pelvis drop scales as (f / f_ref)^-e, f_ref the
  // person's natural cadence (naturalCadenceHz at naturalStepLengthM): a
  // faster step over the same length flattens the pelvis path (more stance-knee
  // flexion). 0: the pendulum's drop at every cadence, so the vertical
  // acceleration grows as f^2; 1: as f.
  double bounceCadenceExponent = 0.0;
  // sd of where mid-stance (the pelvis highest) falls within a step, as a
  // fraction of the step from halfway (clipped at +-0.18): the vault over the
  // stance leg early or late, step to step. 0: always halfway.
  // The forward speed's dip follows mid-stance, and with it the step
  // detector's boundaries (valleys of the forward velocity).
  double midStanceJitter = 0.0;
  // Step-to-step coefficient of variation of the step time on self-paced
  // (free) walks; 0: the simulator's own (2.5 % x variability). Walks on a
  // metronome (marker walks) keep theirs (1.5 % x variability).
  double freeStepTimeCv = 0.0;
  [[nodiscard]] bool isPendulum() const noexcept {
    return bounceCadenceExponent == 0.0 && midStanceJitter == 0.0 && freeStepTimeCv == 0.0;
  }
};

struct GaitSpec {
  double stepLengthM = 0.6;   // nominal (steady) step length
  double cadenceHz = 1.7;     // steady steps per second
  int steps = 20;             // used when the course has no length (straight)
  double lengthCv = 0.02;     // step-to-step coefficient of variation of length
  double timeCv = 0.015;      // ... of step time
  double amplitudeCv = 0.08;  // ... of the oscillation amplitudes and heel-strike transients
  double turnLengthFactor = 0.85;  // steps within 0.5 m of a turn are shorter ...
  double turnTimeFactor = 1.05;    // ... and slower
  double startTimeS = 3.0;    // standing before the first step
  GaitStyle style;
};

// The physical speed of a steady step and the natural cadence a subject
// picks for a step length: f = f0 (L / L0)^0.3, with L0 = 0.41 H and
// f0 = 1.8 Hz sqrt(1.70 m / H) (Froude-scaled). Documented in docs/simulator.md.
[[nodiscard]] double naturalStepLengthM(const SubjectBody& body) noexcept;
[[nodiscard]] double naturalCadenceHz(const SubjectBody& body, double stepLengthM) noexcept;
// The pelvis drop's factor for a step at cadence f (GaitStyle::bounceCadenceExponent).
[[nodiscard]] double bounceCadenceFactor(const GaitStyle& style, const SubjectBody& body, double cadenceHz) noexcept;

struct PlannedStep {
  double tStart = 0.0, tEnd = 0.0;  // s, heel strike to heel strike (the first from quiet standing)
  double lengthM = 0.0;             // forward travel of the pelvis during the step
  double sStart = 0.0;              // course arc length at tStart
  double midStanceShift = 0.0;      // mid-stance at phase 0.5 + this (GaitStyle::midStanceJitter)
};

// Values at heel strike k = 0..N (k = 0: the start from standing, k = N: the stop).
struct HeelStrikeNode {
  double t = 0.0;            // s
  double speedMps = 0.0;     // forward speed of the pelvis at the heel strike
  double dropM = 0.0;        // pelvis below leg length at this double support (inverted pendulum)
  double swayM = 0.0;        // lateral sway amplitude
  double yawDeg = 0.0;       // pelvic rotation amplitude
  double rollDeg = 0.0;      // pelvic obliquity amplitude
  double pitchDeg = 0.0;     // pelvic tilt amplitude
  double impactG = 0.0;      // heel-strike transient, peak vertical specific force
};

// The phase of the once-per-step motion (bounce, tilt, the forward speed's
// dip) in a step whose mid-stance falls at phi = 0.5 + shift:
// psi(phi) = phi + c (1 - cos 2 pi phi), c = -shift / (1 + cos 2 pi shift), so
// psi(0) = 0, psi(1) = 1, psi' = 1 at both heel strikes (no jump in the
// pelvis's velocity or acceleration) and psi(0.5 + shift) = 0.5; monotone for
// |shift| < 0.2. shift 0: psi = phi exactly.
[[nodiscard]] double stanceWarp(double phi, double midStanceShift) noexcept;
[[nodiscard]] double stanceWarpCoefficient(double midStanceShift) noexcept;

struct GaitPlan {
  std::vector<PlannedStep> steps;
  std::vector<HeelStrikeNode> nodes;  // steps.size() + 1
  double speedFluctuation = 0.15;     // forward speed +- within a steady step, fraction
  double distanceM = 0.0;             // sum of step lengths
  [[nodiscard]] double walkStart() const { return steps.front().tStart; }
  [[nodiscard]] double walkEnd() const { return steps.back().tEnd; }
};

// Plans the steps. A course with a length is covered exactly (the step
// lengths are scaled to sum to it); otherwise spec.steps steps are taken.
// Throws std::invalid_argument for impossible specs (non-positive length...).
[[nodiscard]] GaitPlan planGait(const GaitSpec& spec, const SubjectBody& body, const Course& course, Random& rng);

}  // namespace stepfis::sim
