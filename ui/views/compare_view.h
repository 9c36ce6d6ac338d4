#pragma once
// Compare two models: A is the current document (every edit
// updates the tab), B a model loaded from a file, the model before the last
// applied tuning, or a snapshot of A. Side by side: both surfaces as heat
// maps on one colour scale, the difference B - A (diverging colours, its
// colour bar in cm, the largest |B - A| ringed and printed), and Table 4 of
// the subject's walks under each model with the error summary of both.
// Work is done only while the tab is visible (a hidden tab just notes that
// it is out of date), edits are debounced, and the numbers are computed on a
// worker (ModelComparison: Table 4 alone takes ~40 ms); the GUI thread only
// draws the result.

#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "fis/engine.h"
#include "models/surface_difference.h"
#include "tuning/table_report.h"
#include "tuning/trial_data.h"

class QGridLayout;
class QLabel;
class QPushButton;
class QSplitter;
class QTableView;
class QTableWidget;

namespace stepfis::ui {

class CompareDifferenceMap;
class HeatMapView;
class ModelComparison;
class ModelDocument;
struct ComparisonResult;
class SubjectSession;
class Table4Model;

class CompareView : public QWidget {
  Q_OBJECT

 public:
  CompareView(ModelDocument* doc, SubjectSession* session, QWidget* parent = nullptr);

  // Model B. A file that cannot be read changes nothing (false, *error says why).
  bool loadModelB(const QString& path, QString* error);
  void setModelB(fis::Engine engine, const QString& label);
  void clearModelB();
  // B = the model A was before the last tuning applied in this session.
  bool useModelBeforeTuning();
  // B = a copy of A as it is now (then edit A and watch the difference).
  void snapshotAsB();
  [[nodiscard]] bool hasModelB() const noexcept { return modelB_.has_value(); }
  [[nodiscard]] bool hasModelBeforeTuning() const noexcept { return beforeTuning_.has_value(); }
  [[nodiscard]] const QString& modelBLabel() const noexcept { return labelB_; }

  // Starts the update now if anything changed (the tab does it when shown);
  // the result arrives asynchronously: wait for !isBusy().
  void refresh();
  [[nodiscard]] bool isBusy() const noexcept;
  [[nodiscard]] const SurfaceDifference& difference() const noexcept { return diff_; }
  [[nodiscard]] HeatMapView* heatMapA() const noexcept { return heatA_; }
  [[nodiscard]] HeatMapView* heatMapB() const noexcept { return heatB_; }
  [[nodiscard]] CompareDifferenceMap* differenceMap() const noexcept { return diffMap_; }
  [[nodiscard]] Table4Model* tableModelA() const noexcept { return tableA_; }
  [[nodiscard]] Table4Model* tableModelB() const noexcept { return tableB_; }
  [[nodiscard]] QTableWidget* summaryTable() const noexcept { return summary_; }
  [[nodiscard]] QLabel* differenceLabel() const noexcept { return diffLabel_; }
  [[nodiscard]] QPushButton* loadButton() const noexcept { return load_; }
  [[nodiscard]] QPushButton* beforeTuningButton() const noexcept { return beforeTuningButton_; }
  // GUI-thread time of the last update (drawing a result), ms, and how many updates were drawn.
  [[nodiscard]] double lastUpdateMs() const noexcept { return lastUpdateMs_; }
  [[nodiscard]] int updateCount() const noexcept { return updates_; }
  [[nodiscard]] double lastWorkMs() const noexcept { return lastWorkMs_; }  // the worker's time for it

 signals:
  void loadRequested();  // the window asks for a file name (its MessageSink) and calls loadModelB

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  [[nodiscard]] QGridLayout* buildModelRow();
  [[nodiscard]] QSplitter* buildMaps();
  [[nodiscard]] QSplitter* buildTables();
  void onModelChanged();
  void onUndoIndexChanged(int index);
  void reloadTrials();
  void reloadTrialsB();
  void markDirty(bool bToo);
  void recompute();  // sends the inputs to the worker
  void showResult(const ComparisonResult& result);
  void updateLabels();
  void fillSummary();
  void showPoint(double f, double s);

  ModelDocument* doc_;
  SubjectSession* session_;
  std::optional<fis::Engine> modelB_;
  QString labelB_;
  fis::Engine current_;                      // A as last seen
  std::optional<fis::Engine> previous_;      // A before the last change
  std::optional<fis::Engine> beforeTuning_;  // A before the last applied tuning
  int lastUndoIndex_ = 0;
  std::shared_ptr<const std::vector<tuning::TrialData>> trials_;
  std::shared_ptr<const std::vector<tuning::TrialData>> trialsB_;  // B's walks over its own span; empty: trials_
  QString spanNoteB_;  // said after B's label when trialsB_ is used (or could not be loaded)
  ModelComparison* computing_;

  // Cached B side (recomputed only when B, the trials or the grid's box change).
  std::optional<InputBox> boxB_;
  SurfaceGrid gridB_;
  std::optional<tuning::Table4Report> reportB_;
  bool dirtyA_ = true, dirtyB_ = true;
  SurfaceDifference diff_;
  QTimer debounce_;

  QLabel* labelA_;
  QLabel* labelBText_;
  QPushButton* load_;
  QPushButton* beforeTuningButton_;
  QPushButton* snapshot_;
  QPushButton* clear_;
  QLabel* diffLabel_;
  QLabel* pointLabel_;
  HeatMapView* heatA_;
  HeatMapView* heatB_;
  CompareDifferenceMap* diffMap_;
  Table4Model* tableA_;
  Table4Model* tableB_;
  QTableView* tableViewA_;
  QTableView* tableViewB_;
  QTableWidget* summary_;
  double lastUpdateMs_ = 0.0;
  double lastWorkMs_ = 0.0;
  int updates_ = 0;
};

}  // namespace stepfis::ui
