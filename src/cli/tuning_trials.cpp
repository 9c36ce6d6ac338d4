#include "cli/tuning_trials.h"

#include <cstdio>
#include <filesystem>

#include "tuning/trial_loader.h"

namespace stepfis::cli {

std::vector<tuning::TrialData> loadTuningTrials(const subject::Subject& who, const std::vector<std::string>& explicitTrials,
                                                bool verbose) {
  const std::vector<std::filesystem::path> paths =
      explicitTrials.empty() ? tuning::profileTrials(*who.profile, who.profileFile) : tuning::expandTrialPaths(explicitTrials);
  tuning::LoadOptions options;
  options.subject = who;
  std::vector<tuning::TrialData> trials;
  for (const auto& p : paths) {
    std::vector<std::string> warnings;
    trials.push_back(tuning::loadTrial(p, options, &warnings));
    if (verbose)
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  return trials;
}

}  // namespace stepfis::cli
