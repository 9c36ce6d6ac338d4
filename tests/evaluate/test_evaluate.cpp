// Scoring detected steps against the references a recording carries
// (evaluate/evaluate_recording.h) and the totals over recordings.
#include <gtest/gtest.h>

#include <cmath>

#include "evaluate/evaluate_recording.h"
#include "evaluate/evaluate_summary.h"
#include "io/io_error.h"
#include "sim/simulate.h"

using namespace stepfis;

namespace {

signal::StepFeatures stepEndingAt(double tEnd) {
  signal::StepFeatures s;
  s.tStart = tEnd - 0.5;
  s.tEnd = tEnd;
  s.frequencyHz = 2.0;
  return s;
}

io::Recording withMidswing(nlohmann::json left, nlohmann::json right) {
  io::Recording r;
  r.info.raw["foot_midswing_s"] = {{"left", std::move(left)}, {"right", std::move(right)}};
  return r;
}

}  // namespace

TEST(EvaluateReference, MidswingEventsOwnHalfAStepEitherSide) {
  const io::Recording rec = withMidswing({1.0, 2.0, 3.0}, {1.5, 2.5});
  evaluate::ReferenceKind kind{};
  const auto ref = evaluate::referenceSteps(rec, &kind);
  EXPECT_EQ(kind, evaluate::ReferenceKind::FootMidswing);
  ASSERT_EQ(ref.size(), 5U);
  EXPECT_DOUBLE_EQ(ref[0].tStart, 0.75);
  EXPECT_DOUBLE_EQ(ref[1].tStart, 1.25);
  EXPECT_DOUBLE_EQ(ref[1].tEnd, 1.75);
  EXPECT_DOUBLE_EQ(ref[4].tEnd, 3.25);
}

TEST(EvaluateReference, MatchesOneDetectionPerEventAndCountsTheExtraOnes) {
  const io::Recording rec = withMidswing({1.0, 2.0, 3.0}, {1.5, 2.5});
  // Two detections near 1.5 s (one extra), none near 2.5 s, one outside.
  const std::vector<signal::StepFeatures> steps{stepEndingAt(1.1), stepEndingAt(1.45), stepEndingAt(1.70),
                                                stepEndingAt(1.8), stepEndingAt(3.1), stepEndingAt(5.0)};
  const auto e = evaluate::scoreSteps(steps, rec);
  EXPECT_EQ(e.referenceSteps, 5);
  EXPECT_EQ(e.matched, 4);  // 1.0, 1.5, 2.0, 3.0
  EXPECT_EQ(e.detectedInReferenced, 5);
  EXPECT_EQ(e.detected, 6);
  EXPECT_FALSE(e.detectedInWindow);
}

TEST(EvaluateReference, CountsInsideTheWalkWindow) {
  io::Recording rec;
  rec.info.referenceStepCount = 2;
  rec.info.walkWindowS = std::array<double, 2>{1.0, 2.0};
  const auto e = evaluate::scoreSteps({stepEndingAt(0.9), stepEndingAt(1.0), stepEndingAt(2.0), stepEndingAt(2.1)}, rec);
  ASSERT_TRUE(e.detectedInWindow);
  EXPECT_EQ(*e.detectedInWindow, 2);
  EXPECT_EQ(e.matchedAgainst, evaluate::ReferenceKind::None);
}

TEST(EvaluateReference, MalformedMidswingNamesTheField) {
  io::Recording rec;
  rec.jsonPath = "walk.json";
  rec.info.raw["foot_midswing_s"] = {{"left", {1.0, "x"}}};
  try {
    (void)evaluate::referenceSteps(rec);
    FAIL() << "no error";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.field(), "foot_midswing_s.left");
    EXPECT_EQ(e.file(), "walk.json");
  }
  rec.info.raw["foot_midswing_s"] = 3;
  EXPECT_THROW((void)evaluate::referenceSteps(rec), io::IoError);
}

TEST(EvaluateMounting, KnownMountingFromARemountedCopyOrTheSidecar) {
  io::Recording rec;
  rec.info.sensorToBody = signal::parseSensorToBody("+z,-y,+x");
  auto k = evaluate::knownMounting(rec);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->field, "sensor_to_body");
  rec.info.raw["true_sensor_to_body"] = {0, 1, 0, -1, 0, 0, 0, 0, 1};
  k = evaluate::knownMounting(rec);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->field, "true_sensor_to_body");
  EXPECT_DOUBLE_EQ(k->rotation.m[1], 1.0);
  rec.info.raw["true_sensor_to_body"] = {1, 0, 0, 0, 1, 0, 0, 0, -1};  // a reflection
  EXPECT_THROW((void)evaluate::knownMounting(rec), io::IoError);
}

TEST(EvaluateRecording, SimulatedWalkScoresItsOwnTruth) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.steps = 30;
  o.seed = 3;
  o.mounting = signal::parseSensorToBody("+z,-y,+x");
  io::Recording rec = sim::simulate(o).recording;
  rec.csvPath = "sim/walk.csv";
  const auto given = evaluate::evaluateRecording(rec, nullptr, {});
  EXPECT_EQ(given.folder, "sim");
  EXPECT_EQ(given.mounting.source, evaluate::MountingSource::Sidecar);
  ASSERT_TRUE(given.mounting.errorDeg);
  EXPECT_NEAR(*given.mounting.errorDeg, 0.0, 1e-9);
  EXPECT_EQ(given.steps.matchedAgainst, evaluate::ReferenceKind::TrueSteps);
  EXPECT_EQ(given.steps.referenceSteps, 30);
  EXPECT_GE(given.steps.matched, 28);
  ASSERT_TRUE(given.distance.referenceM);
  EXPECT_FALSE(given.distance.estimatedM);  // no model

  evaluate::EvaluateOptions estimate;
  estimate.estimateMounting = true;
  const auto est = evaluate::evaluateRecording(rec, nullptr, estimate);
  EXPECT_EQ(est.mounting.source, evaluate::MountingSource::Estimated);
  ASSERT_TRUE(est.mounting.confidence && est.mounting.forwardErrorDeg);
  EXPECT_LT(*est.mounting.forwardErrorDeg, 10.0);
  ASSERT_TRUE(est.mounting.headingErrorDeg);
  EXPECT_LE(*est.mounting.headingErrorDeg, *est.mounting.forwardErrorDeg + 1e-9);  // the tilt does not count
}

TEST(EvaluateSummary, CountErrorsAddUpInBothDirections) {
  evaluate::RecordingEvaluation a, b;
  a.folder = b.folder = "set";
  a.subject = "p1";
  b.subject = "p2";
  a.steps.reference = 100;
  a.steps.detectedInWindow = 103;
  b.steps.reference = 100;
  b.steps.detectedInWindow = 97;
  a.mounting.errorDeg = 2.0;
  a.mounting.forwardErrorDeg = 1.0;
  a.mounting.headingErrorDeg = 1.0;
  const auto byFolder = evaluate::summarize({a, b}, evaluate::GroupBy::Folder);
  ASSERT_EQ(byFolder.size(), 1U);
  EXPECT_EQ(byFolder[0].countError, 6);  // an extra step is as wrong as a missed one
  EXPECT_NEAR(*byFolder[0].countAccuracyPercent(), 97.0, 1e-12);
  EXPECT_EQ(byFolder[0].mountingKnown, 1);
  EXPECT_EQ(byFolder[0].forwardWithin5Deg, 1);
  const auto bySubject = evaluate::summarize({a, b}, evaluate::GroupBy::Subject);
  ASSERT_EQ(bySubject.size(), 2U);
  EXPECT_EQ(bySubject[1].group, "p2");
  EXPECT_EQ(bySubject[1].countError, 3);
}
