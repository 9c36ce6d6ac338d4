#pragma once
// The walks `tune` and `report` run on: the profile's trials, or the
// recordings and folders given on the command line.

#include <filesystem>
#include <string>
#include <vector>

#include "signal/signal_config.h"
#include "subject/subject.h"
#include "tuning/trial_data.h"

namespace stepfis::cli {

// `who` must have a profile. Warnings of the chain go to stderr when verbose.
// The trials' .csv and .json files are appended to inputFiles (outputs must not replace them).
[[nodiscard]] std::vector<tuning::TrialData> loadTuningTrials(const subject::Subject& who,
                                                              const std::vector<std::string>& explicitTrials, bool verbose,
                                                              std::vector<std::filesystem::path>& inputFiles,
                                                              const signal::SignalConfig& signal = {});

}  // namespace stepfis::cli
