#pragma once
// Automatic tuning of the subject's model: which variables are free, the
// NLopt algorithm, the objective's options, limits and seed; the walks to
// tune on (all, or one per design length); a run on a
// worker thread (TuningRun) with a progress bar, a live plot of the
// objective and Cancel; then the Table-4 numbers before and after, and Apply
// (one undoable step, ModelDocument::replaceEngine) or Discard. After a run,
// Cross-validate tunes leave-one-walk-out on the same walks and options
// (tuning::crossValidate, as `stepfis tune` does) and shows each walk's
// held-out error beside its in-sample one. Cancel leaves the model as it was.

#include <QSet>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "signal/step_feature_span.h"
#include "tuning/table_report.h"
#include "tuning/trial_data.h"
#include "tuning/tune_options_check.h"
#include "tuning/tuner.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QToolButton;
class QTreeWidget;
class QVBoxLayout;

namespace stepfis::ui {

class ModelDocument;
class OptInTuningBox;
class SubjectSession;
class TimeSeriesChart;
class TuningRun;

class TuningPanel : public QWidget {
  Q_OBJECT

 public:
  // The walk list's columns (errors: signed distance error, %).
  enum WalkColumn : int { WalkName, WalkReference, WalkSteps, FuzzyInSample, FuzzyHeldOut, WeinbergInSample,
                          WeinbergHeldOut, WalkColumnCount };

  TuningPanel(ModelDocument* doc, SubjectSession* session, QWidget* parent = nullptr);
  ~TuningPanel() override;

  // The options as the controls set them.
  [[nodiscard]] tuning::TuneOptions options() const;
  // The label the panel shows for an option (its problems are reported by it).
  [[nodiscard]] static QString fieldLabel(tuning::TuneOptionField field);
  // Controls tests and the screenshot set directly.
  [[nodiscard]] QSpinBox* maxEvaluationsBox() const noexcept { return maxEvals_; }
  [[nodiscard]] QComboBox* algorithmBox() const noexcept { return algorithm_; }
  [[nodiscard]] QPushButton* runButton() const noexcept { return run_; }
  [[nodiscard]] QPushButton* cancelButton() const noexcept { return cancel_; }
  [[nodiscard]] QPushButton* applyButton() const noexcept { return apply_; }
  [[nodiscard]] QPushButton* discardButton() const noexcept { return discard_; }
  [[nodiscard]] QProgressBar* progressBar() const noexcept { return progress_; }
  [[nodiscard]] QTableWidget* comparison() const noexcept { return compare_; }
  [[nodiscard]] TimeSeriesChart* objectivePlot() const noexcept { return plot_; }
  [[nodiscard]] QLabel* statusLabel() const noexcept { return status_; }
  [[nodiscard]] QTreeWidget* walkList() const noexcept { return walks_; }
  [[nodiscard]] QPushButton* allWalksButton() const noexcept { return allWalks_; }
  [[nodiscard]] QPushButton* onePerLengthButton() const noexcept { return onePerLength_; }
  [[nodiscard]] QPushButton* crossValidateButton() const noexcept { return crossValidate_; }
  // The totals line under the walk list (in-sample and held out).
  [[nodiscard]] QLabel* crossValidationSummary() const noexcept { return cvSummary_; }

  // The ticked walks, in list order, as the session computes them.
  [[nodiscard]] std::vector<tuning::TrialData> chosenWalks() const;
  // The same with features over `span` (what Run tunes on; see runFeatureSpan).
  [[nodiscard]] std::vector<tuning::TrialData> chosenWalks(signal::StepFeatureSpan span) const;
  // The span the last run started with (that of a pending result): the opt-in
  // choice, else the model's, by subject::featureSpanFor; Apply records it.
  [[nodiscard]] signal::StepFeatureSpan runFeatureSpan() const noexcept { return runSpan_; }
  [[nodiscard]] QToolButton* moreOptionsButton() const noexcept { return more_; }
  void tickAllWalks();
  void tickOnePerLength();  // tuning::onePerLength on the subject's walks
  // The finished run awaiting Apply or Discard (nullptr when none).
  [[nodiscard]] const TuningRun* pendingResult() const noexcept { return result_.get(); }
  // The pending result's report with the held-out figures, after Cross-validate.
  [[nodiscard]] const std::optional<tuning::Table4Report>& crossValidation() const noexcept { return cvReport_; }

  [[nodiscard]] bool isRunning() const;
  [[nodiscard]] bool hasResult() const noexcept { return result_ != nullptr; }
  [[nodiscard]] int progressReports() const noexcept { return reports_; }
  // The longest time (ms) one of the panel's own GUI-thread handlers took
  // (start, each progress report, cancel, the end of a run) since the last start.
  [[nodiscard]] double maxHandlerMs() const noexcept { return maxHandlerMs_; }

  // Starts a run (false with the reason in the status line when it cannot).
  bool startTuning();
  // Leave-one-walk-out on the pending result's walks and options (false with
  // the reason in the status line when it cannot).
  bool startCrossValidation();
  void cancelTuning();  // the tuning or the cross-validation
  bool applyResult();  // one undo step
  void discardResult();
  void setRecommended();  // the controls to tuning::recommendedOptions()

 signals:
  void progressReported(int count);
  void tuningFinished(bool completed);  // false: cancelled or failed
  void crossValidationFinished(bool completed);

 private:
  void onProgress(double fraction, const QString& message, double objective, double elapsedS);
  [[nodiscard]] QGroupBox* buildFreeBox(const tuning::TuneOptions& defaults);
  [[nodiscard]] QGroupBox* buildAlgorithmBox(const tuning::TuneOptions& defaults);
  [[nodiscard]] QWidget* buildOptionColumn(const tuning::TuneOptions& defaults);
  [[nodiscard]] QGroupBox* buildLimitBox(const tuning::TuneOptions& defaults);
  [[nodiscard]] QHBoxLayout* buildButtons();
  [[nodiscard]] QVBoxLayout* buildResultColumn(QGroupBox* walkBox);
  [[nodiscard]] QGroupBox* buildWalkBox();
  void onFinished();
  void onTuningDone(std::unique_ptr<TuningRun> run);
  void onCrossValidationDone(std::unique_ptr<TuningRun> run);
  // A run of `job` on the panel's worker: connects progress and the end.
  void launch(std::unique_ptr<TuningRun> run);
  void updateButtons();
  void fillComparison();
  void fillWalkList();  // keeps the ticks by walk name
  void fillWalkErrors();  // the list's error columns from the pending result
  [[nodiscard]] std::vector<int> tickedRows() const;
  // The ticked walks over the run's span (runSpan_ set); false with the reason in the status line.
  bool loadRunWalks(std::vector<tuning::TrialData>& trials);

  ModelDocument* doc_;
  SubjectSession* session_;
  QCheckBox* freeFrequency_;
  QCheckBox* freeStrength_;
  QCheckBox* freeOutput_;
  QCheckBox* freeFeet_;
  QCheckBox* freeWeights_;
  QDoubleSpinBox* minWidth_;
  QComboBox* algorithm_;
  QDoubleSpinBox* huber_;
  QDoubleSpinBox* pull_;
  QDoubleSpinBox* transientWeight_;
  QDoubleSpinBox* smoothness_;
  QSpinBox* starts_;
  QSpinBox* ensemble_;
  OptInTuningBox* optIn_;
  QToolButton* more_;
  signal::StepFeatureSpan runSpan_ = signal::StepFeatureSpan::Step;
  QPushButton* recommended_;
  QSpinBox* maxEvals_;
  QDoubleSpinBox* maxTime_;
  QSpinBox* seed_;
  QCheckBox* rules_;
  QCheckBox* monotone_;
  QPushButton* run_;
  QPushButton* cancel_;
  QPushButton* apply_;
  QPushButton* discard_;
  QProgressBar* progress_;
  QLabel* status_;
  TimeSeriesChart* plot_;
  QTableWidget* compare_;
  QLabel* compareLabel_;
  QTreeWidget* walks_;
  QPushButton* allWalks_;
  QPushButton* onePerLength_;
  QPushButton* crossValidate_;
  QLabel* cvSummary_;
  QSet<QString> unticked_;  // walk names the user unticked (survive a reload)
  std::optional<tuning::Table4Report> cvReport_;
  std::unique_ptr<TuningRun> runner_;
  std::unique_ptr<TuningRun> result_;  // a finished, completed run awaiting Apply or Discard
  QList<QPointF> objective_;
  int reports_ = 0;
  double maxHandlerMs_ = 0.0;
};

}  // namespace stepfis::ui
