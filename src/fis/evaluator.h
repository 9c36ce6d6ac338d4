#pragma once
// Mamdani inference over a validated Engine: AND = min, OR = max, NOT = 1 - mu,
// implication = min (clip), aggregation = max, weights scale the firing
// strength; centroid defuzzification, exact or sampled.
//
// An Evaluator keeps scratch buffers, so one instance must not be shared
// between threads; make one per thread (construction is cheap).

#include <array>
#include <cstdint>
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
  // Whether evaluate() takes the rule-table fast path (see below), and
  // exactCentroidMerged() there; for tests and benchmarks.
  [[nodiscard]] bool usesTableFastPath() const noexcept { return tableFast_; }
  [[nodiscard]] bool usesMergedCentroid() const noexcept { return tableFast_ && mergedCentroid_; }
  // Everything the rule viewer needs.
  [[nodiscard]] Evaluation evaluateDetailed(std::span<const double> inputs);

 private:
  struct Flags {
    bool noRule = false;
    bool invalid = false;
    unsigned clamped = 0;
  };
  double run(std::span<const double> inputs, Flags& flags, bool wantFiring);
  // The stages of run(). The inputs checked for NaN (false: flags.invalid) and
  // clamped: for the fast path into x, else into clamped_ with their memberships in mu_.
  bool clampTableInputs(std::span<const double> inputs, double (&x)[2], Flags& flags) const noexcept;
  bool fuzzify(std::span<const double> inputs, Flags& flags);
  // Clip levels (max of the firing degrees per output term) into a zeroed
  // clip_; true if any rule fired. fireRules() also fills firing_.
  bool fireRuleTable();
  bool fireRules();
  double runTable(double x0, double x1, Flags& flags);  // the rule-table fast path, inputs clamped
  // The centroid of the clip levels (the fallback when nothing fired); fired:
  // the fast path's bit set of fired output terms, 0 from the general path.
  double defuzzify(bool anyFired, std::uint32_t fired, Flags& flags);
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
  // Rule-table fast path: evaluate() of a two-input rule table with
  // piecewise-linear input terms. It computes what the general path below
  // computes, operation for operation, and skips only work whose result is
  // known, so its values are the same bits (tests/fis/test_fast_eval.cpp).
  // Per input, the cells between the sorted term vertices: inside a cell each
  // term takes one branch of the membership formula for every x (0, rising,
  // 1 or falling), so a cell lists the terms that can be non-zero there and
  // their branch, and only those are computed. The clip levels are the same
  // maxima; exactCentroidMerged() integrates the same pieces as exactCentroid().
  struct CellTerm {
    int term;
    bool flat;     // membership 1
    double p, q;   // else (x - p) / q: (x - a) / (b - a) rising, (x - d) / (c - d) falling
  };
  struct InputCells {
    static constexpr std::size_t kLanes = 32;
    std::array<double, kLanes> ends{};  // the vertices in (min, max], sorted, distinct, then +inf
    std::size_t lanes = 0;              // 8, 16 or 32: how many of `ends` are compared
    std::size_t below = 0;              // vertices <= min (below every clamped input)
    std::vector<int> start;             // while building: cell c's terms are terms[start[c] .. start[c + 1])
    std::vector<CellTerm> terms;        // then: cell c's are terms[c * width .. (c + 1) * width), padded
    std::size_t width = 0;
  };
  void prepareTableFastPath();
  std::size_t firedTerms(std::size_t input, double x, int* terms, double* mu) const noexcept;
  InputCells cells_[2];
  std::vector<int> firedRows_;    // fast path: the frequency terms with mu > 0 ...
  std::vector<double> firedMu0_;  // ... and their memberships
  std::vector<double> firedMu1_;  // the strength terms' (with firedCols_)
  std::vector<double> vertices_;  // scratch for prepareTableFastPath
  std::vector<CellTerm> padded_;  // scratch for prepareTableFastPath
  bool tableFast_ = false;
  bool mergedCentroid_ = false;   // exact mode with exactCentroidMerged()
  // Two-input rule-table models (the paper's shape): cell -> output term or
  // kNoRule. Only the few cells whose two terms are both non-zero are visited.
  std::vector<int> tableCells_;
  std::vector<double> tableWeights_;  // per cell: its rule's weight (1 for a plain table)
  int tableCols_ = 0;
  void takeTableWeights();  // tableWeights_ from engine_'s rules
};

// Grid points (of an n x n grid over the two input ranges) where no rule fires.
[[nodiscard]] std::vector<std::pair<double, double>> noRuleRegions(const Engine& engine, int n);

}  // namespace stepfis::fis
