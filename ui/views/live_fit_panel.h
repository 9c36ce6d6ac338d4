#pragma once
// The live fit: the paper's Table 4 for the subject's walks (reference and
// estimated steps, fuzzy and 4th-root means and standard deviations,
// distances, errors), recomputed whenever the model changes. The step
// features were extracted once per recording (SubjectSession); an edit only
// re-runs the fuzzy evaluation, on a worker thread (tuning::buildReport takes
// 25-45 ms on the demo subject: too long for the GUI thread while a term is
// dragged); the surface behind the points is drawn at once while the panel is
// shown, else when it is shown again. Beside the table,
// the subject's steps as points on the heat map, coloured by the fuzzy
// model's error.

#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "tuning/table_report.h"
#include "tuning/trial_data.h"

class QLabel;
class QTableWidget;

namespace stepfis::ui {

class HeatMapView;
class ModelComparison;
class ModelDocument;
class SubjectSession;
struct ComparisonResult;

class LiveFitPanel : public QWidget {
  Q_OBJECT

 public:
  // Columns in the order (and with the numbers) `stepfis report` prints.
  enum Column {
    Trial = 0, RefSteps, EstSteps, RefMean, FuzzyMean, FuzzyStd, WeinbergMean, WeinbergStd,
    RefDistance, FuzzyDistance, WeinbergDistance, FuzzyError, WeinbergError, ColumnCount
  };

  LiveFitPanel(ModelDocument* doc, SubjectSession* session, QWidget* parent = nullptr);

  [[nodiscard]] QTableWidget* table() const noexcept { return table_; }
  [[nodiscard]] QTableWidget* errorTable() const noexcept { return errors_; }
  [[nodiscard]] HeatMapView* heatMap() const noexcept { return heatMap_; }
  [[nodiscard]] const std::optional<tuning::Table4Report>& report() const noexcept { return report_; }
  // How many times the fuzzy evaluation ran (tests: once per model change).
  [[nodiscard]] int evaluations() const noexcept { return evaluations_; }
  // The table is being recomputed off the GUI thread; updated() follows.
  [[nodiscard]] bool isBusy() const noexcept { return awaiting_; }

 signals:
  void updated();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void refreshSurface();  // the heat map's grid from the current model
  void reloadTrials();
  void recompute();
  void showReport(const ComparisonResult& result);
  void fillTable();
  void fillPoints();

  ModelDocument* doc_;
  SubjectSession* session_;
  QLabel* status_;
  QTableWidget* table_;
  QTableWidget* errors_;
  HeatMapView* heatMap_;
  ModelComparison* computing_;
  std::shared_ptr<const std::vector<tuning::TrialData>> trials_;
  std::optional<tuning::Table4Report> report_;
  int evaluations_ = 0;
  bool awaiting_ = false;  // a request is out and its result is still wanted
  bool surfaceStale_ = false;  // the model changed while the panel was hidden
};

// Green (|error| small) .. red (|error| >= scaleCm); grey when there is no truth.
[[nodiscard]] QColor errorColor(double errorCm, double scaleCm = 20.0);

}  // namespace stepfis::ui
