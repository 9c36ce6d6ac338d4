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
#include <QThread>
#include <QtGlobal>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "fis/engine.h"
#include "io/recording.h"
#include "io/subject_profile.h"
#include "signal/step_feature_span.h"
#include "subject/process.h"
#include "subject/subject.h"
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
  subject::ProcessedRecording processed;  // with per-sample traces (recording view)
  bool processedOk = false;         // false: the chain refused (processError says why)
  QString processError;
  // Walks (kind marker or free): what the tuner and the report use, built
  // exactly as tuning::loadTrial builds it; empty with trialError otherwise.
  std::optional<tuning::TrialData> trial;
  QString trialError;
  bool fromProfile = true;
  QDateTime csvModified, jsonModified;

  [[nodiscard]] bool isWalk() const { return io::isWalk(info.kind); }
  // The mounting estimate the chain used; nullptr when the mounting was given.
  [[nodiscard]] const signal::MountingEstimate* mountingEstimate() const;
  // Empty unless the mounting was estimated with low confidence
  // (signal::isLowMountingConfidence); then one line saying so, for the
  // subject panel's tooltip and the recording view.
  [[nodiscard]] QString lowMountingConfidenceText() const;
};

class SubjectSession : public QObject {
  Q_OBJECT

 public:
  explicit SubjectSession(QObject* parent = nullptr);
  ~SubjectSession() override;  // stops a reprocessing run and waits for it

  // Loads a profile and every recording it lists. On failure returns false,
  // sets *error (file and field or line) and keeps the previous subject.
  bool open(const QString& profilePath, QString* error);
  // One recording (stem, .csv or .json), or a vendor file `stepfis import`
  // reads: that is imported into the profile's folder first (never over an
  // existing trial). False with *error: nothing changed.
  bool addRecording(const QString& path, QString* error);
  // Re-reads files changed on disk since they were read; returns how many.
  // A changed file that no longer reads keeps its old entry and adds a line to *errors.
  int reloadChanged(QStringList* errors);
  // Writes `calibration` into the profile file at once (atomically; every
  // other field kept), then processes every recording again with it on a
  // worker thread (reading + the signal chain: ~0.2 s for the demo subject);
  // back on the GUI thread the session adopts the result (calibrationChanged,
  // recordingsChanged, trialDataChanged, then reprocessFinished). False with
  // *error if no subject is open or the file cannot be written: then nothing
  // changed. A recording that no longer reads keeps its old entry (named in
  // reprocessFinished's list).
  //   A write while one runs is saved at once as well and supersedes it: the
  // running result is dropped, the newest calibration is processed and
  // adopted exactly once. Recordings added or reloaded meanwhile are processed
  // again with it before it is adopted. Opening another subject drops the run
  // (the new subject is never touched); the destructor stops it between two
  // recordings and waits.
  bool startCalibrationWrite(const signal::SensorCalibration& calibration, QString* error);
  [[nodiscard]] bool isReprocessing() const noexcept { return worker_ != nullptr; }
  // What the profile file holds: ahead of profile().calibration while the
  // recordings are processed again with it.
  [[nodiscard]] const signal::SensorCalibration& writtenCalibration() const noexcept {
    return written_ ? written_->calibration : profile_.calibration;
  }

  // The slow part of a calibration write, thread-safe (touches no session):
  // every recording in `paths` read and processed with `profile`'s options.
  // `cancel` (may be null) stops it between two recordings; `progress` (may be
  // empty) is called after each one with how many are done.
  struct Reprocessed {
    io::SubjectProfile profile;
    QStringList paths;  // the entries processed, in order
    std::vector<std::optional<RecordingEntry>> entries;  // nullopt: no longer reads (the old entry stays)
    QStringList failed;
    bool cancelled = false;
    double workMs = 0.0;
  };
  [[nodiscard]] static Reprocessed reprocess(io::SubjectProfile profile, const QStringList& paths,
                                             const std::atomic<bool>* cancel = nullptr,
                                             const std::function<void(int done)>& progress = {},
                                             signal::StepFeatureSpan span = signal::StepFeatureSpan::Step);

  // The span the steps' features are computed over (loadOptions().signal):
  // the model's, by subject::featureSpanFor. It outlives opening another
  // subject (the model stays). Changing it processes every recording again
  // (reading + the chain, on this thread, as open() does) and emits
  // recordingsChanged and trialDataChanged; a recording that no longer reads
  // keeps its old entry and is named in *failed. Returns whether it changed.
  [[nodiscard]] signal::StepFeatureSpan featureSpan() const noexcept { return options_.signal.featureSpan; }
  bool setFeatureSpan(signal::StepFeatureSpan span, QStringList* failed = nullptr);
  // setFeatureSpan with the span `model` records (Step for an unreadable
  // record: the Validation panel names it). Returns the recordings that no
  // longer read and so keep their steps over the old span (for the window to say).
  QStringList followModel(const fis::Engine& model);
  // The walks of walkTrials() with features over `span`: those when it is
  // featureSpan(), else each read and processed again (tuning::loadTrial, as
  // `stepfis tune --feature-span` loads them). Throws what loadTrial throws.
  [[nodiscard]] std::vector<tuning::TrialData> walkTrials(signal::StepFeatureSpan span) const;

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
  // Weinberg's K by subject::resolveWeinbergK: the profile's, else fitted on
  // walkTrials() (as `stepfis report` does), else the default.
  [[nodiscard]] double weinbergK() const noexcept { return weinbergK_; }
  [[nodiscard]] const QString& weinbergKSource() const noexcept { return weinbergKSource_; }

 signals:
  void subjectChanged();             // a new profile
  void recordingsChanged();          // entries added or reloaded
  void trialDataChanged();           // the walks' step data (live fit, tuning)
  void calibrationChanged();         // the profile's calibration was rewritten (then the two above follow)
  // A calibration write's reprocessing on the worker (the busy indicator).
  void reprocessStarted(int recordings);
  void reprocessProgress(int done, int total);
  // adopted: the session holds the new data (failed: recordings that no longer
  // read); false: dropped (another subject was opened), nothing changed.
  void reprocessFinished(bool adopted, const QStringList& failed, double workMs);

 private:
  // Throws io::IoError (unreadable) or std::exception.
  [[nodiscard]] static RecordingEntry loadEntry(const QString& path, const tuning::LoadOptions& options);
  void updateWeinberg();
  // subject::resolveWeinbergK fitting on `walks`; why the fit failed in *fitProblem.
  [[nodiscard]] subject::Sourced<double> resolveK(const std::vector<tuning::TrialData>& walks, QString* fitProblem) const;
  // A vendor file imported into the profile's folder (its new sidecar); a stepfis trial as it is.
  [[nodiscard]] QString importIntoSubjectFolder(const QString& path) const;
  [[nodiscard]] QStringList entryPaths() const;
  // One entry read and processed again; false (the old entry stays, *errors names it) when it no longer reads.
  bool reloadEntry(RecordingEntry& e, QStringList* errors);
  // A running calibration write's result no longer fits the entries: it is processed again when it ends.
  void outdateRunningWrite();
  void launchReprocess();
  void onReprocessDone();
  void adopt(Reprocessed result);

  bool open_ = false;
  io::SubjectProfile profile_;
  QString profilePath_;
  tuning::LoadOptions options_;
  std::vector<RecordingEntry> entries_;
  double weinbergK_ = 0.0;
  QString weinbergKSource_;

  // Calibration writes: the profile as last saved, while it is not adopted.
  std::optional<io::SubjectProfile> written_;
  std::unique_ptr<QThread> worker_;  // waited for before it is released
  std::shared_ptr<Reprocessed> running_;         // the worker's result
  std::shared_ptr<std::atomic<bool>> cancel_;    // set: the worker stops after its current recording
  // The running result is out of date (a newer write, recordings added or
  // reloaded): process again when it ends instead of adopting it.
  bool rerun_ = false;
};

}  // namespace stepfis::ui
