#pragma once
// The walks `tune` and `report` run on: the profile's trials, or the
// recordings and folders given on the command line.

#include <string>
#include <vector>

#include "subject/subject.h"
#include "tuning/trial_data.h"

namespace stepfis::cli {

// `who` must have a profile. Warnings of the chain go to stderr when verbose.
[[nodiscard]] std::vector<tuning::TrialData> loadTuningTrials(const subject::Subject& who,
                                                              const std::vector<std::string>& explicitTrials, bool verbose);

}  // namespace stepfis::cli
