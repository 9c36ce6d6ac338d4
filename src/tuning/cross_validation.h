#pragma once
// Leave-one-trial-out cross-validation: for each trial, tune the fuzzy model
// and fit Weinberg's K on all the other trials, then estimate the one left
// out. The figures say how the tuning does on a walk it never saw.

#include <string>
#include <vector>

#include "fis/engine.h"
#include "tuning/progress.h"
#include "tuning/trial_estimate.h"
#include "tuning/tuner.h"

namespace stepfis::tuning {

struct FoldResult {
  std::string trial;        // the trial left out
  TrialEstimate fuzzy;      // by the model tuned without it
  TrialEstimate weinberg;   // by K fitted without it
  double weinbergK = 0.0;
  double trainObjective = 0.0;
  // Why the trials kept could not be tuned on (the TrainingDataError's text;
  // e.g. too few steady steps left for the subject's law); empty: tuned.
  // A failed fold has no estimates, for either method.
  std::string failure;
  [[nodiscard]] bool tuned() const noexcept { return failure.empty(); }
};

// Throws TrainingDataError with fewer than 2 trials. A fold whose trials
// cannot be tuned on is returned with its failure (the others still run: a
// small fold must not cost the whole tuning). Cancelling stops after the
// running fold; the folds done so far are returned.
[[nodiscard]] std::vector<FoldResult> crossValidate(const fis::Engine& start, const std::vector<TrialData>& trials,
                                                    const TuneOptions& options, ProgressSink& progress);

}  // namespace stepfis::tuning
