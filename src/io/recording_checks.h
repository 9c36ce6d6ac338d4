#pragma once
// Data checks run on every recording read: what is suspicious is reported,
// never averaged away or "fixed". Non-monotonic time is an error (the reader
// throws); these are the warnings.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/recording.h"
#include "signal/sample_rate.h"

namespace stepfis::io {

struct CheckLimits {
  double gapPeriods = 1.5;       // a step in t longer than this many sample periods is a gap
  double rateTolerance = signal::kRateTolerance;  // measured rate off nominal by more than this fraction
  int saturationRunSamples = 3;  // a run this long at the axis' max |value| is saturation, provided more
                                 // samples sit at that value than within 2% below it (a rail, not a flat top)
  int maxReportsPerKind = 10;    // further gaps/saturation runs are counted in one summary warning
};

// Gaps, saturation runs (per axis, at the recording's max |value| on that
// axis) and a measured rate off nominalRateHz. `csvLines[k]` is the CSV line of
// sample k (empty: warnings name the sample index instead). Without a
// gyroscope (hasGyroscope false) the gyro axes are not checked.
[[nodiscard]] std::vector<RecordingWarning> checkSamples(std::span<const signal::ImuSample> samples,
                                                         std::optional<double> nominalRateHz,
                                                         const std::string& csvName,
                                                         std::span<const int> csvLines = {},
                                                         const CheckLimits& limits = {}, bool hasGyroscope = true);

}  // namespace stepfis::io
