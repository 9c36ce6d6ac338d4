#include "views/residual_bars.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace stepfis::ui {

ResidualBars::ResidualBars(QWidget* parent) : QWidget(parent) {
  setToolTip(tr("Per steady segment: |u| - reference after correcting the segment's mean with the estimated "
                "calibration (solid) and with the profile's calibration (outlined)"));
}

void ResidualBars::setResiduals(std::vector<double> estimated, std::vector<double> profile, const QString& unit,
                                const QString& title) {
  estimated_ = std::move(estimated);
  profile_ = std::move(profile);
  unit_ = unit;
  title_ = title;
  update();
}

void ResidualBars::clear() {
  estimated_.clear();
  profile_.clear();
  title_.clear();
  update();
}

void ResidualBars::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  g.fillRect(rect(), palette().color(QPalette::Base));
  const QFontMetrics fm(font());
  g.setPen(palette().color(QPalette::Text));
  if (estimated_.empty()) {
    g.drawText(rect(), Qt::AlignCenter, tr("Run a calibration recording to see its residuals."));
    return;
  }
  const QRectF r(fm.horizontalAdvance(QStringLiteral("-00.00")) + 10.0, fm.height() + 6.0,
                 std::max(10.0, width() - fm.horizontalAdvance(QStringLiteral("-00.00")) - 20.0),
                 std::max(10.0, height() - 3.0 * fm.height() - 14.0));
  g.drawText(QRectF(0, 0, width(), fm.height() + 4), Qt::AlignCenter, title_);
  double peak = 0.0;
  for (double v : estimated_) peak = std::max(peak, std::abs(v));
  for (double v : profile_) peak = std::max(peak, std::abs(v));
  if (!(peak > 0)) peak = 1.0;
  const auto toY = [&](double v) { return r.center().y() - v / peak * r.height() / 2.0; };
  g.setPen(QPen(palette().color(QPalette::Mid), 1.0));
  g.drawRect(r);
  g.setPen(palette().color(QPalette::Text));
  for (double v : {-peak, 0.0, peak}) {
    const double y = toY(v);
    g.drawLine(QPointF(r.left() - 3, y), QPointF(r.left(), y));
    g.drawText(QRectF(0, y - fm.height() / 2.0, r.left() - 5, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v, 'f', peak < 1 ? 3 : 2));
  }
  g.drawLine(QPointF(r.left(), toY(0)), QPointF(r.right(), toY(0)));
  const int n = static_cast<int>(estimated_.size());
  const double slot = r.width() / n;
  const double barW = std::max(1.0, slot * 0.36);
  for (int k = 0; k < n; ++k) {
    const double x = r.left() + slot * k + slot * 0.12;
    const double e = estimated_[static_cast<std::size_t>(k)];
    g.fillRect(QRectF(QPointF(x, toY(0)), QPointF(x + barW, toY(e))).normalized(), QColor(40, 100, 170));
    if (k < static_cast<int>(profile_.size())) {
      const double p = profile_[static_cast<std::size_t>(k)];
      g.setPen(QPen(QColor(120, 120, 120), 1.2));
      g.setBrush(Qt::NoBrush);
      g.drawRect(QRectF(QPointF(x + barW + 1, toY(0)), QPointF(x + 2 * barW + 1, toY(p))).normalized());
    }
    if (n <= 30 || k % 2 == 0) {
      g.setPen(palette().color(QPalette::Text));
      g.drawText(QRectF(r.left() + slot * k, r.bottom() + 2, slot, fm.height()), Qt::AlignCenter, QString::number(k + 1));
    }
  }
  g.setPen(palette().color(QPalette::Text));
  g.drawText(QRectF(r.left(), r.bottom() + fm.height() + 2, r.width(), fm.height()), Qt::AlignCenter,
             tr("segment; %1; solid: estimated calibration, outlined: the profile's").arg(unit_));
}

}  // namespace stepfis::ui
