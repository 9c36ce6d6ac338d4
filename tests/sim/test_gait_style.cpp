// Per-person gait styles of the simulator (sim::GaitStyle): the pendulum
// default changes nothing, the bounce exponent flattens strength against
// cadence, the mid-stance jitter moves the motion but not the truth, and the
// population's gait model draws styles without touching the rest of a person.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/recording_writer.h"
#include "signal/mounting.h"
#include "sim/course.h"
#include "sim/gait_plan.h"
#include "sim/population.h"
#include "sim/simulate.h"
#include "sim/step_feature_probe.h"
#include "sim/walker.h"

namespace stepfis {
namespace {

sim::SimulationOptions straightWalk(double lengthCm, double cadenceHz, sim::GaitStyle style) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Marker;
  o.stepLengthCm = lengthCm;
  o.cadenceHz = cadenceHz;
  o.steps = 20;
  o.seed = 11;
  o.mounting = signal::parseSensorToBody("-z,+y,+x");
  o.gait = style;
  return o;
}

// Median raw strength of the steady steps, over the true steps (no detector).
double steadyStrength(const io::Recording& rec) {
  const auto steps = test::probeSteps(rec);
  std::vector<double> g;
  for (std::size_t i = 3; i + 2 < steps.size(); ++i) g.push_back(steps[i].strengthG);
  std::sort(g.begin(), g.end());
  return g[g.size() / 2];
}

TEST(GaitStyle, PendulumIsTheDefaultAndWritesNothing) {
  const auto plain = sim::simulate(straightWalk(60, 1.5, {})).recording;
  const auto zero = sim::simulate(straightWalk(60, 1.5, {0.0, 0.0, 0.0})).recording;
  EXPECT_EQ(io::samplesToCsv(plain), io::samplesToCsv(zero));
  EXPECT_FALSE(io::trialInfoToJson(plain.info)["simulator"].contains("gait_style"));
  const auto styled = sim::simulate(straightWalk(60, 1.5, {1.25, 0.1, 0.0})).recording;
  const auto json = io::trialInfoToJson(styled.info);
  ASSERT_TRUE(json["simulator"].contains("gait_style"));
  EXPECT_DOUBLE_EQ(json["simulator"]["gait_style"]["bounce_cadence_exponent"].get<double>(), 1.25);
  EXPECT_NE(io::samplesToCsv(plain), io::samplesToCsv(styled));
}

// At a fixed step length the pendulum's strength grows about as f; with the
// bounce exponent it hardly does (the real steps' relation).
TEST(GaitStyle, BounceExponentFlattensStrengthAgainstCadence) {
  const auto slope = [](sim::GaitStyle style) {
    const double slow = steadyStrength(sim::simulate(straightWalk(60, 1.2, style)).recording);
    const double fast = steadyStrength(sim::simulate(straightWalk(60, 2.2, style)).recording);
    return std::log(fast / slow) / std::log(2.2 / 1.2);
  };
  const double pendulum = slope({});
  const double fitted = slope({1.0, 0.0});
  std::printf("d ln g / d ln f at 60 cm, 1.2-2.2 Hz: pendulum %.2f, exponent 1 %.2f\n", pendulum, fitted);
  EXPECT_GT(pendulum, 0.6);
  EXPECT_LT(std::abs(fitted), 0.35);
}

TEST(GaitStyle, StanceWarpKeepsTheStepEndsAndMovesMidStance) {
  for (double shift : {-0.18, -0.07, 0.0, 0.12, 0.18}) {
    EXPECT_DOUBLE_EQ(sim::stanceWarp(0.0, shift), 0.0);
    EXPECT_NEAR(sim::stanceWarp(1.0, shift), 1.0, 1e-15);
    EXPECT_NEAR(sim::stanceWarp(0.5 + shift, shift), 0.5, 1e-12) << "shift " << shift;
    for (int i = 0; i < 1000; ++i)
      ASSERT_LT(sim::stanceWarp(i / 1000.0, shift), sim::stanceWarp((i + 1) / 1000.0, shift)) << "shift " << shift;
  }
  EXPECT_EQ(sim::stanceWarp(0.3, 0.0), 0.3);
}

// The jitter is drawn after every other draw: the true steps are the
// pendulum's; the pelvis still moves forward and covers each step exactly.
TEST(GaitStyle, MidStanceJitterKeepsTheTruth) {
  const auto plain = sim::simulate(straightWalk(90, 1.0, {})).recording;
  const auto jittered = sim::simulate(straightWalk(90, 1.0, {0.0, 0.2, 0.0})).recording;
  ASSERT_EQ(plain.info.trueSteps.size(), jittered.info.trueSteps.size());
  for (std::size_t i = 0; i < plain.info.trueSteps.size(); ++i) {
    EXPECT_EQ(plain.info.trueSteps[i].tStart, jittered.info.trueSteps[i].tStart);
    EXPECT_EQ(plain.info.trueSteps[i].lengthCm, jittered.info.trueSteps[i].lengthCm);
  }
  EXPECT_NE(io::samplesToCsv(plain), io::samplesToCsv(jittered));

  sim::GaitSpec spec;
  spec.stepLengthM = 0.9;
  spec.cadenceHz = 1.0;
  spec.style.midStanceJitter = 0.2;  // most shifts at the +-0.18 clip
  const sim::SubjectBody body;
  const sim::Course course = sim::Course::parse("straight", 1, 0.75);
  sim::Random rng(3, 1), walkerRng(3, 2);
  const sim::GaitPlan plan = sim::planGait(spec, body, course, rng);
  const sim::Walker walker(plan, course, body, sim::WalkerOptions{}, walkerRng);
  double last = 0.0;
  for (double t = plan.walkStart(); t <= plan.walkEnd(); t += 0.001) {
    const double s = walker.distanceAt(t);
    ASSERT_GE(s, last - 1e-12) << "the pelvis moves backwards at t = " << t;
    last = s;
  }
  for (const auto& st : plan.steps) EXPECT_NEAR(walker.distanceAt(st.tEnd - 1e-9), st.sStart + st.lengthM, 1e-6);
}

// The free step-time cv makes self-paced steps irregular in time; marker
// walks (a metronome) keep the simulator's 1.5 %.
TEST(GaitStyle, FreeStepTimeCvAppliesToFreeWalksOnly) {
  const auto cvOf = [](const io::Recording& rec) {
    std::vector<double> t;
    for (std::size_t i = 3; i + 2 < rec.info.trueSteps.size(); ++i)
      t.push_back(rec.info.trueSteps[i].tEnd - rec.info.trueSteps[i].tStart);
    double m = 0.0, q = 0.0;
    for (double x : t) m += x;
    m /= static_cast<double>(t.size());
    for (double x : t) q += (x - m) * (x - m);
    return std::sqrt(q / static_cast<double>(t.size() - 1)) / m;
  };
  sim::SimulationOptions free = straightWalk(60, 1.7, {0.0, 0.0, 0.1});
  free.kind = io::RecordingKind::Free;
  free.steps = 200;
  sim::SimulationOptions marker = free;
  marker.kind = io::RecordingKind::Marker;
  const double freeCv = cvOf(sim::simulate(free).recording);
  const double markerCv = cvOf(sim::simulate(marker).recording);
  EXPECT_NEAR(freeCv, 0.1, 0.02);
  EXPECT_LT(markerCv, 0.025);
}

TEST(GaitModel, FittedChangesOnlyTheGaitStyle) {
  for (int i = 0; i < 20; ++i) {
    const sim::Person a = sim::drawPerson(sim::PopulationKind::Development, i, sim::GaitModel::Pendulum);
    const sim::Person b = sim::drawPerson(sim::PopulationKind::Development, i, sim::GaitModel::Fitted);
    EXPECT_TRUE(a.gait.isPendulum());
    EXPECT_EQ(a.body.heightCm, b.body.heightCm);
    EXPECT_EQ(a.freeCadenceHz, b.freeCadenceHz);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_GE(b.gait.bounceCadenceExponent, 0.875);
    EXPECT_LE(b.gait.bounceCadenceExponent, 1.25);
    EXPECT_GE(b.gait.midStanceJitter, 0.06);
    EXPECT_LE(b.gait.midStanceJitter, 0.14);
    EXPECT_GE(b.gait.freeStepTimeCv, 0.05);
    EXPECT_LE(b.gait.freeStepTimeCv, 0.125);
  }
  EXPECT_EQ(sim::drawPerson(sim::PopulationKind::Development, 0).gait.bounceCadenceExponent, 0.0);
}

TEST(GaitModel, NamesParseBack) {
  for (sim::GaitModel m : {sim::GaitModel::Pendulum, sim::GaitModel::Fitted})
    EXPECT_EQ(sim::parseGaitModel(sim::gaitModelName(m)), m);
  EXPECT_FALSE(sim::parseGaitModel("real").has_value());
}

}  // namespace
}  // namespace stepfis
