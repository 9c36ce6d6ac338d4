// Free rule weights (ParameterMapOptions::freeWeights): the map carries them
// within their bounds, the rule search keeps them with their cells, a weighted
// model survives its files (the law's copy with weights: test_law_fit.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>

#include "synthetic_fixture.h"

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "io/model_file.h"
#include "tuning/parameter_map.h"
#include "tuning/tuner.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

// The paper model with a different weight on every rule, all within the map's bounds.
fis::Engine weightedPaperModel() {
  fis::Engine e = fis::paperTargetSubjectModel();
  for (std::size_t r = 0; r < e.rules.size(); ++r)
    e.rules[r].weight = kMinRuleWeight + (1.0 - kMinRuleWeight) * static_cast<double>((r * 13) % 35) / 34.0;
  return e;
}

ParameterMapOptions withWeights() {
  ParameterMapOptions o;
  o.freeWeights = true;
  return o;
}

std::size_t firstWeightIndex(const ParameterMap& map) {
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map.names()[i] == "rule[0].weight") return i;
  return map.size();
}

}  // namespace

TEST(RuleWeights, TheMapRoundTripsTheStartsWeightsAndNamesThem) {
  const fis::Engine start = weightedPaperModel();
  const ParameterMap terms(start, {});
  const ParameterMap map(start, withWeights());
  ASSERT_EQ(map.size(), terms.size() + start.rules.size());
  const std::size_t first = firstWeightIndex(map);
  ASSERT_EQ(first, terms.size()) << "the weights follow the term parameters";
  EXPECT_EQ(map.names()[first + 12], "rule[12].weight");
  for (std::size_t r = 0; r < start.rules.size(); ++r) {
    EXPECT_EQ(map.initial()[first + r], start.rules[r].weight) << r;
    EXPECT_EQ(map.lowerBounds()[first + r], kMinRuleWeight);
    EXPECT_EQ(map.upperBounds()[first + r], 1.0);
  }
  EXPECT_LT(map.projectionError(), 1e-12);
  EXPECT_EQ(map.apply(map.initial()).rules, start.rules);
}

TEST(RuleWeights, WithoutTheOptionTheStartsWeightsStayAsTheyAre) {
  const fis::Engine start = weightedPaperModel();
  const ParameterMap map(start, {});
  std::mt19937 rng(3);
  std::vector<double> x = map.initial();
  for (double& v : x) v = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  EXPECT_EQ(map.apply(x).rules, start.rules);
}

TEST(RuleWeights, EveryVectorGivesWeightsWithinTheBoundsAndAValidModel) {
  const fis::Engine start = fis::paperTargetSubjectModel();
  const ParameterMap map(start, withWeights());
  const std::size_t first = firstWeightIndex(map);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> beyond(-0.5, 1.5);  // also outside the box: the map clamps
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x = map.initial();
    for (std::size_t r = 0; r < start.rules.size(); ++r) x[first + r] = beyond(rng);
    const fis::Engine e = map.apply(x);
    for (std::size_t r = 0; r < e.rules.size(); ++r) {
      EXPECT_GE(e.rules[r].weight, kMinRuleWeight);
      EXPECT_LE(e.rules[r].weight, 1.0);
      const double want = std::clamp(x[first + r], kMinRuleWeight, 1.0);
      EXPECT_EQ(e.rules[r].weight, want);
    }
    if (trial % 20 == 0) {
      EXPECT_TRUE(fis::validate(e).ok()) << fis::validate(e).summary();
    }
  }
  // A start below the floor is projected onto it, and the map says so.
  fis::Engine low = start;
  low.rules[4].weight = 0.01;
  const ParameterMap projected(low, withWeights());
  EXPECT_NEAR(projected.projectionError(), kMinRuleWeight - 0.01, 1e-12);
  EXPECT_EQ(projected.apply(projected.initial()).rules[4].weight, kMinRuleWeight);
}

TEST(RuleWeights, TheRuleSearchKeepsEachWeightWithItsCell) {
  fis::Engine model = weightedPaperModel();
  auto table = fis::consequentTableOf(model);
  ASSERT_TRUE(table.has_value());
  EXPECT_FALSE(fis::ruleTableOf(model).has_value()) << "weights below 1: not a plain table";
  const int was = table->at(2, 3);
  table->set(2, 3, was == 0 ? 1 : 0);
  const fis::Engine before = model;
  fis::setConsequents(model, *table);
  for (std::size_t r = 0; r < model.rules.size(); ++r) {
    EXPECT_EQ(model.rules[r].weight, before.rules[r].weight);
    EXPECT_EQ(model.rules[r].antecedents, before.rules[r].antecedents);
    const bool edited = model.rules[r].antecedents[0].term == 2 && model.rules[r].antecedents[1].term == 3;
    EXPECT_EQ(model.rules[r].outputTerm, edited ? table->at(2, 3) : before.rules[r].outputTerm);
  }
  fis::RuleTable holed = *table;
  holed.set(0, 0, fis::kNoRule);
  EXPECT_THROW(fis::setConsequents(model, holed), std::invalid_argument);

  // The tuner with both: the rules keep their cells and take the map's weights.
  TuneOptions o;
  o.searchRules = true;
  o.monotone = true;
  o.map.freeWeights = true;
  o.maxEvaluations = 1500;
  o.objective.threads = 1;
  NullProgress quiet;
  const TuneResult r = tune(fis::paperTargetSubjectModel(), trials(), o, quiet);
  ASSERT_TRUE(fis::consequentTableOf(r.model).has_value());
  const ParameterMap map(fis::paperTargetSubjectModel(), o.map);
  const std::size_t first = firstWeightIndex(map);
  bool moved = false;
  for (std::size_t k = 0; k < r.model.rules.size(); ++k) {
    EXPECT_EQ(r.model.rules[k].antecedents, fis::paperTargetSubjectModel().rules[k].antecedents);
    EXPECT_EQ(r.model.rules[k].weight, r.parameters[first + k]);
    moved = moved || r.model.rules[k].weight < 1.0;
  }
  EXPECT_TRUE(moved) << "no weight moved from 1";
  EXPECT_GT(r.ruleChanges, 0) << "the rule search changed no consequent";
  EXPECT_LT(r.finalObjective, r.startObjective);
  EXPECT_TRUE(fis::monotonicityViolations(r.model, *fis::consequentTableOf(r.model)).empty());
}

TEST(RuleWeights, AWeightedModelSurvivesTheModelFiles) {
  const fis::Engine model = weightedPaperModel();
  const auto dir = std::filesystem::temp_directory_path() / "stepfis_rule_weights";
  std::filesystem::create_directories(dir);
  for (const char* name : {"weighted.json", "weighted.fis"}) {
    const auto path = dir / name;
    io::saveModel(model, path);
    const fis::Engine back = io::loadModel(path);
    ASSERT_EQ(back.rules.size(), model.rules.size()) << name;
    fis::Evaluator a(model), b(back);
    for (std::size_t r = 0; r < model.rules.size(); ++r) {
      EXPECT_EQ(back.rules[r].outputTerm, model.rules[r].outputTerm) << name;
      EXPECT_NEAR(back.rules[r].weight, model.rules[r].weight, 1e-12) << name << " rule " << r;
    }
    for (double f = 1.0; f <= 2.6; f += 0.2)
      for (double g = 3.0; g <= 20.0; g += 2.5) EXPECT_NEAR(a.stepLength(f, g), b.stepLength(f, g), 1e-9) << name;
  }
  std::filesystem::remove_all(dir);
}
