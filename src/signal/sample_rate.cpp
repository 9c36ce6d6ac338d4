#include "signal/sample_rate.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stepfis::signal {

std::optional<double> rateFromTimestamps(std::span<const ImuSample> samples) {
  if (samples.size() < 3) return std::nullopt;
  std::vector<double> dt;
  dt.reserve(samples.size() - 1);
  for (std::size_t k = 1; k < samples.size(); ++k) dt.push_back(samples[k].t - samples[k - 1].t);
  const auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  if (!(*mid > 0.0) || !std::isfinite(*mid)) return std::nullopt;
  return 1.0 / *mid;
}

}  // namespace stepfis::signal
