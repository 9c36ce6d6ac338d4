// The prior's two scales (tuning/scale_fit.h): step length and strength.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "synthetic_fixture.h"

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/validation.h"
#include "tuning/progress.h"
#include "tuning/scale_fit.h"
#include "tuning/tuner.h"
#include "tuning/walk_selection.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

// The trials with every target (per step) replaced by `model`'s length at the step.
std::vector<TrialData> labelledBy(const fis::Engine& model) {
  std::vector<TrialData> out = trials();
  fis::Evaluator ev(model);
  for (TrialData& t : out) {
    t.truth = TruthKind::TrueSteps;
    t.targetCm.clear();
    for (const auto& s : t.steps) t.targetCm.push_back(ev.stepLength(s.frequencyHz, s.strengthG));
    t.matchedSteps = t.stepCount();
  }
  return out;
}

}  // namespace

TEST(ScaleFit, ScalesActExactlyOnLengthAndStrength) {
  const fis::Engine prior = fis::paperTargetSubjectModel();
  const fis::Engine scaled = scaledModel(prior, {1.25, 2.0});
  ASSERT_TRUE(fis::validate(scaled).ok());
  fis::Evaluator a(prior), b(scaled);
  for (double f : {1.1, 1.6, 2.2})
    for (double g : {2.0, 6.0, 11.0})  // inside the prior's strength universe, so nothing clamps differently
      EXPECT_NEAR(b.stepLength(f, 2.0 * g), 1.25 * a.stepLength(f, g), 1e-4) << f << " " << g;
  EXPECT_THROW((void)scaledModel(prior, {0.0, 1.0}), std::invalid_argument);
  // Any scale gives a valid model (the range ends stay covered to the last ulp).
  for (double s = 0.5; s <= 2.0; s += 0.0137)
    EXPECT_TRUE(fis::validate(scaledModel(prior, {s, 2.5 - s})).ok()) << s;
}

TEST(ScaleFit, RecoversKnownScales) {
  const fis::Engine prior = fis::paperTargetSubjectModel();
  const std::vector<TrialData> data = labelledBy(scaledModel(prior, {1.15, 0.8}));
  const ScaleFit fit = fitScales(prior, data, ObjectiveOptions{});
  EXPECT_NEAR(fit.scales.length, 1.15, 0.01);
  EXPECT_NEAR(fit.scales.strength, 0.8, 0.02);
  EXPECT_LT(fit.objective, 0.01 * fit.priorObjective);
}

TEST(ScaleFit, ScalesOnlyReturnsTheScaledPrior) {
  const fis::Engine prior = fis::paperTargetSubjectModel();
  const std::vector<TrialData> data = labelledBy(scaledModel(prior, {0.9, 1.3}));
  TuneOptions o;
  o.fitScales = true;
  o.scalesOnly = true;
  NullProgress quiet;
  const TuneResult r = tune(prior, data, o, quiet);
  EXPECT_NEAR(r.lengthScale, 0.9, 0.01);
  EXPECT_NEAR(r.strengthScale, 1.3, 0.03);
  EXPECT_TRUE(fis::validate(r.model).ok());
  o.fitScales = false;
  EXPECT_THROW((void)tune(prior, data, o, quiet), std::invalid_argument);  // scalesOnly without fitScales
}

// TuneOptions::pullCandidates: every candidate is scored by leave-one-trial-out
// and the lowest score's pull is the one used.
TEST(PullByCrossValidation, TheLowestScoringCandidateIsUsed) {
  std::vector<TrialData> few(trials().begin(), trials().begin() + 4);
  TuneOptions o;
  o.maxEvaluations = 150;
  o.pullCandidates = {0.0, 1000.0};
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), few, o, quiet);
  ASSERT_EQ(r.pullScores.size(), 2u);
  for (double s : r.pullScores) EXPECT_TRUE(std::isfinite(s) && s > 0.0);
  const double expected = r.pullScores[0] <= r.pullScores[1] ? 0.0 : 1000.0;
  EXPECT_EQ(r.pullWeight, expected);
  EXPECT_TRUE(fis::validate(r.model).ok());
  o.pullCandidates = {-1.0};
  EXPECT_THROW((void)tune(fis::paperTargetSubjectModel(), few, o, quiet), std::invalid_argument);
}

// TuneOptions::pullFolds: leaving a marker length's walks out together is
// another cross-validation (other scores); with one length it is the same as
// leaving one trial out.
TEST(PullByCrossValidation, LengthFoldsLeaveALengthOutAndFallBackToTrials) {
  const std::vector<TrialData>& all = trials();
  ASSERT_EQ(lengthGroups(all).size(), 3u) << "30, 60 and 90 cm";
  const std::vector<TrialData> twoLengths = {all[0], all[1], all[4], all[5]};
  ASSERT_EQ(lengthGroups(twoLengths).size(), 2u);
  TuneOptions o;
  o.maxEvaluations = 150;
  o.pullCandidates = {0.0, 1000.0};
  NullProgress quiet;
  const TuneResult byTrial = tune(fis::paperTargetSubjectModel(), twoLengths, o, quiet);
  o.pullFolds = PullFolds::Lengths;
  const TuneResult byLength = tune(fis::paperTargetSubjectModel(), twoLengths, o, quiet);
  ASSERT_EQ(byLength.pullScores.size(), 2u);
  for (double s : byLength.pullScores) EXPECT_TRUE(std::isfinite(s) && s > 0.0);
  EXPECT_NE(byLength.pullScores[0], byTrial.pullScores[0]);
  // Predicting a length no kept walk has is harder than a walk whose length others share.
  EXPECT_GT(byLength.pullScores[0], byTrial.pullScores[0]);
  const std::vector<TrialData> oneLength = {all[0], all[1], all[2]};
  const TuneResult oneByLength = tune(fis::paperTargetSubjectModel(), oneLength, o, quiet);
  o.pullFolds = PullFolds::Trials;
  const TuneResult oneByTrial = tune(fis::paperTargetSubjectModel(), oneLength, o, quiet);
  EXPECT_EQ(oneByLength.pullScores, oneByTrial.pullScores);
}
