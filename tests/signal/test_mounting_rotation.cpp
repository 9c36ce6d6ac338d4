// The rotation test: real recordings re-mounted by each of the 24 axis-aligned
// orientations composed with a random tilt of up to 45 deg about a random axis
// (accelerometer and gyroscope turned together, seeded), their sensor_to_body
// dropped, and the mounting estimated again.
//  - mobgap-lab (truth known, "+z,-y,+x"): the forward axis within 5 deg of the
//    truth turned the same way, and no wrong axis above the confidence threshold;
//  - movingreality-lumbar (truth unknown): the same estimate as on the original
//    recording, turned, within 5 deg.
// The truth's forward is the nominal sensor +z made horizontal about the
// estimated up: the McRoberts sensor sits pitched on the back by 2-28 deg, which
// body x rightly leaves out (docs/recording-format.md).
// STEPFIS_LONG_TESTS=1 runs 4 tilts per orientation instead of 1.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "signal/mounting_real_data.h"  // tests/signal/

using namespace stepfis;
using namespace stepfis::signal::testing;
using signal::Rotation;
using signal::Vec3;

namespace {

int tiltsPerOrientation() { return std::getenv("STEPFIS_LONG_TESTS") ? 4 : 1; }

// "Wrong" for the confidence check: farther than this from the truth. The
// forward target is 5 deg; a wrong axis (lateral or reversed) is 90-180 deg off.
constexpr double kWrongDeg = 5.0;

}  // namespace

TEST(MountingRotation, MobgapLabForwardWithinFiveDegrees) {
  const auto recordings = readDataset("mobgap-lab");
  if (recordings.empty()) GTEST_SKIP() << "datasets absent: " << datasetDir("mobgap-lab");
  const auto mountings = randomReMountings(20261221u, tiltsPerOrientation());
  int total = 0, within5 = 0, wrongAboveThreshold = 0, low = 0;
  double worst = 0.0;
  for (const auto& rec : recordings) {
    ASSERT_TRUE(rec.info.sensorToBody) << rec.stem();
    const Vec3 truthForward = rec.info.sensorToBody->row(0);
    double recWorst = 0.0;
    for (const Rotation& m : mountings) {
      const auto est = signal::estimateMounting(reMounted(rec.samples, m), *rec.info.sampleRateHz);
      const double err = std::abs(headingErrorDeg(est.forwardInSensor, m.apply(truthForward), est.upInSensor));
      const bool lowConfidence = signal::isLowMountingConfidence(est);
      ++total;
      within5 += err <= 5.0 ? 1 : 0;
      low += lowConfidence ? 1 : 0;
      if (err > kWrongDeg && !lowConfidence) {
        ++wrongAboveThreshold;
        ADD_FAILURE() << rec.stem() << ": forward " << err << " deg off with confidence " << est.confidence;
      }
      recWorst = std::max(recWorst, err);
    }
    std::printf("  %-22s %zu re-mountings, worst heading error %.2f deg\n", rec.stem().c_str(), mountings.size(), recWorst);
    worst = std::max(worst, recWorst);
  }
  std::printf("  mobgap-lab: %d of %d re-mountings within 5 deg (%.1f %%), worst %.2f deg; %d below the confidence "
              "threshold %.2f; %d more than %.0f deg off above it\n",
              within5, total, 100.0 * within5 / total, worst, low, signal::kLowMountingConfidence, wrongAboveThreshold, kWrongDeg);
  EXPECT_GE(within5, 0.99 * total);
  EXPECT_EQ(wrongAboveThreshold, 0);
}

TEST(MountingRotation, MovingRealityLumbarSameEstimateTurned) {
  const auto recordings = readDataset("movingreality-lumbar");
  if (recordings.empty()) GTEST_SKIP() << "datasets absent: " << datasetDir("movingreality-lumbar");
  const auto mountings = randomReMountings(20261222u, tiltsPerOrientation());
  int total = 0, within5 = 0, confidenceFlips = 0;
  double worst = 0.0;
  for (const auto& rec : recordings) {
    const double rate = *rec.info.sampleRateHz;
    const auto original = signal::estimateMounting(rec.samples, rate);
    for (const Rotation& m : mountings) {
      const auto est = signal::estimateMounting(reMounted(rec.samples, m), rate);
      const double err = signal::angleBetweenDeg(est.forwardInSensor, m.apply(original.forwardInSensor));
      ++total;
      within5 += err <= 5.0 ? 1 : 0;
      confidenceFlips += signal::isLowMountingConfidence(est) != signal::isLowMountingConfidence(original) ? 1 : 0;
      worst = std::max(worst, err);
      EXPECT_LE(err, 5.0) << rec.stem();
    }
  }
  std::printf("  movingreality-lumbar: %d of %d re-mountings give the original's forward turned within 5 deg, worst %.3f deg; "
              "low-confidence verdict changed in %d\n",
              within5, total, worst, confidenceFlips);
  EXPECT_EQ(within5, total);
}
