#include "tuning/cross_validation.h"

#include "tuning/weinberg.h"

namespace stepfis::tuning {

std::vector<FoldResult> crossValidate(const fis::Engine& start, const std::vector<TrialData>& trials,
                                      const TuneOptions& options, ProgressSink& progress) {
  if (trials.size() < 2) throw TrainingDataError("leave-one-trial-out cross-validation needs at least 2 trials, got " +
                                                 std::to_string(trials.size()));
  std::vector<FoldResult> folds;
  const auto n = static_cast<double>(trials.size());
  for (std::size_t out = 0; out < trials.size(); ++out) {
    if (progress.cancelled()) break;
    std::vector<TrialData> train;
    for (std::size_t i = 0; i < trials.size(); ++i)
      if (i != out) train.push_back(trials[i]);
    SubProgress sub(progress, static_cast<double>(out) / n, static_cast<double>(out + 1) / n,
                    "fold " + std::to_string(out + 1) + "/" + std::to_string(trials.size()) + " (without " +
                        trials[out].name + "): ");
    FoldResult f;
    f.trial = trials[out].name;
    TuneResult tuned;
    try {
      tuned = tune(start, train, options, sub);
    } catch (const TrainingDataError& e) {
      f.failure = e.what();
      folds.push_back(std::move(f));
      continue;
    }
    if (tuned.cancelled) break;
    f.fuzzy = estimateFuzzy(tuned.model, trials[out]);
    f.weinbergK = fitWeinberg(train).k;
    f.weinberg = estimateWeinberg(f.weinbergK, trials[out]);
    f.trainObjective = tuned.finalObjective;
    folds.push_back(std::move(f));
  }
  return folds;
}

}  // namespace stepfis::tuning
