#pragma once
// One recording as the signal chain sees it: accelerometer, gyroscope, SVM,
// roll/pitch and forward velocity Vx against time, static periods shaded,
// detected steps marked; the charts zoom and pan together (rubber band,
// wheel, middle-drag, Home / Reset). Beside them the per-step table:
// frequency, strength, fuzzy length (the current model), Weinberg length and
// the truth where the recording has it. When the session's recordings change
// (F5, a calibration write) while the view is hidden, the charts are only
// refilled once it is shown again (they cost tens of ms on the GUI thread).

#include <QWidget>
#include <array>
#include <utility>
#include <vector>

class QComboBox;
class QHBoxLayout;
class QLabel;
class QTableWidget;

namespace stepfis::signal {
struct ChainSample;
struct StepFeatures;
}  // namespace stepfis::signal

namespace stepfis::ui {

class ModelDocument;
class SubjectSession;
class TimeSeriesChart;
struct RecordingEntry;

class RecordingView : public QWidget {
  Q_OBJECT

 public:
  enum Chart { Accel = 0, Gyro, Svm, Attitude, Velocity, ChartCount };
  enum StepColumn { Index = 0, Start, Frequency, Strength, Fuzzy, Weinberg, Truth, StepColumnCount };

  RecordingView(ModelDocument* doc, SubjectSession* session, QWidget* parent = nullptr);

  void showRecording(int index);  // index into the session's entries; -1 clears (at once, also when hidden)
  [[nodiscard]] int currentRecording() const noexcept { return current_; }
  [[nodiscard]] TimeSeriesChart* chart(Chart c) const noexcept { return charts_[static_cast<std::size_t>(c)]; }
  [[nodiscard]] QTableWidget* stepTable() const noexcept { return steps_; }
  [[nodiscard]] QComboBox* recordingBox() const noexcept { return box_; }
  // Shown when the recording's mounting was estimated with low confidence.
  [[nodiscard]] QLabel* mountingWarning() const noexcept { return mountingWarning_; }
  // Where the shown walk lies against the current model's tuning walks; hidden
  // when the model records none or the recording is not a walk.
  [[nodiscard]] QLabel* coverageLine() const noexcept { return coverage_; }
  void resetZoom();
  // The charts wait to be shown (the session changed while the view was hidden).
  [[nodiscard]] bool isStale() const noexcept { return stale_; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  [[nodiscard]] QHBoxLayout* buildTopRow();
  [[nodiscard]] QWidget* buildCharts();
  void buildStepTable();
  void onRecordingsChanged();
  void rebuildList();
  void fillCharts();
  void fillStepLengths();  // the model-dependent columns and the coverage line only
  void fillCoverage(const RecordingEntry& e);
  // The pieces of fillCharts.
  void addTraceSeries(const std::vector<signal::ChainSample>& traces);
  void markStillAndSteps(const std::vector<std::pair<double, double>>& still,
                         const std::vector<signal::StepFeatures>& steps);
  void fillStepTable(const RecordingEntry& e, const std::vector<signal::StepFeatures>& steps);

  ModelDocument* doc_;
  SubjectSession* session_;
  QComboBox* box_;
  QLabel* info_;
  QLabel* mountingWarning_;
  QLabel* coverage_;
  std::array<TimeSeriesChart*, ChartCount> charts_{};
  QTableWidget* steps_;
  int current_ = -1;
  bool syncing_ = false;
  bool stale_ = false;
};

}  // namespace stepfis::ui
