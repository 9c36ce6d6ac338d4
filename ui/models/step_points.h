#pragma once
// A subject's detected steps as the model views draw them: where each step
// sits in the input space (frequency, strength), what the current model says
// (fuzzy length) and what it should say (the per-step truth, NaN if unknown).
// Qt-free except for the colour scale at the bottom.

#include <QColor>
#include <vector>

#include "fis/engine.h"
#include "tuning/trial_data.h"

namespace stepfis::ui {

struct StepPoint {
  double frequencyHz = 0.0;
  double strengthG = 0.0;
  double fuzzyCm = 0.0;  // the model's step length; NaN while the model cannot be evaluated
  double truthCm = 0.0;  // per-step truth (trial targetCm); NaN where there is none
  int trial = 0;         // index into the trials passed in

  [[nodiscard]] double errorCm() const noexcept { return fuzzyCm - truthCm; }  // NaN without truth
};

// Every detected step of every trial, in order; the fuzzy length is evaluated
// with `engine` (NaN for all when it is not a valid two-input model).
[[nodiscard]] std::vector<StepPoint> computeStepPoints(const fis::Engine& engine,
                                                       const std::vector<tuning::TrialData>& trials);

// The error scale of the step points on the model views: diverging, blue for a
// model that is too short (error < 0), white at 0, red for too long, saturated
// at |error| >= scaleCm; grey when there is no truth (NaN).
inline constexpr double kStepErrorScaleCm = 20.0;
[[nodiscard]] QColor divergingErrorColor(double errorCm, double scaleCm = kStepErrorScaleCm);

}  // namespace stepfis::ui
