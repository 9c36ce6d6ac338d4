#include "tuning/trial_loader.h"

#include <algorithm>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/recording_reader.h"

namespace stepfis::tuning {

LoadOptions loadOptionsFor(const io::SubjectProfile& profile, const std::filesystem::path& profileFile) {
  LoadOptions o;
  o.subject = subject::subjectFromProfile(profile, profileFile);
  return o;
}

TrialData trialFromProcessed(const io::Recording& recording, const subject::ProcessedRecording& processed,
                             double referenceTolerance, const std::string& givenName) {
  const std::string name = givenName.empty() ? recording.stem() : givenName;
  // A low-confidence mounting estimate is never tuned on: a wrong forward
  // axis gives wrong steps, and the model would learn them.
  if (processed.mounting().lowConfidence())
    throw TrainingDataError("trial '" + name + "' (" + recording.csvPath.string() + "): not tuned on: " +
                            signal::lowMountingConfidenceWarning(*processed.mounting().estimate) +
                            " (for tune: --sensor-to-body AXES, or the profile's sensor_to_body, set with 'stepfis "
                            "profile ... --sensor-to-body AXES')");
  try {
    return makeTrialData(name, recording.info, subject::stepsInWalkWindow(processed.steps, recording.info),
                         referenceTolerance);
  } catch (const TrainingDataError& e) {
    throw TrainingDataError(std::string(e.what()) + (recording.jsonPath.empty() ? "" : " [" + recording.jsonPath.string() + "]"));
  }
}

TrialData loadTrial(const std::filesystem::path& recording, const LoadOptions& options, std::vector<std::string>* warnings) {
  return trialFromRecording(io::readRecording(recording), options, warnings);
}

TrialData trialFromRecording(const io::Recording& rec, const LoadOptions& options, std::vector<std::string>* warnings,
                             const std::string& givenName) {
  const std::string name = givenName.empty() ? rec.stem() : givenName;
  const std::string where = rec.csvPath.empty() ? std::string("in memory") : rec.csvPath.string();
  subject::ProcessedRecording processed;
  try {
    subject::ProcessOptions po;
    po.signal = options.signal;
    processed = subject::processRecording(rec, options.subject, po);
  } catch (const std::invalid_argument& e) {
    throw TrainingDataError("trial '" + name + "' (" + where + "): " + e.what());
  }
  if (warnings)
    for (const std::string& w : processed.warnings) warnings->push_back(name + ": " + w);
  return trialFromProcessed(rec, processed, options.referenceTolerance, name);
}

std::vector<std::filesystem::path> walkRecordingsIn(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw TrainingDataError("'" + folder.string() + "' is not a folder of recordings");
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    std::filesystem::path csv = entry.path();
    csv.replace_extension(".csv");
    if (!std::filesystem::exists(csv)) continue;
    io::TrialInfo info;
    try {
      info = io::parseTrialInfoText(io::readTextFile(entry.path()), entry.path().string());
    } catch (const io::IoError&) {
      continue;  // not a trial sidecar (or a broken one: reading it directly reports why)
    }
    if (io::isWalk(info.kind)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::filesystem::path> expandTrialPaths(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      const auto found = walkRecordingsIn(p);
      if (found.empty()) throw TrainingDataError("folder '" + p + "' holds no walk recordings (<stem>.csv + <stem>.json of kind marker or free)");
      out.insert(out.end(), found.begin(), found.end());
      continue;
    }
    const io::RecordingPaths rp = io::recordingPaths(p);
    if (!std::filesystem::exists(rp.json, ec) && !std::filesystem::exists(rp.csv, ec))
      throw TrainingDataError("no recording at '" + p + "' (neither " + rp.csv.string() + " nor " + rp.json.string() + " exists)");
    // A shell glob gives both stem.csv and stem.json: one trial.
    if (std::find(out.begin(), out.end(), rp.json) == out.end()) out.push_back(rp.json);
  }
  return out;
}

std::vector<std::filesystem::path> profileTrials(const io::SubjectProfile& profile, const std::filesystem::path& profileFile) {
  if (profile.trials.empty())
    throw TrainingDataError("profile '" + profileFile.string() + "' lists no trials: add recordings to its \"trials\" or give --trials");
  std::vector<std::filesystem::path> out;
  for (const std::string& t : profile.trials) {
    const io::RecordingPaths rp = io::recordingPaths(io::resolveProfilePath(profileFile, t));
    // Calibration and static recordings are listed too; only walks train a step-length model.
    const io::TrialInfo info = io::parseTrialInfoText(io::readTextFile(rp.json), rp.json.string());
    if (io::isWalk(info.kind)) out.push_back(rp.json);
  }
  if (out.empty())
    throw TrainingDataError("profile '" + profileFile.string() + "' lists no walk trials (kind marker or free) to tune on");
  return out;
}

}  // namespace stepfis::tuning
