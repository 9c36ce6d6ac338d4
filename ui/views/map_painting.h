#pragma once
// Painting a frequency x strength map, shared by the heat map and the compare
// view's difference map: the grid image and the frame, ticks and axis titles.

#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <functional>

#include "models/surface_grid.h"

namespace stepfis::ui {

// Draws an n x n grid image (one pixel per grid point) over `plot`, smoothly
// scaled so that pixel centres sit on the grid points (the plot's edges are
// grid points, so the image reaches half a cell beyond them, clipped).
void drawGridImage(QPainter& g, const QRectF& plot, int n, const QImage& image);

// Draws the `level` contour of an n x n grid by marching squares, linear
// interpolation along the cell edges, with the painter's current pen. z(i, j)
// is the grid value, at(i, j) where grid point (i, j) is drawn.
void drawContour(QPainter& g, int n, double level, const std::function<double(int, int)>& z,
                 const std::function<QPointF(int, int)>& at);

// Draws the rectangle `plot`, six ticks with values on each axis over `box`,
// and the two axis titles (the y title rotated, left of the tick labels).
void drawMapAxes(QPainter& g, const QRectF& plot, const InputBox& box, const QString& xLabel, const QString& yLabel);

}  // namespace stepfis::ui
