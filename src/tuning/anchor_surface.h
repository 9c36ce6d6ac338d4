#pragma once
// A simple per-subject model of step length, fitted on the same steps the
// tuner fits, that the fuzzy surface is pulled towards where no step holds
// it (between the design lengths, ObjectiveOptions::anchorWeight):
//
//   L(f, g) = b0 + b1 u [+ b2 f [+ b3 f u]],   u = g^kAnchorStrengthPower,
//
// the number of terms (2, 3 or 4) chosen by leave-one-trial-out on the
// steps (three walks at three lengths do not determine the frequency terms;
// eleven do). A few numbers from a subject's walks are well determined where
// 48 fuzzy parameters are not.

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace stepfis::tuning {

// u = g^0.25: of the bilinear families in f and g^p (p = 0 (ln g), 0.15,
// 0.25, 0.33, 0.4, 0.5) fitted on 11 marker walks, the one whose free-walk
// distance error was lowest on development people 9-24 of the simulated
// population (1.04 % mean against 1.51 % for ln g and 1.62 % for sqrt g).
inline constexpr double kAnchorStrengthPower = 0.25;

struct AnchorSurface {
  std::array<double, 4> coefficients{};  // b0..b3 (cm); unused terms 0
  int terms = 4;                         // 2, 3 or 4

  [[nodiscard]] double lengthCm(double frequencyHz, double strengthG) const noexcept;
};

// One step the anchor is fitted on.
struct AnchorPoint {
  double frequencyHz = 0.0;
  double strengthG = 0.0;
  double targetCm = 0.0;
  double weight = 1.0;
  int trial = 0;  // the leave-one-out group
};

// Weighted least squares with the number of terms chosen by leave-one-trial-
// out (the lowest weighted squared error on the trials left out; with one
// trial, 2 terms; a k-term fit needs more than k usable points, so 3 points
// give 2 terms). Points with a non-finite target, weight <= 0 or strength
// <= 0 are skipped. nullopt with fewer than 3 usable points.
[[nodiscard]] std::optional<AnchorSurface> fitAnchorSurface(std::span<const AnchorPoint> points);

}  // namespace stepfis::tuning
