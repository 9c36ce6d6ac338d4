#include "signal/stride_autocorrelation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace stepfis::signal {

StrideEstimate estimateStride(std::span<const double> ring, std::uint64_t mask, std::uint64_t newest, double rateHz,
                              const StrideSearch& search) noexcept {
  const auto samples = [&](double s) { return static_cast<std::uint64_t>(std::llround(s * rateHz)); };
  const std::uint64_t dec = static_cast<std::uint64_t>(std::max(search.decimation, 1));
  const std::uint64_t w = samples(search.windowS), k0 = samples(search.minLagS), k1 = samples(search.maxLagS);
  const std::uint64_t longest = k1 + dec;  // the last lag read (to see whether k1 is a peak)
  if (w < 4 * dec || k0 < 2 * dec || k1 <= k0 || w + longest > mask + 1 || newest + 1 < w + longest) return {};
  const std::uint64_t first = newest + 1 - w - longest;  // the oldest sample any lag reads
  const auto at = [&](std::uint64_t k) { return ring[k & mask]; };
  double mean = 0.0;
  for (std::uint64_t i = first; i <= newest; i += dec) mean += at(i);
  mean /= static_cast<double>((newest - first) / dec + 1);
  // The normalised coefficient at lag k over the window (both stretches' own energies).
  const auto coefficient = [&](std::uint64_t k) {
    double s = 0.0, e0 = 0.0, e1 = 0.0;
    for (std::uint64_t i = newest + 1 - w; i <= newest; i += dec) {
      const double u = at(i) - mean, v = at(i - k) - mean;
      s += u * v;
      e0 += u * u;
      e1 += v * v;
    }
    return e0 > 0.0 && e1 > 0.0 ? s / std::sqrt(e0 * e1) : 0.0;
  };
  // Local maxima of the coefficient over the lags, decimated.
  constexpr std::size_t kMaxPeaks = 16;
  std::array<StrideEstimate, kMaxPeaks> peaks{};
  std::size_t n = 0;
  double before = coefficient(k0 - dec), here = coefficient(k0), best = -1.0;
  for (std::uint64_t k = k0; k <= k1 && n < kMaxPeaks; k += dec) {
    const double after = coefficient(k + dec);
    if (here > before && here >= after) {
      peaks[n++] = {static_cast<double>(k) / rateHz, here};
      best = std::max(best, here);
    }
    before = here;
    here = after;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (peaks[i].coefficient >= search.shortestPeakFraction * best) return peaks[i];
  return {};
}

}  // namespace stepfis::signal
