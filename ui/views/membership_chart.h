#pragma once
// One variable's membership functions, drawn with QPainter: every term, the
// selected one highlighted, vertices as handles. Dragging a handle emits the
// term's new parameters; ordering (a <= b <= c <= d) and the variable's range
// are enforced while dragging, and values snap to `snapStep` when set.
// The chart edits nothing itself: whoever owns the model applies the signal.
// Optionally the data along the axis (e.g. a subject's step frequencies): a
// rug (one tick per value, under the axis) and a histogram behind the terms.

#include <QString>
#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "fis/variable.h"

class QPainter;
class QPainterPath;

namespace stepfis::ui {

class MembershipChart : public QWidget {
  Q_OBJECT

 public:
  explicit MembershipChart(QWidget* parent = nullptr);

  void setVariable(const fis::Variable& variable);
  [[nodiscard]] const fis::Variable& variable() const noexcept { return variable_; }
  void setSelectedTerm(int term);
  [[nodiscard]] int selectedTerm() const noexcept { return selected_; }
  void setSnapStep(double step) { snap_ = step; }  // 0: no snapping
  // A vertical marker (e.g. the rule viewer's input); NaN hides it.
  void setMarker(double x);
  // Values drawn along the axis as a rug and a histogram (`what` names them in
  // the caption, e.g. "step frequencies"); an empty vector hides both.
  // Values outside the variable's range are counted in the caption, not drawn.
  void setSamples(std::vector<double> values, const QString& what);
  [[nodiscard]] const std::vector<double>& samples() const noexcept { return samples_; }
  // The rug's ticks (the finite values inside the range) and the histogram's
  // counts per bin (kHistogramBins equal bins over the range).
  [[nodiscard]] int rugTickCount() const noexcept { return rugTicks_; }
  [[nodiscard]] const std::vector<int>& histogram() const noexcept { return histogram_; }
  static constexpr int kHistogramBins = 40;

  // Widget coordinates of a term's handle for parameter `param` (tests use it
  // to aim the mouse); nullopt if the term has no such handle.
  [[nodiscard]] std::optional<QPointF> handlePosition(int term, int param) const;
  [[nodiscard]] double valueAt(double widgetX) const;  // inverse of the x axis

  [[nodiscard]] QSize sizeHint() const override { return {520, 200}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {240, 120}; }

 signals:
  void termSelected(int term);
  // While dragging; dragId is the same for all moves of one drag.
  void termParamsDragged(int term, const std::array<double, 4>& params, int dragId);
  void dragFinished(int term);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct Handle {
    int term = -1;
    int param = -1;
  };
  [[nodiscard]] QRectF plotRect() const;
  [[nodiscard]] double toX(double value) const;
  [[nodiscard]] double toY(double mu) const;
  [[nodiscard]] std::optional<Handle> handleAt(QPointF pos) const;
  [[nodiscard]] std::array<double, 4> constrained(const fis::Term& term, int param, double value) const;
  void nudgeSelected(double delta);
  void binSamples();
  [[nodiscard]] double rugSpace() const noexcept { return samples_.empty() ? 0.0 : 9.0; }
  // The layers of paintEvent, in drawing order.
  void paintGrid(QPainter& g, const QRectF& plot) const;
  void paintTitle(QPainter& g, const QRectF& plot) const;
  void paintSamples(QPainter& g, const QRectF& plot) const;
  void paintTerms(QPainter& g, const QRectF& plot) const;
  void paintTermNames(QPainter& g, const QRectF& plot) const;
  void paintMarker(QPainter& g, const QRectF& plot) const;
  void paintDragReadout(QPainter& g, const QRectF& plot) const;
  // The pieces of paintTerms.
  void paintTerm(QPainter& g, int term) const;
  [[nodiscard]] std::vector<double> curveAbscissae(const fis::Term& term) const;
  [[nodiscard]] QPainterPath termCurve(const fis::Term& term, const std::vector<double>& xs) const;
  void paintSelectedFill(QPainter& g, const fis::Term& term, const std::vector<double>& xs, const QColor& colour) const;
  void paintHandles(QPainter& g, int term, const QColor& colour, bool selected) const;

  fis::Variable variable_;
  int selected_ = 0;
  double snap_ = 0.0;
  double marker_ = 0.0;
  bool hasMarker_ = false;
  std::optional<Handle> drag_;
  double dragLo_ = 0.0, dragHi_ = 0.0;  // the allowed interval of the dragged parameter
  int dragId_ = 0;
  std::vector<double> samples_;
  QString samplesWhat_;
  std::vector<int> histogram_;
  int rugTicks_ = 0;
  int outside_ = 0;  // finite samples outside the range
};

}  // namespace stepfis::ui
