#pragma once
// A subject: the profile, its recordings and, for the walks, the step
// features the signal chain extracts once per recording (reused for every
// fuzzy evaluation in the live fit and the tuner). Recordings added by hand
// (file dialog, drag and drop) join the session, not the profile file.
//
// A recording that cannot be read changes nothing: open/add return the
// reader's message and leave the session as it was.

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "io/recording.h"
#include "io/subject_profile.h"
#include "signal/process_recording.h"
#include "tuning/trial_data.h"
#include "tuning/trial_loader.h"

namespace stepfis::ui {

struct RecordingEntry {
  QString path;  // the sidecar (.json), absolute
  QString name;  // the stem
  io::TrialInfo info;
  std::size_t sampleCount = 0;
  double durationS = 0.0;
  QStringList warnings;  // the reader's and the chain's
  signal::ProcessResult processed;  // with per-sample traces (recording view)
  bool processedOk = false;         // false: the chain refused (processError says why)
  QString processError;
  // Walks (kind marker or free): what the tuner and the report use, built
  // exactly as tuning::loadTrial builds it; empty with trialError otherwise.
  std::optional<tuning::TrialData> trial;
  QString trialError;
  bool fromProfile = true;
  QDateTime csvModified, jsonModified;

  [[nodiscard]] bool isWalk() const { return info.kind == "marker" || info.kind == "free"; }
};

class SubjectSession : public QObject {
  Q_OBJECT

 public:
  explicit SubjectSession(QObject* parent = nullptr);

  // Loads a profile and every recording it lists. On failure returns false,
  // sets *error (file and field or line) and keeps the previous subject.
  bool open(const QString& profilePath, QString* error);
  // One recording (stem, .csv or .json). False with *error: nothing changed.
  bool addRecording(const QString& path, QString* error);
  // Re-reads files changed on disk since they were read; returns how many.
  // A changed file that no longer reads keeps its old entry and adds a line to *errors.
  int reloadChanged(QStringList* errors);
  // Writes `calibration` into the profile file (atomically; every other field
  // kept) and processes every recording again with it. False with *error if
  // the file cannot be written: then nothing changed. A recording that no
  // longer reads keeps its old entry (and is named in *error, returning true).
  bool writeCalibration(const signal::SensorCalibration& calibration, QString* error);
  // writeCalibration in three steps, so that the slow middle one can run on a
  // worker: save (changes only the file), reprocess (thread-safe: touches no
  // member), adopt (back on the GUI thread).
  struct Reprocessed {
    io::SubjectProfile profile;
    QStringList paths;  // the entries processed, in order
    std::vector<std::optional<RecordingEntry>> entries;  // nullopt: no longer reads (the old entry stays)
    QStringList failed;
  };
  [[nodiscard]] std::optional<io::SubjectProfile> saveCalibration(const signal::SensorCalibration& calibration,
                                                                  QString* error) const;
  [[nodiscard]] QStringList entryPaths() const;
  [[nodiscard]] static Reprocessed reprocess(io::SubjectProfile profile, const QStringList& paths);
  // False (nothing changed) if the list of recordings is no longer the one processed.
  bool adopt(Reprocessed result);

  [[nodiscard]] bool isOpen() const noexcept { return open_; }
  [[nodiscard]] const io::SubjectProfile& profile() const noexcept { return profile_; }
  [[nodiscard]] const QString& profilePath() const noexcept { return profilePath_; }
  [[nodiscard]] const std::vector<RecordingEntry>& entries() const noexcept { return entries_; }
  [[nodiscard]] const tuning::LoadOptions& loadOptions() const noexcept { return options_; }
  // The model file the profile names (absolute), or empty.
  [[nodiscard]] QString modelPath() const;

  // The walks with usable step data, in list order (what `stepfis report` uses).
  [[nodiscard]] std::vector<tuning::TrialData> walkTrials() const;
  [[nodiscard]] bool hasWalkTrials() const noexcept;
  // Index into entries() of each walkTrials() element.
  [[nodiscard]] std::vector<int> walkEntryIndices() const;
  // The profile's weinberg_k, else fitted on walkTrials() (as `stepfis report` does).
  [[nodiscard]] double weinbergK() const noexcept { return weinbergK_; }
  [[nodiscard]] const QString& weinbergKSource() const noexcept { return weinbergKSource_; }

 signals:
  void subjectChanged();             // a new profile
  void recordingsChanged();          // entries added or reloaded
  void trialDataChanged();           // the walks' step data (live fit, tuning)
  void calibrationChanged();         // the profile's calibration was rewritten (then the two above follow)

 private:
  // Throws io::IoError (unreadable) or std::exception.
  [[nodiscard]] static RecordingEntry loadEntry(const QString& path, const tuning::LoadOptions& options);
  void updateWeinberg();

  bool open_ = false;
  io::SubjectProfile profile_;
  QString profilePath_;
  tuning::LoadOptions options_;
  std::vector<RecordingEntry> entries_;
  double weinbergK_ = 0.0;
  QString weinbergKSource_;
};

}  // namespace stepfis::ui
