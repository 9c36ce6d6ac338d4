#pragma once
// Step length over an n x n grid of frequency x strength: what the heat map
// and the 3-D surface draw. Qt-free so the benchmark and tests can use it.

#include <vector>

#include "fis/engine.h"

namespace stepfis::ui {

struct SurfaceGrid {
  int n = 0;  // points per axis
  double xMin = 0, xMax = 1;  // input 0 (frequency)
  double yMin = 0, yMax = 1;  // input 1 (strength)
  std::vector<double> z;      // row-major: z[i * n + j], i along x, j along y; NaN if the model is invalid
  std::vector<char> noRule;   // 1 where no rule fires (z is the fallback there)
  double zMin = 0, zMax = 1;  // output range (for colour scales)

  [[nodiscard]] bool valid() const noexcept { return n > 1 && !z.empty(); }
  [[nodiscard]] double x(int i) const noexcept { return xMin + (xMax - xMin) * i / (n - 1); }
  [[nodiscard]] double y(int j) const noexcept { return yMin + (yMax - yMin) * j / (n - 1); }
  [[nodiscard]] double at(int i, int j) const { return z.at(static_cast<std::size_t>(i * n + j)); }
};

struct InputBox {
  double xMin = 0, xMax = 1;  // input 0 (frequency)
  double yMin = 0, yMax = 1;  // input 1 (strength)
  bool operator==(const InputBox&) const = default;
};

// Evaluates a two-input model on the grid over its own input ranges. An
// invalid model (or one without two inputs) gives an empty grid: the views
// then say why instead of drawing.
[[nodiscard]] SurfaceGrid computeSurface(const fis::Engine& engine, int n);
// The same on `box` instead of the model's own input ranges (the compare view).
[[nodiscard]] SurfaceGrid computeSurfaceOver(const fis::Engine& engine, int n, const InputBox& box);

}  // namespace stepfis::ui
