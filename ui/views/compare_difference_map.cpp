#include "views/compare_difference_map.h"

#include "views/map_painting.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <array>
#include <cmath>

namespace stepfis::ui {

QColor divergingColor(double t) {
  if (!std::isfinite(t)) return {200, 200, 200};
  t = std::clamp(t, -1.0, 1.0);
  // White at 0 to a saturated blue (B < A) or red (B > A); readable in grey as darkness.
  const QColor end = t < 0 ? QColor(33, 102, 172) : QColor(178, 24, 43);
  const double f = std::abs(t);
  const auto mix = [f](int white, int c) { return static_cast<int>(std::lround(white + f * (c - white))); };
  return {mix(247, end.red()), mix(247, end.green()), mix(247, end.blue())};
}

CompareDifferenceMap::CompareDifferenceMap(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(
      tr("B - A over frequency x strength: red where model B gives longer steps, blue where shorter, white "
         "where they agree. The ring marks the largest |B - A|. Click to read both models at a point."));
  message_ = tr("Load a model B to compare with the current model A.");
}

void CompareDifferenceMap::setDifference(SurfaceDifference difference, const QString& xLabel, const QString& yLabel) {
  diff_ = std::move(difference);
  xLabel_ = xLabel;
  yLabel_ = yLabel;
  if (diff_.valid()) message_.clear();
  renderImage();
  update();
}

void CompareDifferenceMap::setMessage(const QString& text) {
  diff_ = {};
  image_ = QImage();
  message_ = text;
  update();
}

void CompareDifferenceMap::setMarker(double x, double y) {
  marker_ = QPointF(x, y);
  update();
}

double CompareDifferenceMap::colourScale() const noexcept { return std::max(diff_.maxAbs, kMinScaleCm); }

void CompareDifferenceMap::renderImage() {
  if (!diff_.valid()) {
    image_ = QImage();
    return;
  }
  image_ = QImage(diff_.n, diff_.n, QImage::Format_RGB32);
  const double s = colourScale();
  for (int i = 0; i < diff_.n; ++i)
    for (int j = 0; j < diff_.n; ++j) image_.setPixelColor(i, diff_.n - 1 - j, divergingColor(diff_.at(i, j) / s));
}

QRectF CompareDifferenceMap::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("00.0")) + fm.height() + 12.0;
  const double bottom = 2.0 * fm.height() + 10.0;
  const double right = 84.0;  // colour bar and its labels
  return QRectF(left, 8.0, std::max(10.0, width() - left - right), std::max(10.0, height() - 8.0 - bottom));
}

QPointF CompareDifferenceMap::toWidget(double x, double y) const {
  const QRectF r = plotRect();
  const InputBox& b = diff_.box;
  return {r.left() + (x - b.xMin) / (b.xMax - b.xMin) * r.width(),
          r.bottom() - (y - b.yMin) / (b.yMax - b.yMin) * r.height()};
}

std::optional<QPointF> CompareDifferenceMap::toInputs(QPointF p) const {
  const QRectF r = plotRect();
  if (!diff_.valid() || !r.contains(p)) return std::nullopt;
  const InputBox& b = diff_.box;
  return QPointF(b.xMin + (p.x() - r.left()) / r.width() * (b.xMax - b.xMin),
                 b.yMin + (r.bottom() - p.y()) / r.height() * (b.yMax - b.yMin));
}

void CompareDifferenceMap::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  g.fillRect(rect(), palette().color(QPalette::Window));
  const QFontMetrics fm(font());
  if (!diff_.valid()) {
    g.setPen(palette().color(QPalette::Text));
    g.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap, message_);
    return;
  }
  const QRectF r = plotRect();
  drawGridImage(g, r, diff_.n, image_);
  g.setRenderHint(QPainter::Antialiasing);

  // The zero contour (marching squares), where the models agree, when they differ at all.
  if (diff_.maxAbs > 1e-9) {
    g.setPen(QPen(QColor(60, 60, 60, 160), 1.0, Qt::DashLine));
    drawContour(
        g, diff_.n, 0.0, [this](int i, int j) { return diff_.at(i, j); },
        [this](int i, int j) { return toWidget(diff_.x(i), diff_.y(j)); });
    // Where |B - A| is largest.
    const QPointF m = toWidget(diff_.maxX, diff_.maxY);
    g.setPen(QPen(Qt::black, 2.0));
    g.setBrush(Qt::NoBrush);
    g.drawEllipse(m, 7.0, 7.0);
  }

  // Axes.
  g.setPen(palette().color(QPalette::Text));
  drawMapAxes(g, r, diff_.box, xLabel_, yLabel_);

  // Colour bar: +scale at the top, 0 in the middle, -scale at the bottom.
  g.setRenderHint(QPainter::Antialiasing, false);
  const QRectF bar(r.right() + 12, r.top(), 14, r.height());
  for (int k = 0; k < static_cast<int>(bar.height()); ++k) {
    g.setPen(divergingColor(1.0 - 2.0 * k / bar.height()));
    g.drawLine(QPointF(bar.left(), bar.top() + k), QPointF(bar.right(), bar.top() + k));
  }
  g.setPen(palette().color(QPalette::Text));
  g.drawRect(bar);
  const double s = colourScale();
  const int digits = s < 10 ? 2 : 1;
  g.drawText(QRectF(bar.right() + 3, bar.top() - 2, 64, fm.height()), Qt::AlignLeft,
             QStringLiteral("+") + QString::number(s, 'f', digits));
  g.drawText(QRectF(bar.right() + 3, bar.center().y() - fm.height() / 2.0, 64, fm.height()), Qt::AlignLeft,
             QStringLiteral("0"));
  g.drawText(QRectF(bar.right() + 3, bar.bottom() - fm.height() + 2, 64, fm.height()), Qt::AlignLeft,
             QString::fromUtf8("\u2212") + QString::number(s, 'f', digits));
  g.save();
  g.translate(bar.right() + 16 + fm.height() / 2.0 + fm.horizontalAdvance(QStringLiteral("+00.00")) - 20,
              bar.center().y());
  g.rotate(90);
  g.drawText(QRectF(-bar.height() / 2, -fm.height() / 2.0, bar.height(), fm.height()), Qt::AlignCenter,
             tr("B - A (cm)"));
  g.restore();

  if (marker_) {
    const QPointF m = toWidget(marker_->x(), marker_->y());
    g.setRenderHint(QPainter::Antialiasing);
    g.setPen(QPen(QColor(0, 150, 0), 2.0));
    g.drawLine(m - QPointF(7, 0), m + QPointF(7, 0));
    g.drawLine(m - QPointF(0, 7), m + QPointF(0, 7));
  }
}

void CompareDifferenceMap::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (const auto p = toInputs(event->position())) {
    setMarker(p->x(), p->y());
    emit pointPicked(p->x(), p->y());
  }
}

}  // namespace stepfis::ui
