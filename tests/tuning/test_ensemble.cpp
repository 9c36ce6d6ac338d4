// TuneOptions::ensemble: members tuned from nearby starts, their median
// surface, one model fitted to it.
#include <gtest/gtest.h>

#include <stdexcept>

#include "synthetic_fixture.h"

#include "fis/paper_model.h"
#include "fis/validation.h"
#include "tuning/objective.h"
#include "tuning/parameter_map.h"
#include "tuning/progress.h"
#include "tuning/tuner.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

TuneOptions smallEnsemble() {
  TuneOptions o;
  o.maxEvaluations = 300;
  o.objective.pullWeight = 5.0;
  o.ensemble = 4;
  o.memberSpread = 0.05;  // wider than the default, so that 300 evaluations give members that differ
  return o;
}

}  // namespace

TEST(Ensemble, FitsTheMembersMedianAndIsRepeatable) {
  const TuneOptions o = smallEnsemble();
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  const TuneResult again = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_TRUE(fis::validate(r.model).ok());
  EXPECT_EQ(r.parameters, again.parameters);  // members' starts are seeded
  EXPECT_GT(r.ensembleSpreadCm, 0.0);
  // The fit starts at the member closest to the median and keeps the best point,
  // so it is at least as close to the median as the members are on average.
  EXPECT_LE(r.distillationErrorCm, r.ensembleSpreadCm);
  EXPECT_LE(r.evaluations, (o.ensemble + 1) * o.maxEvaluations);
  EXPECT_LT(r.finalObjective, r.startObjective);
}

TEST(Ensemble, FinalObjectiveIsTheFittedModelsJOnTheTrials) {
  const TuneOptions o = smallEnsemble();
  NullProgress quiet;
  const fis::Engine start = fis::paperTargetSubjectModel();
  const TuneResult r = tune(start, trials(), o, quiet);
  Objective j(trials(), o.objective);
  const ParameterMap map(start, o.map);
  const double expected =
      j.dataLoss(r.model) + j.pull(r.parameters, map.initial(), map.lowerBounds(), map.upperBounds());
  EXPECT_NEAR(r.finalObjective, expected, 1e-9 * expected);
  // And the parameters are the model's: sending them through the map gives it back.
  const fis::Engine again = map.apply(r.parameters);
  for (std::size_t v = 0; v < again.inputs.size(); ++v)
    for (std::size_t t = 0; t < again.inputs[v].terms.size(); ++t)
      EXPECT_EQ(again.inputs[v].terms[t].params, r.model.inputs[v].terms[t].params) << v << " " << t;
}

TEST(Ensemble, IdenticalMembersGiveTheSingleRun) {
  TuneOptions o = smallEnsemble();
  o.memberSpread = 0.0;  // every member starts at the starting model: all the same run
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.ensemble = 1;
  const TuneResult single = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_EQ(r.ensembleSpreadCm, 0.0);
  EXPECT_EQ(r.distillationErrorCm, 0.0);
  EXPECT_EQ(r.parameters, single.parameters);
  EXPECT_EQ(r.finalObjective, single.finalObjective);
}

TEST(Ensemble, CancelledEnsembleReturnsAValidMember) {
  TuneOptions o = smallEnsemble();
  o.maxEvaluations = 200;
  // Cancel when the third of the four members starts (the fit is the fifth slot of the bar).
  CallbackProgress cancelling([&](double fraction, std::string_view, double) {
    if (fraction > 0.3) cancelling.requestCancel();
  });
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, cancelling);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.stopReason, "cancelled");
  EXPECT_TRUE(fis::validate(r.model).ok());
  EXPECT_LT(r.evaluations, o.ensemble * o.maxEvaluations);
}

TEST(Ensemble, BadEnsembleOptionsAreRefused) {
  NullProgress quiet;
  const fis::Engine start = fis::paperTargetSubjectModel();
  TuneOptions o;
  o.ensemble = 0;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
  o.ensemble = 2;
  o.starts = 2;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
  o.starts = 1;
  o.distillGrid = 2;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
  o.distillGrid = 16;
  o.memberSpread = 1.5;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
}
