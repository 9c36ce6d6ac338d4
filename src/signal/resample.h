#pragma once
// Resampling a recording to a uniform rate. The chain runs at 100 Hz: the
// strength feature (Eq. 7) is a sum over 100 Hz samples and the filters and
// thresholds were tuned there, so a recording at another rate is brought to
// 100 Hz first (resampleForChain() below decides when).
//
// Each gap-free run of samples is resampled on its own: a time step longer
// than maxGapS is a gap, reported and never interpolated across; the output
// grid is t0 + k / targetRateHz (t0 the first input time) with no samples
// inside a gap. Before decimation (source faster than the target) accel and
// gyro are low-passed without phase shift (a 4th-order Butterworth run
// forwards and backwards, cutoff 0.4 x the target rate) so that nothing
// above the target's Nyquist frequency folds back. Values are linearly
// interpolated at the grid times, which also absorbs jittered timestamps.

#include <optional>
#include <span>
#include <vector>

#include "signal/imu_sample.h"

namespace stepfis::signal {

// A time step longer than this is a gap: 5 periods at 100 Hz, the step the
// chain itself treats as a gap (SignalConfig::gapPeriods).
inline constexpr double kMaxResampleGapS = 0.05;
// The anti-aliasing cutoff as a fraction of the target rate.
inline constexpr double kAntiAliasCutoffRatio = 0.4;

struct ResampleGap {
  double tStartS = 0.0;  // last sample before the gap
  double tEndS = 0.0;    // first sample after it
};

struct Resampled {
  std::vector<ImuSample> samples;
  std::vector<ResampleGap> gaps;  // the gaps not bridged
  double sourceRateHz = 0.0;      // mean rate of the input over its gap-free runs
  bool lowPassed = false;         // the anti-aliasing filter ran (decimation)
};

// Throws std::invalid_argument for a non-positive target rate or gap limit,
// non-increasing or non-finite times.
[[nodiscard]] Resampled resampleUniform(std::span<const ImuSample> in, double targetRateHz,
                                        double maxGapS = kMaxResampleGapS);

// The rate the chain runs at (Eq. 7 sums 100 Hz samples; the filters and
// thresholds were tuned there) and how far a recording's measured rate may be
// from it before it is resampled.
inline constexpr double kChainRateHz = 100.0;
inline constexpr double kChainRateTolerance = 0.01;  // 1 %: 99-101 Hz run as they are

// The chain's samples for a recording measured at measuredRateHz: nullopt
// when the rate is within kChainRateTolerance of kChainRateHz (the
// recording's own samples are used, unchanged), else the samples resampled to
// kChainRateHz (resampleUniform; gaps longer than gapS are not bridged).
[[nodiscard]] std::optional<Resampled> resampleForChain(std::span<const ImuSample> samples, double measuredRateHz,
                                                        double gapS = kMaxResampleGapS);

}  // namespace stepfis::signal
