#include "models/surface_difference.h"

#include <algorithm>
#include <cmath>

#include "fis/evaluator.h"
#include "fis/validation.h"

namespace stepfis::ui {

std::optional<InputBox> commonInputBox(const fis::Engine& a, const fis::Engine& b) {
  if (a.inputCount() != 2 || b.inputCount() != 2) return std::nullopt;
  InputBox box;
  box.xMin = std::max(a.inputs[0].min, b.inputs[0].min);
  box.xMax = std::min(a.inputs[0].max, b.inputs[0].max);
  box.yMin = std::max(a.inputs[1].min, b.inputs[1].min);
  box.yMax = std::min(a.inputs[1].max, b.inputs[1].max);
  if (!(box.xMax > box.xMin) || !(box.yMax > box.yMin)) return std::nullopt;
  return box;
}

SurfaceDifference surfaceDifference(const SurfaceGrid& a, const SurfaceGrid& b) {
  SurfaceDifference d;
  if (!a.valid() || !b.valid() || a.n != b.n || a.xMin != b.xMin || a.xMax != b.xMax || a.yMin != b.yMin ||
      a.yMax != b.yMax)
    return d;
  d.n = a.n;
  d.box = {a.xMin, a.xMax, a.yMin, a.yMax};
  d.z.reserve(a.z.size());
  double sumSq = 0.0;
  for (int i = 0; i < a.n; ++i) {
    for (int j = 0; j < a.n; ++j) {
      const auto k = static_cast<std::size_t>(i * a.n + j);
      const double v = b.z[k] - a.z[k];
      d.z.push_back(v);  // k == d.z.size(): row-major order
      sumSq += v * v;
      if (std::abs(v) > d.maxAbs) {
        d.maxAbs = std::abs(v);
        d.maxSigned = v;
        d.maxX = a.x(i);
        d.maxY = a.y(j);
      }
    }
  }
  d.rms = std::sqrt(sumSq / static_cast<double>(d.z.size()));
  return d;
}

}  // namespace stepfis::ui
