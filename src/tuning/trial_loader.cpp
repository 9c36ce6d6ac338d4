#include "tuning/trial_loader.h"

#include <algorithm>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/recording_reader.h"
#include "signal/mounting.h"
#include "signal/process_recording.h"

namespace stepfis::tuning {

LoadOptions loadOptionsFor(const io::SubjectProfile& profile) {
  LoadOptions o;
  o.calibration = profile.calibration;
  o.sensorToBody = profile.sensorToBody;
  return o;
}

TrialData loadTrial(const std::filesystem::path& recording, const LoadOptions& options, std::vector<std::string>* warnings) {
  return trialFromRecording(io::readRecording(recording), options, warnings);
}

TrialData trialFromRecording(const io::Recording& rec, const LoadOptions& options, std::vector<std::string>* warnings,
                             const std::string& givenName) {
  const std::string name = givenName.empty() ? rec.stem() : givenName;
  const std::string where = rec.csvPath.empty() ? std::string("in memory") : rec.csvPath.string();
  std::optional<signal::Rotation> mounting;
  if (!rec.info.sensorToBody && options.sensorToBody) mounting = signal::parseSensorToBody(*options.sensorToBody);
  signal::ProcessResult processed;
  try {
    processed = signal::processRecording(rec, options.calibration, mounting, options.signal);
  } catch (const std::invalid_argument& e) {
    throw TrainingDataError("trial '" + name + "' (" + where + "): " + e.what());
  }
  if (warnings)
    for (const std::string& w : processed.warnings) warnings->push_back(name + ": " + w);
  std::vector<signal::StepFeatures> steps;
  for (const signal::StepFeatures& s : processed.steps) {
    const double mid = 0.5 * (s.tStart + s.tEnd);
    if (rec.info.walkWindowS && (mid < (*rec.info.walkWindowS)[0] || mid > (*rec.info.walkWindowS)[1])) continue;
    steps.push_back(s);
  }
  try {
    return makeTrialData(name, rec.info, std::move(steps), options.referenceTolerance);
  } catch (const TrainingDataError& e) {
    throw TrainingDataError(std::string(e.what()) + (rec.jsonPath.empty() ? "" : " [" + rec.jsonPath.string() + "]"));
  }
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
    if (info.kind == "marker" || info.kind == "free") out.push_back(entry.path());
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
    if (info.kind == "marker" || info.kind == "free") out.push_back(rp.json);
  }
  if (out.empty())
    throw TrainingDataError("profile '" + profileFile.string() + "' lists no walk trials (kind marker or free) to tune on");
  return out;
}

}  // namespace stepfis::tuning
