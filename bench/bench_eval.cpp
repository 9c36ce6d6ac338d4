// Evaluator::evaluate on the paper model: exact (also with a weight on every
// cell), sampled-101 (MATLAB) and
// sampled-trapz-101 (Octave) centroid, over a fixed set of random in-range
// inputs (one evaluation per iteration); and the cost of reload() (what the
// tuner does per candidate), which rebuilds the fast path's cells.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "fixed_inputs.h"

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/validation.h"

namespace {

using stepfis::bench::fixedInputs;

void run(benchmark::State& state, stepfis::fis::DefuzzMode mode, int samples, bool weighted = false) {
  auto model = stepfis::fis::paperTargetSubjectModel();
  model.defuzzifier = {mode, samples};
  // A weight on every cell (free rule weights in tuning): one multiply per fired cell.
  if (weighted)
    for (std::size_t r = 0; r < model.rules.size(); ++r) model.rules[r].weight = 0.05 + 0.9 * static_cast<double>(r % 7) / 6.0;
  stepfis::fis::Evaluator ev(model);
  const auto inputs = fixedInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev.evaluate(inputs[i]));
    i = (i + 1) & (inputs.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EvaluateExact(benchmark::State& state) { run(state, stepfis::fis::DefuzzMode::CentroidExact, 101); }
void BM_EvaluateExactWeighted(benchmark::State& state) { run(state, stepfis::fis::DefuzzMode::CentroidExact, 101, true); }
void BM_EvaluateSampled101(benchmark::State& state) { run(state, stepfis::fis::DefuzzMode::CentroidSampled, 101); }
void BM_EvaluateSampledTrapz101(benchmark::State& state) {
  run(state, stepfis::fis::DefuzzMode::CentroidSampledTrapz, 101);
}

// Evaluator::reload between two models of the same shape, whose vertices
// are no longer shared between neighbouring terms (as after tuning), then one
// evaluation.
void BM_ReloadSameShape(benchmark::State& state) {
  const auto a = stepfis::fis::paperTargetSubjectModel();
  auto b = a;
  for (auto* v : {&b.inputs[0], &b.inputs[1], &b.output})
    for (std::size_t i = 1; i + 1 < v->terms.size(); ++i) v->terms[i].params[1] += 0.01 * (v->max - v->min);
  stepfis::fis::Evaluator ev(a);
  bool flip = false;
  for (auto _ : state) {
    ev.reload(flip ? a : b, stepfis::fis::AssumeValid{});
    flip = !flip;
    benchmark::DoNotOptimize(ev.stepLength(1.5, 12.0));
  }
}

// validate() on every model edit in the workbench; most of it is the 101 x 101 no-rule scan.
void BM_Validate(benchmark::State& state) {
  const stepfis::fis::Engine model = stepfis::fis::paperTargetSubjectModel();
  for (auto _ : state) benchmark::DoNotOptimize(stepfis::fis::validate(model).issues.size());
}

}  // namespace

BENCHMARK(BM_EvaluateExact);
BENCHMARK(BM_EvaluateExactWeighted);
BENCHMARK(BM_EvaluateSampled101);
BENCHMARK(BM_EvaluateSampledTrapz101);
BENCHMARK(BM_ReloadSameShape);
BENCHMARK(BM_Validate)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
