#pragma once
// The stride period from the autocorrelation of the vertical acceleration
// (Moe-Nilssen & Helbostad 2004): the trunk's vertical motion repeats every
// stride even when the two steps of a stride differ (asymmetric gait), so the
// stride peak of the autocorrelation is a rhythm that holds where the step
// peak and the valleys of Vx do not.
//
// Streaming and allocation-free after construction: the signal is averaged
// down to about 25 Hz, and the products at every lag up to the longest
// stride are summed with an exponential window (time constant windowS), one
// multiply-add per lag per decimated sample. estimate() reads the sums.

#include <cstdint>
#include <vector>

namespace stepfis::signal {

struct StrideEstimate {
  double strideS = 0.0;      // lag of the stride peak; 0: no peak found
  double coefficient = 0.0;  // the normalised autocorrelation there, -1..1
};

struct StrideSearch {
  double windowS = 4.0;    // time constant of the exponential window
  double minLagS = 0.8;    // strides searched (steps of 0.4-1.6 s)
  double maxLagS = 3.2;
  double rateHz = 25.0;    // the rate the signal is averaged down to
  // Of the local maxima at least this fraction of the highest, the shortest
  // lag is the stride: a very regular gait repeats at two strides nearly as
  // well as at one, while an asymmetric gait's step peak stays far lower.
  double shortestPeakFraction = 0.8;
};

class StrideAutocorrelation {
 public:
  StrideAutocorrelation(double sampleRateHz, const StrideSearch& search = {});
  // One sample; the sums are updated once per decimated sample.
  void push(double x) noexcept {
    accumulated_ += x;
    if (++inBlock_ == decimation_) update();
  }
  [[nodiscard]] StrideEstimate estimate() const noexcept;
  void reset() noexcept;

 private:
  void update() noexcept;

  StrideSearch search_;
  int decimation_;
  double rate_;        // of the decimated signal
  double lambda_;      // exp(-1 / (rate_ windowS))
  std::size_t lags_;   // sums kept: lags 0 .. lags_ - 1
  std::vector<double> history_, sums_;  // decimated, mean-removed samples (a ring, stored twice); the lagged products' sums, longest lag first
  std::uint64_t mask_ = 0, count_ = 0;
  double accumulated_ = 0.0, mean_ = 0.0;
  int inBlock_ = 0;
};

}  // namespace stepfis::signal
