// The speed target is a ratio: stepfis' exact centroid at least 25x
// faster than fuzzylite's 101-point centroid on the same model. Both run here,
// in the same process and minutes, on the paper-structure model and the same
// 4096 inputs, so the ratio does not depend on the (shared, noisy) machine.
// fuzzylite is Debian's libfuzzylite-dev (6.0; the issue quotes 7.x).
#include <benchmark/benchmark.h>

#include <fl/Headers.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "fixed_inputs.h"

#include "fis/evaluator.h"
#include "fis/paper_model.h"

namespace {

using stepfis::bench::fixedInputs;

// The same Mamdani system in fuzzylite: min AND, min implication, max
// aggregation, centroid over `resolution` points. fl::Engine owns what is
// added to it (its API takes raw pointers).
std::unique_ptr<fl::Engine> toFuzzylite(const stepfis::fis::Engine& m, int resolution) {
  auto engine = std::make_unique<fl::Engine>();
  const auto addTerms = [](fl::Variable* v, const stepfis::fis::Variable& src) {
    v->setName(src.name);
    v->setRange(src.min, src.max);
    for (const auto& t : src.terms)
      v->addTerm(new fl::Triangle(t.name, t.params[0], t.params[1], t.params[2]));
  };
  for (const auto& in : m.inputs) {
    auto* v = new fl::InputVariable;
    addTerms(v, in);
    engine->addInputVariable(v);
  }
  auto* out = new fl::OutputVariable;
  addTerms(out, m.output);
  out->setAggregation(new fl::Maximum);
  out->setDefuzzifier(new fl::Centroid(resolution));
  out->setDefaultValue(fl::nan);
  engine->addOutputVariable(out);
  auto* rules = new fl::RuleBlock;
  rules->setConjunction(new fl::Minimum);
  rules->setDisjunction(new fl::Maximum);
  rules->setImplication(new fl::Minimum);
  rules->setActivation(new fl::General);
  for (const auto& r : m.rules) {
    std::string text = "if " + m.inputs[0].name + " is " + m.inputs[0].terms[static_cast<std::size_t>(r.antecedents[0].term)].name +
                       " and " + m.inputs[1].name + " is " + m.inputs[1].terms[static_cast<std::size_t>(r.antecedents[1].term)].name +
                       " then " + m.output.name + " is " + m.output.terms[static_cast<std::size_t>(r.outputTerm)].name;
    rules->addRule(fl::Rule::parse(text, engine.get()));
  }
  engine->addRuleBlock(rules);
  return engine;
}

void BM_StepfisExact(benchmark::State& state) {
  stepfis::fis::Evaluator ev(stepfis::fis::paperTargetSubjectModel());
  const auto inputs = fixedInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev.evaluate(inputs[i]));
    i = (i + 1) & (inputs.size() - 1);
  }
}

void BM_FuzzyliteCentroid101(benchmark::State& state) {
  const auto engine = toFuzzylite(stepfis::fis::paperTargetSubjectModel(), 101);
  fl::InputVariable* f = engine->getInputVariable(0);
  fl::InputVariable* s = engine->getInputVariable(1);
  fl::OutputVariable* out = engine->getOutputVariable(0);
  const auto inputs = fixedInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    f->setValue(inputs[i][0]);
    s->setValue(inputs[i][1]);
    engine->process();
    benchmark::DoNotOptimize(out->getValue());
    i = (i + 1) & (inputs.size() - 1);
  }
}

// Before timing: the two compute the same system (fuzzylite at a fine
// resolution against the exact centroid), else the ratio means nothing.
void checkSameSystem() {
  const auto model = stepfis::fis::paperTargetSubjectModel();
  const auto engine = toFuzzylite(model, 20001);
  stepfis::fis::Evaluator ev(model);
  double worst = 0.0;
  for (const auto& x : fixedInputs()) {
    engine->getInputVariable(0)->setValue(x[0]);
    engine->getInputVariable(1)->setValue(x[1]);
    engine->process();
    worst = std::max(worst, std::abs(engine->getOutputVariable(0)->getValue() - ev.evaluate(x)));
  }
  std::printf("same system: fuzzylite Centroid(20001) vs stepfis exact, 4096 inputs: max |difference| %.2e cm\n", worst);
}

}  // namespace

BENCHMARK(BM_StepfisExact);
BENCHMARK(BM_FuzzyliteCentroid101);

int main(int argc, char** argv) {
  checkSameSystem();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
