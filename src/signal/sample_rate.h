#pragma once
// The sample rate a recording was measured at: the one definition every part
// uses (the chain, inspect, the reader's off-nominal check).

#include <optional>
#include <span>

#include "signal/imu_sample.h"

namespace stepfis::signal {

// 1 / the median time step. The median ignores gaps and a few jittered
// stamps, which a mean over the whole recording would count. nullopt with
// fewer than 3 samples or a median step that is not positive and finite.
[[nodiscard]] std::optional<double> rateFromTimestamps(std::span<const ImuSample> samples);

// Measured and nominal rates disagree when they differ by more than this
// fraction (the chain then runs at the measured rate and says so).
inline constexpr double kRateTolerance = 0.01;

}  // namespace stepfis::signal
