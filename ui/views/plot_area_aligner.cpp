#include "views/plot_area_aligner.h"

#include "views/time_series_chart.h"

#include <QTimer>
#include <algorithm>
#include <cmath>

namespace stepfis::ui {

PlotAreaAligner::PlotAreaAligner(std::vector<TimeSeriesChart*> charts, QObject* parent)
    : QObject(parent), charts_(std::move(charts)) {
  for (TimeSeriesChart* c : charts_) connect(c, &TimeSeriesChart::plotAreaChanged, this, &PlotAreaAligner::schedule);
}

void PlotAreaAligner::schedule() {
  if (scheduled_) return;
  scheduled_ = true;
  QTimer::singleShot(0, this, [this] {
    scheduled_ = false;
    align();
  });
}

void PlotAreaAligner::align() {
  double left = 0.0, right = 0.0;
  for (const TimeSeriesChart* c : charts_) {
    if (c->plotArea().isEmpty()) return;  // not laid out yet: its plotAreaChanged comes later
    left = std::max(left, c->naturalLeftInset());
    right = std::max(right, c->naturalRightInset());
  }
  for (TimeSeriesChart* c : charts_)
    c->setExtraInsets(static_cast<int>(std::lround(left - c->naturalLeftInset())),
                      static_cast<int>(std::lround(right - c->naturalRightInset())));
}

}  // namespace stepfis::ui
