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
  history_.assign(size, 0.0);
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

void StrideAutocorrelation::push(double x) noexcept {
  accumulated_ += x;
  if (++inBlock_ < decimation_) return;
  const double y = accumulated_ / decimation_;
  accumulated_ = 0.0;
  inBlock_ = 0;
  // The window's mean removed (an offset from a residual tilt would lift every lag alike).
  mean_ = count_ == 0 ? y : lambda_ * mean_ + (1.0 - lambda_) * y;
  const double u = y - mean_;
  history_[count_ & mask_] = u;
  for (std::size_t k = 0; k < lags_; ++k) sums_[k] = lambda_ * sums_[k] + u * history_[(count_ - k) & mask_];
  ++count_;
}

StrideEstimate StrideAutocorrelation::estimate() const noexcept {
  // Enough history for the longest lag and one window.
  if (count_ < lags_ + static_cast<std::uint64_t>(search_.windowS * rate_) || !(sums_[0] > 0.0)) return {};
  const std::size_t k0 = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(search_.minLagS * rate_)));
  const std::size_t k1 = std::min(lags_ - 2, static_cast<std::size_t>(std::lround(search_.maxLagS * rate_)));
  constexpr std::size_t kMaxPeaks = 16;
  std::array<StrideEstimate, kMaxPeaks> peaks{};
  std::size_t n = 0;
  double best = -1.0;
  for (std::size_t k = k0; k <= k1 && n < kMaxPeaks; ++k) {
    if (sums_[k] > sums_[k - 1] && sums_[k] >= sums_[k + 1]) {
      peaks[n++] = {static_cast<double>(k) / rate_, sums_[k] / sums_[0]};
      best = std::max(best, sums_[k] / sums_[0]);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (peaks[i].coefficient >= search_.shortestPeakFraction * best) return peaks[i];
  return {};
}

}  // namespace stepfis::signal
