#include "fis/rule_table.h"

#include <algorithm>
#include <stdexcept>

namespace stepfis::fis {

RuleTable::RuleTable(int rows, int cols, int fill)
    : rows_(rows), cols_(cols), cells_(static_cast<std::size_t>(rows * cols), fill) {
  if (rows < 0 || cols < 0) throw std::invalid_argument("RuleTable: negative size");
}

std::size_t RuleTable::index(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) {
    throw std::out_of_range("RuleTable: cell (" + std::to_string(row) + ", " + std::to_string(col) +
                            ") outside " + std::to_string(rows_) + "x" + std::to_string(cols_));
  }
  return static_cast<std::size_t>(row * cols_ + col);
}

int RuleTable::ruleCount() const noexcept {
  int n = 0;
  for (int c : cells_) n += c != kNoRule ? 1 : 0;
  return n;
}

namespace {

// The table of the rules, with any weight when `anyWeight`, else only weight 1.
std::optional<RuleTable> tableOf(const Engine& engine, bool anyWeight) {
  if (engine.inputCount() != 2) return std::nullopt;
  RuleTable table(engine.inputs[0].termCount(), engine.inputs[1].termCount());
  for (const Rule& r : engine.rules) {
    if (r.antecedents.size() != 2 || (!anyWeight && r.weight != 1.0) || r.connective != Connective::And) return std::nullopt;
    const Antecedent& f = r.antecedents[0];
    const Antecedent& s = r.antecedents[1];
    if (f.negated || s.negated || f.term < 0 || s.term < 0) return std::nullopt;
    if (f.term >= table.rows() || s.term >= table.cols()) return std::nullopt;
    if (r.outputTerm < 0 || r.outputTerm >= engine.output.termCount()) return std::nullopt;
    if (table.at(f.term, s.term) != kNoRule) return std::nullopt;  // two rules in one cell
    table.set(f.term, s.term, r.outputTerm);
  }
  return table;
}

}  // namespace

std::optional<RuleTable> ruleTableOf(const Engine& engine) { return tableOf(engine, false); }

std::optional<RuleTable> consequentTableOf(const Engine& engine) { return tableOf(engine, true); }

void setConsequents(Engine& engine, const RuleTable& table) {
  for (Rule& r : engine.rules) {
    if (r.antecedents.size() != 2) throw std::invalid_argument("setConsequents: a rule without two antecedents");
    const int out = table.at(r.antecedents[0].term, r.antecedents[1].term);
    if (out == kNoRule)
      throw std::invalid_argument("setConsequents: cell (" + std::to_string(r.antecedents[0].term) + ", " +
                                  std::to_string(r.antecedents[1].term) + ") has a rule but no consequent in the table");
    r.outputTerm = out;
  }
}

namespace {
bool inCell(const Rule& r, int row, int col) noexcept {
  return r.antecedents.size() == 2 && r.antecedents[0].term == row && r.antecedents[1].term == col;
}
}  // namespace

void setTableCell(Engine& engine, int row, int col, int outputTerm) {
  if (engine.inputCount() != 2 || row < 0 || row >= engine.inputs[0].termCount() || col < 0 ||
      col >= engine.inputs[1].termCount())
    throw std::out_of_range("setTableCell: no cell (" + std::to_string(row) + ", " + std::to_string(col) + ")");
  if (outputTerm != kNoRule && (outputTerm < 0 || outputTerm >= engine.output.termCount()))
    throw std::out_of_range("setTableCell: no output term " + std::to_string(outputTerm));
  const auto it = std::find_if(engine.rules.begin(), engine.rules.end(), [&](const Rule& r) { return inCell(r, row, col); });
  if (outputTerm == kNoRule) {
    if (it != engine.rules.end()) engine.rules.erase(it);
  } else if (it != engine.rules.end()) {
    it->outputTerm = outputTerm;
  } else {
    engine.rules.push_back(Rule{{Antecedent{row, false}, Antecedent{col, false}}, outputTerm, 1.0, Connective::And});
  }
}

std::vector<double> cellWeights(const Engine& engine) {
  if (engine.inputCount() != 2) return {};
  const int cols = engine.inputs[1].termCount();
  std::vector<double> w(static_cast<std::size_t>(engine.inputs[0].termCount() * cols), 1.0);
  for (const Rule& r : engine.rules) {
    if (r.antecedents.size() != 2) continue;
    const int row = r.antecedents[0].term, col = r.antecedents[1].term;
    if (row >= 0 && col >= 0 && row < engine.inputs[0].termCount() && col < cols)
      w[static_cast<std::size_t>(row * cols + col)] = r.weight;
  }
  return w;
}

void setRuleTable(Engine& engine, const RuleTable& table) {
  engine.rules.clear();
  for (int row = 0; row < table.rows(); ++row) {
    for (int col = 0; col < table.cols(); ++col) {
      const int out = table.at(row, col);
      if (out == kNoRule) continue;
      engine.rules.push_back(Rule{{Antecedent{row, false}, Antecedent{col, false}}, out, 1.0, Connective::And});
    }
  }
}

std::vector<TableCell> monotonicityViolations(const Engine& engine, const RuleTable& table) {
  std::vector<TableCell> bad;
  const auto peakOf = [&](int term) { return engine.output.terms.at(static_cast<std::size_t>(term)).peak(); };
  for (int row = 0; row < table.rows(); ++row) {
    for (int col = 0; col < table.cols(); ++col) {
      const int here = table.at(row, col);
      if (here == kNoRule) continue;
      bool breaks = false;
      // Along strength (columns): should not decrease.
      if (col + 1 < table.cols() && table.at(row, col + 1) != kNoRule && peakOf(table.at(row, col + 1)) < peakOf(here))
        breaks = true;
      // Along frequency (rows): should not increase.
      if (row + 1 < table.rows() && table.at(row + 1, col) != kNoRule && peakOf(table.at(row + 1, col)) > peakOf(here))
        breaks = true;
      if (breaks) bad.push_back({row, col});
    }
  }
  return bad;
}

}  // namespace stepfis::fis
