// TuneOptions::ensemble: members tuned from nearby starts, their median
// surface, one model fitted to it.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "synthetic_fixture.h"

#include "fis/paper_model.h"
#include "fis/validation.h"
#include "io/model_file.h"
#include "tuning/objective.h"
#include "tuning/parallel_runs.h"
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
  o.memberSpread = 0.01;
  o.workers = -1;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
}

// TuneOptions::memberEvaluations: the members stop at their own budget, the
// fit to their median keeps maxEvaluations.
TEST(Ensemble, MembersStopAtTheirOwnBudget) {
  TuneOptions o = smallEnsemble();
  NullProgress quiet;
  const TuneResult full = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.memberEvaluations = 100;
  const TuneResult early = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_TRUE(fis::validate(early.model).ok());
  EXPECT_LE(early.evaluations, o.ensemble * 100 + o.maxEvaluations);
  EXPECT_GT(full.evaluations, o.ensemble * 100 + o.maxEvaluations);  // the bound above says something
  EXPECT_NE(early.parameters, full.parameters);
  // A member budget equal to the limit is the ordinary ensemble.
  o.memberEvaluations = o.maxEvaluations;
  const TuneResult same = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_EQ(io::modelToJson(same.model), io::modelToJson(full.model));
}

TEST(Ensemble, MemberBudgetNeedsAnEnsembleAndHoldsInThePullFolds) {
  NullProgress quiet;
  const fis::Engine start = fis::paperTargetSubjectModel();
  TuneOptions o = smallEnsemble();
  o.memberEvaluations = -1;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
  o.memberEvaluations = 100;
  o.ensemble = 1;
  EXPECT_THROW((void)tune(start, trials(), o, quiet), std::invalid_argument);
  // The pull's cross-validation runs one member per fold, with the member's budget.
  o.ensemble = 2;
  o.pullCandidates = {1.0, 5.0};
  const TuneResult r = tune(start, trials(), o, quiet);
  EXPECT_EQ(r.pullScores.size(), 2u);
  EXPECT_TRUE(fis::validate(r.model).ok());
}

// TuneOptions::ensembleTrim: 0.5 is the median (the ordinary ensemble), 0 the
// members' mean surface, which the fit then follows.
TEST(Ensemble, TrimRunsFromTheMedianToTheMeanSurface) {
  TuneOptions o = smallEnsemble();
  NullProgress quiet;
  const TuneResult median = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.ensembleTrim = 0.5;
  EXPECT_EQ(io::modelToJson(tune(fis::paperTargetSubjectModel(), trials(), o, quiet).model), io::modelToJson(median.model));
  o.ensembleTrim = 0.0;
  const TuneResult mean = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_TRUE(fis::validate(mean.model).ok());
  EXPECT_NE(mean.parameters, median.parameters);
  EXPECT_LE(mean.distillationErrorCm, mean.ensembleSpreadCm);
  for (double bad : {-0.1, 0.6}) {
    o.ensembleTrim = bad;
    EXPECT_THROW((void)tune(fis::paperTargetSubjectModel(), trials(), o, quiet), std::invalid_argument) << bad;
  }
}

// TuneOptions::fitStarts: fits from the closest members, the nearest kept.
// The first is the single fit, so the result is at least as close to the
// members' surface; and it is the same on any number of workers.
TEST(Ensemble, FitsFromSeveralMembersKeepTheNearest) {
  TuneOptions o = smallEnsemble();
  NullProgress quiet;
  const TuneResult one = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.fitStarts = 3;
  o.workers = 1;
  const TuneResult three = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_TRUE(fis::validate(three.model).ok());
  EXPECT_LE(three.distillationErrorCm, one.distillationErrorCm);
  EXPECT_GT(three.evaluations, one.evaluations);  // three fits counted
  o.workers = 3;
  const TuneResult parallel = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_EQ(io::modelToJson(parallel.model), io::modelToJson(three.model));
  EXPECT_EQ(parallel.evaluations, three.evaluations);
  o.fitStarts = 0;
  EXPECT_THROW((void)tune(fis::paperTargetSubjectModel(), trials(), o, quiet), std::invalid_argument);
}

// The members run on several threads; each is seeded by its index and writes
// only its own slot, so the model (its file, byte for byte) is the one the
// sequential run gives.
TEST(Ensemble, SameModelOnAnyNumberOfWorkers) {
  TuneOptions o = smallEnsemble();
  o.searchRules = true;
  o.monotone = true;
  o.objective.smoothnessWeight = 3.0;
  NullProgress quiet;
  o.workers = 1;
  const TuneResult sequential = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  for (int workers : {2, 3, 0}) {
    o.workers = workers;
    const TuneResult parallel = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
    EXPECT_EQ(io::modelToJson(parallel.model), io::modelToJson(sequential.model)) << workers << " workers";
    EXPECT_EQ(parallel.parameters, sequential.parameters);
    EXPECT_EQ(parallel.evaluations, sequential.evaluations);
    EXPECT_EQ(parallel.finalObjective, sequential.finalObjective);
    EXPECT_EQ(parallel.ensembleSpreadCm, sequential.ensembleSpreadCm);
  }
}

// Multi-start with a stochastic algorithm: NLopt's generator is per thread and
// seeded before every run, so the starts do not depend on the threads either.
TEST(Ensemble, MultiStartWithAStochasticAlgorithmIsTheSameOnAnyNumberOfWorkers) {
  TuneOptions o;
  o.algorithm = "GN_CRS2_LM";
  o.maxEvaluations = 300;
  o.starts = 3;
  NullProgress quiet;
  o.workers = 1;
  const TuneResult sequential = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.workers = 3;
  const TuneResult parallel = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_EQ(parallel.parameters, sequential.parameters);
  EXPECT_EQ(parallel.finalObjective, sequential.finalObjective);
}

// The progress callback of a parallel ensemble is never entered by two threads
// at once, and its fraction stays in [0, 1] and never goes back.
TEST(Ensemble, ParallelMembersReportOneAtATime) {
  TuneOptions o = smallEnsemble();
  o.workers = 4;
  std::atomic<int> inside{0};
  std::atomic<bool> overlapped{false};
  double last = 0.0;
  bool backwards = false;
  bool outOfRange = false;
  CallbackProgress sink([&](double fraction, std::string_view, double) {
    if (inside.fetch_add(1) != 0) overlapped = true;
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // widen the window a race would need
    if (fraction < last - 1e-12) backwards = true;
    if (fraction < 0.0 || fraction > 1.0) outOfRange = true;
    last = fraction;
    inside.fetch_sub(1);
  });
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, sink);
  EXPECT_TRUE(fis::validate(r.model).ok());
  EXPECT_FALSE(overlapped);
  EXPECT_FALSE(backwards);
  EXPECT_FALSE(outOfRange);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

TEST(ParallelRuns, EveryJobRunsOnceAndTheFirstErrorIsRethrown) {
  std::vector<int> hits(50, 0);
  runParallel(50, 3, [&](int i) { ++hits[static_cast<std::size_t>(i)]; });
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_EQ(workerCount(0, 1), 1);
  EXPECT_EQ(workerCount(8, 3), 3);
  try {
    runParallel(6, 2, [](int i) {
      if (i == 2 || i == 4) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 2");
  }
}
