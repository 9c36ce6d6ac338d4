#pragma once
// A walk a model was tuned on, as a point of the model's input plane: kept
// with the model (model file field "tuning_walks") so that a walk the model is
// later run on can be placed against the walks that hold its surface
// (tuning/walk_coverage.h). Between two design lengths no walk holds it: there
// the estimate is the model's interpolation, not the subject's data.

namespace stepfis::fis {

struct TuningWalk {
  double lengthCm = 0.0;       // mean target length of its steady steps
  double frequencyHz = 0.0;    // median step frequency of its steady steps (Eq. 6)
  double strengthG = 0.0;      // median step strength of its steady steps (Eq. 7)
  double logStrengthSd = 0.0;  // step-to-step sd of ln(strength)
  double frequencySdHz = 0.0;  // step-to-step sd of the frequency
  int steps = 0;               // steady steps summarised

  friend bool operator==(const TuningWalk&, const TuningWalk&) = default;
};

}  // namespace stepfis::fis
