#pragma once
// The two-input rule table view: rows are the terms of input 0 (frequency),
// columns the terms of input 1 (strength), each cell an output term or none.

#include <optional>
#include <vector>

#include "fis/engine.h"

namespace stepfis::fis {

inline constexpr int kNoRule = -1;

class RuleTable {
 public:
  RuleTable() = default;
  RuleTable(int rows, int cols, int fill = kNoRule);

  [[nodiscard]] int rows() const noexcept { return rows_; }
  [[nodiscard]] int cols() const noexcept { return cols_; }
  [[nodiscard]] int at(int row, int col) const { return cells_.at(index(row, col)); }
  void set(int row, int col, int outputTerm) { cells_.at(index(row, col)) = outputTerm; }
  [[nodiscard]] int ruleCount() const noexcept;

  friend bool operator==(const RuleTable&, const RuleTable&) = default;

 private:
  [[nodiscard]] std::size_t index(int row, int col) const;
  int rows_ = 0;
  int cols_ = 0;
  std::vector<int> cells_;
};

// The table of a two-input model whose rules are plain AND rules of weight 1
// with both inputs named and no negation, one rule per cell at most.
// nullopt when the rule list cannot be shown as a table.
[[nodiscard]] std::optional<RuleTable> ruleTableOf(const Engine& engine);

// Replaces the rules with the table's (row-major, weight 1, AND).
void setRuleTable(Engine& engine, const RuleTable& table);

// The consequents of a two-input model whose rules would be a table but for
// their weights (any weight: a model whose per-cell weights were tuned).
// nullopt when the rule list cannot be shown as a table.
[[nodiscard]] std::optional<RuleTable> consequentTableOf(const Engine& engine);

// Writes the table's consequents into the rules of their cells, in place:
// each rule keeps its position and weight. The table must have a consequent
// in every cell that has a rule (consequentTableOf's table, edited). Throws
// std::invalid_argument otherwise.
void setConsequents(Engine& engine, const RuleTable& table);

// One cell of a table (weighted or not) edited in place: the cell's rule gets
// `outputTerm` and keeps its weight, or is removed (kNoRule); an empty cell
// gets a new AND rule of weight 1 at the end. The other rules keep their
// order and weights. Throws std::out_of_range for a cell or term outside the
// model.
void setTableCell(Engine& engine, int row, int col, int outputTerm);

// The weight of each cell's rule, row-major over rows x cols of input 0's and
// input 1's terms (1 where the cell has no rule). For consequentTableOf's tables.
[[nodiscard]] std::vector<double> cellWeights(const Engine& engine);

// A monotonicity check for the table: step length should not fall as strength
// (columns) rises nor rise as frequency (rows) rises. Output terms are compared
// by their peak. Returns the cells that break it.
// Rule weights do not change the order of distinct consequents: clipped at
// any height, the centroids of two terms whose feet and peaks are both in
// order stay in order (each lies between its full triangle's centroid and its
// support's middle, and those are ordered). Cells sharing a consequent with
// unequal weights can differ where the term is asymmetric; the check does
// not see that.
struct TableCell {
  int row;
  int col;
  friend bool operator==(const TableCell&, const TableCell&) = default;
};
[[nodiscard]] std::vector<TableCell> monotonicityViolations(const Engine& engine, const RuleTable& table);

}  // namespace stepfis::fis
