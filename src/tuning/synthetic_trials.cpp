#include "tuning/synthetic_trials.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace stepfis::tuning {

double syntheticStrength(double lengthCm, double frequencyHz) noexcept {
  // Rises with length and, less, with cadence; about 4 g at 30 cm / 1 Hz, 22 g at 90 cm / 2.5 Hz.
  return 0.11 * lengthCm * (0.75 + 0.35 * frequencyHz) + 0.3;
}

std::vector<TrialData> syntheticTrials(const SyntheticOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<TrialData> trials;
  for (double length : o.lengthsCm) {
    for (double freq : o.frequenciesHz) {
      io::TrialInfo info;
      info.kind = io::RecordingKind::Marker;
      info.markerStepLengthCm = length;
      info.referenceStepCount = o.stepsPerTrial;
      info.referenceDistanceM = length * o.stepsPerTrial / 100.0;
      std::vector<signal::StepFeatures> steps;
      double t = 1.0;
      for (int i = 0; i < o.stepsPerTrial; ++i) {
        const double ramp = i < o.initiationSteps ? 0.6 + 0.4 * i / o.initiationSteps : 1.0;
        const double trueLength = length * ramp * (1.0 + 0.02 * unit(rng));
        const double f = freq * (i < o.initiationSteps ? 0.8 + 0.2 * i / o.initiationSteps : 1.0) * (1.0 + 0.5 * o.noise * unit(rng));
        signal::StepFeatures s;
        s.tStart = t;
        s.tEnd = t + 1.0 / f;
        t = s.tEnd;
        s.frequencyHz = f;
        s.strengthG = syntheticStrength(trueLength, f) * (1.0 + o.noise * unit(rng));
        // Weinberg's law with K = 48 cm/g^0.25, plus noise.
        const double range = std::pow(trueLength / 48.0, 4.0) * (1.0 + 2.0 * o.noise * unit(rng));
        s.verticalMaxG = 1.0 + 0.5 * range;
        s.verticalMinG = 1.0 - 0.5 * range;
        steps.push_back(s);
        if (o.trueSteps) info.trueSteps.push_back({s.tStart, s.tEnd, trueLength});
      }
      if (o.trueSteps) info.trueStepsComplete = true;
      if (o.trueSteps) info.referenceDistanceM.reset();
      char name[64];
      std::snprintf(name, sizeof name, "synthetic-%.0fcm-%.1fHz", length, freq);
      trials.push_back(makeTrialData(name, info, std::move(steps)));
    }
  }
  return trials;
}

}  // namespace stepfis::tuning
