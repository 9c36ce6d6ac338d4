#pragma once
// The median of a sample (mean of the two middle values for an even count).

#include <algorithm>
#include <limits>
#include <vector>

namespace stepfis::tuning {

// NaN for an empty sample.
[[nodiscard]] inline double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace stepfis::tuning
