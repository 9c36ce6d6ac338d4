#include "tuning/parameter_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stepfis::tuning {

namespace {

double clampTo(double x, double lo, double hi) noexcept { return x < lo ? lo : (x > hi ? hi : x); }

}  // namespace

fis::Variable& ParameterMap::variableOf(fis::Engine& e, int variable) {
  return variable < 0 ? e.output : e.inputs[static_cast<std::size_t>(variable)];
}
const fis::Variable& ParameterMap::variableOf(const fis::Engine& e, int variable) {
  return variable < 0 ? e.output : e.inputs[static_cast<std::size_t>(variable)];
}

ParameterMap::ParameterMap(const fis::Engine& start, ParameterMapOptions options)
    : start_(start), options_(std::move(options)) {
  if (!(options_.minWidth >= 0.0) || !std::isfinite(options_.minWidth))
    throw std::invalid_argument("minimum term width must be a finite number >= 0, got " + std::to_string(options_.minWidth));
  if (options_.freeInputs.size() > start_.inputs.size())
    throw std::invalid_argument("the model has " + std::to_string(start_.inputs.size()) + " inputs, but " +
                                std::to_string(options_.freeInputs.size()) + " were named free");
  for (std::size_t k = 0; k < options_.freeInputs.size(); ++k)
    if (options_.freeInputs[k]) addBlock(static_cast<int>(k));
  if (options_.freeOutput) addBlock(-1);
  if (options_.freeWeights) addWeights();
  // How far the start moves when sent through the map.
  const fis::Engine projected = apply(initial_);
  for (const Block& b : blocks_) {
    const fis::Variable& a = variableOf(start_, b.variable);
    const fis::Variable& p = variableOf(projected, b.variable);
    for (std::size_t t = 0; t < a.terms.size(); ++t)
      for (std::size_t i = 0; i < 3; ++i)
        projectionError_ =
            std::max(projectionError_, std::abs(a.terms[t].params[i] - p.terms[t].params[i]) / (a.max - a.min));
  }
  if (options_.freeWeights)
    for (std::size_t r = 0; r < start_.rules.size(); ++r)
      projectionError_ = std::max(projectionError_, std::abs(start_.rules[r].weight - projected.rules[r].weight));
}

void ParameterMap::addWeights() {
  firstWeight_ = lower_.size();
  for (std::size_t r = 0; r < start_.rules.size(); ++r) {
    lower_.push_back(kMinRuleWeight);
    upper_.push_back(1.0);
    initial_.push_back(clampTo(start_.rules[r].weight, kMinRuleWeight, 1.0));
    names_.push_back("rule[" + std::to_string(r) + "].weight");
  }
}

void ParameterMap::addBlock(int variable) {
  const fis::Variable& v = variableOf(start_, variable);
  const std::string label = "'" + v.name + "'";
  const int n = v.termCount();
  if (n < 2) throw std::invalid_argument("variable " + label + " has " + std::to_string(n) + " term(s); tuning needs at least 2");
  if (!(v.min < v.max) || !std::isfinite(v.min) || !std::isfinite(v.max))
    throw std::invalid_argument("variable " + label + " has an invalid range");
  for (const fis::Term& t : v.terms)
    if (t.shape != fis::TermShape::Triangle)
      throw std::invalid_argument("variable " + label + " has a " + std::string(fis::toString(t.shape)) + " term '" + t.name +
                                  "'; only triangular terms can be tuned (leave this variable fixed)");
  const double range = v.max - v.min;
  const double minGap = options_.minWidth * range;
  if (minGap * (n - 1) >= range)
    throw std::invalid_argument("minimum term width " + std::to_string(options_.minWidth) + " of the range does not fit " +
                                std::to_string(n) + " terms in variable " + label);
  Block b{variable, lower_.size(), n};
  blocks_.push_back(b);

  // Peaks -> gap shares. Peaks outside the range or out of order are projected.
  std::vector<double> peaks(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) peaks[static_cast<std::size_t>(i)] = v.terms[static_cast<std::size_t>(i)].peak();
  peaks.front() = v.min;
  peaks.back() = v.max;
  const double rest = range - minGap * (n - 1);
  std::vector<double> share(static_cast<std::size_t>(n - 1));
  for (int k = 0; k + 1 < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    share[kk] = std::max(0.0, peaks[kk + 1] - peaks[kk] - minGap) / rest;
  }
  const double maxShare = *std::max_element(share.begin(), share.end());
  // Only the shares' ratios matter: the largest at kStartShare, unless that
  // would clamp the smallest at kMinGapShare (a tuned model's gaps can span
  // the whole box), then scaled up as far as needed so the model is kept.
  double minShare = maxShare;
  for (double d : share)
    if (d > 0.0) minShare = std::min(minShare, d);
  // (Written as before where nothing clamps: a start vector one rounding
  // step away takes the optimiser elsewhere.)
  const bool clamps = maxShare > 0.0 && kStartShare * minShare / maxShare < kMinGapShare;
  const double top = clamps ? std::min(1.0, kMinGapShare * maxShare / minShare) : kStartShare;
  for (int k = 0; k + 1 < n; ++k) {
    lower_.push_back(kMinGapShare);
    upper_.push_back(1.0);
    initial_.push_back(maxShare > 0.0 ? clampTo(top * share[static_cast<std::size_t>(k)] / maxShare, kMinGapShare, 1.0)
                                      : kStartShare);
    names_.push_back(v.name + ".gap[" + std::to_string(k) + "]");
  }
  if (!options_.freeFeet) return;
  // Feet -> crossings, measured against the projected peaks.
  std::vector<double> gaps(share.size());
  double sumD = 0.0;
  for (std::size_t k = 0; k < share.size(); ++k) sumD += initial_[b.first + k];
  double p = v.min;
  for (int k = 0; k + 1 < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double gap = minGap + rest * initial_[b.first + kk] / sumD;
    const double right = v.terms[kk].params[2];     // right foot of term k
    const double left = v.terms[kk + 1].params[0];  // left foot of term k+1
    const double m = 0.5 * (left + right);
    const double h = 0.5 * (right - left);
    const double u = ((m - p) / gap - kCrossingMargin) / (1.0 - 2.0 * kCrossingMargin);
    const double uc = clampTo(u, 0.0, 1.0);
    const double mc = p + gap * (kCrossingMargin + (1.0 - 2.0 * kCrossingMargin) * uc);
    const double room = std::min(mc - p, p + gap - mc);
    const double vv = room > 0.0 ? clampTo(h / room, kMinCrossingWidth, 1.0) : 1.0;
    lower_.push_back(0.0);
    upper_.push_back(1.0);
    initial_.push_back(uc);
    names_.push_back(v.name + ".crossing[" + std::to_string(k) + "].u");
    lower_.push_back(kMinCrossingWidth);
    upper_.push_back(1.0);
    initial_.push_back(vv);
    names_.push_back(v.name + ".crossing[" + std::to_string(k) + "].v");
    p += gap;
  }
}

void ParameterMap::writeBlock(const Block& b, std::span<const double> x, fis::Variable& v) const {
  const int n = b.terms;
  const double range = v.max - v.min;
  const double minGap = options_.minWidth * range;
  const double rest = range - minGap * (n - 1);
  const std::size_t gaps = static_cast<std::size_t>(n - 1);
  double sumD = 0.0;
  for (std::size_t k = 0; k < gaps; ++k) sumD += clampTo(x[b.first + k], kMinGapShare, 1.0);
  // Peaks (b) first: the shoulders sit on the range ends.
  double p = v.min;
  for (int i = 0; i < n; ++i) {
    fis::Term& t = v.terms[static_cast<std::size_t>(i)];
    t.params[1] = i == n - 1 ? v.max : p;
    if (i + 1 < n) p += minGap + rest * clampTo(x[b.first + static_cast<std::size_t>(i)], kMinGapShare, 1.0) / sumD;
    if (i + 1 == n - 1) p = std::min(p, v.max);
  }
  v.terms.front().params[0] = v.min;
  v.terms.back().params[2] = v.max;
  // Feet.
  for (std::size_t k = 0; k < gaps; ++k) {
    fis::Term& lo = v.terms[k];
    fis::Term& hi = v.terms[k + 1];
    const double pk = lo.params[1];
    const double pn = hi.params[1];
    if (!options_.freeFeet) {
      lo.params[2] = pn;
      hi.params[0] = pk;
      continue;
    }
    const double gap = pn - pk;
    const double u = clampTo(x[b.first + gaps + 2 * k], 0.0, 1.0);
    const double w = clampTo(x[b.first + gaps + 2 * k + 1], kMinCrossingWidth, 1.0);
    const double m = pk + gap * (kCrossingMargin + (1.0 - 2.0 * kCrossingMargin) * u);
    const double h = w * std::min(m - pk, pn - m);
    lo.params[2] = std::min(m + h, pn);
    hi.params[0] = std::max(m - h, pk);
  }
}

fis::Engine ParameterMap::apply(std::span<const double> x) const {
  fis::Engine e = start_;
  applyTo(x, e);
  return e;
}

void ParameterMap::applyTo(std::span<const double> x, fis::Engine& engine) const {
  if (x.size() != size())
    throw std::invalid_argument("parameter vector has " + std::to_string(x.size()) + " values, the map has " +
                                std::to_string(size()));
  for (const Block& b : blocks_) writeBlock(b, x, variableOf(engine, b.variable));
  if (!options_.freeWeights) return;
  if (engine.rules.size() != start_.rules.size())
    throw std::invalid_argument("the model has " + std::to_string(engine.rules.size()) + " rules, the map's weights are for " +
                                std::to_string(start_.rules.size()));
  for (std::size_t r = 0; r < engine.rules.size(); ++r)
    engine.rules[r].weight = clampTo(x[firstWeight_ + r], kMinRuleWeight, 1.0);
}

}  // namespace stepfis::tuning
