#include "views/map_painting.h"

namespace stepfis::ui {

void drawGridImage(QPainter& g, const QRectF& r, int n, const QImage& image) {
  const double cellW = r.width() / (n - 1);
  const double cellH = r.height() / (n - 1);
  g.save();
  g.setClipRect(r);
  g.setRenderHint(QPainter::SmoothPixmapTransform);
  g.drawImage(r.adjusted(-cellW / 2, -cellH / 2, cellW / 2, cellH / 2), image);
  g.restore();
}

void drawMapAxes(QPainter& g, const QRectF& r, const InputBox& b, const QString& xLabel, const QString& yLabel) {
  const QFontMetrics fm = g.fontMetrics();
  g.drawRect(r);
  for (int k = 0; k <= 5; ++k) {
    const double f = k / 5.0;
    const double x = b.xMin + (b.xMax - b.xMin) * f;
    const double y = b.yMin + (b.yMax - b.yMin) * f;
    const QPointF px(r.left() + f * r.width(), r.bottom());
    const QPointF py(r.left(), r.bottom() - f * r.height());
    g.drawLine(px, px + QPointF(0, 4));
    g.drawText(QRectF(px.x() - 30, r.bottom() + 5, 60, fm.height()), Qt::AlignCenter, QString::number(x, 'g', 3));
    g.drawLine(py, py - QPointF(4, 0));
    g.drawText(QRectF(0, py.y() - fm.height() / 2.0, r.left() - 6, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(y, 'g', 3));
  }
  g.drawText(QRectF(r.left(), r.bottom() + fm.height() + 6, r.width(), fm.height()), Qt::AlignCenter, xLabel);
  g.save();
  g.translate(fm.height() / 2.0 + 2, r.center().y());
  g.rotate(-90);
  g.drawText(QRectF(-r.height() / 2, -fm.height() / 2.0, r.height(), fm.height()), Qt::AlignCenter, yLabel);
  g.restore();
}

}  // namespace stepfis::ui
