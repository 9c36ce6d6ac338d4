#pragma once
// The map between a fuzzy model's term parameters and the flat vector NLopt
// searches. Every vector within the bounds gives a valid model by
// construction, so the bounds are the only constraints the optimiser needs:
//
//  - peaks: the first and last terms are shoulders pinned at the range ends;
//    the n-1 gaps between neighbouring peaks are  minGap + rest * d_k / sum(d),
//    with shares d_k in [0.05, 1] (the start's largest at 0.5). Peaks stay
//    ordered and at least minGap apart.
//  - feet (optional): between peaks p_k and p_k+1 the right foot of term k and
//    the left foot of term k+1 form a crossing  [m - h, m + h]  with
//    m = p_k + gap (e + (1 - 2e) u),  h = v * min(m - p_k, p_k+1 - m),
//    u in [0, 1], v in [0.1, 1]. Feet never pass the neighbouring peaks and
//    neighbours always overlap (h > 0), so no input value is uncovered.
//    u = 0.5, v = 1 is the Ruspini partition (feet at the neighbours' peaks);
//    with feet fixed the partition stays Ruspini.
//  - rule weights (optional): one per rule, in [kMinRuleWeight, 1], the
//    factor on its firing strength. Clipping a cell's consequent lower moves
//    its centroid where the term is asymmetric (the shoulders above all) and
//    shifts the blend with the neighbouring cells, so a table's weights are
//    one continuous degree of freedom per cell inside its structure (the
//    rules and output terms stay). The weight i belongs to rule i: the rule
//    search changes consequents in place, never the rule list.
//
// Only triangular terms can be free. Variables that are not free keep the
// starting model's terms untouched.

#include <span>
#include <string>
#include <vector>

#include "fis/engine.h"

namespace stepfis::tuning {

struct ParameterMapOptions {
  std::vector<bool> freeInputs = {true, true};  // per input variable (0 frequency, 1 strength)
  bool freeOutput = true;                       // the step-length terms
  bool freeFeet = true;                         // false: only the peaks move (Ruspini partitions)
  double minWidth = 0.02;                       // minimum peak spacing, as a fraction of the range
  bool freeWeights = false;                     // also each rule's weight
};

class ParameterMap {
 public:
  // Throws std::invalid_argument naming the variable when a free variable
  // cannot be parametrised (non-triangular terms, fewer than 2 terms, or a
  // minimum width that does not fit).
  ParameterMap(const fis::Engine& start, ParameterMapOptions options);

  [[nodiscard]] std::size_t size() const noexcept { return lower_.size(); }
  [[nodiscard]] const std::vector<double>& lowerBounds() const noexcept { return lower_; }
  [[nodiscard]] const std::vector<double>& upperBounds() const noexcept { return upper_; }
  // The starting model expressed in parameters (projected when it is not
  // exactly representable: see projectionError()).
  [[nodiscard]] const std::vector<double>& initial() const noexcept { return initial_; }
  // Largest change, as a fraction of the variable's range, of any term
  // parameter (or of any free rule weight) when the starting model is sent
  // through the map: 0 when the start is exactly representable.
  [[nodiscard]] double projectionError() const noexcept { return projectionError_; }
  // Names such as "strength.gap[2]", "step_length.crossing[0].u",
  // "rule[12].weight", for reports.
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  [[nodiscard]] const fis::Engine& start() const noexcept { return start_; }

  // The model for x (x.size() == size(), each within its bounds; values
  // outside are clamped to the bounds).
  [[nodiscard]] fis::Engine apply(std::span<const double> x) const;
  // Same, writing only the free variables' term parameters (and the free
  // weights) of `engine`, which must have the starting model's structure
  // (its rule list as long as the start's; consequents may differ). No
  // allocation.
  void applyTo(std::span<const double> x, fis::Engine& engine) const;

 private:
  struct Block {
    int variable;       // input index, or -1 for the output
    std::size_t first;  // index of its first parameter in x
    int terms;          // n
  };
  [[nodiscard]] static fis::Variable& variableOf(fis::Engine& e, int variable);
  [[nodiscard]] static const fis::Variable& variableOf(const fis::Engine& e, int variable);
  void writeBlock(const Block& b, std::span<const double> x, fis::Variable& v) const;
  void addBlock(int variable);
  void addWeights();

  fis::Engine start_;
  ParameterMapOptions options_;
  std::vector<Block> blocks_;
  std::size_t firstWeight_ = 0;  // index in x of rule 0's weight, when weights are free
  std::vector<double> lower_;
  std::vector<double> upper_;
  std::vector<double> initial_;
  std::vector<std::string> names_;
  double projectionError_ = 0.0;
};

// Bounds of each kind of parameter (see the comment at the top).
inline constexpr double kMinGapShare = 0.05;
inline constexpr double kStartShare = 0.5;  // the start's largest gap share: room to grow and shrink
inline constexpr double kMinCrossingWidth = 0.1;
inline constexpr double kCrossingMargin = 0.05;  // e: a crossing's centre stays this fraction of the gap off a peak
// The lowest free rule weight. A weight of 0 switches a cell off: where its
// rule alone fires the model would have no output (validate() refuses it).
// Near 0 the clipped consequent is a flat box whose centroid hardly moves any
// more, while the neighbouring cells' blend swings on a weak rule: the floor
// keeps the parameter where it changes the centroid.
inline constexpr double kMinRuleWeight = 0.05;

}  // namespace stepfis::tuning
