// Where a walk lies against a model's tuning walks (tuning::walkCoverage):
// on a length within one step spread, between two lengths, below / above
// them, outside their cadences; the walks summarised from tuning trials.
#include <gtest/gtest.h>

#include <cmath>

#include "tuning/walk_coverage.h"

using namespace stepfis;
using tuning::CoverageKind;

namespace {

// A design of 30 / 60 / 90 cm at 1.5 and 2.0 Hz; strength grows with length
// and cadence; every walk with a step-to-step sd of ln g of 0.1.
std::vector<fis::TuningWalk> design() {
  std::vector<fis::TuningWalk> w;
  for (const auto& [length, g15, g20] : {std::tuple{30.0, 4.0, 5.0}, {60.0, 8.0, 11.0}, {90.0, 20.0, 24.0}}) {
    w.push_back({length, 1.5, g15, 0.1, 0.04, 17});
    w.push_back({length, 2.0, g20, 0.1, 0.04, 17});
  }
  return w;
}

}  // namespace

TEST(WalkCoverage, TheTuningLengthsAreTheGroupsMeans) {
  std::vector<fis::TuningWalk> walks = design();
  walks.push_back({30.5, 1.4, 3.6, 0.1, 0.04, 47});  // within 5 % of 30: the same length
  const std::vector<double> lengths = tuning::tuningLengthsCm(walks);
  ASSERT_EQ(lengths.size(), 3U);
  EXPECT_NEAR(lengths[0], (30.0 + 30.0 + 30.5) / 3.0, 1e-12);
  EXPECT_EQ(tuning::tuningLengthsText(walks), "30, 60 and 90 cm");
  EXPECT_EQ(tuning::tuningLengthsText({}), "");
}

TEST(WalkCoverage, AWalkWithinOneStepSpreadOfALengthIsOnIt) {
  const auto c = tuning::pointCoverage(design(), 1.5, 8.0 * std::exp(0.09), 40);
  EXPECT_EQ(c.kind, CoverageKind::OnLength);
  EXPECT_TRUE(c.heldByTuningWalks());
  EXPECT_DOUBLE_EQ(c.nearLengthCm, 60.0);
  EXPECT_NEAR(c.spreads, 0.9, 1e-9);
  EXPECT_EQ(tuning::coverageLabel(c), "on 60 cm");
}

TEST(WalkCoverage, BetweenTwoLengthsTheWalkGetsItsPlaceInLogStrength) {
  // At 1.75 Hz the 60 cm walks give ln g halfway between ln 8 and ln 11, the 90 cm ones between ln 20 and ln 24.
  const double lg60 = 0.5 * (std::log(8.0) + std::log(11.0)), lg90 = 0.5 * (std::log(20.0) + std::log(24.0));
  const double g = std::exp(lg60 + 0.25 * (lg90 - lg60));
  const auto c = tuning::pointCoverage(design(), 1.75, g, 100);
  ASSERT_EQ(c.kind, CoverageKind::BetweenLengths);
  EXPECT_FALSE(c.heldByTuningWalks());
  EXPECT_DOUBLE_EQ(c.nearLengthCm, 60.0);
  EXPECT_DOUBLE_EQ(c.otherLengthCm, 90.0);
  EXPECT_NEAR(c.position, 0.25, 1e-9);
  EXPECT_NEAR(c.spreads, 0.25 * (lg90 - lg60) / 0.1, 1e-9);
  EXPECT_EQ(tuning::coverageLabel(c), "60-90 cm (25 %)");
  EXPECT_NE(tuning::coverageText(c).find("between the 60 and 90 cm tuning walks"), std::string::npos);
  // Nearer the 90 cm walks: they are named as the near ones, the place still counts from the shorter length.
  const auto late = tuning::pointCoverage(design(), 1.75, std::exp(lg60 + 0.8 * (lg90 - lg60)), 100);
  ASSERT_EQ(late.kind, CoverageKind::BetweenLengths);
  EXPECT_DOUBLE_EQ(late.nearLengthCm, 90.0);
  EXPECT_NEAR(late.position, 0.8, 1e-9);
}

TEST(WalkCoverage, BeyondTheShortestOrLongestLengthIsExtrapolation) {
  EXPECT_EQ(tuning::pointCoverage(design(), 1.5, 2.0, 40).kind, CoverageKind::BelowShortest);
  const auto above = tuning::pointCoverage(design(), 2.0, 40.0, 40);
  EXPECT_EQ(above.kind, CoverageKind::AboveLongest);
  EXPECT_DOUBLE_EQ(above.nearLengthCm, 90.0);
}

TEST(WalkCoverage, ACadenceNoLengthWasWalkedAtIsOutside) {
  // 2.0 Hz + 2 x 0.04 Hz is the edge of the lengths' cadence range.
  EXPECT_EQ(tuning::pointCoverage(design(), 2.07, 11.0, 40).kind, CoverageKind::OnLength);
  EXPECT_EQ(tuning::pointCoverage(design(), 2.2, 11.0, 40).kind, CoverageKind::OutsideCadence);
  EXPECT_EQ(tuning::pointCoverage(design(), 1.0, 8.0, 40).kind, CoverageKind::OutsideCadence);
}

TEST(WalkCoverage, NoTuningWalksOrTooFewStepsSayNothing) {
  EXPECT_EQ(tuning::pointCoverage({}, 1.5, 8.0, 40).kind, CoverageKind::Unknown);
  const auto few = tuning::pointCoverage(design(), 1.5, 8.0, tuning::kMinCoverageSteps - 1);
  EXPECT_EQ(few.kind, CoverageKind::Unknown);
  EXPECT_NE(tuning::coverageText(few).find("too few steady steps"), std::string::npos);
  EXPECT_EQ(tuning::coverageLabel(few), "");
}

TEST(WalkCoverage, AWalksSteadyStepsAreItsMedianLeavingOutItsEnds) {
  std::vector<signal::StepFeatures> steps;
  for (int i = 0; i < 12; ++i) {
    signal::StepFeatures s;
    s.frequencyHz = 1.5;
    s.strengthG = 8.0;
    steps.push_back(s);
  }
  // Gait initiation (the first two steps) and termination (the last) are left out, as the objective counts them.
  steps[0].strengthG = steps[1].strengthG = steps[11].strengthG = 100.0;
  steps[5].strengthG = 8.5;
  const auto c = tuning::walkCoverage(design(), steps);
  EXPECT_EQ(c.kind, CoverageKind::OnLength);
  EXPECT_EQ(c.steps, 9);
  EXPECT_DOUBLE_EQ(c.strengthG, 8.0);
}

TEST(WalkCoverage, TuningWalksAreSummarisedFromTrialsWithPerStepTargets) {
  tuning::TrialData marker;
  marker.name = "60";
  marker.truth = tuning::TruthKind::Marker;
  for (int i = 0; i < 10; ++i) {
    signal::StepFeatures s;
    s.frequencyHz = i % 2 ? 1.9 : 2.1;
    s.strengthG = i % 2 ? 10.0 : 12.0;
    marker.steps.push_back(s);
    marker.targetCm.push_back(i == 0 ? 30.0 : 60.0);  // the first (an initiation step) is left out
  }
  tuning::TrialData distanceOnly = marker;
  distanceOnly.name = "free";
  distanceOnly.truth = tuning::TruthKind::DistanceOnly;
  distanceOnly.targetCm.assign(10, std::numeric_limits<double>::quiet_NaN());
  tuning::TrialData shortWalk = marker;
  shortWalk.steps.resize(6);
  shortWalk.targetCm.resize(6);  // 3 steady steps: too few

  const auto walks = tuning::summarizeTuningWalks({distanceOnly, marker, shortWalk});
  ASSERT_EQ(walks.size(), 1U);
  EXPECT_DOUBLE_EQ(walks[0].lengthCm, 60.0);
  EXPECT_EQ(walks[0].steps, 7);  // steps 2..8
  EXPECT_DOUBLE_EQ(walks[0].frequencyHz, 2.1);  // 4 of 7 steady steps are even
  EXPECT_NEAR(walks[0].strengthG, 12.0, 1e-12);
  EXPECT_GT(walks[0].logStrengthSd, 0.05);
  EXPECT_GT(walks[0].frequencySdHz, 0.05);
}
