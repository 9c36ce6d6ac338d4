// The tuner on synthetic data of the demo subject's size: it improves the
// model, keeps it valid, honours the rule constraints, stops when asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "synthetic_fixture.h"

#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "tuning/algorithms.h"
#include "tuning/cross_validation.h"
#include "tuning/synthetic_trials.h"
#include "tuning/table_report.h"
#include "tuning/tuner.h"
#include "tuning/weinberg.h"

using namespace stepfis;
using namespace stepfis::tuning;

TEST(Tuner, ImprovesOnThePaperModelAndStaysValid) {
  TuneOptions o;
  o.maxEvaluations = 1500;
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_LT(r.finalObjective, 0.5 * r.startObjective) << r.startObjective << " -> " << r.finalObjective;
  EXPECT_LE(r.evaluations, o.maxEvaluations);
  EXPECT_TRUE(fis::validate(r.model).ok());
  EXPECT_FALSE(r.cancelled);
  EXPECT_NE(r.model.metadata.provenance.find("LN_BOBYQA"), std::string::npos);
}

TEST(Tuner, EveryOfferedAlgorithmRunsAndReturnsAValidModel) {
  for (const AlgorithmInfo& a : availableAlgorithms()) {
    TuneOptions o;
    o.algorithm = std::string(a.name);
    o.maxEvaluations = 300;
    o.map.freeFeet = false;
    NullProgress quiet;
    const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
    EXPECT_TRUE(fis::validate(r.model).ok()) << a.name;
    EXPECT_LE(r.finalObjective, r.startObjective + 1e-9) << a.name;
    EXPECT_LE(r.evaluations, 300) << a.name;
  }
}

TEST(Tuner, SameSeedSameResult) {
  TuneOptions o;
  o.algorithm = "GN_CRS2_LM";
  o.maxEvaluations = 400;
  o.seed = 11;
  NullProgress quiet;
  const TuneResult a = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  const TuneResult b = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_EQ(a.parameters, b.parameters);
}

TEST(Tuner, UnknownAlgorithmListsTheValidOnes) {
  TuneOptions o;
  o.algorithm = "LN_BOBYQUA";
  NullProgress quiet;
  try {
    (void)tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("LN_BOBYQUA"), std::string::npos);
    EXPECT_NE(m.find("GN_DIRECT_L"), std::string::npos) << m;
    EXPECT_NE(m.find("LN_NELDERMEAD"), std::string::npos) << m;
  }
}

TEST(Tuner, RuleSearchWithMonotonicityKeepsTheTableMonotone) {
  TuneOptions o;
  o.maxEvaluations = 2000;
  o.searchRules = true;
  o.monotone = true;
  NullProgress quiet;
  const fis::Engine start = fis::paperTargetSubjectModel();
  const TuneResult r = tune(start, trials(), o, quiet);
  const auto table = fis::ruleTableOf(r.model);
  ASSERT_TRUE(table.has_value());
  EXPECT_TRUE(fis::monotonicityViolations(r.model, *table).empty());
  EXPECT_TRUE(fis::validate(r.model).ok());
  // Without the rule search, from the same budget, the objective is no better.
  TuneOptions plain = o;
  plain.searchRules = false;
  plain.monotone = false;  // monotone constrains the rule search: without it, it is refused
  const TuneResult p = tune(start, trials(), plain, quiet);
  EXPECT_LE(r.finalObjective, p.finalObjective * 1.05);
}

TEST(Tuner, RuleSearchNeedsATableModel) {
  fis::Engine e = fis::paperTargetSubjectModel();
  e.rules[0].connective = fis::Connective::Or;
  TuneOptions o;
  o.searchRules = true;
  o.maxEvaluations = 200;
  NullProgress quiet;
  EXPECT_THROW((void)tune(e, trials(), o, quiet), std::invalid_argument);
  // A table whose cells carry weights is still a table (free rule weights).
  e = fis::paperTargetSubjectModel();
  e.rules[0].weight = 0.5;
  const TuneResult r = tune(e, trials(), o, quiet);
  EXPECT_EQ(r.model.rules[0].weight, 0.5) << "weights not free: the start's stay";
}

TEST(Tuner, CancellationStopsEarlyWithAValidModel) {
  int reports = 0;
  CallbackProgress progress([&](double, std::string_view, double) { ++reports; });
  TuneOptions o;
  o.maxEvaluations = 1000000;
  o.relativeTolerance = 0.0;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    progress.requestCancel();
  });
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, progress);
  canceller.join();
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.stopReason, "cancelled");
  EXPECT_LT(r.seconds, 5.0);
  EXPECT_GE(reports, 2);
  EXPECT_TRUE(fis::validate(r.model).ok());
  EXPECT_LE(r.finalObjective, r.startObjective);
}

TEST(Tuner, TimeLimitIsHonoured) {
  TuneOptions o;
  o.maxEvaluations = 1000000;
  o.maxTimeS = 0.5;
  o.relativeTolerance = 0.0;
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_LT(r.seconds, 2.0);
}

TEST(Tuner, PullKeepsTheModelCloserToTheStart) {
  TuneOptions o;
  o.maxEvaluations = 800;
  NullProgress quiet;
  const TuneResult free = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.objective.pullWeight = 1000.0;
  const TuneResult pulled = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  const ParameterMap map(fis::paperTargetSubjectModel(), o.map);
  const auto dist = [&](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - map.initial()[i]) * (x[i] - map.initial()[i]);
    return s;
  };
  EXPECT_LT(dist(pulled.parameters), dist(free.parameters));
}

TEST(Tuner, HuberLossResistsOutlierSteps) {
  // Corrupt a tenth of the targets badly; Huber's fit should stay closer to the clean truth.
  std::vector<TrialData> noisy = trials();
  for (auto& t : noisy)
    for (std::size_t i = 0; i < t.targetCm.size(); i += 10) t.targetCm[i] += 40.0;
  TuneOptions o;
  o.maxEvaluations = 1500;
  NullProgress quiet;
  const TuneResult squared = tune(fis::paperTargetSubjectModel(), noisy, o, quiet);
  o.objective.huberDeltaCm = 3.0;
  const TuneResult huber = tune(fis::paperTargetSubjectModel(), noisy, o, quiet);
  const auto cleanError = [&](const fis::Engine& m) {
    double worst = 0;
    for (const auto& t : trials()) worst = std::max(worst, std::abs(estimateFuzzy(m, t).meanCm - t.referenceMeanStepCm()));
    return worst;
  };
  EXPECT_LT(cleanError(huber.model), cleanError(squared.model));
}

TEST(CrossValidation, OneFoldPerTrialAndAReport) {
  SyntheticOptions so;
  so.frequenciesHz = {1.0, 2.0};
  so.stepsPerTrial = 30;
  const auto small = syntheticTrials(so);
  TuneOptions o;
  o.maxEvaluations = 300;
  NullProgress quiet;
  const auto folds = crossValidate(fis::paperTargetSubjectModel(), small, o, quiet);
  ASSERT_EQ(folds.size(), small.size());
  const TuneResult all = tune(fis::paperTargetSubjectModel(), small, o, quiet);
  const double k = fitWeinberg(small).k;
  EXPECT_NEAR(k, 48.0, 2.0);
  const Table4Report rep = buildReport(all.model, k, small, folds);
  ASSERT_TRUE(rep.cvFuzzy.has_value());
  EXPECT_EQ(rep.rows.size(), small.size());
  EXPECT_EQ(rep.referenceSteps, 30 * 6);
  const std::string md = toMarkdown(rep);
  EXPECT_NE(md.find("| FL mean | FL std | 4th-r mean | 4th-r std |"), std::string::npos);
  EXPECT_NE(md.find("CV FL dist"), std::string::npos);
  const auto j = nlohmann::json::parse(toJson(rep));
  EXPECT_EQ(j["trials"].size(), small.size());
  EXPECT_TRUE(j["cv_fuzzy"].contains("distance_error_pct"));
  const std::string csv = toCsv(rep);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(small.size()) + 1);
  EXPECT_THROW((void)crossValidate(fis::paperTargetSubjectModel(), {small[0]}, o, quiet), TrainingDataError);
}

TEST(CrossValidation, AFoldThatCannotBeTunedIsReportedAndTheOthersRun) {
  SyntheticOptions so;
  so.frequenciesHz = {1.5};
  so.stepsPerTrial = 30;
  std::vector<TrialData> trials = syntheticTrials(so);
  ASSERT_GE(trials.size(), 2U);
  // A walk with no reference at all: tuned on alone, the objective has nothing to fit.
  TrialData bare = trials.back();
  bare.name = "bare";
  std::fill(bare.targetCm.begin(), bare.targetCm.end(), std::nan(""));
  bare.truth = TruthKind::DistanceOnly;
  bare.markerStepLengthCm.reset();
  bare.referenceDistanceM.reset();
  bare.referenceStepCount.reset();
  bare.matchedSteps = 0;
  const std::vector<TrialData> two = {trials.front(), bare};
  TuneOptions o;
  o.maxEvaluations = 200;
  NullProgress quiet;
  const auto folds = crossValidate(fis::paperTargetSubjectModel(), two, o, quiet);
  ASSERT_EQ(folds.size(), 2U);
  EXPECT_TRUE(folds[1].tuned());  // without "bare": tuned on the walk with a reference
  ASSERT_FALSE(folds[0].tuned());  // without the walk with a reference: nothing to tune on
  EXPECT_NE(folds[0].failure.find("reference"), std::string::npos) << folds[0].failure;
  const Table4Report rep = buildReport(fis::paperTargetSubjectModel(), 48.0, two, folds);
  EXPECT_FALSE(rep.rows[0].cvFuzzy.has_value());
  EXPECT_FALSE(rep.rows[0].cvWeinberg.has_value());  // both methods leave it out
  EXPECT_TRUE(rep.rows[1].cvFuzzy.has_value());
  bool named = false;
  for (const std::string& n : rep.notes) {
    named = named || (n.find("without " + two[0].name + " could not be tuned") != std::string::npos);
    EXPECT_EQ(n.find("cancelled"), std::string::npos) << n;  // a failure, not a cancel
  }
  EXPECT_TRUE(named) << toMarkdown(rep);
}

TEST(Tuner, ReachesThePaperTargetsOnSyntheticData) {
  TuneOptions o;
  o.maxEvaluations = 3000;
  o.objective.huberDeltaCm = 5.0;
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  const Table4Report rep = buildReport(r.model, fitWeinberg(trials()).k, trials());
  EXPECT_LE(rep.fuzzy.distanceErrorPct, 1.4) << toMarkdown(rep);
  EXPECT_LE(rep.fuzzy.maxMeanErrorCm, 1.73 + 2.0) << toMarkdown(rep);  // synthetic first steps are deliberately short
}

TEST(Tuner, MultiStartIsNoWorseThanOneStartAndRepeatable) {
  TuneOptions o;
  o.maxEvaluations = 400;
  NullProgress quiet;
  const TuneResult one = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  o.starts = 3;
  const TuneResult three = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  const TuneResult again = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  // The first start is the single-start run itself, so the best of three cannot be worse.
  EXPECT_LE(three.finalObjective, one.finalObjective);
  EXPECT_EQ(three.startObjective, one.startObjective);
  EXPECT_GT(three.evaluations, one.evaluations);  // the budget is per start
  EXPECT_LE(three.evaluations, 3 * o.maxEvaluations);
  EXPECT_EQ(three.parameters, again.parameters);  // seeded: same options, same result
  EXPECT_TRUE(fis::validate(three.model).ok());
  o.seed = 2;
  const TuneResult otherSeed = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  EXPECT_TRUE(fis::validate(otherSeed.model).ok());
}

TEST(Tuner, BadMultiStartOptionsAreRefused) {
  NullProgress quiet;
  TuneOptions o;
  o.starts = 0;
  EXPECT_THROW((void)tune(fis::paperTargetSubjectModel(), trials(), o, quiet), std::invalid_argument);
  o.starts = 2;
  o.startSpread = 1.5;
  EXPECT_THROW((void)tune(fis::paperTargetSubjectModel(), trials(), o, quiet), std::invalid_argument);
}

TEST(Objective, TransientWeightScalesTheFirstAndLastSteps) {
  SyntheticOptions so;
  so.stepsPerTrial = 12;
  so.frequenciesHz = {1.5};
  const std::vector<TrialData> small = syntheticTrials(so);
  const fis::Engine model = fis::paperTargetSubjectModel();
  // Squared errors by hand: transient (first 2, last 1 of each trial) and steady sums.
  double transient = 0.0;
  double steady = 0.0;
  double nTransient = 0.0;
  double nSteady = 0.0;
  for (const TrialData& t : small) {
    const TrialEstimate e = estimateFuzzy(model, t);
    const std::size_t n = t.steps.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double r2 = (e.lengthsCm[i] - t.targetCm[i]) * (e.lengthsCm[i] - t.targetCm[i]);
      const bool isTransient = i < 2 || i + 1 == n;
      (isTransient ? transient : steady) += r2;
      (isTransient ? nTransient : nSteady) += 1.0;
    }
  }
  ASSERT_GT(nTransient, 0.0);
  for (double w : {1.0, 0.25, 0.0}) {
    ObjectiveOptions oo;
    oo.transientWeight = w;
    oo.threads = 1;
    Objective objective(small, oo);
    const double expected = (steady + w * transient) / (nSteady + w * nTransient);
    EXPECT_NEAR(objective.dataLoss(model), expected, 1e-9 * expected) << "weight " << w;
  }
  ObjectiveOptions bad;
  bad.transientWeight = 1.5;
  EXPECT_THROW(Objective(small, bad), TrainingDataError);
  // Every step transient and weighted 0: nothing left to fit.
  ObjectiveOptions none;
  none.transientWeight = 0.0;
  none.initiationSteps = 100;
  EXPECT_THROW(Objective(small, none), TrainingDataError);
}
