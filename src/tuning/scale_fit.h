#pragma once
// The first, physically meaningful departure of a subject from a population
// prior: two scales. A length scale s multiplies every step length (the
// output's universe and terms, so the centroid scales exactly): people with
// longer legs take longer steps at the same cadence and strength. A strength
// scale c stretches the strength input (its universe and terms), as if the
// subject's strength were g / c: sensor, placement and body mass change how
// much acceleration one step makes. Both are fitted on the subject's trials
// before (and instead of, when the data are few) moving every term.

#include <vector>

#include "fis/engine.h"
#include "tuning/objective.h"
#include "tuning/trial_data.h"

namespace stepfis::tuning {

struct Scales {
  double length = 1.0;    // s
  double strength = 1.0;  // c
};

inline constexpr double kMinLengthScale = 0.5, kMaxLengthScale = 2.0;
inline constexpr double kMinStrengthScale = 0.25, kMaxStrengthScale = 4.0;

// The prior with its output scaled by s and its strength input (input 1) by c.
// Throws std::invalid_argument for a scale <= 0 or a model with fewer than
// two inputs.
[[nodiscard]] fis::Engine scaledModel(const fis::Engine& prior, Scales scales);

struct ScaleFit {
  Scales scales;
  double objective = 0.0;  // the data term of J at the fitted scales (cm^2)
  double priorObjective = 0.0;  // at s = c = 1
};

// s and c minimising the data term of J (options' loss, transient weights and
// smoothness; no pull) over the trials, within the bounds above (BOBYQA on
// log s, log c). Throws TrainingDataError when the trials give nothing to fit.
[[nodiscard]] ScaleFit fitScales(const fis::Engine& prior, const std::vector<TrialData>& trials, ObjectiveOptions options);

}  // namespace stepfis::tuning
