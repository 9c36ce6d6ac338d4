#pragma once
// A simple per-subject model of step length, fitted on the same steps the
// tuner fits, that the fuzzy surface is pulled towards where no step holds
// it (between the design lengths):
//
//   L(f, g) = b0 + b1 u + b2 f + b3 f u,   u = g^p (p > 0) or ln g (p = 0),
//
// bilinear in frequency and transformed strength, so that it has no
// roughness on the smoothness grid spaced the same way (ObjectiveOptions::
// smoothnessStrengthPower). Four numbers from a subject's walks are well
// determined where 48 fuzzy parameters are not.

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace stepfis::tuning {

struct AnchorSurface {
  std::array<double, 4> coefficients{};  // b0..b3 (cm)
  double strengthPower = 0.0;

  [[nodiscard]] double lengthCm(double frequencyHz, double strengthG) const noexcept;
};

// Weighted least squares on (frequency Hz, strength g) -> target cm. nullopt
// with fewer than 4 usable points (finite target, weight > 0, strength > 0).
// A tiny ridge on the standardised terms keeps walks at one cadence solvable
// (the interaction then goes to about 0).
[[nodiscard]] std::optional<AnchorSurface> fitAnchorSurface(std::span<const std::pair<double, double>> inputs,
                                                            std::span<const double> targetCm,
                                                            std::span<const double> weights, double strengthPower);

}  // namespace stepfis::tuning
