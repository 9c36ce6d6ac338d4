#include "tuning/recommended_options.h"

namespace stepfis::tuning {

TuneOptions recommendedOptions() {
  TuneOptions o;
  o.searchRules = true;
  o.monotone = true;
  o.objective.pullWeight = 5.0;  // squared error: chosen over Huber 4 / 8 cm and pulls 1 / 20 by the CV
  // The surface bends least where no design walk says how it bends.
  o.objective.smoothnessWeight = 3.0;
  // Gait initiation and termination (3 of a 20-step design walk) weighted so
  // that they count as much as in a 50-step walk: 3w / (17 + 3w) = 3 / 50.
  o.objective.transientWeight = 0.36;
  // One run's result moves with rounding-level changes; the median of eight
  // hardly does (docs/tuning.md, "Ensemble").
  o.ensemble = 8;
  return o;
}

}  // namespace stepfis::tuning
