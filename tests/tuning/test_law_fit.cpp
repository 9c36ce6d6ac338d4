// The fuzzy model fitted to a subject's law (tuning/law_fit.h) and the staged
// tuning that starts from it (TuneOptions::lawFirst, lawOnly).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "synthetic_fixture.h"

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "io/model_file.h"
#include "tuning/law_fit.h"
#include "tuning/objective.h"
#include "tuning/tune_options_check.h"
#include "tuning/tuner.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

// A law of the anchor's family, within the paper model's output range over
// the synthetic subject's steps.
AnchorSurface knownLaw() {
  AnchorSurface law;
  law.terms = 4;
  law.coefficients = {-60.0, 75.0, 10.0, -9.0};
  return law;
}

// The paper-structure model with the step-length universe widened (a
// centroid never reaches the universe's ends).
fis::Engine wideOutputModel() {
  fis::Engine e = fis::paperTargetSubjectModel();
  std::vector<std::string> names;
  for (const fis::Term& t : e.output.terms) names.push_back(t.name);
  e.output.min = 0.0;
  e.output.max = 130.0;
  e.output.terms = fis::evenTriangles(0.0, 130.0, names);
  return e;
}

TuneOptions lawOptions() {
  TuneOptions o;
  o.searchRules = true;
  o.monotone = true;
  o.maxEvaluations = 4000;
  o.objective.threads = 1;
  return o;
}

}  // namespace

TEST(OperatingRegion, HoldsTheStepsButNotTheBoxCornersNobodyWalks) {
  const LawRegion region = operatingRegion(trials());
  ASSERT_GE(region.hull.size(), 3u);
  int inside = 0, steady = 0;
  for (const TrialData& t : trials())
    for (std::size_t i = 3; i + 1 < t.steps.size(); ++i, ++steady)
      inside += region.contains(t.steps[i].frequencyHz, t.steps[i].strengthG);
  EXPECT_GE(inside, 0.9 * steady) << "the steady steps lie in the region";
  // Fast and weak, slow and strong: corners of the box, outside the band the steps form.
  const bool fastWeak = region.contains(region.frequencyHiHz, region.strengthLoG);
  const bool slowStrong = region.contains(region.frequencyLoHz, region.strengthHiG);
  EXPECT_FALSE(fastWeak && slowStrong);
  const auto grid = regionGrid(region, 20);
  EXPECT_GT(grid.size(), 40u);
  EXPECT_LT(grid.size(), 400u);
  for (const auto& [f, g] : grid) EXPECT_TRUE(region.contains(f, g));
}

TEST(OperatingRegion, NeedsSteadySteps) {
  EXPECT_THROW((void)operatingRegion({}), TrainingDataError);
}

TEST(LawFit, TheStartFollowsAKnownLawOverTheRegion) {
  const AnchorSurface law = knownLaw();
  const LawRegion region = operatingRegion(trials());
  const fis::Engine start = wideOutputModel();
  const auto [startRms, startMax] = lawDeparture(start, law, regionGrid(region, kLawGrid));
  NullProgress quiet;
  const LawFit fit = fitModelToLaw(start, law, region, lawOptions(), quiet);
  EXPECT_LT(fit.rmsCm, 2.5) << "start " << startRms << " cm";
  EXPECT_LT(fit.rmsCm, 0.5 * startRms);
  EXPECT_LT(fit.maxCm, startMax);
  EXPECT_GT(fit.evaluations, 100);
}

TEST(LawFit, FreeRuleWeightsBringTheCopyCloserThanTheTermsAlone) {
  // 35 cells share 7 output levels; a weight per cell moves each cell's centroid.
  const AnchorSurface law = knownLaw();
  const LawRegion region = operatingRegion(trials());
  TuneOptions o = lawOptions();
  o.maxEvaluations = 6000;
  NullProgress quiet;
  const LawFit terms = fitModelToLaw(wideOutputModel(), law, region, o, quiet);
  o.map.freeWeights = true;
  const LawFit weighted = fitModelToLaw(wideOutputModel(), law, region, o, quiet);
  std::printf("law copy: terms only %.3f cm RMS (max %.3f), with weights %.3f cm RMS (max %.3f)\n", terms.rmsCm, terms.maxCm,
              weighted.rmsCm, weighted.maxCm);
  EXPECT_LT(weighted.rmsCm, 0.9 * terms.rmsCm);
  bool moved = false;
  for (const fis::Rule& r : weighted.model.rules) moved = moved || r.weight < 1.0;
  EXPECT_TRUE(moved);
}

TEST(LawFirst, LawOnlyReturnsTheCopyAndTheStagedTuningStartsFromIt) {
  TuneOptions o = lawOptions();
  o.maxEvaluations = 600;
  o.lawFirst = o.lawOnly = true;
  NullProgress quiet;
  const fis::Engine start = wideOutputModel();
  const TuneResult copy = tune(start, trials(), o, quiet);
  EXPECT_EQ(copy.stopReason, "law only");
  EXPECT_GT(copy.lawDepartureCm, 0.0);
  // The copy holds the subject's own law (fitted on the same steps), so it
  // fits the steps far better than the start does.
  ObjectiveOptions judge;
  judge.threads = 1;
  Objective j(trials(), judge);
  const double startJ = j.dataLoss(start), copyJ = j.dataLoss(copy.model);
  EXPECT_LT(copyJ, 0.5 * startJ);
  EXPECT_NE(copy.model.metadata.provenance.find("subject's law"), std::string::npos) << copy.model.metadata.provenance;
  // Stage 3 from the copy lowers J on the steps further.
  o.lawOnly = false;
  const TuneResult staged = tune(start, trials(), o, quiet);
  EXPECT_LE(staged.finalObjective, staged.startObjective);
  EXPECT_NEAR(staged.startObjective, copy.finalObjective, 1e-9 * copy.finalObjective)
      << "stage 3 starts where law-only ends; projection " << staged.projectionError;
  EXPECT_NEAR(staged.lawDepartureCm, copy.lawDepartureCm, 1e-12);
}

TEST(LawFirst, OptionsAreChecked) {
  TuneOptions o;
  o.lawOnly = true;
  auto p = validateTuneOptions(o);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->field, TuneOptionField::LawOnly);
  EXPECT_EQ(p->message, "--law-only needs the staged tuning (--law-first)");
  o.lawFirst = true;
  EXPECT_EQ(validateTuneOptions(o), std::nullopt);
  o.lawOnly = false;
  o.fitScales = o.scalesOnly = true;
  p = validateTuneOptions(o);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->field, TuneOptionField::LawFirst);
  EXPECT_EQ(tuneOptionName(TuneOptionField::LawFirst), "law first");
}

TEST(LawFit, TheShippedWideOutputStartIsThePaperStructureWithTheWiderUniverse) {
  const auto path = std::filesystem::path(STEPFIS_SOURCE_DIR) / "fis_models" / "paper-structure-wide-output.json";
  fis::Engine shipped = io::loadModel(path);
  fis::Engine expected = wideOutputModel();
  shipped.metadata = expected.metadata;  // its own name and notes
  for (std::size_t t = 0; t < expected.output.terms.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(shipped.output.terms[t].params[k], expected.output.terms[t].params[k], 1e-9);
  shipped.output.terms = expected.output.terms;
  EXPECT_TRUE(shipped == expected) << "only the step-length universe and its terms differ from the paper-structure model";
}
