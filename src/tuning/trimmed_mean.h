#pragma once
// The trimmed mean of a sample: the mean of what is left when a fraction of
// the values is dropped from each end. Trim 0 is the mean; trim 0.5 (or more)
// is the median. Between them it keeps most of the mean's efficiency and the
// median's indifference to a few outliers.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tuning/median.h"

namespace stepfis::tuning {

// floor(trim x n) values dropped from each end, at least one (odd n) or two
// (even n) kept. NaN for an empty sample.
[[nodiscard]] inline double trimmedMean(std::vector<double> v, double trim) {
  if (trim >= 0.5 || v.empty()) return median(std::move(v));
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const std::size_t most = (n - 1) / 2;  // leaves the middle one or two
  const std::size_t k = std::min(most, static_cast<std::size_t>(std::floor(std::max(trim, 0.0) * static_cast<double>(n))));
  double sum = 0.0;
  for (std::size_t i = k; i < n - k; ++i) sum += v[i];
  return sum / static_cast<double>(n - 2 * k);
}

}  // namespace stepfis::tuning
