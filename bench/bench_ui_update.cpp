// What one edit costs the workbench: a term moves (as during a drag), the
// document validates and rebuilds its evaluator, the item models refresh
// (the rule table recomputes its monotonicity and no-rule flags) and the
// 41 x 41 output surface is recomputed. Target: under 20 ms per edit.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "document/model_document.h"
#include "fis/paper_model.h"
#include "io/model_file.h"
#include "models/rule_table_model.h"
#include "models/surface_grid.h"
#include "models/term_table_model.h"

namespace {

using namespace stepfis;

fis::Engine defaultModel() {
  const std::filesystem::path file = std::filesystem::path(STEPFIS_SOURCE_DIR) / "fis_models" / "paper-target-subject.json";
  if (std::filesystem::exists(file)) return io::loadModel(file);
  return fis::paperTargetSubjectModel();
}

void BM_SurfaceOnly(benchmark::State& state) {
  const fis::Engine e = defaultModel();
  for (auto _ : state) benchmark::DoNotOptimize(ui::computeSurface(e, 41));
}
BENCHMARK(BM_SurfaceOnly)->Unit(benchmark::kMillisecond);

void BM_EditThenSurface(benchmark::State& state) {
  ui::ModelDocument doc;
  doc.reset(defaultModel(), {}, false);
  ui::TermTableModel terms(&doc, 0);
  ui::RuleTableModel rules(&doc);
  const auto start = doc.engine().inputs[0].terms[2].params;
  int k = 0;
  for (auto _ : state) {
    auto p = start;
    p[1] += 0.001 * (k++ % 100);  // the peak of frequency 'M' slides, as in a drag
    doc.setTermParams(0, 2, p, 1);  // one merged drag: the undo stack does not grow
    benchmark::DoNotOptimize(ui::computeSurface(doc.engine(), 41));
  }
}
BENCHMARK(BM_EditThenSurface)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
