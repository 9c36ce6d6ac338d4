#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "fis/centroid.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"

using namespace stepfis::fis;

namespace {

Engine withMode(Engine e, DefuzzMode mode, int samples) {
  e.defuzzifier = {mode, samples};
  return e;
}

// A random valid two-input model: sorted random vertices, random rule table.
Engine randomModel(std::mt19937& rng) {
  Engine e = paperTargetSubjectModel();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Variable* v : {&e.inputs[0], &e.inputs[1], &e.output}) {
    const int n = v->termCount();
    std::vector<double> peaks(static_cast<std::size_t>(n));
    for (auto& p : peaks) p = v->min + u(rng) * (v->max - v->min);
    std::sort(peaks.begin(), peaks.end());
    peaks.front() = v->min;
    peaks.back() = v->max;
    for (int i = 0; i < n; ++i) {
      const double a = i == 0 ? v->min : peaks[static_cast<std::size_t>(i - 1)] - u(rng) * 0.1 * (v->max - v->min);
      const double c = i == n - 1 ? v->max : peaks[static_cast<std::size_t>(i + 1)] + u(rng) * 0.1 * (v->max - v->min);
      v->terms[static_cast<std::size_t>(i)].params = {std::max(a, v->min - 1.0), peaks[static_cast<std::size_t>(i)],
                                                      std::min(c, v->max + 1.0), 0.0};
    }
  }
  RuleTable t(5, 7);
  std::uniform_int_distribution<int> pick(0, 6);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 7; ++c) t.set(r, c, pick(rng));
  setRuleTable(e, t);
  return e;
}

}  // namespace

TEST(Engine, PaperModelIsValidAndComplete) {
  const Engine e = paperTargetSubjectModel();
  const ValidationReport r = validate(e);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_TRUE(r.issues.empty()) << r.summary();
  auto table = ruleTableOf(e);
  ASSERT_TRUE(table.has_value());
  EXPECT_EQ(table->ruleCount(), 35);
  EXPECT_TRUE(monotonicityViolations(e, *table).empty());
}

TEST(Engine, StepLengthRisesWithStrengthAndFallsWithFrequency) {
  Evaluator ev(paperTargetSubjectModel());
  EXPECT_LT(ev.stepLength(1.5, 5.0), ev.stepLength(1.5, 20.0));
  EXPECT_GT(ev.stepLength(1.0, 12.0), ev.stepLength(2.5, 12.0));
}

TEST(Engine, ExactCentroidOfOneFullTriangleIsItsCentroid) {
  // A single fully fired triangle (a, b, c) has centroid (a + b + c) / 3.
  const Term t[] = {Term::triangle("t", 10.0, 30.0, 80.0)};
  const double clip[] = {1.0};
  const CentroidResult r = exactCentroid(t, clip, 0.0, 100.0);
  EXPECT_NEAR(r.centroid, 40.0, 1e-12);
  EXPECT_NEAR(r.area, 35.0, 1e-12);
}

TEST(Engine, ExactAgreesWithDenseSampling) {
  std::mt19937 rng(7);
  for (int m = 0; m < 10; ++m) {
    const Engine base = m == 0 ? paperTargetSubjectModel() : randomModel(rng);
    Evaluator exact(withMode(base, DefuzzMode::CentroidExact, 101));
    Evaluator dense(withMode(base, DefuzzMode::CentroidSampled, 100001));
    std::uniform_real_distribution<double> f(0.6, 3.0);
    std::uniform_real_distribution<double> s(2.0, 25.0);
    for (int i = 0; i < 50; ++i) {
      const double in[2] = {f(rng), s(rng)};
      const auto a = exact.evaluateDetailed(in);
      const auto b = dense.evaluateDetailed(in);
      ASSERT_EQ(a.noRuleFired, b.noRuleFired);
      EXPECT_NEAR(a.value, b.value, 0.01) << "model " << m << " at " << in[0] << ", " << in[1];
    }
  }
}

TEST(Engine, ClampsAndFlagsOutOfRangeInputs) {
  Evaluator ev(paperTargetSubjectModel());
  const double in[2] = {5.0, 1.0};
  const Evaluation r = ev.evaluateDetailed(in);
  EXPECT_TRUE(r.clamped(0));
  EXPECT_TRUE(r.clamped(1));
  const double edge[2] = {3.0, 2.0};
  EXPECT_DOUBLE_EQ(r.value, ev.evaluate(edge));
}

TEST(Engine, NanInputIsFlaggedNotANumber) {
  Evaluator ev(paperTargetSubjectModel());
  const double in[2] = {std::nan(""), 10.0};
  const Evaluation r = ev.evaluateDetailed(in);
  EXPECT_TRUE(r.invalidInput);
  EXPECT_TRUE(std::isnan(r.value));
}

TEST(Engine, NoRuleFiredGivesFlaggedFallback) {
  Engine e = paperTargetSubjectModel();
  RuleTable t(5, 7);
  t.set(0, 0, 3);  // only very low frequency and very weak
  setRuleTable(e, t);
  Evaluator ev(e);
  const double in[2] = {2.5, 20.0};
  const Evaluation r = ev.evaluateDetailed(in);
  EXPECT_TRUE(r.noRuleFired);
  EXPECT_DOUBLE_EQ(r.value, fallbackValue(e));
  EXPECT_FALSE(validate(e).issues.empty());  // warns about the no-rule region
}

TEST(Validation, NoRuleRegionsAreWhereTheEvaluatorFiresNothing) {
  // A sparse table: only some cells have rules, so most of the plane fires nothing.
  Engine e = paperTargetSubjectModel();
  RuleTable t(5, 7);
  t.set(0, 0, 3);
  t.set(2, 3, 4);
  t.set(4, 6, 6);
  t.set(1, 5, 2);
  setRuleTable(e, t);
  Evaluator ev(e);
  constexpr int n = 41;
  const auto gaps = noRuleRegions(e, n);
  std::size_t expected = 0;
  std::size_t k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double in[2] = {e.inputs[0].min + (e.inputs[0].max - e.inputs[0].min) * i / (n - 1),
                            e.inputs[1].min + (e.inputs[1].max - e.inputs[1].min) * j / (n - 1)};
      if (!ev.evaluateDetailed(in).noRuleFired) continue;
      ++expected;
      ASSERT_LT(k, gaps.size());
      EXPECT_EQ(gaps[k].first, in[0]);  // same points, same order (frequency outer)
      EXPECT_EQ(gaps[k].second, in[1]);
      ++k;
    }
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(gaps.size(), expected);
  EXPECT_TRUE(noRuleRegions(paperTargetSubjectModel(), n).empty());
}

TEST(Validation, NamesTheProblem) {
  Engine e = paperTargetSubjectModel();
  e.inputs[1].terms[2].params = {10.0, 8.0, 12.0, 0.0};
  e.rules[3].outputTerm = 9;
  const ValidationReport r = validate(e);
  ASSERT_FALSE(r.ok());
  const std::string s = r.summary();
  EXPECT_NE(s.find("inputs[1].terms[2]"), std::string::npos) << s;
  EXPECT_NE(s.find("rules[3]"), std::string::npos) << s;
  EXPECT_THROW(Evaluator{e}, std::invalid_argument);
}

TEST(Validation, FindsCoverageHoles) {
  Engine e = paperTargetSubjectModel();
  // Shrink the middle frequency term so that it no longer meets its neighbours.
  e.inputs[0].terms[1].params = {1.2, 1.2, 1.3, 0.0};
  e.inputs[0].terms[2].params = {1.7, 1.8, 2.4, 0.0};
  e.inputs[0].terms[0].params = {0.6, 0.6, 1.0, 0.0};
  const auto holes = coverageHoles(e.inputs[0]);
  ASSERT_FALSE(holes.empty());
  EXPECT_NEAR(holes.front().lo, 1.0, 1e-6);
  EXPECT_NEAR(holes.front().hi, 1.2, 1e-6);
  EXPECT_FALSE(validate(e).ok());
}

TEST(Validation, EmptyRulesIsAnError) {
  Engine e = paperTargetSubjectModel();
  e.rules.clear();
  EXPECT_FALSE(validate(e).ok());
}

TEST(Engine, ReloadGivesTheSameValuesAsAFreshEvaluator) {
  std::mt19937 rng(11);
  Evaluator reused(paperTargetSubjectModel(), AssumeValid{});
  for (int m = 0; m < 5; ++m) {
    const Engine e = randomModel(rng);
    reused.reload(e, AssumeValid{});
    Evaluator fresh(e);
    for (double f : {0.7, 1.3, 2.2, 2.9})
      for (double s : {3.0, 9.5, 17.0, 24.0}) EXPECT_DOUBLE_EQ(reused.stepLength(f, s), fresh.stepLength(f, s));
  }
  // A different rule table changes the shape: reload must pick it up.
  Engine e = paperTargetSubjectModel();
  RuleTable t(5, 7, 0);
  setRuleTable(e, t);
  reused.reload(e, AssumeValid{});
  EXPECT_DOUBLE_EQ(reused.stepLength(1.5, 12.0), Evaluator(e).stepLength(1.5, 12.0));
}

TEST(RuleTableCell, EditsOneCellInPlaceAndKeepsTheWeights) {
  Engine e = paperTargetSubjectModel();
  for (std::size_t i = 0; i < e.rules.size(); ++i) e.rules[i].weight = 0.2 + 0.02 * static_cast<double>(i);
  const Engine before = e;
  const Rule target = e.rules[12];
  const int row = target.antecedents[0].term, col = target.antecedents[1].term;
  setTableCell(e, row, col, (target.outputTerm + 1) % e.output.termCount());
  ASSERT_EQ(e.rules.size(), before.rules.size());
  EXPECT_EQ(e.rules[12].weight, target.weight);
  EXPECT_NE(e.rules[12].outputTerm, target.outputTerm);
  const std::vector<double> w = cellWeights(e);
  ASSERT_EQ(w.size(), 35U);
  EXPECT_EQ(w[static_cast<std::size_t>(row * 7 + col)], target.weight);
  setTableCell(e, row, col, kNoRule);
  EXPECT_EQ(e.rules.size(), before.rules.size() - 1);
  EXPECT_EQ(cellWeights(e)[static_cast<std::size_t>(row * 7 + col)], 1.0);  // no rule: weight 1
  setTableCell(e, row, col, target.outputTerm);
  EXPECT_EQ(e.rules.back().weight, 1.0);
  EXPECT_EQ(e.rules.back().outputTerm, target.outputTerm);
  EXPECT_TRUE(consequentTableOf(e).has_value());
  EXPECT_THROW(setTableCell(e, 5, 0, 0), std::out_of_range);
  EXPECT_THROW(setTableCell(e, 0, 0, 7), std::out_of_range);
}
