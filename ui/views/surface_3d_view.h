#pragma once
// The rotatable 3-D surface, behind a small adapter so the rest of the
// workbench never sees the plotting module: today Qt DataVisualization's
// Q3DSurface in a window container (Qt marks it superseded by Qt Graphs;
// only this file pair changes when we move). Without OpenGL (the offscreen
// platform used by the tests) it shows a placeholder instead.

#include <QColor>
#include <QImage>
#include <QWidget>
#include <memory>
#include <vector>

#include "models/surface_grid.h"

namespace stepfis::ui {

// A marker in the graph (e.g. a subject's step): x, y are the inputs, z the
// output value; drawn as a small solid of this colour.
struct Surface3DPoint {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  QColor color;
};

class Surface3DView : public QWidget {
  Q_OBJECT

 public:
  explicit Surface3DView(QWidget* parent = nullptr);
  ~Surface3DView() override;

  void setGrid(const SurfaceGrid& grid, const QString& xLabel, const QString& yLabel, const QString& zLabel);
  // Markers over the surface. Q3DSurface draws only surface series, so they
  // are one custom item (QCustom3DItem) whose mesh holds a small octahedron
  // per point, spanning the axis box; rebuilt (coalesced) when the points or
  // the ranges change. Points outside the grid's box are left out.
  void setPoints(std::vector<Surface3DPoint> points);
  [[nodiscard]] const std::vector<Surface3DPoint>& points() const noexcept;
  // How many points the mesh drawn holds (0 without a graph, or before the
  // coalesced rebuild ran).
  [[nodiscard]] int drawnPointCount() const noexcept;
  // False when the platform has no OpenGL and the placeholder is shown.
  [[nodiscard]] bool hasGraph() const noexcept;
  // The graph rendered off-screen at this widget's size (for --screenshot:
  // QWidget::grab() cannot see into a GL window container). Null without a graph.
  [[nodiscard]] QImage renderImage() const;

  [[nodiscard]] QSize sizeHint() const override { return {460, 380}; }

 private:
  void rebuildPoints();
  // The pieces of rebuildPoints.
  struct PlacedPoints;
  [[nodiscard]] PlacedPoints placePoints() const;
  [[nodiscard]] bool writePointsMesh(const QString& file, const PlacedPoints& points) const;
  void showPointsItem(const QString& file, const QImage& texture);

  struct Impl;
  std::unique_ptr<Impl> impl_;  // keeps Q3DSurface out of this header
};

// Whether the current platform can host the 3-D graph (not offscreen/minimal,
// and STEPFIS_NO_GL unset).
[[nodiscard]] bool platformHasOpenGL();

}  // namespace stepfis::ui
