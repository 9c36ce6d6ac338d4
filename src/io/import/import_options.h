#pragma once
// What the user may tell an importer that the file does not (or not reliably) say.

#include <filesystem>
#include <optional>
#include <string>

namespace stepfis::io {

struct ImportOptions {
  std::optional<double> rateHz;                        // overrides the file's rate
  std::optional<std::string> deviceId;                 // which sensor of a multi-sensor file (id or label)
  std::optional<std::filesystem::path> placementFile;  // a set's placement map (e.g. sensorspec.json)
};

}  // namespace stepfis::io
