// The feature span (SignalConfig::featureSpan): per-step features averaged
// with neighbours that share a valley, without changing the steps.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "fis/paper_model.h"
#include "signal/step_feature_span.h"
#include "subject/model_feature_span.h"

using namespace stepfis::signal;

namespace {

StepFeatures step(double tStart, double duration, double strength) {
  StepFeatures s;
  s.tStart = tStart;
  s.tEnd = tStart + duration;
  s.frequencyHz = 1.0 / duration;
  s.strengthG = strength;
  s.verticalMaxG = 0.2;
  s.verticalMinG = -0.2;
  return s;
}

// A walk whose valleys alternate late / early: 0.6 s steps become 0.7, 0.5, 0.7, ...
// with strengths following the durations; then a pause and one more step.
std::vector<StepFeatures> alternating() {
  std::vector<StepFeatures> out;
  double t = 1.0;
  for (int i = 0; i < 8; ++i) {
    const double d = i % 2 == 0 ? 0.7 : 0.5;
    out.push_back(step(t, d, 10.0 * d));
    t += d;
  }
  out.push_back(step(t + 3.0, 0.6, 6.0));  // after a pause: no neighbour
  return out;
}

std::vector<StepFeatures> through(StepFeatureSpan span, const std::vector<StepFeatures>& in, std::vector<bool>* flags = nullptr) {
  StepSpanFilter filter(span);
  std::vector<StepFeatures> out;
  bool init = false;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (const auto s = filter.push(in[i], i == 0, &init)) {
      out.push_back(*s);
      if (flags) flags->push_back(init);
    }
  while (const auto s = filter.flush(&init)) {
    out.push_back(*s);
    if (flags) flags->push_back(init);
  }
  return out;
}

}  // namespace

TEST(StepFeatureSpan, StepLeavesEveryStepAsItIs) {
  const auto in = alternating();
  const auto out = through(StepFeatureSpan::Step, in);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].frequencyHz, in[i].frequencyHz);
    EXPECT_EQ(out[i].strengthG, in[i].strengthG);
  }
}

TEST(StepFeatureSpan, PairAndCentredStrideCancelAnAlternatingValley) {
  const auto in = alternating();
  for (StepFeatureSpan span : {StepFeatureSpan::PreviousPair, StepFeatureSpan::CentredStride}) {
    std::vector<bool> flags;
    const auto out = through(span, in, &flags);
    ASSERT_EQ(out.size(), in.size()) << stepFeatureSpanName(span);
    // Inside the walk every step is back at the 0.6 s rhythm (Eq. 6 on the mean step time).
    for (std::size_t i = 1; i + 2 < in.size(); ++i) {
      EXPECT_NEAR(out[i].frequencyHz, 1.0 / 0.6, 1e-9) << stepFeatureSpanName(span) << " step " << i;
      EXPECT_NEAR(out[i].strengthG, 6.0, 1e-9) << i;
    }
    for (std::size_t i = 0; i < in.size(); ++i) {
      EXPECT_EQ(out[i].tStart, in[i].tStart);  // times and Weinberg's feature unchanged
      EXPECT_EQ(out[i].tEnd, in[i].tEnd);
      EXPECT_EQ(out[i].weinbergFeature(), in[i].weinbergFeature());
      EXPECT_EQ(flags[i], i == 0) << i;  // the initiation flag stays with its step
    }
    // The step after the pause has no neighbour: its own features.
    EXPECT_DOUBLE_EQ(out.back().frequencyHz, in.back().frequencyHz);
    EXPECT_DOUBLE_EQ(out.back().strengthG, in.back().strengthG);
  }
  // The walk's first step: the pair has no step before it, the centred
  // stride only the one after (weights 2/3, 1/3).
  EXPECT_DOUBLE_EQ(through(StepFeatureSpan::PreviousPair, in)[0].frequencyHz, in[0].frequencyHz);
  EXPECT_NEAR(through(StepFeatureSpan::CentredStride, in)[0].frequencyHz, 3.0 / (2 * 0.7 + 0.5), 1e-9);
}

TEST(StepFeatureSpan, CentredStrideHoldsOneStepUntilFlushed) {
  StepSpanFilter filter(StepFeatureSpan::CentredStride);
  bool init = true;
  EXPECT_FALSE(filter.push(step(0.0, 0.6, 6.0), false, &init).has_value());
  EXPECT_TRUE(filter.push(step(0.6, 0.6, 6.0), false, &init).has_value());
  EXPECT_TRUE(filter.flush(&init).has_value());
  EXPECT_FALSE(filter.flush(&init).has_value());
}

TEST(StepFeatureSpan, NamesRoundTrip) {
  for (StepFeatureSpan span : {StepFeatureSpan::Step, StepFeatureSpan::PreviousPair, StepFeatureSpan::CentredStride})
    EXPECT_EQ(parseStepFeatureSpan(stepFeatureSpanName(span)), span);
  EXPECT_FALSE(parseStepFeatureSpan("stride").has_value());
}

TEST(ModelFeatureSpan, ATunedSpanIsRecordedAndAMismatchNamesBothSpans) {
  stepfis::fis::Engine model = stepfis::fis::paperTargetSubjectModel();
  // A file without the record is for the paper's per-step features.
  EXPECT_FALSE(stepfis::subject::featureSpanMismatch(model, StepFeatureSpan::Step));
  const auto unrecorded = stepfis::subject::featureSpanMismatch(model, StepFeatureSpan::CentredStride);
  ASSERT_TRUE(unrecorded);
  EXPECT_NE(unrecorded->find("over 'step'"), std::string::npos) << *unrecorded;
  EXPECT_NE(unrecorded->find("over 'centred'"), std::string::npos) << *unrecorded;

  stepfis::subject::recordFeatureSpan(model, StepFeatureSpan::PreviousPair);
  EXPECT_EQ(model.metadata.extra.at(stepfis::subject::kFeatureSpanKey), "pair");
  EXPECT_FALSE(stepfis::subject::featureSpanMismatch(model, StepFeatureSpan::PreviousPair));
  const auto perStep = stepfis::subject::featureSpanMismatch(model, StepFeatureSpan::Step);
  ASSERT_TRUE(perStep);
  EXPECT_NE(perStep->find("--feature-span pair"), std::string::npos) << *perStep;
  // Back to the paper's features: no record left behind.
  stepfis::subject::recordFeatureSpan(model, StepFeatureSpan::Step);
  EXPECT_EQ(model.metadata.extra.count(stepfis::subject::kFeatureSpanKey), 0U);
}

TEST(ModelFeatureSpan, ARequestWinsThenTheRecordThenTheStep) {
  using stepfis::subject::featureSpanFor;
  stepfis::fis::Engine model = stepfis::fis::paperTargetSubjectModel();
  EXPECT_EQ(featureSpanFor(model), StepFeatureSpan::Step);  // no record: the paper's
  EXPECT_EQ(featureSpanFor(model, StepFeatureSpan::CentredStride), StepFeatureSpan::CentredStride);
  stepfis::subject::recordFeatureSpan(model, StepFeatureSpan::PreviousPair);
  EXPECT_EQ(featureSpanFor(model), StepFeatureSpan::PreviousPair);
  EXPECT_EQ(featureSpanFor(model, StepFeatureSpan::Step), StepFeatureSpan::Step);
  EXPECT_EQ(featureSpanFor(model, StepFeatureSpan::CentredStride), StepFeatureSpan::CentredStride);
  // A request other than the record keeps its warning.
  EXPECT_TRUE(stepfis::subject::featureSpanMismatch(model, featureSpanFor(model, StepFeatureSpan::Step)));
  EXPECT_FALSE(stepfis::subject::featureSpanMismatch(model, featureSpanFor(model)));
}

TEST(ModelFeatureSpan, AnUnreadableRecordIsAnErrorNamingTheFieldAndTheValue) {
  stepfis::fis::Engine model = stepfis::fis::paperTargetSubjectModel();
  model.metadata.extra[stepfis::subject::kFeatureSpanKey] = "stride";
  try {
    (void)stepfis::subject::featureSpanFor(model);
    FAIL() << "an unknown span was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("feature_span"), std::string::npos) << what;
    EXPECT_NE(what.find("'stride'"), std::string::npos) << what;
  }
  // A request does not read the record.
  EXPECT_EQ(stepfis::subject::featureSpanFor(model, StepFeatureSpan::PreviousPair), StepFeatureSpan::PreviousPair);
}
