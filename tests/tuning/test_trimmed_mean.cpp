// tuning::trimmedMean: the mean (trim 0) to the median (trim 0.5).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tuning/median.h"
#include "tuning/trimmed_mean.h"

using stepfis::tuning::median;
using stepfis::tuning::trimmedMean;

TEST(TrimmedMean, RunsFromTheMeanToTheMedian) {
  const std::vector<double> v{100.0, 1.0, 3.0, 2.0};  // unsorted, one outlier
  EXPECT_DOUBLE_EQ(trimmedMean(v, 0.0), 26.5);
  EXPECT_DOUBLE_EQ(trimmedMean(v, 0.25), 2.5);  // one dropped at each end
  EXPECT_DOUBLE_EQ(trimmedMean(v, 0.5), median(v));
  const std::vector<double> odd{1.0, 2.0, 3.0, 4.0, 100.0};
  EXPECT_DOUBLE_EQ(trimmedMean(odd, 0.1), 22.0);  // floor(0.5): nothing dropped
  EXPECT_DOUBLE_EQ(trimmedMean(odd, 0.2), 3.0);   // 1 of 5 at each end
  EXPECT_DOUBLE_EQ(trimmedMean(odd, 0.45), 3.0);  // the middle one is kept
}

TEST(TrimmedMean, KeepsTheMiddleValuesAndIsNanWhenEmpty) {
  EXPECT_DOUBLE_EQ(trimmedMean({4.0, 8.0}, 0.49), 6.0);
  EXPECT_DOUBLE_EQ(trimmedMean({7.0}, 0.3), 7.0);
  EXPECT_TRUE(std::isnan(trimmedMean({}, 0.2)));
}
