#pragma once
// How `stepfis steps` and `pdr` say where a walk lies against the model's
// tuning walks (tuning/walk_coverage.h): one text line, one JSON object.

#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "fis/tuning_walk.h"
#include "signal/step_features.h"
#include "tuning/walk_coverage.h"

namespace stepfis::cli {

// nullopt when the model records no tuning walks (untuned or older models:
// their outputs stay as they were).
[[nodiscard]] std::optional<tuning::WalkCoverage> coverageOf(std::span<const fis::TuningWalk> tuningWalks,
                                                             std::span<const signal::StepFeatures> steps);
[[nodiscard]] nlohmann::json coverageJson(const tuning::WalkCoverage& coverage);

}  // namespace stepfis::cli
