// The mounting estimate with standing periods of any length, or none, on the
// real mobgap-lab recordings (truth known: sensor_to_body "+z,-y,+x"):
//  - none: only the samples from the first reference step's start to the last
//    one's end (the walk, no standing before or after);
//  - long: the recording after two minutes of standing, made of the
//    recording's own quietest 2 s looped (real sensor noise and posture; the
//    joins are a few mg apart).
// Never a wrong axis (more than 30 deg off: lateral or reversed) above the
// confidence threshold; with the long standing every heading within 5 deg.
// Measured (docs/signal-chain.md): without standing 4 of 8 within 5 deg, two
// at 5.2 and 5.6 deg, and the two shortest walks (3.1 and 5.3 s) 90 deg off
// and flagged; after 120 s of standing 8 of 8 within 5 deg (worst 3.54).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "signal/mounting_real_data.h"  // tests/signal/

using namespace stepfis;
using namespace stepfis::signal::testing;
using signal::ImuSample;
using signal::Vec3;

namespace {

std::vector<ImuSample> walkOnly(const io::Recording& rec) {
  const double t0 = rec.info.trueSteps.front().tStart, t1 = rec.info.trueSteps.back().tEnd;
  std::vector<ImuSample> out;
  for (const auto& s : rec.samples)
    if (s.t >= t0 && s.t <= t1) out.push_back(s);
  return out;
}

// The 2 s window with the least accelerometer-magnitude variance.
std::size_t quietestStart(const std::vector<ImuSample>& s, std::size_t n) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t i = 0; i + n <= s.size(); i += n / 4) {
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t k = i; k < i + n; ++k) {
      const double m = std::sqrt(dot3(s[k].accel, s[k].accel));
      sum += m;
      sum2 += m * m;
    }
    const double var = sum2 / static_cast<double>(n) - (sum / static_cast<double>(n)) * (sum / static_cast<double>(n));
    if (var < best) {
      best = var;
      at = i;
    }
  }
  return at;
}

std::vector<ImuSample> afterLongStanding(const io::Recording& rec, double standingS) {
  const double rate = *rec.info.sampleRateHz;
  const auto n = static_cast<std::size_t>(2.0 * rate);
  const std::size_t q = quietestStart(rec.samples, n);
  std::vector<ImuSample> out;
  const auto total = static_cast<std::size_t>(standingS * rate);
  for (std::size_t k = 0; k < total; ++k) {
    ImuSample s = rec.samples[q + k % n];
    s.t = static_cast<double>(k) / rate;
    out.push_back(s);
  }
  const double shift = static_cast<double>(total) / rate - rec.samples.front().t;
  for (ImuSample s : rec.samples) {
    s.t += shift;
    out.push_back(s);
  }
  return out;
}

// Farther than this from the truth is a wrong axis, not an imprecise one.
constexpr double kWrongAxisDeg = 30.0;

struct Tally {
  int right = 0, flagged = 0, wrongAboveThreshold = 0;
  double worst = 0.0;
};

void score(const io::Recording& rec, const std::vector<ImuSample>& samples, const char* what, Tally& t) {
  const auto est = signal::estimateMounting(samples, *rec.info.sampleRateHz);
  const double err = std::abs(headingErrorDeg(est.forwardInSensor, rec.info.sensorToBody->row(0), est.upInSensor));
  const bool low = signal::isLowMountingConfidence(est);
  std::printf("  %-22s %-14s %6.1f s: heading error %6.2f deg, confidence %.2f%s\n", rec.stem().c_str(), what,
              samples.back().t - samples.front().t, err, est.confidence, low ? " (flagged)" : "");
  if (err <= 5.0) ++t.right;
  if (low) ++t.flagged;
  t.worst = std::max(t.worst, err);
  if (err > kWrongAxisDeg && !low) {
    ++t.wrongAboveThreshold;
    ADD_FAILURE() << rec.stem() << " " << what << ": forward " << err << " deg off with confidence " << est.confidence;
  }
}

}  // namespace

TEST(MountingStanding, NoStandingOrTwoMinutesOfItKeepForwardOrFlagIt) {
  const auto recordings = readDataset("mobgap-lab");
  if (recordings.empty()) GTEST_SKIP() << "datasets absent: " << datasetDir("mobgap-lab");
  Tally none, longStanding;
  for (const auto& rec : recordings) {
    ASSERT_TRUE(rec.info.sensorToBody && !rec.info.trueSteps.empty()) << rec.stem();
    score(rec, walkOnly(rec), "no standing", none);
    score(rec, afterLongStanding(rec, 120.0), "120 s standing", longStanding);
  }
  const auto n = static_cast<int>(recordings.size());
  std::printf("  no standing: %d of %d within 5 deg, %d flagged; after 120 s standing: %d of %d within 5 deg (worst %.2f), "
              "%d flagged\n",
              none.right, n, none.flagged, longStanding.right, n, longStanding.worst, longStanding.flagged);
  EXPECT_EQ(none.wrongAboveThreshold, 0);
  EXPECT_EQ(longStanding.wrongAboveThreshold, 0);
  // Standing adds a cue ("up"), it must not take forward away.
  EXPECT_EQ(longStanding.right, n);
}
