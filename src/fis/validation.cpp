#include "fis/validation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "fis/evaluator.h"

namespace stepfis::fis {

std::string ValidationIssue::toString() const {
  return std::string(severity == Severity::Error ? "error: " : "warning: ") + where + ": " + message;
}

bool ValidationReport::ok() const noexcept {
  return std::none_of(issues.begin(), issues.end(), [](const auto& i) { return i.severity == Severity::Error; });
}

std::vector<ValidationIssue> ValidationReport::errors() const {
  std::vector<ValidationIssue> out;
  std::copy_if(issues.begin(), issues.end(), std::back_inserter(out),
               [](const auto& i) { return i.severity == Severity::Error; });
  return out;
}

std::string ValidationReport::summary() const {
  std::string s;
  for (const auto& i : issues) s += i.toString() + "\n";
  return s;
}

namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

class Checker {
 public:
  explicit Checker(ValidationReport& r) : report_(r) {}
  void error(std::string where, std::string what) { report_.issues.push_back({Severity::Error, std::move(where), std::move(what)}); }
  void warn(std::string where, std::string what) { report_.issues.push_back({Severity::Warning, std::move(where), std::move(what)}); }

 private:
  ValidationReport& report_;
};

// The centroid sums x * mu * dx over the range: ends beyond +-1e15 or a width
// too small to resolve make it overflow to inf or underflow to 0.
constexpr double kMaxMagnitude = 1e15;
constexpr double kMinRelativeSpan = 1e-9;

bool rangeCarried(const Variable& v) {
  const double magnitude = std::max({1.0, std::abs(v.min), std::abs(v.max)});
  return magnitude <= kMaxMagnitude && v.max - v.min >= kMinRelativeSpan * magnitude;
}

void checkTerm(Checker& c, const Variable& v, const Term& t, const std::string& where) {
  const auto& p = t.params;
  for (int i = 0; i < t.parameterCount(); ++i) {
    if (!std::isfinite(p[static_cast<std::size_t>(i)])) {
      c.error(where, "parameter " + std::to_string(i) + " is not a finite number");
      return;
    }
    if (std::abs(p[static_cast<std::size_t>(i)]) > kMaxMagnitude) {
      c.error(where, "parameter " + std::to_string(i) + " = " + num(p[static_cast<std::size_t>(i)]) +
                         " is beyond what the arithmetic carries (+-" + num(kMaxMagnitude) + ")");
      return;
    }
  }
  switch (t.shape) {
    case TermShape::Triangle:
      if (p[0] > p[1] || p[1] > p[2])
        c.error(where, "triangle parameters not ordered (need a <= b <= c): a=" + num(p[0]) + " b=" + num(p[1]) + " c=" + num(p[2]));
      else if (p[0] == p[2])
        c.error(where, "degenerate triangle: a == b == c = " + num(p[0]) + " (zero width)");
      break;
    case TermShape::Trapezoid:
      if (p[0] > p[1] || p[1] > p[2] || p[2] > p[3])
        c.error(where, "trapezoid parameters not ordered (need a <= b <= c <= d): " + num(p[0]) + ", " + num(p[1]) + ", " +
                           num(p[2]) + ", " + num(p[3]));
      else if (p[0] == p[3])
        c.error(where, "degenerate trapezoid: zero width at " + num(p[0]));
      break;
    case TermShape::Gaussian:
      if (p[0] <= 0.0) c.error(where, "gaussian sigma must be > 0, got " + num(p[0]));
      break;
  }
  if (t.supportMax() <= v.min || t.supportMin() >= v.max) {
    c.error(where, "term '" + t.name + "' lies outside the range [" + num(v.min) + ", " + num(v.max) + "]");
  } else if (t.peak() < v.min || t.peak() > v.max) {
    c.warn(where, "peak of term '" + t.name + "' at " + num(t.peak()) + " is outside the range [" + num(v.min) + ", " +
                      num(v.max) + "]");
  }
}

bool checkVariable(Checker& c, const Variable& v, const std::string& where) {
  bool fine = true;
  if (v.name.empty()) c.warn(where, "variable has no name");
  if (!std::isfinite(v.min) || !std::isfinite(v.max) || !(v.min < v.max)) {
    c.error(where, "range must be finite with min < max, got [" + num(v.min) + ", " + num(v.max) + "]");
    return false;
  }
  if (!rangeCarried(v)) {
    c.error(where, "range [" + num(v.min) + ", " + num(v.max) + "] is beyond what the arithmetic carries: ends within +-" +
                       num(kMaxMagnitude) + " and a width of at least " + num(kMinRelativeSpan) +
                       " times the larger of 1 and the ends' magnitude (the centroid's sums overflow or underflow otherwise)");
    return false;
  }
  if (v.terms.empty()) {
    c.error(where, "variable '" + v.name + "' has no terms");
    return false;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < v.terms.size(); ++i) {
    const Term& t = v.terms[i];
    const std::string tw = where + ".terms[" + std::to_string(i) + "]";
    if (t.name.empty()) c.warn(tw, "term has no name");
    else if (!names.insert(t.name).second) c.error(tw, "duplicate term name '" + t.name + "'");
    ValidationReport local;
    Checker lc(local);
    checkTerm(lc, v, t, tw);
    for (auto& issue : local.issues) {
      if (issue.severity == Severity::Error) {
        c.error(issue.where, issue.message);
        fine = false;
      } else {
        c.warn(issue.where, issue.message);
      }
    }
    if (i > 0 && t.peak() < v.terms[i - 1].peak())
      c.warn(tw, "terms are not ordered: '" + t.name + "' peaks at " + num(t.peak()) + ", before '" + v.terms[i - 1].name +
                     "' at " + num(v.terms[i - 1].peak()));
  }
  if (fine) {
    for (const Interval& h : coverageHoles(v))
      c.error(where, "coverage hole: no term of '" + v.name + "' covers " + num(h.lo) + " .. " + num(h.hi) +
                         (v.unit.empty() ? "" : " " + v.unit));
  }
  return fine;
}

}  // namespace

std::vector<Interval> coverageHoles(const Variable& v) {
  // Grid of 2000 cells plus every vertex and its neighbours: holes narrower
  // than a cell between two vertices are still caught at the vertices.
  std::vector<double> xs;
  constexpr int kCells = 2000;
  for (int i = 0; i <= kCells; ++i) xs.push_back(v.min + (v.max - v.min) * i / kCells);
  const double eps = (v.max - v.min) * 1e-9;
  for (const Term& t : v.terms) {
    for (int i = 0; i < t.parameterCount() && t.isPiecewiseLinear(); ++i) {
      for (double x : {t.params[static_cast<std::size_t>(i)] - eps, t.params[static_cast<std::size_t>(i)] + eps})
        if (x > v.min && x < v.max) xs.push_back(x);
    }
  }
  std::sort(xs.begin(), xs.end());
  std::vector<Interval> holes;
  bool inHole = false;
  double start = 0.0;
  double lastCovered = v.min;
  for (double x : xs) {
    double mu = 0.0;
    for (const Term& t : v.terms) mu = std::max(mu, t.membership(x));
    if (mu <= 0.0 && !inHole) {
      inHole = true;
      start = lastCovered;
    } else if (mu > 0.0) {
      if (inHole) holes.push_back({start, x});
      inHole = false;
      lastCovered = x;
    }
  }
  if (inHole) holes.push_back({start, v.max});
  return holes;
}

ValidationReport validate(const Engine& e) {
  ValidationReport report;
  Checker c(report);
  if (e.inputs.empty()) c.error("inputs", "the model has no input variables");
  bool varsOk = true;
  for (std::size_t i = 0; i < e.inputs.size(); ++i)
    varsOk = checkVariable(c, e.inputs[i], "inputs[" + std::to_string(i) + "]") && varsOk;
  varsOk = checkVariable(c, e.output, "output") && varsOk;

  if (isSampled(e.defuzzifier.mode) && e.defuzzifier.samples < 2)
    c.error("defuzzifier.samples", "need at least 2 samples, got " + std::to_string(e.defuzzifier.samples));
  if (e.defuzzifier.mode == DefuzzMode::CentroidExact) {
    for (std::size_t i = 0; i < e.output.terms.size(); ++i)
      if (!e.output.terms[i].isPiecewiseLinear())
        c.error("output.terms[" + std::to_string(i) + "]",
                "exact centroid needs piecewise-linear output terms; use the sampled centroid for gaussian terms");
  }

  if (e.rules.empty()) c.error("rules", "the model has no rules");
  bool rulesOk = !e.rules.empty();
  for (std::size_t r = 0; r < e.rules.size(); ++r) {
    const Rule& rule = e.rules[r];
    const std::string where = "rules[" + std::to_string(r) + "]";
    if (rule.antecedents.size() != e.inputs.size()) {
      c.error(where, "has " + std::to_string(rule.antecedents.size()) + " antecedents, the model has " +
                         std::to_string(e.inputs.size()) + " inputs");
      rulesOk = false;
      continue;
    }
    bool any = false;
    for (std::size_t k = 0; k < rule.antecedents.size(); ++k) {
      const int term = rule.antecedents[k].term;
      if (term == -1) continue;
      any = true;
      if (term < 0 || term >= e.inputs[k].termCount()) {
        c.error(where, "input " + std::to_string(k + 1) + " term index " + std::to_string(term + 1) +
                           " out of bounds (1.." + std::to_string(e.inputs[k].termCount()) + ")");
        rulesOk = false;
      }
    }
    if (!any) c.warn(where, "rule has no antecedent (all inputs are 'don't care')");
    if (rule.outputTerm < 0 || rule.outputTerm >= e.output.termCount()) {
      c.error(where, "output term index " + std::to_string(rule.outputTerm + 1) + " out of bounds (1.." +
                         std::to_string(e.output.termCount()) + ")");
      rulesOk = false;
    }
    if (!std::isfinite(rule.weight) || rule.weight < 0.0 || rule.weight > 1.0) {
      c.error(where, "weight must be in [0, 1], got " + num(rule.weight));
      rulesOk = false;
    }
  }

  // Where no rule fires, the engine can only return its fallback: say where.
  if (varsOk && rulesOk && report.ok() && e.inputCount() == 2) {
    const auto gaps = noRuleRegions(e, 101);
    if (!gaps.empty()) {
      const auto& g = gaps.front();
      c.warn("rules", std::to_string(gaps.size()) + " of 101x101 grid points fire no rule (first at " +
                          e.inputs[0].name + "=" + num(g.first) + ", " + e.inputs[1].name + "=" + num(g.second) +
                          "); the fallback value is returned there");
    }
  }
  return report;
}

}  // namespace stepfis::fis
