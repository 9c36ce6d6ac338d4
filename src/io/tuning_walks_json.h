#pragma once
// A model's tuning walks (fis::TuningWalk) as JSON: the model file's
// "tuning_walks" array and the same array in a .fis file's '% stepfis:' lines.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fis/tuning_walk.h"

namespace stepfis::io {

[[nodiscard]] nlohmann::ordered_json tuningWalkJson(const fis::TuningWalk& walk);

// Throws IoError(source, line, "tuning_walks[i].field", what) for a wrong
// type, a missing or unknown field, or a value out of range.
[[nodiscard]] std::vector<fis::TuningWalk> tuningWalksFromJson(const nlohmann::json& array, const std::string& source,
                                                               int line = 0);

}  // namespace stepfis::io
