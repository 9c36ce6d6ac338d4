#include "models/surface_grid.h"

#include "fis/evaluator.h"
#include "fis/validation.h"

namespace stepfis::ui {

SurfaceGrid computeSurface(const fis::Engine& engine, int n) {
  if (engine.inputCount() != 2) return {};
  return computeSurfaceOver(engine, n, {engine.inputs[0].min, engine.inputs[0].max, engine.inputs[1].min, engine.inputs[1].max});
}

SurfaceGrid computeSurfaceOver(const fis::Engine& engine, int n, const InputBox& box) {
  SurfaceGrid g;
  if (engine.inputCount() != 2 || n < 2 || !fis::validate(engine).ok()) return g;
  g.n = n;
  g.xMin = box.xMin;
  g.xMax = box.xMax;
  g.yMin = box.yMin;
  g.yMax = box.yMax;
  g.zMin = engine.output.min;
  g.zMax = engine.output.max;
  fis::Evaluator ev(engine);
  const auto cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  g.z.resize(cells);
  g.noRule.resize(cells);
  // evaluateDetailed would allocate per point; the fallback flag is all we need
  // beyond the value, and a point where no rule fires returns exactly the fallback
  // only when every firing is zero, so ask the detailed path only there.
  const double fallback = fis::fallbackValue(engine);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double in[2] = {g.x(i), g.y(j)};
      const double v = ev.evaluate(in);
      const auto k = static_cast<std::size_t>(i * n + j);
      g.z[k] = v;
      g.noRule[k] = v == fallback ? static_cast<char>(ev.evaluateDetailed(in).noRuleFired) : 0;
    }
  }
  return g;
}

}  // namespace stepfis::ui
