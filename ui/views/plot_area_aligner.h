#pragma once
// Lines up the plot areas of charts stacked over one time axis: each chart
// gets the extra room beside its plot that makes its left and right edges
// those of the widest-labelled chart, so a time (a step boundary) is at the
// same x in every chart. Re-aligns whenever a chart's plot area changes
// (resize, new data, other axis labels); the pass is coalesced and settles
// after one round, because the extra room does not change the natural room.

#include <QObject>
#include <vector>

namespace stepfis::ui {

class TimeSeriesChart;

class PlotAreaAligner : public QObject {
  Q_OBJECT

 public:
  PlotAreaAligner(std::vector<TimeSeriesChart*> charts, QObject* parent);

  // Sets every chart's extra insets now (also called by the queued pass).
  void align();

 private:
  void schedule();

  std::vector<TimeSeriesChart*> charts_;
  bool scheduled_ = false;
};

}  // namespace stepfis::ui
