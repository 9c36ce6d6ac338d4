#include "views/time_series_chart.h"

#include "views/nice_step.h"

#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QKeyEvent>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPainter>
#include <QValueAxis>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

namespace stepfis::ui {

namespace {
constexpr int kBaseMargin = 2;  // px beside the chart, left and right
}  // namespace

// QChartView plus shading, markers and the mouse and keyboard handling.
class TimeSeriesChartView final : public QChartView {
 public:
  TimeSeriesChartView(TimeSeriesChart* owner, QChart* chart) : QChartView(chart), owner_(owner) {
    setRubberBand(QChartView::HorizontalRubberBand);
    setRenderHint(QPainter::Antialiasing, false);  // thousands of points: keep repaints cheap
    setFocusPolicy(Qt::StrongFocus);
  }

  QValueAxis* axisX = nullptr;
  QValueAxis* axisY = nullptr;
  std::vector<std::pair<double, double>> shading;
  QColor shadingColor;
  std::vector<double> markers;
  QColor markerColor;

 protected:
  void drawForeground(QPainter* painter, const QRectF& rect) override {
    QChartView::drawForeground(painter, rect);
    const QRectF area = chart()->plotArea();
    const double lo = axisX->min(), hi = axisX->max();
    if (!(hi > lo)) return;
    const auto px = [&](double x) { return area.left() + (x - lo) / (hi - lo) * area.width(); };
    painter->save();
    painter->setClipRect(area);
    for (const auto& [a, b] : shading) {
      if (b < lo || a > hi) continue;
      painter->fillRect(QRectF(QPointF(px(a), area.top()), QPointF(px(b), area.bottom())), shadingColor);
    }
    painter->setPen(QPen(markerColor, 1.0, Qt::DashLine));
    for (double x : markers)
      if (x >= lo && x <= hi) painter->drawLine(QPointF(px(x), area.top()), QPointF(px(x), area.bottom()));
    painter->restore();
  }

  void wheelEvent(QWheelEvent* event) override {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) return;
    if (event->modifiers() & Qt::ShiftModifier) {
      owner_->panX(-0.1 * steps);
    } else {
      const QRectF area = chart()->plotArea();
      const double f = std::clamp((event->position().x() - area.left()) / area.width(), 0.0, 1.0);
      owner_->zoomX(std::pow(0.8, steps), axisX->min() + f * (axisX->max() - axisX->min()));
    }
    event->accept();
  }

  void mousePressEvent(QMouseEvent* event) override {
    if (event->button() == Qt::MiddleButton) {
      panFrom_ = event->position().x();
      event->accept();
      return;
    }
    if (event->button() == Qt::RightButton) {  // QChartView would zoom out a step; we reset instead
      owner_->resetZoom();
      event->accept();
      return;
    }
    QChartView::mousePressEvent(event);
  }
  void mouseMoveEvent(QMouseEvent* event) override {
    if (panFrom_ >= 0 && (event->buttons() & Qt::MiddleButton)) {
      const double dx = event->position().x() - panFrom_;
      panFrom_ = event->position().x();
      owner_->panX(-dx / std::max(1.0, chart()->plotArea().width()));
      event->accept();
      return;
    }
    QChartView::mouseMoveEvent(event);
  }
  void mouseReleaseEvent(QMouseEvent* event) override {
    if (event->button() == Qt::MiddleButton) {
      panFrom_ = -1;
      event->accept();
      return;
    }
    if (event->button() == Qt::RightButton) {
      event->accept();
      return;
    }
    QChartView::mouseReleaseEvent(event);
  }
  void mouseDoubleClickEvent(QMouseEvent* event) override {
    owner_->resetZoom();
    event->accept();
  }
  void keyPressEvent(QKeyEvent* event) override {
    switch (event->key()) {
      case Qt::Key_Left: owner_->panX(-0.1); break;
      case Qt::Key_Right: owner_->panX(0.1); break;
      case Qt::Key_Plus: case Qt::Key_Equal: owner_->zoomX(0.8, 0.5 * (axisX->min() + axisX->max())); break;
      case Qt::Key_Minus: owner_->zoomX(1.25, 0.5 * (axisX->min() + axisX->max())); break;
      case Qt::Key_Home: owner_->resetZoom(); break;
      default: QChartView::keyPressEvent(event); return;
    }
    event->accept();
  }

 private:
  TimeSeriesChart* owner_;
  double panFrom_ = -1;
};

TimeSeriesChart::TimeSeriesChart(const QString& title, const QString& xLabel, const QString& yLabel, QWidget* parent)
    : QWidget(parent) {
  auto* chart = new QChart();
  chart->setTitle(title);
  QFont small = chart->titleFont();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  chart->setTitleFont(small);
  chart->legend()->setFont(small);
  chart->setMargins(QMargins(kBaseMargin, 0, kBaseMargin, 0));
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  chart->setBackgroundRoundness(0);
  chart->legend()->setAlignment(Qt::AlignRight);
  chart->setAnimationOptions(QChart::NoAnimation);
  view_ = new TimeSeriesChartView(this, chart);
  view_->axisX = new QValueAxis(chart);
  view_->axisY = new QValueAxis(chart);
  view_->axisX->setTitleText(xLabel);
  view_->axisY->setTitleText(yLabel);
  view_->axisX->setLabelFormat(QStringLiteral("%.4g"));
  view_->axisY->setLabelFormat(QStringLiteral("%.3g"));
  QFont axisFont = view_->axisX->labelsFont();
  axisFont.setPointSizeF(axisFont.pointSizeF() * 0.85);
  for (QValueAxis* a : {view_->axisX, view_->axisY}) {
    a->setLabelsFont(axisFont);
    a->setTitleFont(axisFont);
  }
  chart->addAxis(view_->axisX, Qt::AlignBottom);
  chart->addAxis(view_->axisY, Qt::AlignLeft);
  connect(view_->axisX, &QValueAxis::rangeChanged, this, [this](qreal lo, qreal hi) {
    view_->viewport()->update();  // shading and markers follow the axis
    if (!settingRange_) emit xRangeChanged(lo, hi);
  });
  connect(chart, &QChart::plotAreaChanged, this, &TimeSeriesChart::plotAreaChanged);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
}

TimeSeriesChart::~TimeSeriesChart() = default;

void TimeSeriesChart::clear() {
  view_->chart()->removeAllSeries();
  view_->shading.clear();
  view_->markers.clear();
  dataX0_ = 0.0;
  dataX1_ = 1.0;
  view_->viewport()->update();
}

int TimeSeriesChart::addSeries(const QString& name, const QList<QPointF>& points, const QColor& color) {
  auto* s = new QLineSeries();
  s->setName(name);
  s->setPen(QPen(color, 1.2));
  s->replace(points);
  view_->chart()->addSeries(s);
  s->attachAxis(view_->axisX);
  s->attachAxis(view_->axisY);
  const auto count = view_->chart()->series().size();
  view_->chart()->legend()->setVisible(count > 1);
  return static_cast<int>(count) - 1;
}

void TimeSeriesChart::setSeriesPoints(int index, const QList<QPointF>& points) {
  const auto all = view_->chart()->series();
  if (index < 0 || index >= all.size()) return;
  static_cast<QLineSeries*>(all[index])->replace(points);
}

void TimeSeriesChart::setLegendAlignment(Qt::Alignment alignment) { view_->chart()->legend()->setAlignment(alignment); }

int TimeSeriesChart::seriesCount() const { return static_cast<int>(view_->chart()->series().size()); }

qsizetype TimeSeriesChart::pointCount(int series) const {
  const auto all = view_->chart()->series();
  if (series < 0 || series >= all.size()) return 0;
  return static_cast<QLineSeries*>(all[series])->count();
}

void TimeSeriesChart::setShading(std::vector<std::pair<double, double>> intervals, const QColor& color) {
  view_->shading = std::move(intervals);
  view_->shadingColor = color;
  view_->viewport()->update();
}

void TimeSeriesChart::setMarkers(std::vector<double> xs, const QColor& color) {
  view_->markers = std::move(xs);
  view_->markerColor = color;
  view_->viewport()->update();
}

void TimeSeriesChart::fitY() {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const double x0 = view_->axisX->min(), x1 = view_->axisX->max();
  for (QAbstractSeries* a : view_->chart()->series()) {
    for (const QPointF& p : static_cast<QLineSeries*>(a)->points()) {
      if (p.x() < x0 || p.x() > x1 || !std::isfinite(p.y())) continue;
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }
  if (!(hi >= lo)) lo = 0.0, hi = 1.0;
  const double pad = hi > lo ? 0.06 * (hi - lo) : std::max(1e-3, 0.1 * std::abs(hi));
  view_->axisY->setTickType(QValueAxis::TicksDynamic);
  view_->axisY->setTickAnchor(0.0);
  view_->axisY->setTickInterval(niceTickStep(hi - lo + 2 * pad, 3.0));
  view_->axisY->setRange(lo - pad, hi + pad);
}

void TimeSeriesChart::resetZoom() {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (QAbstractSeries* a : view_->chart()->series()) {
    const auto pts = static_cast<QLineSeries*>(a)->points();
    if (pts.isEmpty()) continue;
    lo = std::min(lo, pts.front().x());
    hi = std::max(hi, pts.back().x());
  }
  if (!(hi > lo)) lo = 0.0, hi = 1.0;
  dataX0_ = lo;
  dataX1_ = hi;
  setXRange(lo, hi);
}

void TimeSeriesChart::setXRange(double lo, double hi) {
  if (!(hi > lo)) return;
  view_->axisX->setTickType(QValueAxis::TicksDynamic);
  view_->axisX->setTickAnchor(0.0);
  view_->axisX->setTickInterval(niceTickStep(hi - lo, xTickCount()));
  view_->axisX->setRange(lo, hi);  // emits xRangeChanged
  fitY();
}

// About one tick label per 90 px, 3 to 8: a narrow chart (the tuning
// panel's objective) would otherwise elide every label.
double TimeSeriesChart::xTickCount() const { return std::clamp(width() / 90.0, 3.0, 8.0); }

void TimeSeriesChart::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  const auto [lo, hi] = xRange();
  if (hi > lo) view_->axisX->setTickInterval(niceTickStep(hi - lo, xTickCount()));
}

QRectF TimeSeriesChart::plotArea() const { return view_->chart()->plotArea(); }

double TimeSeriesChart::naturalLeftInset() const { return plotArea().left() - extraLeft_; }

double TimeSeriesChart::naturalRightInset() const {
  return view_->chart()->size().width() - plotArea().right() - extraRight_;
}

void TimeSeriesChart::setExtraInsets(int left, int right) {
  left = std::max(0, left);
  right = std::max(0, right);
  if (left == extraLeft_ && right == extraRight_) return;
  extraLeft_ = left;
  extraRight_ = right;
  view_->chart()->setMargins(QMargins(kBaseMargin + left, 0, kBaseMargin + right, 0));
}

std::pair<double, double> TimeSeriesChart::xRange() const { return {view_->axisX->min(), view_->axisX->max()}; }

void TimeSeriesChart::zoomX(double factor, double centre) {
  const auto [lo, hi] = xRange();
  const double span = std::clamp((hi - lo) * factor, 1e-3, std::max(1e-3, dataX1_ - dataX0_));
  const double f = hi > lo ? (centre - lo) / (hi - lo) : 0.5;
  double a = centre - f * span;
  a = std::clamp(a, dataX0_, std::max(dataX0_, dataX1_ - span));
  setXRange(a, a + span);
}

void TimeSeriesChart::panX(double fraction) {
  const auto [lo, hi] = xRange();
  const double span = hi - lo;
  const double a = std::clamp(lo + fraction * span, dataX0_, std::max(dataX0_, dataX1_ - span));
  setXRange(a, a + span);
}

}  // namespace stepfis::ui
