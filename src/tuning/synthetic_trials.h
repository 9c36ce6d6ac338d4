#pragma once
// A synthetic subject for tests and benchmarks: marker trials at the paper's
// design grid (30/60/90 cm x 1/1.5/2/2.5 Hz), whose step features follow a
// smooth made-up gait law with noise and slower first steps. It is not a gait
// model (src/sim is); it only gives the tuner data of the right
// shape and size, with a known answer.

#include <vector>

#include "tuning/trial_data.h"

namespace stepfis::tuning {

struct SyntheticOptions {
  int stepsPerTrial = 50;
  std::vector<double> lengthsCm = {30.0, 60.0, 90.0};
  std::vector<double> frequenciesHz = {1.0, 1.5, 2.0, 2.5};
  double noise = 0.05;     // relative noise on the features
  int initiationSteps = 3;  // first steps shorter and slower
  bool trueSteps = false;   // per-step truth instead of the marker
  unsigned seed = 7;
};

// The made-up law: strength (g) of a step of length L (cm) at frequency f (Hz).
[[nodiscard]] double syntheticStrength(double lengthCm, double frequencyHz) noexcept;

[[nodiscard]] std::vector<TrialData> syntheticTrials(const SyntheticOptions& options = {});

}  // namespace stepfis::tuning
