#pragma once
// The frame, ticks and axis titles of a frequency x strength map, shared by
// the heat map and the compare view's difference map.

#include <QFontMetrics>
#include <QPainter>
#include <QRectF>
#include <QString>

#include "models/surface_grid.h"

namespace stepfis::ui {

// Draws the rectangle `plot`, six ticks with values on each axis over `box`,
// and the two axis titles (the y title rotated, left of the tick labels).
void drawMapAxes(QPainter& g, const QRectF& plot, const InputBox& box, const QString& xLabel, const QString& yLabel);

}  // namespace stepfis::ui
