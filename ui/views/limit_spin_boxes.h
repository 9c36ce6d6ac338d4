#pragma once
// Spin boxes take their ranges from the tuning options' limits
// (tuning/tune_options_check.h), so the panel offers exactly what the one
// check of the options accepts.

#include <QDoubleSpinBox>
#include <QSpinBox>
#include <cmath>

#include "tuning/tune_options_check.h"

namespace stepfis::ui {

inline void setLimits(QSpinBox* box, tuning::IntegerLimits limits) {
  box->setRange(static_cast<int>(limits.min), static_cast<int>(limits.max));
}

// An excluded end moves in by the box's last decimal.
inline void setLimits(QDoubleSpinBox* box, tuning::NumberLimits limits, int decimals) {
  box->setDecimals(decimals);
  const double step = std::pow(10.0, -decimals);
  box->setRange(limits.minIncluded ? limits.min : limits.min + step, limits.maxIncluded ? limits.max : limits.max - step);
}

}  // namespace stepfis::ui
