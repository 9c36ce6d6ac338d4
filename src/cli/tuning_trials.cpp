#include "cli/tuning_trials.h"

#include <cstdio>
#include <filesystem>

#include "io/recording_reader.h"
#include "tuning/trial_loader.h"

namespace stepfis::cli {

std::vector<tuning::TrialData> loadTuningTrials(const subject::Subject& who, const std::vector<std::string>& explicitTrials,
                                                bool verbose, std::vector<std::filesystem::path>& inputFiles,
                                                const signal::SignalConfig& signal) {
  const std::vector<std::filesystem::path> paths =
      explicitTrials.empty() ? tuning::profileTrials(*who.profile, who.profileFile) : tuning::expandTrialPaths(explicitTrials);
  tuning::LoadOptions options;
  options.subject = who;
  options.signal = signal;
  std::vector<tuning::TrialData> trials;
  for (const auto& p : paths) {
    const io::RecordingPaths files = io::recordingPaths(p);
    inputFiles.push_back(files.csv);
    inputFiles.push_back(files.json);
    std::vector<std::string> warnings;
    trials.push_back(tuning::loadTrial(p, options, &warnings));
    if (verbose)
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  return trials;
}

}  // namespace stepfis::cli
