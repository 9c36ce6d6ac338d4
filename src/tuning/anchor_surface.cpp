#include "tuning/anchor_surface.h"

#include <cmath>

namespace stepfis::tuning {

namespace {

double transformed(double strengthG, double power) noexcept {
  return power > 0.0 ? std::pow(strengthG, power) : std::log(strengthG);
}

std::array<double, 4> terms(double f, double u) noexcept { return {1.0, u, f, f * u}; }

// Solves the 4 x 4 system a x = b in place (Gaussian elimination, partial
// pivoting); false when singular.
bool solve4(std::array<std::array<double, 4>, 4>& a, std::array<double, 4>& b) noexcept {
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (!(std::abs(a[p][c]) > 1e-300)) return false;
    std::swap(a[c], a[p]);
    std::swap(b[c], b[p]);
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double k = a[r][c] / a[c][c];
      for (int j = c; j < 4; ++j) a[r][j] -= k * a[c][j];
      b[r] -= k * b[c];
    }
  }
  for (int c = 0; c < 4; ++c) b[c] /= a[c][c];
  return true;
}

}  // namespace

double AnchorSurface::lengthCm(double frequencyHz, double strengthG) const noexcept {
  const auto t = terms(frequencyHz, transformed(std::max(strengthG, 1e-6), strengthPower));
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) sum += coefficients[static_cast<std::size_t>(i)] * t[static_cast<std::size_t>(i)];
  return sum;
}

std::optional<AnchorSurface> fitAnchorSurface(std::span<const std::pair<double, double>> inputs,
                                              std::span<const double> targetCm, std::span<const double> weights,
                                              double strengthPower) {
  // Normal equations on centred and scaled inputs (f and u of very different
  // sizes), then mapped back.
  double sw = 0.0, mf = 0.0, mu = 0.0;
  int used = 0;
  const auto usable = [&](std::size_t i) {
    return i < targetCm.size() && i < weights.size() && std::isfinite(targetCm[i]) && weights[i] > 0.0 && inputs[i].second > 0.0;
  };
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (usable(i)) {
      sw += weights[i];
      mf += weights[i] * inputs[i].first;
      mu += weights[i] * transformed(inputs[i].second, strengthPower);
      ++used;
    }
  if (used < 4) return std::nullopt;
  mf /= sw;
  mu /= sw;
  double vf = 0.0, vu = 0.0;
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (usable(i)) {
      vf += weights[i] * std::pow(inputs[i].first - mf, 2);
      vu += weights[i] * std::pow(transformed(inputs[i].second, strengthPower) - mu, 2);
    }
  const double sf = vf > 0.0 ? std::sqrt(vf / sw) : 1.0, su = vu > 0.0 ? std::sqrt(vu / sw) : 1.0;
  std::array<std::array<double, 4>, 4> a{};
  std::array<double, 4> b{};
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!usable(i)) continue;
    const auto t = terms((inputs[i].first - mf) / sf, (transformed(inputs[i].second, strengthPower) - mu) / su);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) a[r][c] += weights[i] * t[r] * t[c];
      b[r] += weights[i] * t[r] * targetCm[i];
    }
  }
  for (int r = 1; r < 4; ++r) a[r][r] += 1e-6 * sw;  // the ridge (not on the intercept)
  if (!solve4(a, b)) return std::nullopt;
  // L = c0 + c1 U + c2 F + c3 F U with U = (u - mu) / su, F = (f - mf) / sf.
  const double c0 = b[0], c1 = b[1] / su, c2 = b[2] / sf, c3 = b[3] / (sf * su);
  AnchorSurface s;
  s.strengthPower = strengthPower;
  s.coefficients = {c0 - c1 * mu - c2 * mf + c3 * mf * mu, c1 - c3 * mf, c2 - c3 * mu, c3};
  return s;
}

}  // namespace stepfis::tuning
