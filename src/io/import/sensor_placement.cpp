#include "io/import/sensor_placement.h"

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/import/text_table.h"
#include "io/io_error.h"

namespace stepfis::io {

std::vector<Placement> readPlacementMap(const std::filesystem::path& file) {
  const std::string text = readTextFile(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw IoError(file.string(), 0, "", std::string("placement map is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw IoError(file.string(), 0, "", "placement map must be a JSON object {\"site\": \"file or device\"}");
  std::vector<Placement> out;
  for (const auto& [site, target] : j.items()) {
    if (!target.is_string()) throw IoError(file.string(), 0, site, "must be a string (file name or device id)");
    out.push_back({site, target.get<std::string>()});
  }
  return out;
}

std::optional<Placement> waistPlacement(const std::vector<Placement>& map) {
  for (const char* site : {"lumbar", "pelvis", "waist", "sacrum", "lowerback", "lower_back", "lower back", "back"})
    for (const auto& p : map)
      if (lowerCase(p.site) == site) return p;
  return std::nullopt;
}

std::optional<Placement> placementOf(const std::vector<Placement>& map, const std::string& name) {
  const std::string n = lowerCase(name);
  for (const auto& p : map) {
    const std::string t = lowerCase(p.target);
    if (!t.empty() && n.size() >= t.size() && n.compare(n.size() - t.size(), t.size(), t) == 0) return p;
  }
  return std::nullopt;
}

}  // namespace stepfis::io
