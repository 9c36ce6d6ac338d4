#pragma once
// Two models' surfaces on one grid and their difference B - A (the compare
// view). The grid spans the inputs both models cover (the intersection of
// their ranges), so that no value is an extrapolation of either model.
// Qt-free.

#include <optional>
#include <vector>

#include "fis/engine.h"
#include "models/surface_grid.h"

namespace stepfis::ui {

// The inputs both two-input models cover; nullopt when they do not overlap
// (or a model does not have two inputs).
[[nodiscard]] std::optional<InputBox> commonInputBox(const fis::Engine& a, const fis::Engine& b);

struct SurfaceDifference {
  int n = 0;
  InputBox box;
  std::vector<double> z;          // b - a, row-major as SurfaceGrid (i along x, j along y)
  double maxAbs = 0.0;            // max |b - a| over the grid (output units: cm)
  double maxX = 0.0, maxY = 0.0;  // where it is
  double maxSigned = 0.0;         // b - a there (its sign)
  double rms = 0.0;               // root mean square of b - a over the grid

  [[nodiscard]] bool valid() const noexcept { return n > 1 && !z.empty(); }
  [[nodiscard]] double at(int i, int j) const { return z.at(static_cast<std::size_t>(i * n + j)); }
  [[nodiscard]] double x(int i) const noexcept { return box.xMin + (box.xMax - box.xMin) * i / (n - 1); }
  [[nodiscard]] double y(int j) const noexcept { return box.yMin + (box.yMax - box.yMin) * j / (n - 1); }
};

// b - a on their common grid. Both grids must be valid, of the same size and
// over the same box; otherwise the result is empty (valid() false).
[[nodiscard]] SurfaceDifference surfaceDifference(const SurfaceGrid& a, const SurfaceGrid& b);

}  // namespace stepfis::ui
