#pragma once
// How long the GUI thread stalls: the largest gap between the ticks of a
// 10 ms precise timer while the probe runs (the 50 ms responsiveness checks).

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <algorithm>

namespace stepfis::ui::test {

struct GapProbe {
  QTimer timer;
  QElapsedTimer clock;
  qint64 last = -1;
  qint64 maxGap = 0;  // ms
  qint64 maxGapEnd = 0;  // ms since start() when the largest gap ended
  long ticks = 0;
  GapProbe() {
    timer.setInterval(10);
    timer.setTimerType(Qt::PreciseTimer);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = clock.elapsed();
      if (last >= 0 && now - last > maxGap) {
        maxGap = now - last;
        maxGapEnd = now;
      }
      last = now;
      ++ticks;
    });
  }
  void start() {
    clock.start();
    last = -1;
    timer.start();
  }
};

}  // namespace stepfis::ui::test
