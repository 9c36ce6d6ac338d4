#pragma once
// From recordings to training data: each recording is read (io), run once
// through the signal chain (subject::processRecording) and turned into a
// TrialData. The step features are then reused for every objective
// evaluation.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/recording.h"
#include "io/subject_profile.h"
#include "signal/signal_config.h"
#include "subject/process.h"
#include "subject/subject.h"
#include "tuning/trial_data.h"

namespace stepfis::tuning {

struct LoadOptions {
  subject::Subject subject;          // calibration and mounting, by subject::resolveRecording's rules
  signal::SignalConfig signal;
  double referenceTolerance = 0.10;  // see makeTrialData
};

// Options for a profile (read from profileFile, against which its paths resolve).
[[nodiscard]] LoadOptions loadOptionsFor(const io::SubjectProfile& profile, const std::filesystem::path& profileFile = {});

// The training data of a recording already processed: its steps inside the
// walk window. Throws TrainingDataError naming the sidecar, and for a
// low-confidence mounting estimate (it says how to give the mounting).
[[nodiscard]] TrialData trialFromProcessed(const io::Recording& recording, const subject::ProcessedRecording& processed,
                                           double referenceTolerance, const std::string& name = {});

// One recording (stem, .csv or .json). Steps whose middle lies outside the
// sidecar's walk_window_s are dropped. Throws io::IoError for an unreadable
// file, TrainingDataError for a trial that cannot be used (the message names
// the file); `warnings` receives the reader's and the chain's warnings.
[[nodiscard]] TrialData loadTrial(const std::filesystem::path& recording, const LoadOptions& options,
                                  std::vector<std::string>* warnings = nullptr);

// The same for a recording already in memory (a simulated one); the
// messages name it by its stem, or by `name` when given.
[[nodiscard]] TrialData trialFromRecording(const io::Recording& recording, const LoadOptions& options,
                                           std::vector<std::string>* warnings = nullptr, const std::string& name = {});

// The recordings of a folder: every <stem>.json with a matching .csv whose
// kind is a walk (marker or free), in name order.
[[nodiscard]] std::vector<std::filesystem::path> walkRecordingsIn(const std::filesystem::path& folder);

// Folders expanded with walkRecordingsIn, files (stem, .csv or .json) kept;
// a path that does not exist is a TrainingDataError naming it.
[[nodiscard]] std::vector<std::filesystem::path> expandTrialPaths(const std::vector<std::string>& paths);

// The profile's walk trials (kind marker or free; resolved against the
// profile's folder). Throws TrainingDataError when it lists none, io::IoError
// when a listed sidecar cannot be read.
[[nodiscard]] std::vector<std::filesystem::path> profileTrials(const io::SubjectProfile& profile,
                                                               const std::filesystem::path& profileFile);

}  // namespace stepfis::tuning
