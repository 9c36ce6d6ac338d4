#include "sim/gait_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stepfis::sim {

namespace {

// Gait initiation and stopping, as factors on the steady step length and time.
// The first step runs from the first weight shift to the first heel strike:
// 1.1-1.4 steady step times on mobgap-lab's standing starts (test5).
constexpr double kStartLength[] = {0.6, 0.85, 0.95};
constexpr double kStartTime[] = {1.3, 1.05, 1.0};
constexpr double kStopLength[] = {0.9, 0.65};  // second to last, last
constexpr double kStopTime[] = {1.0, 1.1};

constexpr double kMinDropM = 0.02;

double roundMs(double t) { return std::round(t * 1000.0) / 1000.0; }

// Inverted pendulum: the pelvis is lowest in double support, with the legs
// (length l) spread by the step length L: h = l - sqrt(l^2 - (L/2)^2).
// Short steps still lift the pelvis by about 2 cm (stance-knee flexion and
// extension), which the pendulum alone misses: a floor below 35 cm steps.
double pendulumDrop(double legM, double stepM) {
  const double half = std::min(stepM / 2.0, 0.95 * legM);
  return std::max(legM - std::sqrt(legM * legM - half * half), kMinDropM);
}

struct StepDraw {
  double lengthNoise, timeNoise;
  double amp[6];
};

}  // namespace

double naturalStepLengthM(const SubjectBody& body) noexcept { return 0.0041 * body.heightCm; }

double naturalCadenceHz(const SubjectBody& body, double stepLengthM) noexcept {
  const double f0 = 1.8 * std::sqrt(170.0 / body.heightCm);
  return f0 * std::pow(std::max(stepLengthM, 0.05) / naturalStepLengthM(body), 0.3);
}

double bounceCadenceFactor(const GaitStyle& style, const SubjectBody& body, double cadenceHz) noexcept {
  const double reference = naturalCadenceHz(body, naturalStepLengthM(body));
  return std::pow(cadenceHz / reference, -style.bounceCadenceExponent);  // exactly 1 for exponent 0
}

double stanceWarpCoefficient(double midStanceShift) noexcept {
  return -midStanceShift / (1.0 + std::cos(2.0 * std::numbers::pi * midStanceShift));
}

double stanceWarp(double phi, double midStanceShift) noexcept {
  return phi + stanceWarpCoefficient(midStanceShift) * (1.0 - std::cos(2.0 * std::numbers::pi * phi));
}

namespace {

void checkGaitSpec(const GaitSpec& spec, bool courseHasLength) {
  if (!(spec.stepLengthM > 0.05 && spec.stepLengthM < 1.6))
    throw std::invalid_argument("step length " + std::to_string(spec.stepLengthM * 100.0) + " cm is outside 5..160 cm");
  if (!(spec.cadenceHz >= 0.3 && spec.cadenceHz <= 4.0))
    throw std::invalid_argument("cadence " + std::to_string(spec.cadenceHz) + " Hz is outside 0.3..4 Hz");
  if (!courseHasLength && spec.steps < 4) throw std::invalid_argument("a walk needs at least 4 steps");
  if (!(spec.style.bounceCadenceExponent >= -1.0 && spec.style.bounceCadenceExponent <= 3.0))
    throw std::invalid_argument("bounce cadence exponent " + std::to_string(spec.style.bounceCadenceExponent) +
                                " is outside -1..3");
  if (!(spec.style.midStanceJitter >= 0.0 && spec.style.midStanceJitter <= 1.0))
    throw std::invalid_argument("mid-stance jitter " + std::to_string(spec.style.midStanceJitter) + " is outside 0..1");
}

// Random draws per step index, made up front so that the number of steps
// does not change the draws of earlier steps.
std::vector<StepDraw> drawSteps(int maxSteps, Random& rng) {
  std::vector<StepDraw> draws(static_cast<std::size_t>(maxSteps) + 1);
  for (auto& d : draws) {
    d.lengthNoise = rng.normal();
    d.timeNoise = rng.normal();
    for (double& a : d.amp) a = rng.normal();
  }
  return draws;
}

// Step lengths and times of an n-step walk: the steady step with start, stop
// and turn factors and each step's own variation.
struct StepSizer {
  const GaitSpec& spec;
  const Course& course;
  const std::vector<StepDraw>& draws;
  double l0, t0;

  // Fills len and dur with n steps; returns the summed length.
  double operator()(int n, std::vector<double>& len, std::vector<double>& dur) const {
    len.assign(static_cast<std::size_t>(n), 0.0);
    dur.assign(static_cast<std::size_t>(n), 0.0);
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      double lf = 1.0, tf = 1.0;
      if (i < 3) { lf = kStartLength[i]; tf = kStartTime[i]; }
      if (i == n - 2) { lf = std::min(lf, kStopLength[0]); tf = std::max(tf, kStopTime[0]); }
      if (i == n - 1) { lf = std::min(lf, kStopLength[1]); tf = std::max(tf, kStopTime[1]); }
      if (course.distanceToTurn(s + 0.5 * l0 * lf) < 0.5) { lf *= spec.turnLengthFactor; tf *= spec.turnTimeFactor; }
      const auto& d = draws[static_cast<std::size_t>(i)];
      len[static_cast<std::size_t>(i)] = l0 * lf * (1.0 + spec.lengthCv * std::clamp(d.lengthNoise, -3.0, 3.0));
      dur[static_cast<std::size_t>(i)] = t0 * tf * (1.0 + spec.timeCv * std::clamp(d.timeNoise, -3.0, 3.0));
      s += len[static_cast<std::size_t>(i)];
    }
    return s;
  }
};

// A course with a length gets the fewest steps that cover it, scaled to
// cover it exactly; a straight course gets spec.steps steps.
void sizeSteps(const StepSizer& sizer, std::optional<double> target, int maxSteps,
               std::vector<double>& len, std::vector<double>& dur) {
  int n = sizer.spec.steps;
  if (target) {
    n = 4;
    while (sizer(n, len, dur) < *target) {
      if (++n > maxSteps) throw std::logic_error("step planning did not converge");
    }
    const double scale = *target / sizer(n, len, dur);  // covers the course exactly
    for (double& l : len) l *= scale;
  } else {
    sizer(n, len, dur);
  }
}

// Steps on the clock (to the millisecond) and on the course; sets distanceM.
void placeSteps(GaitPlan& plan, double startTimeS, std::optional<double> target,
                const std::vector<double>& len, const std::vector<double>& dur) {
  const int n = static_cast<int>(len.size());
  double t = roundMs(startTimeS), s = 0.0;
  for (int i = 0; i < n; ++i) {
    PlannedStep st;
    st.tStart = t;
    st.tEnd = roundMs(t + dur[static_cast<std::size_t>(i)]);
    // Lengths to 0.1 mm, so the sidecar's numbers are the simulated ones.
    st.lengthM = std::round(len[static_cast<std::size_t>(i)] * 1e4) / 1e4;
    st.sStart = s;
    s += st.lengthM;
    t = st.tEnd;
    plan.steps.push_back(st);
  }
  if (target) {
    // Rounding to 0.1 mm must not open the loop: the last step takes the rest.
    const double others = s - plan.steps.back().lengthM;
    plan.steps.back().lengthM = std::round((*target - others) * 1e4) / 1e4;
    s = others + plan.steps.back().lengthM;
  }
  plan.distanceM = s;
}

// Heel-strike nodes. Node k sits between step k and k+1 (1-based steps).
void placeHeelStrikes(GaitPlan& plan, const GaitSpec& spec, const SubjectBody& body,
                      const std::vector<StepDraw>& draws) {
  const double leg = body.legM();
  const double fluct = plan.speedFluctuation;
  plan.nodes.resize(plan.steps.size() + 1);
  const double massFactor = std::sqrt(65.0 / std::max(body.massKg, 20.0));
  for (std::size_t k = 0; k < plan.nodes.size(); ++k) {
    HeelStrikeNode& node = plan.nodes[k];
    node.t = k == 0 ? plan.steps[0].tStart : plan.steps[k - 1].tEnd;
    if (k == 0 || k == plan.steps.size()) {
      // Quiet standing at both ends: no speed, no sway; the stopping heel
      // strike still lands.
      if (k > 0) {
        const auto& prev = plan.steps[k - 1];
        const double v = prev.lengthM / (prev.tEnd - prev.tStart);
        node.impactG = 0.5 * (0.2 + 0.2 * v) * massFactor;
      }
      continue;
    }
    const auto& prev = plan.steps[k - 1];
    const auto& next = plan.steps[k];
    const double vPrev = prev.lengthM / (prev.tEnd - prev.tStart);
    const double vNext = next.lengthM / (next.tEnd - next.tStart);
    const double tPrev = prev.tEnd - prev.tStart;
    const double f = 2.0 / (tPrev + (next.tEnd - next.tStart));
    const double l = 0.5 * (prev.lengthM + next.lengthM);
    const auto& d = draws[k];
    auto vary = [&](int i) { return 1.0 + spec.amplitudeCv * std::clamp(d.amp[i], -3.0, 3.0); };
    node.speedMps = (1.0 + fluct) * 0.5 * (vPrev + vNext);
    node.dropM = pendulumDrop(leg, prev.lengthM) * vary(0) * bounceCadenceFactor(spec.style, body, f);
    node.swayM = std::clamp(0.02 * std::pow(1.8 / f, 0.7), 0.008, 0.05) * vary(1);
    node.yawDeg = 4.0 * (l / 0.65) * vary(2);
    node.rollDeg = 3.5 * std::sqrt(l / 0.65) * vary(3);
    node.pitchDeg = 1.5 * std::sqrt(l / 0.65) * vary(4);
    node.impactG = (0.2 + 0.2 * 0.5 * (vPrev + vNext)) * massFactor * vary(5);
  }
}

// Where each step's mid-stance falls. Drawn after everything else from the
// same stream, so a pendulum gait (no jitter) keeps every other draw.
void placeMidStances(GaitPlan& plan, const GaitSpec& spec, Random& rng) {
  constexpr double kMaxShift = 0.18;  // keeps the walker's phase warp monotone (its slope >= 0.2)
  for (PlannedStep& st : plan.steps) {
    const double n = rng.normal();
    st.midStanceShift = std::clamp(spec.style.midStanceJitter * n, -kMaxShift, kMaxShift);
  }
}

// Keep the forward speed non-negative within every step: the speed at a
// heel strike may not exceed what the adjacent steps' lengths allow.
void capHeelStrikeSpeeds(GaitPlan& plan) {
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    const double T = st.tEnd - st.tStart;
    auto& a = plan.nodes[i].speedMps;
    auto& b = plan.nodes[i + 1].speedMps;
    // u(phase) >= 2 L - T max(a, b) (walker.cpp), so cap both at 1.9 L / T.
    // A shifted mid-stance deepens the speed's dip by up to 1 + 2 pi |c|
    // (stanceWarp's slope): the cap 0.95 F / (F - 1) L / T, F = 2 (1 + 2 pi |c|).
    double limit = 1.9 * st.lengthM / T;
    if (st.midStanceShift != 0.0) {
      const double F = 2.0 * (1.0 + 2.0 * std::numbers::pi * std::abs(stanceWarpCoefficient(st.midStanceShift)));
      limit = 0.95 * F / (F - 1.0) * st.lengthM / T;
    }
    a = std::min(a, limit);
    b = std::min(b, limit);
  }
}

}  // namespace

GaitPlan planGait(const GaitSpec& spec, const SubjectBody& body, const Course& course, Random& rng) {
  const auto target = course.lengthM();
  checkGaitSpec(spec, target.has_value());
  const double l0 = spec.stepLengthM, t0 = 1.0 / spec.cadenceHz;
  const int maxSteps = target ? static_cast<int>(std::ceil(*target / (0.5 * l0))) + 10 : spec.steps;
  const std::vector<StepDraw> draws = drawSteps(maxSteps, rng);

  std::vector<double> len, dur;
  sizeSteps(StepSizer{spec, course, draws, l0, t0}, target, maxSteps, len, dur);

  GaitPlan plan;
  placeSteps(plan, spec.startTimeS, target, len, dur);
  placeHeelStrikes(plan, spec, body, draws);
  placeMidStances(plan, spec, rng);
  capHeelStrikeSpeeds(plan);
  return plan;
}

}  // namespace stepfis::sim
