#include "cli/coverage_output.h"

#include "subject/process.h"

namespace stepfis::cli {

std::optional<tuning::WalkCoverage> coverageOf(std::span<const fis::TuningWalk> tuningWalks,
                                               std::span<const signal::StepFeatures> steps, const io::TrialInfo& info) {
  if (tuningWalks.empty()) return std::nullopt;
  return tuning::walkCoverage(tuningWalks, subject::stepsInWalkWindow(steps, info));
}

nlohmann::json coverageJson(const tuning::WalkCoverage& c) {
  nlohmann::json j = {{"kind", std::string(tuning::coverageKindName(c.kind))},
                      {"held_by_tuning_walks", c.heldByTuningWalks()},
                      {"steady_steps", c.steps},
                      {"frequency_hz", c.frequencyHz},
                      {"strength_g", c.strengthG},
                      {"text", tuning::coverageText(c)}};
  if (c.kind != tuning::CoverageKind::Unknown && c.kind != tuning::CoverageKind::OutsideCadence) {
    j["near_length_cm"] = c.nearLengthCm;
    j["step_spreads"] = c.spreads;
  }
  if (c.kind == tuning::CoverageKind::BetweenLengths) {
    j["other_length_cm"] = c.otherLengthCm;
    j["position"] = c.position;
  }
  return j;
}

}  // namespace stepfis::cli
