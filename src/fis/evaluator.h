#pragma once
// Mamdani inference over a validated Engine: AND = min, OR = max, NOT = 1 - mu,
// implication = min (clip), aggregation = max, weights scale the firing
// strength; centroid defuzzification, exact or sampled.
//
// An Evaluator keeps scratch buffers, so one instance must not be shared
// between threads; make one per thread (construction is cheap).

#include <span>
#include <utility>
#include <vector>

#include "fis/centroid.h"
#include "fis/engine.h"

namespace stepfis::fis {

struct Evaluation {
  double value = 0.0;         // defuzzified output (cm for a step-length model)
  bool noRuleFired = false;   // value is the fallback (middle of the output range)
  bool invalidInput = false;  // an input was NaN; value is NaN
  unsigned clampedInputs = 0; // bit k set: input k was outside its range and clamped
  std::vector<double> firing;      // per rule, after weight
  std::vector<double> clipLevels;  // per output term: max firing of its rules
  std::vector<double> inputsUsed;  // the inputs after clamping
  [[nodiscard]] bool clamped(int input) const noexcept { return (clampedInputs >> input) & 1U; }
};

// What evaluation returns where no rule fires: the middle of the output
// range. MATLAB and Octave do the same (with a warning); it is the least
// surprising number, and the flag says it is not an estimate.
[[nodiscard]] double fallbackValue(const Engine& engine) noexcept;

// Tag for callers that guarantee a valid model (e.g. the tuner, whose
// parameter map keeps every candidate valid by construction): skips
// validate(), which costs about a millisecond.
struct AssumeValid {};

class Evaluator {
 public:
  // Throws std::invalid_argument with validate()'s errors if the model is invalid.
  explicit Evaluator(Engine engine);
  Evaluator(Engine engine, AssumeValid);

  // Swaps in another model, reusing the buffers when it has the same shape
  // (an optimizer's next candidate): no allocation then. Not validated.
  void reload(const Engine& engine, AssumeValid);

  [[nodiscard]] const Engine& engine() const noexcept { return engine_; }

  // Hot path: the output value only (NaN for NaN input, fallback if no rule fires).
  [[nodiscard]] double evaluate(std::span<const double> inputs);
  // Two-input shorthand: step length (cm) from frequency (Hz) and strength (g).
  [[nodiscard]] double stepLength(double frequencyHz, double strengthG) {
    const double in[2] = {frequencyHz, strengthG};
    return evaluate(in);
  }
  // Everything the rule viewer needs.
  [[nodiscard]] Evaluation evaluateDetailed(std::span<const double> inputs);

 private:
  struct Flags {
    bool noRule = false;
    bool invalid = false;
    unsigned clamped = 0;
  };
  double run(std::span<const double> inputs, Flags& flags, bool wantFiring);
  void compile();
  void prepareTerms();  // the per-term geometry below, after any parameter change

  Engine engine_;
  std::vector<int> termOffset_;   // per input: first index into mu_
  std::vector<int> ruleTerms_;    // rules x inputs: index into mu_, or -1
  std::vector<char> ruleNegated_; // rules x inputs
  std::vector<double> mu_;
  std::vector<double> firing_;
  std::vector<double> clip_;
  std::vector<double> clamped_;
  std::vector<CentroidTerm> outputTerms_;  // exact centroid: edge lines prepared once per model
  struct Trapezoid {
    double a, b, c, d;  // a triangle has b == c
  };
  std::vector<Trapezoid> inputTerms_;  // as mu_; empty if an input has a gaussian term
  std::vector<int> firedCols_;         // rule-table path: the strength terms with mu > 0
  // Two-input rule-table models (the paper's shape): cell -> output term or
  // kNoRule. Only the few cells whose two terms are both non-zero are visited.
  std::vector<int> tableCells_;
  int tableCols_ = 0;
};

// Grid points (of an n x n grid over the two input ranges) where no rule fires.
[[nodiscard]] std::vector<std::pair<double, double>> noRuleRegions(const Engine& engine, int n);

}  // namespace stepfis::fis
