#include "signal/stride_autocorrelation.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace stepfis::signal {

StrideAutocorrelation::StrideAutocorrelation(double sampleRateHz, const StrideSearch& search)
    : search_(search),
      decimation_(std::max(1, static_cast<int>(std::lround(sampleRateHz / search.rateHz)))),
      rate_(sampleRateHz / decimation_),
      lambda_(std::exp(-1.0 / (rate_ * search.windowS))),
      lags_(static_cast<std::size_t>(std::ceil(search.maxLagS * rate_)) + 2U) {
  if (!(sampleRateHz > 0.0) || !(search.windowS > 0.0) || !(search.minLagS > 0.0) || !(search.maxLagS > search.minLagS))
    throw std::invalid_argument("stride autocorrelation: rate, window and lags must be positive, maxLagS above minLagS");
  const auto size = std::bit_ceil(static_cast<std::uint64_t>(lags_));
  history_.assign(2 * size, 0.0);  // every sample stored twice: the lagged ones are contiguous
  sums_.assign(lags_, 0.0);
  mask_ = size - 1U;
}

void StrideAutocorrelation::reset() noexcept {
  std::fill(history_.begin(), history_.end(), 0.0);
  std::fill(sums_.begin(), sums_.end(), 0.0);
  count_ = 0;
  accumulated_ = mean_ = 0.0;
  inBlock_ = 0;
}

void StrideAutocorrelation::update() noexcept {
  const double y = accumulated_ / decimation_;
  accumulated_ = 0.0;
  inBlock_ = 0;
  // The window's mean removed (an offset from a residual tilt would lift every lag alike).
  mean_ = count_ == 0 ? y : lambda_ * mean_ + (1.0 - lambda_) * y;
  const double u = y - mean_;
  const std::size_t at = static_cast<std::size_t>(count_ & mask_), size = static_cast<std::size_t>(mask_ + 1);
  history_[at] = history_[at + size] = u;
  // sums_[j] holds lag lags_ - 1 - j, so the loop reads the history forwards
  // (it vectorises): the sample lags_ - 1 - j before the newest.
  const double* lagged = history_.data() + at + size - (lags_ - 1);
  for (std::size_t j = 0; j < lags_; ++j) sums_[j] = lambda_ * sums_[j] + u * lagged[j];
  ++count_;
}

StrideEstimate StrideAutocorrelation::estimate() const noexcept {
  const auto sum = [&](std::size_t lag) { return sums_[lags_ - 1 - lag]; };
  // Enough history for the longest lag and one window.
  if (count_ < lags_ + static_cast<std::uint64_t>(search_.windowS * rate_) || !(sum(0) > 0.0)) return {};
  const std::size_t k0 = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(search_.minLagS * rate_)));
  const std::size_t k1 = std::min(lags_ - 2, static_cast<std::size_t>(std::lround(search_.maxLagS * rate_)));
  constexpr std::size_t kMaxPeaks = 16;
  std::array<StrideEstimate, kMaxPeaks> peaks{};
  std::size_t n = 0;
  double best = -1.0;
  for (std::size_t k = k0; k <= k1 && n < kMaxPeaks; ++k) {
    if (sum(k) > sum(k - 1) && sum(k) >= sum(k + 1)) {
      peaks[n++] = {static_cast<double>(k) / rate_, sum(k) / sum(0)};
      best = std::max(best, peaks[n - 1].coefficient);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (peaks[i].coefficient >= search_.shortestPeakFraction * best) return peaks[i];
  return {};
}

}  // namespace stepfis::signal
