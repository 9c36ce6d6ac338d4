#pragma once
// A line chart over time (or any x): the only file pair that includes Qt
// Charts, the way Surface3DView is the only one with Qt Data Visualization.
// Adds what the recording view needs on top of a QChartView: shaded x
// intervals (static periods), vertical markers (step boundaries), zoom with
// a rubber band or the wheel, pan (middle button, Shift+wheel, arrow keys),
// Home / double-click to reset, and an x range other charts can follow.

#include <QColor>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

namespace stepfis::ui {

class TimeSeriesChartView;

class TimeSeriesChart : public QWidget {
  Q_OBJECT

 public:
  explicit TimeSeriesChart(const QString& title, const QString& xLabel, const QString& yLabel, QWidget* parent = nullptr);
  ~TimeSeriesChart() override;

  void clear();
  // Returns the series index.
  int addSeries(const QString& name, const QList<QPointF>& points, const QColor& color);
  void setSeriesPoints(int index, const QList<QPointF>& points);
  // Where the legend goes (right by default); a chart with one series has
  // none (its title names it), so its plot keeps the width.
  void setLegendAlignment(Qt::Alignment alignment);
  void setShading(std::vector<std::pair<double, double>> intervals, const QColor& color);
  void setMarkers(std::vector<double> xs, const QColor& color);
  // Fits both axes to the data (the zoom's reset).
  void resetZoom();
  void setXRange(double lo, double hi);
  [[nodiscard]] std::pair<double, double> xRange() const;
  [[nodiscard]] std::pair<double, double> dataXRange() const noexcept { return {dataX0_, dataX1_}; }
  [[nodiscard]] int seriesCount() const;
  [[nodiscard]] qsizetype pointCount(int series) const;
  // Scales the x range about `centre` (factor < 1 zooms in), as the wheel does.
  void zoomX(double factor, double centre);
  void panX(double fraction);  // of the visible range

  // The plot area in the chart's own coordinates, and the room beside it
  // (axis labels and title on the left, legend on the right) without the
  // extra room set below: what stacked charts line up by (PlotAreaAligner).
  [[nodiscard]] QRectF plotArea() const;
  [[nodiscard]] double naturalLeftInset() const;
  [[nodiscard]] double naturalRightInset() const;
  // Extra room beside the plot area, pixels; no-op when unchanged.
  void setExtraInsets(int left, int right);

  [[nodiscard]] QSize sizeHint() const override { return {700, 170}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {240, 110}; }

 signals:
  void xRangeChanged(double lo, double hi);
  void plotAreaChanged();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  friend class TimeSeriesChartView;
  [[nodiscard]] double xTickCount() const;
  void fitY();

  TimeSeriesChartView* view_;
  double dataX0_ = 0.0, dataX1_ = 1.0;
  bool settingRange_ = false;
  int extraLeft_ = 0, extraRight_ = 0;
};

}  // namespace stepfis::ui
