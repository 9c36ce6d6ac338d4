#pragma once
// The stride period from the autocorrelation of the vertical acceleration
// (Moe-Nilssen & Helbostad 2004): the trunk's vertical motion repeats every
// stride even when the two steps of a stride differ (asymmetric gait), so the
// stride peak of the autocorrelation is a robust rhythm where the step peak
// and the valleys of Vx are not. Computed over a fixed window of a
// power-of-two ring of samples; no allocation.

#include <cstdint>
#include <span>

namespace stepfis::signal {

struct StrideEstimate {
  double strideS = 0.0;      // lag of the stride peak; 0: no peak found
  double coefficient = 0.0;  // the normalised autocorrelation there, -1..1
};

struct StrideSearch {
  double windowS = 4.0;       // the correlated stretch, ending at the newest sample
  double minLagS = 0.8;       // strides searched (steps of 0.4-1.6 s)
  double maxLagS = 3.2;
  int decimation = 2;         // every n-th sample and lag (50 Hz at 100 Hz)
  // Of the local maxima at least this fraction of the highest, the shortest
  // lag is the stride: a very regular gait repeats at two strides nearly as
  // well as at one, and an asymmetric one's step peak stays far lower.
  double shortestPeakFraction = 0.8;
};

// ring: samples at rateHz, index k stored at ring[k & mask]; newest: the
// index of the newest sample. The window and the longest lag must fit in the
// ring (else no estimate).
[[nodiscard]] StrideEstimate estimateStride(std::span<const double> ring, std::uint64_t mask, std::uint64_t newest,
                                            double rateHz, const StrideSearch& search = {}) noexcept;

}  // namespace stepfis::signal
