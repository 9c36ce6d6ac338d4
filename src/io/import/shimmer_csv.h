#pragma once
// Shimmer Consensys CSV exports: an optional "sep=," line, a names row
// (<Device>_<Signal>_<CAL|UNCAL>), a units row (ms, m/(s^2), deg/s, ...),
// often a trailing delimiter on every line and CRLF line ends.

#include <filesystem>
#include <string_view>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

[[nodiscard]] bool looksLikeShimmerCsv(std::string_view head);

// Calibrated (_CAL) columns only, in the units the units row names; the
// wide-range accelerometer (Accel_WR) is preferred over the low-noise one
// (Accel_LN, +/-2 g: a waist sensor's heel strikes can reach it) and the
// choice is noted. Uncalibrated exports (units "no_units") are refused.
[[nodiscard]] Recording readShimmerCsv(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
