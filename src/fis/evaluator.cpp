#include "fis/evaluator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "fis/centroid.h"
#include "fis/rule_table.h"
#include "fis/validation.h"

namespace stepfis::fis {

double fallbackValue(const Engine& engine) noexcept { return 0.5 * (engine.output.min + engine.output.max); }

Evaluator::Evaluator(Engine engine) : engine_(std::move(engine)) {
  const ValidationReport report = validate(engine_);
  if (!report.ok()) {
    std::string msg = "invalid model";
    if (!engine_.metadata.name.empty()) msg += " '" + engine_.metadata.name + "'";
    msg += ":\n";
    for (const auto& e : report.errors()) msg += "  " + e.toString() + "\n";
    throw std::invalid_argument(msg);
  }
  compile();
}

Evaluator::Evaluator(Engine engine, AssumeValid) : engine_(std::move(engine)) { compile(); }

void Evaluator::reload(const Engine& engine, AssumeValid) {
  // Rules that differ only in their weights (a tuner moving them) keep the compiled rule list.
  const auto sameButWeight = [](const Rule& a, const Rule& b) {
    return a.antecedents == b.antecedents && a.outputTerm == b.outputTerm && a.connective == b.connective;
  };
  const bool sameShape = engine.inputs.size() == engine_.inputs.size() && engine.rules.size() == engine_.rules.size() &&
                         std::equal(engine.rules.begin(), engine.rules.end(), engine_.rules.begin(), sameButWeight) &&
                         engine.output.terms.size() == engine_.output.terms.size() &&
                         std::equal(engine.inputs.begin(), engine.inputs.end(), engine_.inputs.begin(),
                                    [](const Variable& a, const Variable& b) { return a.terms.size() == b.terms.size(); });
  if (!sameShape) {
    engine_ = engine;
    compile();
    return;
  }
  // Same rules and term counts: only ranges, term parameters and the defuzzifier can differ.
  for (std::size_t k = 0; k < engine.inputs.size(); ++k) {
    Variable& v = engine_.inputs[k];
    v.min = engine.inputs[k].min;
    v.max = engine.inputs[k].max;
    for (std::size_t i = 0; i < v.terms.size(); ++i) {
      v.terms[i].shape = engine.inputs[k].terms[i].shape;
      v.terms[i].params = engine.inputs[k].terms[i].params;
    }
  }
  engine_.output.min = engine.output.min;
  engine_.output.max = engine.output.max;
  for (std::size_t i = 0; i < engine_.output.terms.size(); ++i) {
    engine_.output.terms[i].shape = engine.output.terms[i].shape;
    engine_.output.terms[i].params = engine.output.terms[i].params;
  }
  engine_.defuzzifier = engine.defuzzifier;
  for (std::size_t r = 0; r < engine_.rules.size(); ++r) engine_.rules[r].weight = engine.rules[r].weight;
  takeTableWeights();
  prepareTerms();
}

void Evaluator::takeTableWeights() {
  if (tableCells_.empty()) return;
  const auto cols = static_cast<std::size_t>(tableCols_);
  for (const Rule& r : engine_.rules)
    tableWeights_[static_cast<std::size_t>(r.antecedents[0].term) * cols + static_cast<std::size_t>(r.antecedents[1].term)] =
        r.weight;
}

void Evaluator::prepareTerms() {
  outputTerms_.clear();
  if (engine_.defuzzifier.mode == DefuzzMode::CentroidExact)
    for (const Term& t : engine_.output.terms) outputTerms_.push_back(centroidTerm(t));
  inputTerms_.clear();
  for (const Variable& v : engine_.inputs)
    for (const Term& t : v.terms) {
      if (!t.isPiecewiseLinear()) {
        inputTerms_.clear();
        return;
      }
      const auto& p = t.params;
      inputTerms_.push_back(t.shape == TermShape::Triangle ? Trapezoid{p[0], p[1], p[1], p[2]}
                                                           : Trapezoid{p[0], p[1], p[2], p[3]});
    }
  prepareTableFastPath();
}

void Evaluator::prepareTableFastPath() {
  tableFast_ = false;
  mergedCentroid_ = false;
  if (tableCells_.empty() || inputTerms_.empty() || engine_.inputs.size() != 2 || engine_.output.terms.size() > 32) return;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 2; ++k) {
    const Variable& v = engine_.inputs[k];
    InputCells& cells = cells_[k];
    const Trapezoid* t = inputTerms_.data() + termOffset_[k];
    const auto n = static_cast<std::size_t>(v.termCount());
    std::vector<double>& vx = vertices_;
    vx.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Trapezoid& z = t[i];
      if (!(std::isfinite(z.a) && std::isfinite(z.b) && std::isfinite(z.c) && std::isfinite(z.d) && z.a <= z.b &&
            z.b <= z.c && z.c <= z.d))
        return;  // validate() refuses such terms; the general path copes as it can
      vx.insert(vx.end(), {z.a, z.b, z.c, z.d});
      // A vertical fall is 1 at d and 0 just after: x == d gets a cell of its own.
      if (z.c == z.d) vx.push_back(std::nextafter(z.d, inf));
    }
    std::sort(vx.begin(), vx.end());
    vx.erase(std::unique(vx.begin(), vx.end()), vx.end());
    // For a cell [lo, hi) between neighbouring vertices, the branch that
    // trapezoidMembership() takes is the same for every x in it. At x == c the
    // falling branch gives (c - d) / (c - d) == 1, the value of the flat one.
    cells.start.clear();
    cells.terms.clear();
    for (std::size_t c = 0; c <= vx.size(); ++c) {
      const double lo = c == 0 ? -inf : vx[c - 1];
      const double hi = c == vx.size() ? inf : vx[c];
      cells.start.push_back(static_cast<int>(cells.terms.size()));
      for (std::size_t i = 0; i < n; ++i) {
        const Trapezoid& z = t[i];
        const auto term = static_cast<int>(i);
        if (hi <= z.a) continue;                                            // x < a: 0
        if (lo >= z.d) {                                                    // x >= d
          if (z.c == z.d && lo == z.d) cells.terms.push_back({term, true, 0.0, 1.0});  // the point d of a vertical fall
          continue;                                                         // else 0 (x > d, or the fall's end)
        }
        if (hi <= z.b) cells.terms.push_back({term, false, z.a, z.b - z.a});       // a <= x < b: rising
        else if (hi <= z.c) cells.terms.push_back({term, true, 0.0, 1.0});         // b <= x < c: 1
        else cells.terms.push_back({term, false, z.d, z.c - z.d});                  // c <= x < d: falling
      }
    }
    cells.start.push_back(static_cast<int>(cells.terms.size()));
    // Every cell padded to the same length, so that the loop over a cell's
    // terms runs the same number of times wherever x is (no mispredicted
    // exit): a pad's "membership" (x - inf) / 1 is -inf, never kept.
    std::size_t longest = 0;
    for (std::size_t c = 0; c + 1 < cells.start.size(); ++c)
      longest = std::max(longest, static_cast<std::size_t>(cells.start[c + 1] - cells.start[c]));
    padded_.clear();
    for (std::size_t c = 0; c + 1 < cells.start.size(); ++c) {
      const auto first = cells.terms.begin() + cells.start[c];
      const auto last = cells.terms.begin() + cells.start[c + 1];
      padded_.insert(padded_.end(), first, last);
      padded_.insert(padded_.end(), longest - static_cast<std::size_t>(last - first), CellTerm{0, false, inf, 1.0});
    }
    cells.terms.swap(padded_);
    cells.width = longest;
    // Inputs are clamped to [min, max]: vertices <= min are always passed,
    // those > max never; only the ones between are compared.
    const auto from = std::upper_bound(vx.begin(), vx.end(), v.min);
    const auto to = std::upper_bound(from, vx.end(), v.max);
    const auto inside = static_cast<std::size_t>(to - from);
    if (inside > InputCells::kLanes) return;
    cells.below = static_cast<std::size_t>(from - vx.begin());
    cells.ends.fill(inf);
    std::copy(from, to, cells.ends.begin());
    cells.lanes = inside <= 8 ? 8 : inside <= 16 ? 16 : 32;
  }
  // firedTerms() writes one past the terms kept so far, pads included.
  firedRows_.resize(static_cast<std::size_t>(engine_.inputs[0].termCount()) + cells_[0].width);
  firedMu0_.resize(firedRows_.size());
  firedCols_.resize(static_cast<std::size_t>(engine_.inputs[1].termCount()) + cells_[1].width);
  firedMu1_.resize(firedCols_.size());
  tableFast_ = true;
  mergedCentroid_ = engine_.defuzzifier.mode == DefuzzMode::CentroidExact && orderedForMergedCentroid(outputTerms_);
}

namespace {
// Term::membership of a trapezoid, inlined for the hot path (same arithmetic, same bits).
inline double trapezoidMembership(double x, double a, double b, double c, double d) noexcept {
  if (x < a || x > d) return 0.0;
  if (x < b) return (x - a) / (b - a);
  if (x <= c) return 1.0;
  return (d - x) / (d - c);
}
}  // namespace

void Evaluator::compile() {
  termOffset_.clear();
  ruleTerms_.clear();
  ruleNegated_.clear();
  int offset = 0;
  for (const Variable& v : engine_.inputs) {
    termOffset_.push_back(offset);
    offset += v.termCount();
  }
  mu_.assign(static_cast<std::size_t>(offset), 0.0);
  const std::size_t nIn = engine_.inputs.size();
  for (const Rule& r : engine_.rules) {
    for (std::size_t k = 0; k < nIn; ++k) {
      const Antecedent& a = r.antecedents[k];
      ruleTerms_.push_back(a.term < 0 ? -1 : termOffset_[k] + a.term);
      ruleNegated_.push_back(a.negated ? 1 : 0);
    }
  }
  firing_.assign(engine_.rules.size(), 0.0);
  clip_.assign(engine_.output.terms.size(), 0.0);
  clamped_.assign(nIn, 0.0);
  tableCells_.clear();
  tableCols_ = 0;
  if (const auto table = consequentTableOf(engine_)) {
    tableCols_ = table->cols();
    firedCols_.assign(static_cast<std::size_t>(tableCols_), 0);
    for (int r = 0; r < table->rows(); ++r)
      for (int c = 0; c < table->cols(); ++c) tableCells_.push_back(table->at(r, c));
    tableWeights_.assign(tableCells_.size(), 1.0);
    takeTableWeights();
  }
  prepareTerms();
}

namespace {
// How many of the first N values are <= x (a fixed count, so it vectorises).
template <std::size_t N>
std::size_t countAtOrBelow(const double* v, double x) noexcept {
  std::size_t c = 0;
  for (std::size_t i = 0; i < N; ++i) c += x >= v[i] ? 1 : 0;
  return c;
}
}  // namespace

std::size_t Evaluator::firedTerms(std::size_t input, double x, int* terms, double* mu) const noexcept {
  const InputCells& cells = cells_[input];
  const double* e = cells.ends.data();
  const std::size_t c = cells.below + (cells.lanes == 8    ? countAtOrBelow<8>(e, x)
                                       : cells.lanes == 16 ? countAtOrBelow<16>(e, x)
                                                           : countAtOrBelow<32>(e, x));
  std::size_t n = 0;
  const CellTerm* t = cells.terms.data() + c * cells.width;
  for (const CellTerm* end = t + cells.width; t < end; ++t) {
    // trapezoidMembership()'s branch for this cell: the same operations on the same numbers.
    const double m = t->flat ? 1.0 : (x - t->p) / t->q;
    terms[n] = t->term;  // kept only if m > 0
    mu[n] = m;
    n += m > 0.0 ? 1 : 0;
  }
  return n;
}

double Evaluator::runTable(double x0, double x1, Flags& flags) {
  const std::size_t n0 = firedTerms(0, x0, firedRows_.data(), firedMu0_.data());
  const std::size_t n1 = firedTerms(1, x1, firedCols_.data(), firedMu1_.data());
  // clip_[t] is written only where bit t of `fired` is set: the first rule
  // for t writes its w, later ones keep the maximum (all w > 0 here, so these
  // are the general path's maxima from 0); the other entries are stale.
  std::uint32_t fired = 0;
  const auto cols = static_cast<std::size_t>(tableCols_);
  for (std::size_t r = 0; r < n0; ++r) {
    const std::size_t rowStart = static_cast<std::size_t>(firedRows_[r]) * cols;
    const int* row = tableCells_.data() + rowStart;
    const double* weight = tableWeights_.data() + rowStart;
    const double m0 = firedMu0_[r];
    for (std::size_t c = 0; c < n1; ++c) {
      const auto col = static_cast<std::size_t>(firedCols_[c]);
      const int out = row[col];
      if (out == kNoRule) continue;
      const double w = std::min(m0, firedMu1_[c]) * weight[col];  // times 1 is exact: unweighted tables as before
      if (!(w > 0.0)) continue;  // a weight of 0 fires nothing, as on the general path
      const std::uint32_t bit = std::uint32_t{1} << out;
      double& h = clip_[static_cast<std::size_t>(out)];
      const double prev = (fired & bit) ? h : 0.0;
      h = w > prev ? w : prev;  // the general path's `if (w > c) c = w`, from 0
      fired |= bit;
    }
  }
  if (fired && !mergedCentroid_)  // the other centroids read every clip level
    for (std::size_t t = 0; t < clip_.size(); ++t)
      if (!((fired >> t) & 1U)) clip_[t] = 0.0;
  return defuzzify(fired != 0, fired, flags);
}

double Evaluator::defuzzify(bool anyFired, std::uint32_t fired, Flags& flags) {
  const Variable& out = engine_.output;
  CentroidResult cr;
  if (anyFired) {
    const int n = engine_.defuzzifier.samples;
    switch (engine_.defuzzifier.mode) {
      case DefuzzMode::CentroidExact:
        // The merged sweep reads only the clip levels of `fired` (the fast path's).
        cr = fired != 0 && mergedCentroid_ ? exactCentroidMerged(outputTerms_, clip_, fired, out.min, out.max)
                                           : exactCentroid(outputTerms_, clip_, out.min, out.max);
        break;
      case DefuzzMode::CentroidSampled: cr = sampledCentroid(out.terms, clip_, out.min, out.max, n); break;
      case DefuzzMode::CentroidSampledTrapz: cr = sampledTrapzCentroid(out.terms, clip_, out.min, out.max, n); break;
    }
  }
  if (!(cr.area > 0.0)) {
    flags.noRule = true;
    return fallbackValue(engine_);
  }
  return cr.centroid;
}

// run()'s stages, inline so that the hot path stays one function body (no calls).
inline bool Evaluator::clampTableInputs(std::span<const double> inputs, double (&x)[2], Flags& flags) const noexcept {
  for (std::size_t k = 0; k < 2; ++k) {
    const Variable& v = engine_.inputs[k];
    x[k] = inputs[k];
    if (std::isnan(x[k])) {
      flags.invalid = true;
      return false;
    }
    if (x[k] < v.min || x[k] > v.max) {
      flags.clamped |= 1U << k;
      x[k] = v.clamp(x[k]);
    }
  }
  return true;
}

inline bool Evaluator::fuzzify(std::span<const double> inputs, Flags& flags) {
  for (std::size_t k = 0; k < engine_.inputs.size(); ++k) {
    const Variable& v = engine_.inputs[k];
    double x = inputs[k];
    if (std::isnan(x)) {
      flags.invalid = true;
      return false;
    }
    if (x < v.min || x > v.max) {
      flags.clamped |= 1U << k;
      x = v.clamp(x);
    }
    clamped_[k] = x;
    double* mu = mu_.data() + termOffset_[k];
    if (!inputTerms_.empty()) {
      const Trapezoid* t = inputTerms_.data() + termOffset_[k];
      for (int i = 0, n = v.termCount(); i < n; ++i, ++t) *mu++ = trapezoidMembership(x, t->a, t->b, t->c, t->d);
    } else {
      for (const Term& t : v.terms) *mu++ = t.membership(x);
    }
  }
  return true;
}

inline bool Evaluator::fireRuleTable() {
  bool anyFired = false;
  const int rows = engine_.inputs[0].termCount();
  const std::size_t cols = static_cast<std::size_t>(tableCols_);
  const double* mu0 = mu_.data();
  const double* mu1 = mu_.data() + rows;
  // Only the cells whose two terms are both non-zero (a few of the table).
  std::size_t nCols = 0;
  for (std::size_t j = 0; j < cols; ++j)
    if (mu1[j] > 0.0) firedCols_[nCols++] = static_cast<int>(j);
  for (int i = 0; i < rows; ++i) {
    if (!(mu0[i] > 0.0)) continue;
    const int* row = tableCells_.data() + static_cast<std::size_t>(i) * cols;
    const double* weight = tableWeights_.data() + static_cast<std::size_t>(i) * cols;
    for (std::size_t n = 0; n < nCols; ++n) {
      const auto j = static_cast<std::size_t>(firedCols_[n]);
      if (row[j] == kNoRule) continue;
      const double w = std::min(mu0[i], mu1[j]) * weight[j];
      double& c = clip_[static_cast<std::size_t>(row[j])];
      if (w > c) c = w;
      anyFired = anyFired || w > 0.0;
    }
  }
  return anyFired;
}

inline bool Evaluator::fireRules() {
  const std::size_t nIn = engine_.inputs.size();
  bool anyFired = false;
  for (std::size_t r = 0; r < engine_.rules.size(); ++r) {
    const Rule& rule = engine_.rules[r];
    const bool isAnd = rule.connective == Connective::And;
    double w = isAnd ? 1.0 : 0.0;
    const int* terms = ruleTerms_.data() + r * nIn;
    const char* neg = ruleNegated_.data() + r * nIn;
    for (std::size_t k = 0; k < nIn; ++k) {
      if (terms[k] < 0) continue;
      double mu = mu_[static_cast<std::size_t>(terms[k])];
      if (neg[k]) mu = 1.0 - mu;
      w = isAnd ? std::min(w, mu) : std::max(w, mu);
    }
    w *= rule.weight;
    firing_[r] = w;
    double& c = clip_[static_cast<std::size_t>(rule.outputTerm)];
    if (w > c) c = w;
    anyFired = anyFired || w > 0.0;
  }
  return anyFired;
}

double Evaluator::run(std::span<const double> inputs, Flags& flags, bool wantFiring) {
  const std::size_t nIn = engine_.inputs.size();
  if (inputs.size() != nIn) throw std::invalid_argument("evaluate: expected " + std::to_string(nIn) + " inputs, got " +
                                                        std::to_string(inputs.size()));
  if (tableFast_ && !wantFiring) {
    double x[2];
    if (!clampTableInputs(inputs, x, flags)) return std::numeric_limits<double>::quiet_NaN();
    return runTable(x[0], x[1], flags);
  }
  if (!fuzzify(inputs, flags)) return std::numeric_limits<double>::quiet_NaN();
  std::fill(clip_.begin(), clip_.end(), 0.0);
  // The rule table visits only the cells that can fire; the firing degrees
  // (evaluateDetailed) need every rule.
  const bool anyFired = !wantFiring && !tableCells_.empty() ? fireRuleTable() : fireRules();
  return defuzzify(anyFired, 0, flags);
}

double Evaluator::evaluate(std::span<const double> inputs) {
  Flags flags;
  return run(inputs, flags, false);
}

Evaluation Evaluator::evaluateDetailed(std::span<const double> inputs) {
  Flags flags;
  Evaluation e;
  e.value = run(inputs, flags, true);
  e.noRuleFired = flags.noRule;
  e.invalidInput = flags.invalid;
  e.clampedInputs = flags.clamped;
  if (!flags.invalid) {
    e.firing = firing_;
    e.clipLevels = clip_;
    e.inputsUsed = clamped_;
  }
  return e;
}

std::vector<std::pair<double, double>> noRuleRegions(const Engine& engine, int n) {
  std::vector<std::pair<double, double>> points;
  if (engine.inputCount() != 2 || n < 2) return points;
  // Only whether some rule fires matters here, so no Evaluator (and no
  // validation) is needed. Each rule's firing degree is min (AND) or max (OR)
  // of one value per input, times its weight; it is > 0 exactly where the
  // per-input values times the weight are (multiplying by w > 0 is monotone,
  // also after rounding). So every rule marks a product (AND) or a union (OR)
  // of grid lines: n per term and rule instead of n^2 membership calls per
  // rule, which had made validate() the slow part of an edit in the workbench.
  const auto count = static_cast<std::size_t>(n);
  std::array<std::vector<double>, 2> coord;
  std::array<std::vector<std::vector<double>>, 2> mu;  // [input][term][grid index]
  for (std::size_t k = 0; k < 2; ++k) {
    const Variable& v = engine.inputs[k];
    coord[k].resize(count);
    for (int i = 0; i < n; ++i) coord[k][static_cast<std::size_t>(i)] = v.min + (v.max - v.min) * i / (n - 1);
    mu[k].resize(v.terms.size());
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      mu[k][t].resize(count);
      for (std::size_t i = 0; i < count; ++i) mu[k][t][i] = v.terms[t].membership(coord[k][i]);
    }
  }
  std::vector<char> fired(count * count, 0);  // [i * count + j]
  std::array<std::vector<char>, 2> active{std::vector<char>(count), std::vector<char>(count)};
  for (const Rule& r : engine.rules) {
    const bool isAnd = r.connective == Connective::And;
    std::array<bool, 2> present{};
    for (std::size_t k = 0; k < 2; ++k) {
      const Antecedent& a = r.antecedents[k];
      present[k] = a.term >= 0;
      for (std::size_t i = 0; i < count; ++i) {
        if (!present[k]) {
          active[k][i] = isAnd ? (1.0 * r.weight > 0.0) : 0;  // AND starts at 1, OR at 0
          continue;
        }
        double m = mu[k][static_cast<std::size_t>(a.term)][i];
        if (a.negated) m = 1.0 - m;
        active[k][i] = m * r.weight > 0.0;
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (isAnd && !active[0][i]) continue;  // AND: only the product of the active lines
      char* row = &fired[i * count];
      for (std::size_t j = 0; j < count; ++j)
        if (isAnd ? active[1][j] : (active[0][i] || active[1][j])) row[j] = 1;
    }
  }
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < count; ++j)
      if (!fired[i * count + j]) points.emplace_back(coord[0][i], coord[1][j]);
  return points;
}

}  // namespace stepfis::fis
