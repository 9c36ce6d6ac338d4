#pragma once
// Where an imported vendor file goes: the one rule `stepfis import` and the
// workbench's drop both follow (never over an existing trial).

#include <filesystem>

#include "io/recording.h"

namespace stepfis::io {

// DIR/<stem>: the stem of the vendor file, or of a phone logger's folder.
[[nodiscard]] std::filesystem::path importTarget(const std::filesystem::path& outDir, const Recording& imported);

// Throws IoError naming the file when <stem>.csv or <stem>.json exists.
void refuseExistingTrial(const std::filesystem::path& stem);

}  // namespace stepfis::io
