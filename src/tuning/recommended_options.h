#pragma once
// The tuning options recommended for a subject's design walks (marker-paced
// walks of about 20 steps at the design step lengths and cadences), chosen by
// the design walks' leave-one-trial-out cross-validation (docs/tuning.md):
// rule search with monotone consequents and a pull of 5 towards the starting
// model, squared error. `stepfis tune --recommended`, the tests and the
// benchmark use this one definition.

#include "tuning/tuner.h"

namespace stepfis::tuning {

[[nodiscard]] TuneOptions recommendedOptions();

}  // namespace stepfis::tuning
