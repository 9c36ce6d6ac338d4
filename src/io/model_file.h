#pragma once
// Model files: the stepfis JSON format ("format": "stepfis-fis/1") and, by
// extension, MATLAB .fis (see fis_file.h). Every parse error names the field.

#include <filesystem>
#include <string>
#include <string_view>

#include "fis/engine.h"

namespace stepfis::io {

inline constexpr std::string_view kModelFormat = "stepfis-fis/1";

[[nodiscard]] fis::Engine parseModelJson(std::string_view text, const std::string& sourceName);
[[nodiscard]] std::string modelToJson(const fis::Engine& engine);

// By extension: .json (stepfis-fis/1) or .fis (MATLAB). Throws IoError.
// A .fis import with features stepfis cannot represent throws IoError listing them.
[[nodiscard]] fis::Engine loadModel(const std::filesystem::path& path);
// The text saveModel writes, by the extension of `path`. Throws IoError.
[[nodiscard]] std::string modelText(const fis::Engine& engine, const std::filesystem::path& path);
// Atomic; by extension. Throws IoError (and leaves an existing file untouched).
void saveModel(const fis::Engine& engine, const std::filesystem::path& path);

// Runs fis::validate(); throws IoError naming the source and listing every
// error (the field is the first error's path) if the model is invalid.
// Warnings pass. Used by every loader.
void validateLoaded(const fis::Engine& engine, const std::string& sourceName);

}  // namespace stepfis::io
