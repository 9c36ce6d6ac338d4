#include "models/step_points.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "fis/evaluator.h"

namespace stepfis::ui {

std::vector<StepPoint> computeStepPoints(const fis::Engine& engine, const std::vector<tuning::TrialData>& trials) {
  std::optional<fis::Evaluator> evaluator;
  if (engine.inputCount() == 2) {
    try {
      evaluator.emplace(engine);  // validates; an invalid model leaves the lengths NaN
    } catch (const std::exception&) {
      evaluator.reset();
    }
  }
  std::vector<StepPoint> points;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const tuning::TrialData& trial = trials[t];
    for (std::size_t k = 0; k < trial.steps.size(); ++k) {
      StepPoint p;
      p.frequencyHz = trial.steps[k].frequencyHz;
      p.strengthG = trial.steps[k].strengthG;
      p.fuzzyCm = evaluator ? evaluator->stepLength(p.frequencyHz, p.strengthG) : NAN;
      p.truthCm = k < trial.targetCm.size() ? trial.targetCm[k] : NAN;
      p.trial = static_cast<int>(t);
      points.push_back(p);
    }
  }
  return points;
}

QColor divergingErrorColor(double errorCm, double scaleCm) {
  if (!std::isfinite(errorCm)) return {150, 150, 150};
  const double t = std::clamp(errorCm / scaleCm, -1.0, 1.0);
  // White at 0, towards (33, 102, 172) below and (178, 24, 43) above.
  const auto mix = [](int from, int to, double a) { return static_cast<int>(std::lround(from + (to - from) * a)); };
  const double a = std::abs(t);
  if (t < 0) return {mix(247, 33, a), mix(247, 102, a), mix(247, 172, a)};
  return {mix(247, 178, a), mix(247, 24, a), mix(247, 43, a)};
}

}  // namespace stepfis::ui
