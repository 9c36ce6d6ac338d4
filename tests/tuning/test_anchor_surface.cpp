// The anchor surface (tuning/anchor_surface.h) and the objective's anchor
// and strength-spacing terms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "synthetic_fixture.h"

#include "fis/paper_model.h"
#include "tuning/anchor_surface.h"
#include "tuning/objective.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

double bilinear(double f, double g) {
  const double u = std::pow(g, kAnchorStrengthPower);
  return 10.0 + 30.0 * u - 8.0 * f + 4.0 * f * u;
}

// Three "walks" at each of three cadences, lengths on `law` plus a small
// deterministic wobble.
std::vector<AnchorPoint> walks(double (*law)(double, double)) {
  std::vector<AnchorPoint> out;
  int trial = 0;
  for (double f : {1.0, 1.5, 2.0})
    for (double g : {3.0, 9.0, 20.0}) {
      for (int i = 0; i < 10; ++i) {
        const double fi = f * (1.0 + 0.01 * (i % 3 - 1)), gi = g * (1.0 + 0.02 * (i % 5 - 2));
        out.push_back({fi, gi, law(fi, gi) + 0.1 * ((i * 7) % 3 - 1), 1.0, trial});
      }
      ++trial;
    }
  return out;
}

}  // namespace

TEST(AnchorSurface, RecoversABilinearLawAndInterpolatesIt) {
  const auto fit = fitAnchorSurface(walks(bilinear));
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->terms, 4) << "the frequency terms are there, leave-one-trial-out keeps them";
  // Between the walks (no point there) the fit follows the law.
  EXPECT_NEAR(fit->lengthCm(1.75, 14.0), bilinear(1.75, 14.0), 0.2);
  EXPECT_NEAR(fit->lengthCm(1.2, 5.0), bilinear(1.2, 5.0), 0.2);
}

TEST(AnchorSurface, DropsTermsTheTrialsDoNotSupport) {
  // Length depends on strength alone: the frequency terms only add noise.
  const auto fit = fitAnchorSurface(walks([](double, double g) { return 20.0 + 25.0 * std::pow(g, kAnchorStrengthPower); }));
  ASSERT_TRUE(fit);
  EXPECT_LT(fit->terms, 4);
  EXPECT_NEAR(fit->lengthCm(1.75, 14.0), 20.0 + 25.0 * std::pow(14.0, kAnchorStrengthPower), 0.2);
}

TEST(AnchorSurface, NeedsMoreUsablePointsThanTerms) {
  std::vector<AnchorPoint> few = {{1.0, 3.0, 30.0, 1.0, 0}, {1.5, 9.0, 60.0, 1.0, 1}, {2.0, 20.0, NAN, 1.0, 2},
                                  {2.0, 20.0, 90.0, 0.0, 2}, {2.0, 0.0, 90.0, 1.0, 2}};
  EXPECT_FALSE(fitAnchorSurface(few)) << "2 usable points";
  // A third usable point (a walk of 3 steps, as a small real fold has): the
  // 2-term law, not nothing; the 3- and 4-term fits are not attempted.
  const auto law = [](double g) { return -50.0 + 62.0 * std::pow(g, kAnchorStrengthPower); };
  few = {{1.0, 3.0, law(3.0), 1.0, 0}, {1.5, 9.0, law(9.0), 1.0, 0}, {2.0, 20.0, law(20.0), 1.0, 0}};
  const auto fit = fitAnchorSurface(few);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->terms, 2);
  EXPECT_NEAR(fit->lengthCm(1.2, 12.0), law(12.0), 1e-6);
}

TEST(AnchorTerm, ZeroWeightLeavesTheObjectiveAsItWas) {
  const fis::Engine model = fis::paperTargetSubjectModel();
  ObjectiveOptions plain;
  plain.threads = 1;
  plain.smoothnessWeight = 3.0;
  ObjectiveOptions anchored = plain;
  anchored.anchorWeight = 10.0;
  const double j0 = Objective(trials(), plain).dataLoss(model);
  const double j1 = Objective(trials(), anchored).dataLoss(model);
  EXPECT_GT(j1, j0) << "the paper model is not the subject's simple model in the gaps";
  anchored.anchorWeight = 20.0;
  EXPECT_NEAR(Objective(trials(), anchored).dataLoss(model) - j0, 2.0 * (j1 - j0), 1e-9 * j1);
  anchored.anchorWeight = -1.0;
  EXPECT_THROW(Objective(trials(), anchored), TrainingDataError);
}

TEST(StrengthSpacing, PowerSpacesTheGridEvenlyInGToThePower) {
  const auto logGrid = Objective::inputGrid(trials(), 5);
  const auto cubeGrid = Objective::inputGrid(trials(), 5, 1.0 / 3.0);
  ASSERT_EQ(logGrid.size(), 25u);
  ASSERT_EQ(cubeGrid.size(), 25u);
  // Same ends, other spacing: rows j = 0..4 are at index 5 j.
  EXPECT_NEAR(cubeGrid[0].second, logGrid[0].second, 1e-9);
  EXPECT_NEAR(cubeGrid[20].second, logGrid[20].second, 1e-9 * logGrid[20].second);
  const auto cube = [](double g) { return std::cbrt(g); };
  for (int j = 1; j < 4; ++j)
    EXPECT_NEAR(cube(cubeGrid[5 * (j + 1)].second) - cube(cubeGrid[5 * j].second),
                cube(cubeGrid[5].second) - cube(cubeGrid[0].second), 1e-9);
  EXPECT_GT(cubeGrid[10].second, logGrid[10].second) << "the middle row lies higher than the geometric one";
}
