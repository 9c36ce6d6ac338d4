#include "tuning/anchor_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace stepfis::tuning {

namespace {

constexpr int kMaxTerms = 4;
using Terms = std::array<double, kMaxTerms>;

Terms termsAt(double f, double g) noexcept {
  const double u = std::pow(std::max(g, 1e-6), kAnchorStrengthPower);
  return {1.0, u, f, f * u};
}

bool usable(const AnchorPoint& p) noexcept { return std::isfinite(p.targetCm) && p.weight > 0.0 && p.strengthG > 0.0; }

// Solves the k x k system a x = b in place (Gaussian elimination, partial
// pivoting); false when singular.
bool solve(std::array<std::array<double, kMaxTerms>, kMaxTerms>& a, Terms& b, int k) noexcept {
  for (int c = 0; c < k; ++c) {
    int p = c;
    for (int r = c + 1; r < k; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (!(std::abs(a[p][c]) > 1e-12)) return false;
    std::swap(a[c], a[p]);
    std::swap(b[c], b[p]);
    for (int r = 0; r < k; ++r) {
      if (r == c) continue;
      const double m = a[r][c] / a[c][c];
      for (int j = c; j < k; ++j) a[r][j] -= m * a[c][j];
      b[r] -= m * b[c];
    }
  }
  for (int c = 0; c < k; ++c) b[c] /= a[c][c];
  return true;
}

// The k-term fit on the usable points not in trial `leftOut` (-1: none).
std::optional<AnchorSurface> fitTerms(std::span<const AnchorPoint> points, int k, int leftOut) {
  std::array<std::array<double, kMaxTerms>, kMaxTerms> a{};
  Terms b{};
  int used = 0;
  for (const AnchorPoint& p : points) {
    if (!usable(p) || p.trial == leftOut) continue;
    const Terms t = termsAt(p.frequencyHz, p.strengthG);
    for (int r = 0; r < k; ++r) {
      for (int c = 0; c < k; ++c) a[r][c] += p.weight * t[r] * t[c];
      b[r] += p.weight * t[r] * p.targetCm;
    }
    ++used;
  }
  if (used < kMaxTerms || !solve(a, b, k)) return std::nullopt;
  AnchorSurface s;
  s.terms = k;
  for (int i = 0; i < k; ++i) s.coefficients[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)];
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
