#pragma once
// Which detected step stands for which reference step.
//
// A detected step runs from one valley of Vx to the next (section 4.1). The
// pelvis is slowest at mid-stance, so the valleys fall near mid-stance, about
// half a step after the heel strikes that bound a reference (motion-capture or
// simulator) step: on mobgap the closing valley lies at 40-70 % of the true
// step. Interval overlap is therefore about 50 % either way and cannot decide;
// instead a detected step matches the true step that contains its closing
// valley (tEnd), one-to-one, in time order.

#include <vector>

#include "signal/true_step.h"
#include "signal/step_features.h"

namespace stepfis::signal {

// For each detected step, the index of its true step, or -1.
[[nodiscard]] std::vector<int> matchStepsToTruth(const std::vector<StepFeatures>& detected,
                                                 const std::vector<TrueStep>& truth);

// The reference distance a detected step covers: the sum over true steps of
// length x (the fraction of that true step's time inside the detected step).
// Valley-to-valley steps straddle two true steps, so this, not either true
// step's length, is what the pelvis travelled. NaN where less than half of the
// detected step lies inside true steps (no reference there).
[[nodiscard]] std::vector<double> coveredTrueLengthCm(const std::vector<StepFeatures>& detected,
                                                      const std::vector<TrueStep>& truth);

}  // namespace stepfis::signal
