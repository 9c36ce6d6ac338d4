#pragma once
// Choosing the waist sensor of a multi-sensor set: a placement map such as
// MovingReality's sensorspec.json ({"lumbar": "00B4778F.txt", ...}) names the
// file (or file-name suffix, or device id) of each body site.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace stepfis::io {

struct Placement {
  std::string site;    // "lumbar"
  std::string target;  // "00B4778F.txt"
};

// Every entry of the map; throws IoError naming the file when it is not a JSON object of strings.
[[nodiscard]] std::vector<Placement> readPlacementMap(const std::filesystem::path& file);
// The entry for the back of the waist (lumbar, pelvis, waist, sacrum, lower back), if any.
[[nodiscard]] std::optional<Placement> waistPlacement(const std::vector<Placement>& map);
// The site whose target is a suffix of `name` (case-insensitive), if any.
[[nodiscard]] std::optional<Placement> placementOf(const std::vector<Placement>& map, const std::string& name);

}  // namespace stepfis::io
