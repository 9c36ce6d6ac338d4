// How long a subject's tuning takes: the demo subject's design trials (helper
// D's recordings) when they are there, else synthetic trials of the same size
// (11 trials x 20 steps). The target: default tuning <= 10 s on 2 cores.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "fis/paper_model.h"
#include "io/model_file.h"
#include "io/subject_profile.h"
#include "tuning/recommended_options.h"
#include "tuning/synthetic_trials.h"
#include "tuning/trial_loader.h"
#include "tuning/tuner.h"

using namespace stepfis;
using namespace stepfis::tuning;
namespace fs = std::filesystem;

namespace {

struct Data {
  std::vector<TrialData> trials;
  fis::Engine start;
  std::string label;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    const fs::path root = STEPFIS_SOURCE_DIR;
    const fs::path profileFile = root / "subject_profiles/demo-subject.json";
    out.start = fis::paperTargetSubjectModel();
    if (fs::exists(profileFile) && fs::exists(root / "recordings/demo-subject")) {
      const io::SubjectProfile profile = io::loadProfile(profileFile);
      for (const fs::path& p : walkRecordingsIn(root / "recordings/demo-subject"))
        if (p.stem().string().rfind("design-", 0) == 0) out.trials.push_back(loadTrial(p, loadOptionsFor(profile)));
      out.label = "demo-subject design trials";
    } else {
      SyntheticOptions so;
      so.stepsPerTrial = 20;
      so.lengthsCm = {30, 60, 90};
      out.trials = syntheticTrials(so);
      out.trials.pop_back();  // 11 trials, like the demo subject
      out.label = "synthetic trials (demo subject absent)";
    }
    return out;
  }();
  return d;
}

void run(benchmark::State& state, const TuneOptions& options) {
  const Data& d = data();
  long evals = 0;
  int steps = 0;
  for (const auto& t : d.trials) steps += t.stepCount();
  for (auto _ : state) {
    NullProgress quiet;
    const TuneResult r = tune(d.start, d.trials, options, quiet);
    evals = r.evaluations;
    benchmark::DoNotOptimize(r.finalObjective);
  }
  state.counters["evaluations"] = static_cast<double>(evals);
  state.counters["steps"] = steps;
  state.SetLabel(d.label);
}

void BM_TuneDefault(benchmark::State& state) { run(state, TuneOptions{}); }

// docs/tuning.md's recommendation for design walks (stepfis tune --recommended):
// eight members and the fit to their median; the members on one thread per
// core (the default) and all on the calling thread. The target: <= 5 s on 2 cores.
void BM_TuneRecommended(benchmark::State& state) { run(state, recommendedOptions()); }
void BM_TuneRecommendedSequential(benchmark::State& state) {
  TuneOptions o = recommendedOptions();
  o.workers = 1;
  run(state, o);
}

// One member of it (--recommended --ensemble 1): the baseline of the ensemble's cost.
void BM_TuneRecommendedOneMember(benchmark::State& state) {
  TuneOptions o = recommendedOptions();
  o.ensemble = 1;
  run(state, o);
}

// Four starts instead of the ensemble (--recommended --starts 4), best J kept.
void BM_TuneRecommendedFourStarts(benchmark::State& state) {
  TuneOptions o = recommendedOptions();
  o.ensemble = 1;
  o.starts = 4;
  run(state, o);
}

void BM_ObjectiveEvaluation(benchmark::State& state) {
  const Data& d = data();
  ObjectiveOptions oo;
  oo.threads = static_cast<int>(state.range(0));
  Objective objective(d.trials, oo);
  const fis::Engine model = d.start;
  for (auto _ : state) benchmark::DoNotOptimize(objective.dataLoss(model));
  state.SetLabel(d.label + ", " + std::to_string(objective.stepCount()) + " steps");
}

}  // namespace

BENCHMARK(BM_TuneDefault)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TuneRecommended)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TuneRecommendedSequential)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TuneRecommendedOneMember)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TuneRecommendedFourStarts)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ObjectiveEvaluation)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
