#pragma once
// The subject: the profile's fields and the list of its recordings with each
// trial's metadata (kind, marker length, cadence, reference and detected
// steps, distance, warnings). Recordings are added with the button or by
// dropping .csv/.json files on the panel; the window does the adding (and
// reports failures through its MessageSink). Below the list, the
// calibration recordings can be run through the calibration estimator
// (CalibrationPanel: residuals, parameters beside the profile's, Write).

#include <QStringList>
#include <QWidget>

class QLabel;
class QTableWidget;

namespace stepfis::ui {

class CalibrationPanel;
class SubjectSession;

class SubjectPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column { Name = 0, Kind, Marker, Cadence, RefSteps, Detected, Distance, Duration, Warnings, ColumnCount };

  explicit SubjectPanel(SubjectSession* session, QWidget* parent = nullptr);

  [[nodiscard]] QTableWidget* table() const noexcept { return table_; }
  [[nodiscard]] QLabel* profileLabel() const noexcept { return profile_; }
  [[nodiscard]] CalibrationPanel* calibrationPanel() const noexcept { return calibration_; }
  // The selected recording's index in the session, or -1.
  [[nodiscard]] int selectedRecording() const;
  void selectRecording(int index);

 signals:
  void addRequested();
  void reloadRequested();
  void openRequested();
  void filesDropped(const QStringList& paths);
  void recordingActivated(int index);  // double-click or Enter: show it in the recording view

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void refreshProfile();
  void refreshRecordings();

  SubjectSession* session_;
  QLabel* profile_;
  QTableWidget* table_;
  CalibrationPanel* calibration_;
};

}  // namespace stepfis::ui
