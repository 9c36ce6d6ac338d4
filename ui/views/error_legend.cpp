#include "views/error_legend.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

#include "models/step_points.h"

namespace stepfis::ui {

ErrorLegend::ErrorLegend(QWidget* parent) : QWidget(parent), scale_(kStepErrorScaleCm) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(tr("Step points: fuzzy length - true length. Blue: the model is too short, red: too long, "
                "grey: the step has no per-step truth."));
}

void ErrorLegend::setScale(double scaleCm) {
  scale_ = scaleCm;
  update();
}

QSize ErrorLegend::sizeHint() const {
  const QFontMetrics fm(font());
  return {360, 2 * fm.height() + 12};
}

void ErrorLegend::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  const QFontMetrics fm(font());
  const QString title = tr("step error, fuzzy - truth (cm):");
  const double titleW = fm.horizontalAdvance(title) + 8;
  const QString grey = tr("no truth");
  const double greyW = fm.horizontalAdvance(grey) + 22;
  const QRectF bar(titleW, 3, std::max(40.0, width() - titleW - greyW - 12), fm.height() - 2);
  g.setPen(palette().color(QPalette::Text));
  g.drawText(QRectF(0, 0, titleW, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, title);
  const int w = static_cast<int>(bar.width());
  for (int k = 0; k < w; ++k) {
    const double err = -scale_ + 2.0 * scale_ * (k + 0.5) / w;
    g.setPen(divergingErrorColor(err, scale_));
    g.drawLine(QPointF(bar.left() + k, bar.top()), QPointF(bar.left() + k, bar.bottom()));
  }
  g.setPen(palette().color(QPalette::Text));
  g.drawRect(bar);
  for (int k = -2; k <= 2; ++k) {
    const double v = scale_ * k / 2.0;
    const double x = bar.left() + bar.width() * (k + 2) / 4.0;
    g.drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + 3));
    const QString label = (k == -2 ? QStringLiteral("<=") : k == 2 ? QStringLiteral(">=") : QString()) +
                          (v > 0 ? QStringLiteral("+") : QString()) + QString::number(v, 'g', 3);
    g.drawText(QRectF(x - 40, bar.bottom() + 3, 80, fm.height()), Qt::AlignCenter, label);
  }
  const QRectF swatch(bar.right() + 12, bar.top(), 10, bar.height());
  g.fillRect(swatch, divergingErrorColor(NAN));
  g.drawRect(swatch);
  g.drawText(QRectF(swatch.right() + 4, 0, greyW, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, grey);
}

}  // namespace stepfis::ui
