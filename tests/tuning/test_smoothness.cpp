// The objective's surface-smoothness term (ObjectiveOptions::smoothnessWeight)
// and what it does to a tuning.
#include <gtest/gtest.h>

#include "synthetic_fixture.h"

#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "tuning/objective.h"
#include "tuning/recommended_options.h"
#include "tuning/tuner.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

double loss(const fis::Engine& model, double smoothness) {
  ObjectiveOptions o;
  o.threads = 1;
  o.smoothnessWeight = smoothness;
  Objective objective(trials(), o);
  return objective.dataLoss(model);
}

// The mean squared second difference of the model's surface on the grid.
double roughness(const fis::Engine& model) { return loss(model, 1.0) - loss(model, 0.0); }

}  // namespace

TEST(Smoothness, AddsWeightTimesTheRoughnessAndLeavesTheStepsAlone) {
  const fis::Engine model = fis::paperTargetSubjectModel();
  const double plain = loss(model, 0.0);
  const double r = roughness(model);
  EXPECT_GT(r, 0.0) << "the paper model's surface is not a plane";
  EXPECT_NEAR(loss(model, 3.0) - plain, 3.0 * r, 1e-9 * (plain + r));
  ObjectiveOptions o;
  o.smoothnessWeight = 3.0;
  EXPECT_EQ(Objective(trials(), o).stepCount(), Objective(trials(), ObjectiveOptions{}).stepCount());
}

TEST(Smoothness, AFlatSurfaceHasNoRoughness) {
  // Every cell -> the middle output term (a symmetric triangle): whatever
  // fires, the centroid of the clipped term is its peak.
  fis::Engine flat = fis::paperTargetSubjectModel();
  fis::RuleTable table = *fis::ruleTableOf(flat);
  const int middle = flat.output.termCount() / 2;
  for (int r = 0; r < table.rows(); ++r)
    for (int c = 0; c < table.cols(); ++c) table.set(r, c, middle);
  fis::setRuleTable(flat, table);
  ASSERT_TRUE(fis::validate(flat).ok());
  EXPECT_NEAR(roughness(flat), 0.0, 1e-9);
}

TEST(Smoothness, BadWeightOrGridIsRefused) {
  ObjectiveOptions o;
  o.smoothnessWeight = -1.0;
  EXPECT_THROW(Objective(trials(), o), TrainingDataError);
  o.smoothnessWeight = 1.0;
  o.smoothnessGrid = 2;
  EXPECT_THROW(Objective(trials(), o), TrainingDataError);
}

TEST(Smoothness, TuningWithItGivesASmootherSurface) {
  TuneOptions rough;
  rough.maxEvaluations = 1500;
  TuneOptions smooth = rough;
  smooth.objective.smoothnessWeight = 3.0;
  NullProgress quiet;
  const TuneResult a = tune(fis::paperTargetSubjectModel(), trials(), rough, quiet);
  const TuneResult b = tune(fis::paperTargetSubjectModel(), trials(), smooth, quiet);
  EXPECT_TRUE(fis::validate(b.model).ok());
  EXPECT_LT(roughness(b.model), roughness(a.model));
  // It still fits: far better than the starting model.
  EXPECT_LT(loss(b.model, 0.0), 0.5 * loss(fis::paperTargetSubjectModel(), 0.0));
}

TEST(Smoothness, RecommendedOptionsAreTheDocumentedOnes) {
  const TuneOptions o = recommendedOptions();
  EXPECT_TRUE(o.searchRules);
  EXPECT_TRUE(o.monotone);
  EXPECT_DOUBLE_EQ(o.objective.pullWeight, 5.0);
  EXPECT_FALSE(o.objective.huberDeltaCm.has_value());
  EXPECT_DOUBLE_EQ(o.objective.smoothnessWeight, 3.0);
  EXPECT_DOUBLE_EQ(o.objective.transientWeight, 0.36);
  EXPECT_EQ(o.ensemble, 8);
  EXPECT_EQ(o.starts, 1);
}
