// Step counting on real recordings: mobgap-lab (lower-back IMU, motion-capture
// reference). test5: straight walks with every step referenced; test11:
// daily-life walks where only some bouts are referenced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "evaluate/evaluate_recording.h"
#include "io/recording_reader.h"
#include "signal/calibration_fit.h"
#include "subject/process.h"
#include "signal/step_scoring.h"  // tests/signal/step_scoring.h

namespace fs = std::filesystem;
using namespace stepfis;
using signal::testing::countInWindow;

namespace {

fs::path mobgapDir() { return fs::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab"; }

std::vector<fs::path> trials(const std::string& test) {
  std::vector<fs::path> out;
  if (!fs::is_directory(mobgapDir())) return out;
  for (const auto& e : fs::directory_iterator(mobgapDir()))
    if (e.path().extension() == ".csv" && e.path().stem().string().find("-" + test + "-") != std::string::npos)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(StepCountingMobgap, Test5StraightWalksWithinOneStep) {
  const auto files = trials("test5");
  if (files.empty()) GTEST_SKIP() << "no mobgap-lab test5 trials under " << mobgapDir();
  int reference = 0, detected = 0;
  for (const auto& f : files) {
    const io::Recording rec = io::readRecording(f);
    ASSERT_TRUE(rec.info.referenceStepCount && rec.info.walkWindowS) << f;
    const auto result = subject::processRecording(rec, subject::Subject{});
    const int n = countInWindow(result.steps, *rec.info.walkWindowS);
    std::printf("  %-24s reference %3d  detected in window %3d  (all %3zu)\n", rec.stem().c_str(),
                *rec.info.referenceStepCount, n, result.steps.size());
    reference += *rec.info.referenceStepCount;
    detected += n;
    EXPECT_LE(std::abs(n - *rec.info.referenceStepCount), 1) << rec.stem();
  }
  std::printf("  test5 total: reference %d, detected %d\n", reference, detected);
}

namespace {
// The test11 recordings through the chain with `config`: referenced true
// steps, those matched by a detected step, detections inside the bouts
// (per recording printed when `perRecording`).
struct Test11Tally {
  int total = 0, matched = 0, inBouts = 0;
};
Test11Tally tallyTest11(const std::vector<std::filesystem::path>& files, const signal::SignalConfig& config,
                        bool perRecording) {
  Test11Tally t;
  for (const auto& f : files) {
    const io::Recording rec = io::readRecording(f);
    const auto steps = subject::processRecording(rec, subject::Subject{}, subject::ProcessOptions{config}).steps;
    // Matched true steps, and detections inside a referenced bout (a run of
    // contiguous true steps): matching alone cannot see over-counting.
    const evaluate::StepEvaluation e = evaluate::scoreSteps(steps, rec);
    const int m = e.matched;
    const int b = e.detectedInReferenced;
    if (perRecording)
      std::printf("  %-24s true steps %3zu  matched %3d (%.1f %%)  detected in bouts %3d  detected %3zu\n",
                  rec.stem().c_str(), rec.info.trueSteps.size(), m,
                  100.0 * m / static_cast<double>(rec.info.trueSteps.size()), b, steps.size());
    t.total += static_cast<int>(rec.info.trueSteps.size());
    t.matched += m;
    t.inBouts += b;
  }
  return t;
}
}  // namespace

TEST(StepCountingMobgap, Test11ReferencedStepsMatched) {
  const auto files = trials("test11");
  if (files.empty()) GTEST_SKIP() << "no mobgap-lab test11 trials under " << mobgapDir();
  const auto [total, matched, inBouts] = tallyTest11(files, {}, true);
  ASSERT_GT(total, 0);
  std::printf("  test11 total: %d of %d true steps matched (%.1f %%), %d detected inside the bouts\n", matched,
              total, 100.0 * matched / total, inBouts);
  // Target 95 % (116 of 122): met, 116 (95.1 %). Splitting long intervals
  // (SignalConfig::splitLongStepRatio) raised the paper's chain from 95 to
  // 114; placing the pieces of a split interval at the rhythm when Vx shows
  // no weak valley inside it (splitAtRhythmWithoutWeakValley: the interval
  // ends a walk, it did not lose a valley) recovers the last steps of two
  // bouts (ms001 137.0 and 221.3 s). The 6 left: short steps turned on the
  // spot or shuffled (4-18 cm; Vx swings once per two steps, or its valley
  // falls 0.01 s before the step), the first step out of a slow turn on the
  // spot, and the last step of a bout whose valley comes after the last heel
  // strike. The second check: not bought by counting steps that are not
  // there (measured: 127 detected inside the bouts for 122 true steps; 129 before the limping and stale-rhythm rules).
  EXPECT_GE(matched, 116);
  EXPECT_GE(100.0 * matched / total, 95.0);
  EXPECT_LE(inBouts, total + total / 10);
}

TEST(StepCountingMobgap, Test11SplitPieces) {
  // The two fixed placements of a split interval's pieces, beside the
  // default's choice by the data: equal pieces everywhere
  // (splitAtRhythmWithoutWeakValley = false) measured 114 of 122, 126 inside
  // the bouts; the rhythm everywhere (splitPiecesAtRhythm) 116, 129 - the
  // same count as the default, but the latter also moves the one demo-subject
  // boundary the default leaves (docs/signal-chain.md).
  const auto files = trials("test11");
  if (files.empty()) GTEST_SKIP() << "no mobgap-lab test11 trials under " << mobgapDir();
  signal::SignalConfig equal;
  equal.splitAtRhythmWithoutWeakValley = false;
  const auto e = tallyTest11(files, equal, false);
  signal::SignalConfig atRhythm;
  atRhythm.splitPiecesAtRhythm = true;
  const auto r = tallyTest11(files, atRhythm, false);
  ASSERT_GT(e.total, 0);
  std::printf("  test11, equal split pieces: %d of %d true steps matched (%.1f %%), %d detected inside the bouts\n",
              e.matched, e.total, 100.0 * e.matched / e.total, e.inBouts);
  std::printf("  test11, split pieces at the rhythm: %d of %d true steps matched (%.1f %%), %d detected inside the bouts\n",
              r.matched, r.total, 100.0 * r.matched / r.total, r.inBouts);
  EXPECT_GE(e.matched, 114);
  EXPECT_GE(r.matched, 116);
  EXPECT_LE(e.inBouts, e.total + e.total / 10);
  EXPECT_LE(r.inBouts, r.total + r.total / 10);
}

TEST(StepCountingMobgap, Test11PaperChainWithoutSplitting) {
  // The paper's chain (one step per valley-to-valley interval) for comparison:
  // 95 of 122 matched. Shows what the splitting adds, and that turning it off
  // gives the paper's behaviour back.
  const auto files = trials("test11");
  if (files.empty()) GTEST_SKIP() << "no mobgap-lab test11 trials under " << mobgapDir();
  signal::SignalConfig paper;
  paper.splitLongStepRatio = 0.0;
  const auto [total, matched, inBouts] = tallyTest11(files, paper, false);
  std::printf("  test11, paper's chain: %d of %d true steps matched (%.1f %%)\n", matched, total,
              100.0 * matched / total);
  EXPECT_LE(matched, 100);
  EXPECT_GE(matched, 0.77 * total);
}

TEST(StepCountingDemoSubject, SimulatedTrialsWithinOneStep) {
  // The simulated demo subject (recordings/demo-subject), calibrated with its
  // own calibration recordings. A walk from standing has one valley-to-valley
  // interval fewer than steps; the chain counts the initiation step by
  // splitting the first interval (SignalConfig::splitLongStepRatio).
  const fs::path dir = fs::path(STEPFIS_SOURCE_DIR) / "recordings" / "demo-subject";
  if (!fs::exists(dir / "accel-calibration.csv") || !fs::exists(dir / "gyro-calibration.csv"))
    GTEST_SKIP() << "no demo-subject recordings under " << dir;
  signal::SensorCalibration cal;
  {
    const auto a = io::readRecording(dir / "accel-calibration");
    cal.accel = signal::calibrateAccelerometer(a.samples, subject::resolveSampleRate(a).value).calibration;
    const auto g = io::readRecording(dir / "gyro-calibration");
    cal.gyro = signal::calibrateGyroscope(g.samples, subject::resolveSampleRate(g).value, *g.info.turntableRateDps).calibration;
  }
  int reference = 0, miscounted = 0, trialsCounted = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const io::Recording rec = io::readRecording(f);
    if (!rec.info.referenceStepCount || rec.info.kind == io::RecordingKind::AccelCalibration || rec.info.kind == io::RecordingKind::GyroCalibration) continue;
    subject::Subject calibrated;
    calibrated.overrides.calibration = cal;
    const auto result = subject::processRecording(rec, calibrated);
    const int n = static_cast<int>(result.steps.size());
    const int off = n - *rec.info.referenceStepCount;
    std::printf("  %-24s reference %3d  detected %3d  off %+d\n", rec.stem().c_str(), *rec.info.referenceStepCount, n,
                off);
    EXPECT_LE(std::abs(off), 1) << rec.stem();
    reference += *rec.info.referenceStepCount;
    miscounted += std::abs(off);  // a step too many is as wrong as one missed
    ++trialsCounted;
  }
  ASSERT_GT(trialsCounted, 0);
  const double accuracy = 100.0 * (reference - miscounted) / reference;
  std::printf("  demo subject: %d steps miscounted of %d (%.2f %% counted right) in %d trials\n", miscounted,
              reference, accuracy, trialsCounted);
  // The paper (Table 4): at least 99.5 %, no trial off by more than one
  // (measured: every trial exact, 1016 of 1016; the paper's chain, without
  // splitting, 988).
  EXPECT_GE(accuracy, 99.5);
}
