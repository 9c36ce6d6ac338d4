// The mounting estimate on movingreality-lumbar against the forward axis
// checked by eye, and the confidence threshold chosen leave-one-person-out on
// the real sets (mobgap-lab: 3 people, truth known; movingreality-lumbar: 7
// people, the by-eye truth below).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "signal/mounting_real_data.h"  // tests/signal/

using namespace stepfis;
using namespace stepfis::signal::testing;
using signal::Vec3;

namespace {

// The forward axis (body x) of each movingreality-lumbar walk in sensor
// coordinates, as estimated and then checked by eye (docs/recording-format.md,
// "movingreality-lumbar"): 4 s plots of the vertical, forward and left
// acceleration (0.3-12 Hz and 6-25 Hz) with the foot sensors' mid-swing times,
// 2 walks per person. Checked: (1) the left acceleration is positive around
// each left mid-swing and negative around each right one (the pelvis over the
// stance foot accelerates towards the other side): with up, that fixes forward
// = left x up, axis and sign, independently of the estimator's cues; (2) the
// forward component repeats every step (on pp02 and pp08 it peaks just before
// each heel strike and drops at it: braking); (3) on all 7 people up is sensor
// +x and forward about sensor -z (turned -29 to +14 deg about up): the case
// lies flat on the back, z pointing backward. The estimate's own scatter is
// below what a plot shows, so the values are the estimate's, to 5 deg.
struct ExpectedForward {
  const char* stem;
  Vec3 forward;
};
constexpr ExpectedForward kMovingRealityForward[] = {
    {"mr-pp01-2FB", {+0.307, -0.011, -0.952}},
    {"mr-pp01-FBIC04", {+0.259, +0.048, -0.965}},
    {"mr-pp02-2FB", {+0.429, -0.064, -0.901}},
    {"mr-pp02-2Reg", {+0.419, -0.055, -0.906}},
    {"mr-pp02-FBIC", {+0.446, -0.045, -0.894}},
    {"mr-pp02-FBPO", {+0.460, +0.099, -0.883}},
    {"mr-pp05-1Reg01", {-0.015, -0.169, -0.985}},
    {"mr-pp05-2FB", {-0.032, -0.306, -0.952}},
    {"mr-pp05-2Reg", {-0.036, -0.167, -0.985}},
    {"mr-pp05-FBIC", {-0.035, -0.484, -0.874}},
    {"mr-pp05-FBPO", {-0.030, -0.131, -0.991}},
    {"mr-pp06-1Reg", {+0.144, -0.327, -0.934}},
    {"mr-pp06-2FB", {+0.136, -0.086, -0.987}},
    {"mr-pp06-FBPO", {+0.139, -0.054, -0.989}},
    {"mr-pp07-2FB", {+0.148, +0.159, -0.976}},
    {"mr-pp07-2Reg", {+0.111, +0.226, -0.968}},
    {"mr-pp07-FBIC", {+0.147, +0.246, -0.958}},
    {"mr-pp07-FBPO", {+0.251, -0.041, -0.967}},
    {"mr-pp08-1Reg02", {+0.356, -0.050, -0.933}},
    {"mr-pp08-2FB", {+0.388, +0.033, -0.921}},
    {"mr-pp08-2Reg", {+0.345, +0.002, -0.939}},
    {"mr-pp08-FBIC", {+0.368, +0.018, -0.930}},
    {"mr-pp08-FBPO02", {+0.373, -0.033, -0.927}},
    {"mr-pp09-1Reg", {-0.005, +0.173, -0.985}},
    {"mr-pp09-2FB", {-0.021, +0.090, -0.996}},
    {"mr-pp09-2Reg", {-0.025, +0.192, -0.981}},
    {"mr-pp09-FBIC", {-0.024, +0.104, -0.994}},
    {"mr-pp09-FBPO", {+0.023, +0.086, -0.996}},
};

const Vec3* expectedForward(const std::string& stem) {
  for (const auto& e : kMovingRealityForward)
    if (stem == e.stem) return &e.forward;
  return nullptr;
}

// Farther than this from the truth is a wrong axis for the confidence: the
// 24 axis-aligned mountings are 90 deg apart, a lateral or reversed forward is
// 90-180 deg off; 30 deg is well past any belt yaw and estimation scatter.
constexpr double kWrongAxisDeg = 30.0;

struct Piece {
  std::string stem;
  double startS = 0.0;
  signal::MountingEstimate estimate;
  std::string person;
  double seconds = 0.0;
  double errorDeg = 0.0;
  double confidence = 0.0;
  bool wrong() const { return errorDeg > kWrongAxisDeg; }
};

// Each recording whole and cut into non-overlapping pieces of 20 s and 40 s:
// shorter stretches give the wrong axes a threshold can be calibrated on.
void addPieces(const io::Recording& rec, const Vec3& truthForward, std::vector<Piece>& out) {
  const double rate = *rec.info.sampleRateHz;
  const auto n = rec.samples.size();
  for (double len : {0.0, 20.0, 40.0}) {
    const std::size_t m = len == 0.0 ? n : static_cast<std::size_t>(len * rate);
    if (m > n) continue;
    for (std::size_t start = 0; start + m <= n; start += m) {
      const std::span<const signal::ImuSample> part(rec.samples.data() + start, m);
      signal::MountingEstimate est;
      try {
        est = signal::estimateMounting(part, rate);
      } catch (const std::invalid_argument&) {
        continue;
      }
      Piece p{rec.stem(), static_cast<double>(start) / rate, est, personOf(rec), static_cast<double>(m) / rate, 0.0, est.confidence};
      p.errorDeg = std::abs(headingErrorDeg(est.forwardInSensor, truthForward, est.upInSensor));
      out.push_back(p);
    }
  }
}

// The threshold rule: twice the highest confidence of a wrong piece (2
// decimals, rounded up; at least 0.01). Twice, not just above it: a person not
// seen can be a little worse than those seen, and right estimates of whole
// walks mostly score far higher (0.16-0.31 on mobgap, 0.49-0.99 on most of
// movingreality).
constexpr double kThresholdMarginFactor = 2.0;
double thresholdFor(const std::vector<Piece>& pieces) {
  double t = 0.0;
  for (const auto& p : pieces)
    if (p.wrong()) t = std::max(t, p.confidence);
  return std::max(0.01, std::ceil(kThresholdMarginFactor * t * 100.0 - 1e-9) / 100.0);
}

}  // namespace

TEST(MountingMovingReality, ForwardAxisAsCheckedByEye) {
  const auto recordings = readDataset("movingreality-lumbar");
  if (recordings.empty()) GTEST_SKIP() << "datasets absent: " << datasetDir("movingreality-lumbar");
  int checked = 0;
  for (const auto& rec : recordings) {
    const Vec3* expected = expectedForward(rec.stem());
    ASSERT_NE(expected, nullptr) << rec.stem() << " has no expected forward axis";
    const auto est = signal::estimateMounting(rec.samples, *rec.info.sampleRateHz);
    const double err = signal::angleBetweenDeg(est.forwardInSensor, *expected);
    std::printf("  %-16s forward [%+.2f %+.2f %+.2f], %.1f deg from the expected; rule: %s; confidence %.2f\n",
                rec.stem().c_str(), est.forwardInSensor[0], est.forwardInSensor[1], est.forwardInSensor[2], err,
                signal::forwardRuleName(est.forwardRule), est.confidence);
    EXPECT_LE(err, 5.0) << rec.stem();
    ++checked;
  }
  EXPECT_EQ(checked, 28);
}

TEST(MountingConfidence, ThresholdLeaveOnePersonOut) {
  std::vector<Piece> pieces;
  for (const auto& rec : readDataset("mobgap-lab"))
    addPieces(rec, rec.info.sensorToBody->row(0), pieces);
  for (const auto& rec : readDataset("movingreality-lumbar"))
    if (const Vec3* f = expectedForward(rec.stem())) addPieces(rec, *f, pieces);
  if (pieces.empty()) GTEST_SKIP() << "datasets absent under " << datasetDir("");
  std::set<std::string> people;
  for (const auto& p : pieces) people.insert(p.person);
  for (const auto& p : pieces)
    if (p.wrong() || std::getenv("STEPFIS_VERBOSE"))
      std::printf("  %s %-20s %5.0f s + %3.0f s: error %5.1f deg, confidence %.2f (forward %.2f, sign %.2f), %3.0f s walking, "
                  "cues %3.0f deg apart, step axis %4.1f:1; %s\n",
                  p.wrong() ? "wrong" : "right", p.stem.c_str(), p.startS, p.seconds, p.errorDeg, p.confidence,
                  p.estimate.forwardQuality, p.estimate.signQuality, p.estimate.walkingSeconds, p.estimate.cuesApartDeg,
                  p.estimate.stepAxisPolarization, signal::forwardRuleName(p.estimate.forwardRule));

  int heldWrong = 0, heldWrongAbove = 0, heldRight = 0, heldRightBelow = 0, heldBelow = 0, heldBelowWrong = 0;
  double maxThreshold = 0.0;
  for (const auto& person : people) {
    std::vector<Piece> train, test;
    for (const auto& p : pieces) (p.person == person ? test : train).push_back(p);
    const double t = thresholdFor(train);
    maxThreshold = std::max(maxThreshold, t);
    int wrong = 0, wrongAbove = 0, right = 0, rightBelow = 0;
    for (const auto& p : test) {
      const bool below = p.confidence < t;
      (p.wrong() ? wrong : right) += 1;
      wrongAbove += p.wrong() && !below ? 1 : 0;
      rightBelow += !p.wrong() && below ? 1 : 0;
      heldBelow += below ? 1 : 0;
      heldBelowWrong += below && p.wrong() ? 1 : 0;
    }
    std::printf("  held out %-14s threshold %.2f (from the other %zu people): %3zu pieces, %2d wrong (%d above the threshold), "
                "%3d right (%d below it)\n",
                person.c_str(), t, people.size() - 1, test.size(), wrong, wrongAbove, right, rightBelow);
    heldWrong += wrong, heldWrongAbove += wrongAbove, heldRight += right, heldRightBelow += rightBelow;
    EXPECT_EQ(wrongAbove, 0) << "held-out " << person << ": a wrong axis above the threshold";
  }
  // In-sample: the same rule on all people.
  const double all = thresholdFor(pieces);
  int wrong = 0, rightBelow = 0, right = 0;
  for (const auto& p : pieces) {
    wrong += p.wrong() ? 1 : 0;
    right += p.wrong() ? 0 : 1;
    rightBelow += !p.wrong() && p.confidence < signal::kLowMountingConfidence ? 1 : 0;
  }
  std::printf("  held out (each person once): %d wrong pieces, %d of them above their threshold; %d right pieces, %d flagged "
              "low; of the %d flagged low %d wrong\n",
              heldWrong, heldWrongAbove, heldRight, heldRightBelow, heldBelow, heldBelowWrong);
  std::printf("  in-sample (all %zu people): threshold %.2f, highest leave-one-out threshold %.2f, shipped "
              "kLowMountingConfidence %.2f: %d wrong pieces, %d of %d right pieces flagged low\n",
              people.size(), all, maxThreshold, signal::kLowMountingConfidence, wrong, rightBelow, right);
  EXPECT_EQ(heldWrongAbove, 0);
  EXPECT_GE(signal::kLowMountingConfidence, all - 1e-9) << "the shipped threshold is below what the data ask";
}
