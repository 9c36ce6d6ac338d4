#pragma once
// Axivity AX3 / AX6 .cwa binary recordings.

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

[[nodiscard]] io::Recording readAxivityCwa(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
