#include "tuning/recommended_options.h"

namespace stepfis::tuning {

TuneOptions recommendedOptions() {
  TuneOptions o;
  o.searchRules = true;
  o.monotone = true;
  // Squared error: chosen over Huber 4 / 8 cm and pulls 1 / 20 by the CV.
  // Surface smoothness (ObjectiveOptions::smoothnessWeight) is not in it: it
  // steadies the 50-step validation walks but over-estimates the free walks
  // between the 60 and 90 cm design walks by 5-6 % (docs/tuning.md).
  o.objective.pullWeight = 5.0;
  return o;
}

}  // namespace stepfis::tuning
