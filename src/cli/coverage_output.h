#pragma once
// How `stepfis steps` and `pdr` say where a walk lies against the model's
// tuning walks (tuning/walk_coverage.h): one text line, one JSON object.

#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "fis/tuning_walk.h"
#include "io/recording.h"
#include "signal/step_features.h"
#include "tuning/walk_coverage.h"

namespace stepfis::cli {

// The steps inside the walk window (as the tuner and the report take them)
// against the tuning walks; nullopt when the model records none (untuned or
// older models: their outputs stay as they were).
[[nodiscard]] std::optional<tuning::WalkCoverage> coverageOf(std::span<const fis::TuningWalk> tuningWalks,
                                                             std::span<const signal::StepFeatures> steps,
                                                             const io::TrialInfo& info);
[[nodiscard]] nlohmann::json coverageJson(const tuning::WalkCoverage& coverage);

}  // namespace stepfis::cli
