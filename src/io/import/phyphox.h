#pragma once
// phyphox CSV exports: "Accelerometer.csv" (acceleration with g) and
// "Gyroscope.csv", each "Time (s)","X (m/s^2)",... with the unit in the
// column name, each on its own clock.

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

[[nodiscard]] bool looksLikePhyphoxFolder(const std::filesystem::path& folder);

// A folder holding the pair, or either file of it. Units from the column
// names (m/s^2 or g; rad/s or deg/s; a name without a unit is refused).
// "Linear Accelerometer.csv" (gravity removed) is not used. The gyroscope is
// aligned on the accelerometer's clock (phone_streams.h). Throws IoError.
[[nodiscard]] Recording readPhyphox(const std::filesystem::path& folderOrFile, const ImportOptions& options);

}  // namespace stepfis::io
