// The parameter map keeps every candidate valid by construction.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/validation.h"
#include "tuning/parameter_map.h"
#include "tuning/step_predictor.h"

using namespace stepfis;
using tuning::ParameterMap;
using tuning::ParameterMapOptions;

namespace {

std::vector<double> randomVector(const ParameterMap& map, std::mt19937& rng) {
  std::vector<double> x(map.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::bernoulli_distribution corner(0.15);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lo = map.lowerBounds()[i];
    const double hi = map.upperBounds()[i];
    // Often exactly on a bound: the corners are where a careless map breaks.
    x[i] = corner(rng) ? (u(rng) < 0.5 ? lo : hi) : lo + (hi - lo) * u(rng);
  }
  return x;
}

void expectWellFormed(const fis::Variable& v, double minGap) {
  ASSERT_GE(v.terms.size(), 2u);
  EXPECT_EQ(v.terms.front().params[0], v.min);
  EXPECT_EQ(v.terms.front().params[1], v.min);  // left shoulder at the range end
  EXPECT_EQ(v.terms.back().params[1], v.max);
  EXPECT_EQ(v.terms.back().params[2], v.max);
  for (std::size_t i = 0; i + 1 < v.terms.size(); ++i) {
    EXPECT_GE(v.terms[i + 1].peak() - v.terms[i].peak(), minGap * (1 - 1e-9)) << v.name << " term " << i;
    EXPECT_LT(v.terms[i + 1].params[0], v.terms[i].params[2]) << v.name << ": neighbours must overlap";
    EXPECT_GE(v.terms[i + 1].params[0], v.terms[i].params[1]) << v.name << ": a foot passed the neighbour's peak";
    EXPECT_LE(v.terms[i].params[2], v.terms[i + 1].params[1]) << v.name << ": a foot passed the neighbour's peak";
  }
}

}  // namespace

TEST(ParameterMap, PaperModelIsExactlyRepresentable) {
  const fis::Engine start = fis::paperTargetSubjectModel();
  const ParameterMap map(start, {});
  EXPECT_EQ(map.size(), 3u * (4 + 6 + 6));
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map.names()[i].find(".gap[") != std::string::npos) {
      EXPECT_NEAR(map.initial()[i], tuning::kStartShare, 1e-12) << map.names()[i];
    }
  EXPECT_LT(map.projectionError(), 1e-12);
  const fis::Engine back = map.apply(map.initial());
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t t = 0; t < start.inputs[k].terms.size(); ++t)
      for (std::size_t p = 0; p < 3; ++p)
        EXPECT_NEAR(back.inputs[k].terms[t].params[p], start.inputs[k].terms[t].params[p], 1e-12);
  EXPECT_EQ(back.rules, start.rules);
}

TEST(ParameterMap, ThousandsOfRandomVectorsGiveValidModels) {
  // 4 configurations x 1000 vectors: each checked for order, shoulders,
  // overlap and coverage; every 4th also through the full fis::validate()
  // (which costs milliseconds), on two threads.
  const fis::Engine start = fis::paperTargetSubjectModel();
  std::mt19937 rng(2024);
  std::vector<fis::Engine> toValidate;
  int checked = 0;
  for (bool feet : {true, false}) {
    for (double minWidth : feet ? std::vector<double>{0.0, 0.02, 0.1} : std::vector<double>{0.02}) {
      ParameterMapOptions o;
      o.freeFeet = feet;
      o.minWidth = minWidth;
      const ParameterMap map(start, o);
      for (int trial = 0; trial < 1000; ++trial) {
        fis::Engine e = map.apply(randomVector(map, rng));
        expectWellFormed(e.inputs[0], minWidth * 2.4);
        expectWellFormed(e.inputs[1], minWidth * 23.0);
        expectWellFormed(e.output, minWidth * 85.0);
        for (const fis::Variable* v : {&e.inputs[0], &e.inputs[1], &e.output})
          EXPECT_TRUE(fis::coverageHoles(*v).empty()) << v->name;
        if (::testing::Test::HasFailure()) return;
        ++checked;
        if (trial % 4 == 0) toValidate.push_back(std::move(e));
      }
    }
  }
  EXPECT_EQ(checked, 4000);
  std::vector<std::string> failures(toValidate.size());
  const auto run = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const fis::ValidationReport r = fis::validate(toValidate[i]);
      if (!r.ok()) failures[i] = r.summary();
      for (const auto& issue : r.issues)
        if (issue.message.find("not ordered") != std::string::npos) failures[i] += issue.toString();
    }
  };
  std::thread half(run, 0, toValidate.size() / 2);
  run(toValidate.size() / 2, toValidate.size());
  half.join();
  for (const std::string& f : failures) ASSERT_TRUE(f.empty()) << f;
}

TEST(ParameterMap, FixedVariablesAreUntouched) {
  const fis::Engine start = fis::paperTargetSubjectModel();
  ParameterMapOptions o;
  o.freeInputs = {false, true};
  o.freeOutput = false;
  const ParameterMap map(start, o);
  EXPECT_EQ(map.size(), 18u);
  std::mt19937 rng(1);
  const fis::Engine e = map.apply(randomVector(map, rng));
  EXPECT_EQ(e.inputs[0], start.inputs[0]);
  EXPECT_EQ(e.output, start.output);
  EXPECT_NE(e.inputs[1], start.inputs[1]);
}

TEST(ParameterMap, RefusesWhatItCannotParametrise) {
  fis::Engine e = fis::paperTargetSubjectModel();
  e.inputs[1].terms[3] = fis::Term::trapezoid("M", 10, 12, 14, 16);
  try {
    const ParameterMap map(e, {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("'strength'"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("trapezoid"), std::string::npos) << err.what();
  }
  ParameterMapOptions fixedStrength;
  fixedStrength.freeInputs = {true, false};
  EXPECT_NO_THROW(ParameterMap(e, fixedStrength));
  ParameterMapOptions tooWide;
  tooWide.minWidth = 0.3;  // 6 gaps of 30 % do not fit
  EXPECT_THROW(ParameterMap(fis::paperTargetSubjectModel(), tooWide), std::invalid_argument);
}

TEST(ParameterMap, NonRuspiniStartIsProjectedAndSaysSo) {
  fis::Engine e = fis::paperTargetSubjectModel();
  // A foot beyond the neighbour's peak is outside what the map can express.
  e.inputs[0].terms[2].params[0] = e.inputs[0].terms[0].params[1] + 0.01;
  ASSERT_TRUE(fis::validate(e).ok());
  const ParameterMap map(e, {});
  EXPECT_GT(map.projectionError(), 0.01);
  EXPECT_TRUE(fis::validate(map.apply(map.initial())).ok());
}

TEST(StepPredictor, TwoThreadsGiveTheSameAsOne) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> f(0.6, 3.0);
  std::uniform_real_distribution<double> s(2.0, 25.0);
  std::vector<std::pair<double, double>> in;
  for (int i = 0; i < 1000; ++i) in.emplace_back(f(rng), s(rng));
  tuning::StepPredictor one(in, 1);
  tuning::StepPredictor two(in, 2);
  const ParameterMap map(fis::paperTargetSubjectModel(), {});
  for (int m = 0; m < 20; ++m) {
    const fis::Engine e = map.apply(randomVector(map, rng));
    const auto a = one.predict(e);
    const std::vector<double> av(a.begin(), a.end());
    const auto b = two.predict(e);
    ASSERT_EQ(b.size(), av.size());
    for (std::size_t i = 0; i < av.size(); ++i) ASSERT_EQ(av[i], b[i]);
  }
}

TEST(ParameterMap, ATunedModelWhoseGapsSpanTheWholeBoxIsKept) {
  const fis::Engine start = fis::paperTargetSubjectModel();
  const stepfis::tuning::ParameterMap map(start, {});
  // Every gap share at one end of its box or the other: ratios of 20 that
  // the start's scaling (largest share at 0.5) would clamp.
  std::vector<double> x = map.initial();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = i % 2 == 0 ? map.lowerBounds()[i] : map.upperBounds()[i];
  const fis::Engine tuned = map.apply(x);
  const stepfis::tuning::ParameterMap again(tuned, {});
  EXPECT_LT(again.projectionError(), 1e-9) << "a model the map made is one it can start from";
  const fis::Engine back = again.apply(again.initial());
  for (int v = 0; v < 2; ++v)
    for (std::size_t t = 0; t < tuned.inputs[v].terms.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(back.inputs[v].terms[t].params[k], tuned.inputs[v].terms[t].params[k], 1e-9);
}
