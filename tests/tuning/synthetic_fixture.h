#pragma once
// The synthetic trials (tuning/synthetic_trials.h) with the default options,
// built once per test binary and shared by its tests.

#include <vector>

#include "tuning/synthetic_trials.h"

namespace stepfis::tuning {

inline const std::vector<TrialData>& trials() {
  static const std::vector<TrialData> t = syntheticTrials();
  return t;
}

}  // namespace stepfis::tuning
