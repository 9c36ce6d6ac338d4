#pragma once
// Any other delimited text file, through a column map (--columns
// t=..,ax=..,..., names or #N column numbers), with units and the time unit
// given as options or in the column names ("acc_x (m/s^2)", "time [ms]").

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// Lines starting with '#' are comments; the first other line is the header.
// Nothing is assumed: a unit neither given nor named in the header is an
// error, and so is a missing time column without --rate. Throws IoError.
[[nodiscard]] Recording readGenericCsv(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
