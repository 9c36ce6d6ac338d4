#pragma once
// The subject's calibration recordings run through the calibration estimator
// (signal::calibrateAccelerometer / calibrateGyroscope, as `stepfis calibrate`
// runs them) on a worker thread: the estimated 9 parameters beside the
// profile's, the residuals (RMS and per segment, also with the profile's
// calibration) and an explicit Write into the profile (and Restore, which
// writes the previous values back); after a write the recordings are
// processed again with the new calibration, also on the worker.

#include <QElapsedTimer>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "document/subject_session.h"
#include "signal/calibration_fit.h"
#include "signal/sensor_calibration.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QThread;

namespace stepfis::ui {

class ResidualBars;

// One calibration run: what `stepfis calibrate accel|gyro RECORDING --dry-run` computes.
struct CalibrationOutcome {
  QString recording;  // the sidecar's path
  bool accel = true;
  bool ok = false;
  QString error;
  double sampleRateHz = 0.0;
  double reference = 1.0;  // 1 g, or the turntable rate (deg/s)
  signal::CalibrationFit fit;
  signal::TriadCalibration profileCalibration;  // the profile's at the start of the run
  std::vector<double> profileResidualPercent;   // per fitted segment, with profileCalibration
  double profileRmsPercent = 0.0;
  double seconds = 0.0;  // the worker's time
};

// Reads the recording and fits; never throws (errors land in `error`). Thread-safe.
[[nodiscard]] CalibrationOutcome runCalibration(const QString& recordingJson, bool accel,
                                                const signal::TriadCalibration& profileCalibration);

class CalibrationPanel : public QWidget {
  Q_OBJECT

 public:
  // Table rows: scale x y z, bias x y z, non-orthogonal angle x y z.
  enum Column { Parameter = 0, Profile, Estimated, Difference, ColumnCount };

  explicit CalibrationPanel(SubjectSession* session, QWidget* parent = nullptr);
  ~CalibrationPanel() override;  // waits for a running fit

  [[nodiscard]] QComboBox* recordingBox() const noexcept { return recordings_; }
  [[nodiscard]] QPushButton* runButton() const noexcept { return run_; }
  [[nodiscard]] QPushButton* writeButton() const noexcept { return write_; }
  [[nodiscard]] QPushButton* restoreButton() const noexcept { return restore_; }
  [[nodiscard]] QTableWidget* parameterTable() const noexcept { return table_; }
  [[nodiscard]] QLabel* summaryLabel() const noexcept { return summary_; }
  [[nodiscard]] ResidualBars* residualBars() const noexcept { return bars_; }
  [[nodiscard]] const std::optional<CalibrationOutcome>& outcome() const noexcept { return outcome_; }
  // A fit is running (on the panel's worker).
  [[nodiscard]] bool isRunning() const noexcept { return thread_ != nullptr; }
  // A write of this panel is being processed (on the session's worker); profileWritten follows.
  [[nodiscard]] bool isWriting() const noexcept { return writing_.has_value(); }
  // The longest time one of the panel's handlers held the GUI thread (ms).
  [[nodiscard]] double longestGuiHandlerMs() const noexcept { return longestHandlerMs_; }

  // Starts the selected recording's fit; false if none is selected or one runs.
  bool startCalibration();
  // Writes the estimated triad into the profile file, then the session
  // processes the recordings again with it on a worker (profileWritten when
  // it has adopted them). False with *error when there is nothing to write,
  // the profile already holds it, or the file cannot be written (it is then
  // unchanged). A write while the previous one is processed builds on it.
  bool writeToProfile(QString* error);
  // Writes back the triad that the last write replaced (the same way).
  bool restorePrevious(QString* error);

 signals:
  void calibrationFinished(bool ok);
  void profileWritten(bool restored);

 private:
  void refreshRecordings();
  void finish(const CalibrationOutcome& outcome);
  void fillTable();
  void noteHandler(const QElapsedTimer& timer);
  bool startWrite(const signal::SensorCalibration& next, bool restoring, QString* error);
  void finishWrite(bool adopted, const QStringList& failed, double workMs);
  void updateButtons();

  SubjectSession* session_;
  QComboBox* recordings_;
  QPushButton* run_;
  QPushButton* write_;
  QPushButton* restore_;
  QLabel* summary_;
  QTableWidget* table_;
  ResidualBars* bars_;
  std::unique_ptr<QThread> thread_;  // waited for before it is released
  std::shared_ptr<CalibrationOutcome> pending_;
  // While the session processes this panel's write: true if the newest was a Restore.
  std::optional<bool> writing_;
  std::optional<CalibrationOutcome> outcome_;
  std::optional<signal::SensorCalibration> beforeWrite_;  // what Restore writes back
  double longestHandlerMs_ = 0.0;
};

}  // namespace stepfis::ui
