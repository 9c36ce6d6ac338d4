#pragma once
// The tuning options recommended for a subject's design walks (marker-paced
// walks of about 20 steps at the design step lengths and cadences), for
// estimating walks of about 50 steps (docs/tuning.md): rule search with
// monotone consequents, a pull of 5 towards the starting model, squared
// error, surface smoothness 3, gait-transient steps at weight 0.36, and the
// median of an 8-member ensemble. `stepfis tune --recommended`, the
// workbench's Recommended button, the tests and the benchmark use this one
// definition.

#include "tuning/tuner.h"

namespace stepfis::tuning {

[[nodiscard]] TuneOptions recommendedOptions();

}  // namespace stepfis::tuning
