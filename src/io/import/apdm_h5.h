#pragma once
// APDM Opal HDF5 (.h5) recordings.

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

[[nodiscard]] io::Recording readApdmH5(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
