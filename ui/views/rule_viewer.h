#pragma once
// The rule viewer, after MATLAB's: pick a point (click the small heat map or
// type the inputs) and see, per rule, each input term with its membership at
// the point, the output term clipped at the rule's firing strength, and at
// the bottom the aggregate with its centroid -- the step length.

#include <QRectF>
#include <QWidget>
#include <optional>

#include "fis/evaluator.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

class QPainter;

namespace stepfis::ui {

class HeatMapView;
class ModelDocument;

// The painted rows (one per rule, plus the aggregate).
class RuleViewerCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit RuleViewerCanvas(QWidget* parent = nullptr);
  void setContent(const fis::Engine& engine, const std::optional<fis::Evaluation>& evaluation, bool onlyFiring);
  [[nodiscard]] QSize sizeHint() const override;
  // Rows share the canvas' height, within [26, 64] px.
  [[nodiscard]] double rowHeight() const;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  [[nodiscard]] std::vector<int> shownRules() const;
  [[nodiscard]] QString ruleInWords(const fis::Rule& rule) const;
  void paintAggregate(QPainter& g, const QRectF& area) const;
  fis::Engine engine_;
  std::optional<fis::Evaluation> eval_;
  bool onlyFiring_ = false;
};

class RuleViewer : public QWidget {
  Q_OBJECT

 public:
  explicit RuleViewer(ModelDocument* doc, QWidget* parent = nullptr);

  void setPoint(double frequency, double strength);
  [[nodiscard]] double frequency() const;
  [[nodiscard]] double strength() const;
  // The evaluation shown (nullopt while the model is invalid).
  [[nodiscard]] const std::optional<fis::Evaluation>& evaluation() const noexcept { return eval_; }
  [[nodiscard]] HeatMapView* picker() const noexcept { return picker_; }
  // The picker's surface waits to be shown (the model changed while hidden).
  [[nodiscard]] bool isPickerStale() const noexcept { return pickerStale_; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void reevaluate();
  void refreshPicker();  // the spin boxes' ranges at once; the picker's grid when shown

  ModelDocument* doc_;
  QDoubleSpinBox* frequency_;
  QDoubleSpinBox* strength_;
  QCheckBox* onlyFiring_;
  QLabel* result_;
  HeatMapView* picker_;
  RuleViewerCanvas* canvas_;
  std::optional<fis::Evaluation> eval_;
  bool pickerStale_ = false;
};

}  // namespace stepfis::ui
