#include "views/heat_map_view.h"

#include "views/map_painting.h"

#include <QMouseEvent>
#include <QPainter>
#include <array>
#include <cmath>

#include "models/term_colors.h"

namespace stepfis::ui {

HeatMapView::HeatMapView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMouseTracking(true);
  setToolTip(tr("Step length over frequency and strength. Click to inspect a point in the rule viewer."));
}

void HeatMapView::setGrid(SurfaceGrid grid, const QString& xLabel, const QString& yLabel, const QString& zLabel) {
  grid_ = std::move(grid);
  xLabel_ = xLabel;
  yLabel_ = yLabel;
  zLabel_ = zLabel;
  if (grid_.valid()) message_.clear();
  renderImage();
  update();
}

void HeatMapView::setMarker(double x, double y) {
  marker_ = QPointF(x, y);
  update();
}

void HeatMapView::setPoints(std::vector<HeatMapPoint> points) {
  points_ = std::move(points);
  update();
}

void HeatMapView::setMessage(const QString& text) {
  message_ = text;
  update();
}

void HeatMapView::setContourStep(double step) {
  contourStep_ = step;
  update();
}

void HeatMapView::renderImage() {
  if (!grid_.valid()) {
    image_ = QImage();
    return;
  }
  // x (frequency) to the right, y (strength) up.
  image_ = QImage(grid_.n, grid_.n, QImage::Format_RGB32);
  const double span = grid_.zMax - grid_.zMin;
  for (int i = 0; i < grid_.n; ++i) {
    for (int j = 0; j < grid_.n; ++j) {
      const double t = span > 0 ? (grid_.at(i, j) - grid_.zMin) / span : 0.5;
      image_.setPixelColor(i, grid_.n - 1 - j, scaleColor(t));
    }
  }
}

QRectF HeatMapView::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("00.0")) + fm.height() + 12.0;
  const double bottom = 2.0 * fm.height() + 10.0;
  const double right = 70.0;  // colour bar
  return QRectF(left, 8.0, std::max(10.0, width() - left - right), std::max(10.0, height() - 8.0 - bottom));
}

QPointF HeatMapView::toWidget(double x, double y) const {
  const QRectF r = plotRect();
  const double fx = (x - grid_.xMin) / (grid_.xMax - grid_.xMin);
  const double fy = (y - grid_.yMin) / (grid_.yMax - grid_.yMin);
  return {r.left() + fx * r.width(), r.bottom() - fy * r.height()};
}

std::optional<QPointF> HeatMapView::toInputs(QPointF p) const {
  const QRectF r = plotRect();
  if (!grid_.valid() || !r.contains(p)) return std::nullopt;
  const double fx = (p.x() - r.left()) / r.width();
  const double fy = (r.bottom() - p.y()) / r.height();
  return QPointF(grid_.xMin + fx * (grid_.xMax - grid_.xMin), grid_.yMin + fy * (grid_.yMax - grid_.yMin));
}

void HeatMapView::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  g.fillRect(rect(), palette().color(QPalette::Window));
  const QFontMetrics fm(font());
  if (!grid_.valid()) {
    g.setPen(palette().color(QPalette::Text));
    g.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap,
               message_.isEmpty() ? tr("No surface: the model is not valid (see the Validation panel).") : message_);
    return;
  }
  const QRectF r = plotRect();
  drawGridImage(g, r, grid_.n, image_);
  g.setRenderHint(QPainter::Antialiasing);

  // No-rule points, one cell around each.
  const double cellW = r.width() / (grid_.n - 1);
  const double cellH = r.height() / (grid_.n - 1);
  g.setPen(Qt::NoPen);
  g.setBrush(QBrush(QColor(255, 255, 255, 180), Qt::DiagCrossPattern));
  for (int i = 0; i < grid_.n; ++i)
    for (int j = 0; j < grid_.n; ++j)
      if (grid_.noRule[static_cast<std::size_t>(i * grid_.n + j)] != 0)
        g.drawRect(QRectF(toWidget(grid_.x(i), grid_.y(j)) - QPointF(cellW / 2, cellH / 2), QSizeF(cellW, cellH)));
  g.setBrush(Qt::NoBrush);

  // Contours by marching squares on the grid, linear interpolation along edges.
  if (contourStep_ > 0) {
    const double first = std::ceil(grid_.zMin / contourStep_) * contourStep_;
    for (double level = first; level <= grid_.zMax; level += contourStep_) {
      const bool major = std::fmod(std::abs(level), 2 * contourStep_) < 1e-9;
      g.setPen(QPen(QColor(255, 255, 255, major ? 220 : 130), major ? 1.4 : 0.9));
      drawContour(
          g, grid_.n, level, [this](int i, int j) { return grid_.at(i, j); },
          [this](int i, int j) { return toWidget(grid_.x(i), grid_.y(j)); });
    }
  }

  // Overlay points (dark outline so that they read on every colour).
  g.save();
  g.setClipRect(r);
  for (const HeatMapPoint& p : points_) {
    if (p.x < grid_.xMin || p.x > grid_.xMax || p.y < grid_.yMin || p.y > grid_.yMax) continue;
    g.setPen(QPen(QColor(20, 20, 20), 0.8));
    g.setBrush(p.color);
    g.drawEllipse(toWidget(p.x, p.y), 3.2, 3.2);
  }
  g.restore();
  g.setBrush(Qt::NoBrush);

  // Axes.
  g.setPen(palette().color(QPalette::Text));
  drawMapAxes(g, r, {grid_.xMin, grid_.xMax, grid_.yMin, grid_.yMax}, xLabel_, yLabel_);

  // Colour bar.
  const QRectF bar(r.right() + 12, r.top(), 14, r.height());
  for (int k = 0; k < static_cast<int>(bar.height()); ++k) {
    g.setPen(scaleColor(1.0 - k / bar.height()));
    g.drawLine(QPointF(bar.left(), bar.top() + k), QPointF(bar.right(), bar.top() + k));
  }
  g.setPen(palette().color(QPalette::Text));
  g.drawRect(bar);
  g.drawText(QRectF(bar.right() + 3, bar.top() - 2, 60, fm.height()), Qt::AlignLeft, QString::number(grid_.zMax, 'g', 4));
  g.drawText(QRectF(bar.right() + 3, bar.bottom() - fm.height() + 2, 60, fm.height()), Qt::AlignLeft,
             QString::number(grid_.zMin, 'g', 4));
  g.save();
  g.translate(bar.right() + 10 + fm.height() / 2.0, bar.center().y());
  g.rotate(90);
  g.drawText(QRectF(-bar.height() / 2, -fm.height() / 2.0, bar.height(), fm.height()), Qt::AlignCenter, zLabel_);
  g.restore();

  if (marker_) {
    const QPointF m = toWidget(marker_->x(), marker_->y());
    g.setPen(QPen(QColor(220, 0, 0), 2.0));
    g.drawLine(m - QPointF(7, 0), m + QPointF(7, 0));
    g.drawLine(m - QPointF(0, 7), m + QPointF(0, 7));
    g.drawEllipse(m, 4.0, 4.0);
  }
}

void HeatMapView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (const auto p = toInputs(event->position())) {
    setMarker(p->x(), p->y());
    emit pointPicked(p->x(), p->y());
  }
}

void HeatMapView::mouseMoveEvent(QMouseEvent* event) {
  const auto p = toInputs(event->position());
  if (!p) return;
  if (event->buttons() & Qt::LeftButton) {
    setMarker(p->x(), p->y());
    emit pointPicked(p->x(), p->y());
  }
}

}  // namespace stepfis::ui
