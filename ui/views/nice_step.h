#pragma once
// Round steps for axis ticks and snapping: 1, 2 or 5 times a power of ten.

#include <cmath>

namespace stepfis::ui {

// The round step nearest span / ticks: tick labels stay short.
inline double niceTickStep(double span, double ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// The smallest round step of at least `raw` (a snap no finer than asked).
inline double niceStepAtLeast(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

}  // namespace stepfis::ui
