// One walk per design length (tuning::onePerLength): the cadence rising with
// the length (the shortest length's slowest walk, the longest's fastest, the
// middle one's median), lengths within 5 % grouped, walks without a marker
// length never chosen.
#include <gtest/gtest.h>

#include <cmath>

#include "tuning/walk_selection.h"

using namespace stepfis;

namespace {

// A walk of `n` steps at `hz` (the middle step slower, so the mean is not the median).
tuning::TrialData walk(const char* name, std::optional<double> markerCm, double hz, int n = 5) {
  tuning::TrialData t;
  t.name = name;
  t.markerStepLengthCm = markerCm;
  t.truth = markerCm ? tuning::TruthKind::Marker : tuning::TruthKind::DistanceOnly;
  for (int i = 0; i < n; ++i) {
    signal::StepFeatures s;
    s.frequencyHz = i == n / 2 ? hz / 3.0 : hz;
    t.steps.push_back(s);
  }
  return t;
}

}  // namespace

TEST(WalkSelection, StepFrequencyIsTheMedianOfTheSteps) {
  EXPECT_DOUBLE_EQ(tuning::walkStepFrequencyHz(walk("a", 30.0, 1.8)), 1.8);
  EXPECT_TRUE(std::isnan(tuning::walkStepFrequencyHz(walk("a", 30.0, 1.8, 0))));
}

TEST(WalkSelection, OnePerLengthRaisesTheCadenceWithTheLength) {
  const std::vector<tuning::TrialData> trials = {
      walk("free", std::nullopt, 1.8),  // no marker: never chosen
      walk("30-1.0", 30.0, 1.0),   walk("30-2.5", 30.0, 2.5), walk("30.5-own", 30.5, 1.9),  // 30.5 is 30
      walk("30-1.5", 30.0, 1.5),
      walk("90-1.0", 90.0, 1.0),   walk("90-2.0", 90.0, 2.0), walk("90-1.4", 90.0, 1.4),
      walk("60-2.0", 60.0, 2.0),                                                              // alone
  };
  const std::vector<std::size_t> chosen = tuning::onePerLength(trials);
  ASSERT_EQ(chosen.size(), 3U);
  EXPECT_EQ(chosen[0], 1U);  // 30 cm, the shortest: 1.0, 1.5, 1.9, 2.5 -> the slowest, 1.0
  EXPECT_EQ(chosen[1], 6U);  // 90 cm, the longest: 1.0, 1.4, 2.0 -> the fastest, 2.0
  EXPECT_EQ(chosen[2], 8U);  // 60 cm: the only one
  // Three walks at 60 cm: the middle length takes its median.
  std::vector<tuning::TrialData> more = trials;
  more.push_back(walk("60-1.0", 60.0, 1.0));
  more.push_back(walk("60-1.5", 60.0, 1.5));
  EXPECT_EQ(tuning::onePerLength(more), (std::vector<std::size_t>{1U, 6U, 10U}));
}

TEST(WalkSelection, LengthsMoreThanFivePercentApartAreTwoLengths) {
  const std::vector<tuning::TrialData> trials = {walk("30", 30.0, 1.5), walk("32", 32.0, 1.5), walk("31", 31.0, 1.6)};
  // 30 and 31 (3.3 % apart) are one length, 32 (6.7 % above 30) another.
  const std::vector<std::size_t> chosen = tuning::onePerLength(trials);
  ASSERT_EQ(chosen.size(), 2U);
  EXPECT_EQ(chosen[1], 1U);
  EXPECT_TRUE(tuning::onePerLength({walk("free", std::nullopt, 1.5)}).empty());
}
