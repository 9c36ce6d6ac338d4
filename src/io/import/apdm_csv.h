#pragma once
// APDM Motion Studio CSV exports, both layouts of the samples:
//  - "Test Name:" / "Sample Rate:,128,Hz" lines, a names row
//    "Time,<Sensor>/Acceleration/X,..." and a units row (s, m/s^2, rad/s, ...);
//  - "Format=7": a row of sensor ids and labels, a quantity row
//    (Accelerometer, Gyroscope, ...), an axis row; time in microseconds since
//    the Unix epoch; no units row (APDM's SI units, m/s^2 and rad/s, assumed).

#include <filesystem>
#include <string_view>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

[[nodiscard]] bool looksLikeApdmCsv(std::string_view head);

// Several sensors in one file: --device (label or id), else the waist one
// (Lumbar, Sacrum, Pelvis, Waist), else the only one. Throws IoError.
[[nodiscard]] Recording readApdmCsv(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
