#include "tuning/anchor_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <Eigen/Dense>

namespace stepfis::tuning {

namespace {

constexpr int kMaxTerms = 4;
using Terms = std::array<double, kMaxTerms>;

Terms termsAt(double f, double g) noexcept {
  const double u = std::pow(std::max(g, 1e-6), kAnchorStrengthPower);
  return {1.0, u, f, f * u};
}

bool usable(const AnchorPoint& p) noexcept { return std::isfinite(p.targetCm) && p.weight > 0.0 && p.strengthG > 0.0; }

// At most 4 x 4, on the stack.
using Normal = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTerms, kMaxTerms>;
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTerms, 1>;

// The k-term fit on the usable points not in trial `leftOut` (-1: none).
std::optional<AnchorSurface> fitTerms(std::span<const AnchorPoint> points, int k, int leftOut) {
  Normal a = Normal::Zero(k, k);
  Column b = Column::Zero(k);
  int used = 0;
  for (const AnchorPoint& p : points) {
    if (!usable(p) || p.trial == leftOut) continue;
    const Terms all = termsAt(p.frequencyHz, p.strengthG);
    const Column t = Eigen::Map<const Column>(all.data(), k);
    a.noalias() += p.weight * t * t.transpose();  // the weighted normal equations
    b += p.weight * p.targetCm * t;
    ++used;
  }
  if (used <= k) return std::nullopt;  // at least one point more than terms: a fit, not an interpolation
  const Eigen::FullPivLU<Normal> lu(a);
  if (!lu.isInvertible()) return std::nullopt;
  const Column x = lu.solve(b);
  AnchorSurface s;
  s.terms = k;
  for (int i = 0; i < k; ++i) s.coefficients[static_cast<std::size_t>(i)] = x[i];
  return s;
}

// Weighted squared error on each trial under the fit without it.
double leaveOneOutError(std::span<const AnchorPoint> points, int k, const std::set<int>& trials) {
  double sum = 0.0;
  for (int out : trials) {
    const auto fit = fitTerms(points, k, out);
    if (!fit) return std::numeric_limits<double>::infinity();
    for (const AnchorPoint& p : points)
      if (usable(p) && p.trial == out) sum += p.weight * std::pow(fit->lengthCm(p.frequencyHz, p.strengthG) - p.targetCm, 2);
  }
  return sum;
}

}  // namespace

double AnchorSurface::lengthCm(double frequencyHz, double strengthG) const noexcept {
  const Terms t = termsAt(frequencyHz, strengthG);
  double sum = 0.0;
  for (int i = 0; i < terms; ++i) sum += coefficients[static_cast<std::size_t>(i)] * t[static_cast<std::size_t>(i)];
  return sum;
}

std::optional<AnchorSurface> fitAnchorSurface(std::span<const AnchorPoint> points) {
  std::set<int> trials;
  for (const AnchorPoint& p : points)
    if (usable(p)) trials.insert(p.trial);
  int best = 2;
  if (trials.size() >= 2) {
    double bestError = std::numeric_limits<double>::infinity();
    for (int k = 2; k <= kMaxTerms; ++k) {
      const double e = leaveOneOutError(points, k, trials);
      if (e < bestError) bestError = e, best = k;
    }
  }
  return fitTerms(points, best, -1);
}

}  // namespace stepfis::tuning
