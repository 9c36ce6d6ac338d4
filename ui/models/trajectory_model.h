#pragma once
// The PDR track of one recording under the current model, kept up to date
// off the GUI thread: pdr::runPdr (section 4.3: gyro heading, one heading per
// step, step-and-heading dead reckoning) with the subject's calibration and
// mounting, step lengths from the document's fuzzy model. A new recording
// runs at once; model edits are debounced (a drag is one run, not fifty).
// The recording's samples are read once (on the worker) and cached; a run
// owns copies of everything it reads, so the document may change meanwhile.
// A result that is out of date when it arrives is replaced by a newer run.

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>

#include "models/true_path.h"
#include "pdr/run_pdr.h"

class QThread;

namespace stepfis::io {
struct Recording;
}

namespace stepfis::ui {

class ModelDocument;
class SubjectSession;

struct TrajectoryResult {
  QString path;                       // the recording's sidecar
  QString name;                       // its stem
  quint64 modelRevision = 0;          // ModelDocument::revision() the run used
  std::optional<pdr::PdrResult> pdr;  // empty when the run failed (error says why)
  std::optional<TruePath> truth;      // simulated recordings only
  QString truthNote;                  // why there is no true path, or how it was made
  QString error;
  double runMs = 0.0;  // worker time (read + PDR), for the status line
};

class TrajectoryModel : public QObject {
  Q_OBJECT

 public:
  TrajectoryModel(ModelDocument* doc, SubjectSession* session, QObject* parent = nullptr);
  ~TrajectoryModel() override;  // waits for a running worker

  // Index into session->entries(); -1 clears. Runs at once (no debounce).
  void setRecording(int entryIndex);
  [[nodiscard]] int recording() const noexcept { return entry_; }
  [[nodiscard]] const std::optional<TrajectoryResult>& result() const noexcept { return result_; }
  // True while a run is scheduled or running.
  [[nodiscard]] bool isBusy() const noexcept;
  // Runs started so far (tests: a drag of many moves is one or two runs).
  [[nodiscard]] int runCount() const noexcept { return runs_; }
  void setDebounceMs(int ms) { debounce_.setInterval(ms); }

 signals:
  void resultChanged();
  void busyChanged(bool busy);

 private:
  void onModelChanged();
  void onRecordingsChanged();
  void onSubjectChanged();
  void launch();
  void onWorkerFinished();

  ModelDocument* doc_;
  SubjectSession* session_;
  int entry_ = -1;
  QTimer debounce_;
  std::unique_ptr<QThread> worker_;  // waited for before it is released
  bool pending_ = false;  // a change arrived while the worker ran
  std::shared_ptr<TrajectoryResult> running_;
  // Which file (and which version of it) a recording was read from.
  struct FileKey {
    QString path;
    QDateTime csvModified, jsonModified;
    bool operator==(const FileKey&) const = default;
  };
  [[nodiscard]] FileKey keyOf(int entry) const;
  std::shared_ptr<const io::Recording> cached_;  // the last recording read
  FileKey cachedKey_, runningKey_;
  std::shared_ptr<std::shared_ptr<const io::Recording>> loaded_;  // set by the worker
  std::optional<TrajectoryResult> result_;
  int runs_ = 0;
};

}  // namespace stepfis::ui
