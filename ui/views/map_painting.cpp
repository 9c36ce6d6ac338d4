#include "views/map_painting.h"

#include <array>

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

void drawContour(QPainter& g, int n, double level, const std::function<double(int, int)>& z,
                 const std::function<QPointF(int, int)>& at) {
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const std::array<double, 4> v{z(i, j), z(i + 1, j), z(i + 1, j + 1), z(i, j + 1)};
      const std::array<QPointF, 4> p{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      std::array<QPointF, 4> cross;
      std::size_t nc = 0;
      for (std::size_t e = 0; e < 4; ++e) {
        const double va = v[e], vb = v[(e + 1) % 4];
        if ((va < level) != (vb < level)) {
          const double t = (level - va) / (vb - va);
          cross[nc++] = p[e] + t * (p[(e + 1) % 4] - p[e]);
        }
      }
      if (nc >= 2) g.drawLine(cross[0], cross[1]);
      if (nc == 4) g.drawLine(cross[2], cross[3]);
    }
  }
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
