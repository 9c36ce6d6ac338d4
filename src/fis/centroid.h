#pragma once
// Centroid defuzzification of the Mamdani aggregate
//   mu(y) = max_i min(clip_i, mu_i(y)),  y in [lo, hi].

#include <cstdint>
#include <span>
#include <vector>

#include "fis/term.h"

namespace stepfis::fis {

struct CentroidResult {
  double centroid = 0.0;
  double area = 0.0;  // integral (exact) or sum (sampled) of mu; 0 when nothing fired
};

// A piecewise-linear output term prepared for exactCentroid: its trapezoid
// (a triangle has b == c) and the lines of its edges, mu = c0 + c1 y.
// Evaluators prepare these once per model instead of once per evaluation.
struct CentroidTerm {
  double a, b, c, d;
  double riseC0, riseC1;  // on [a, b]; zero when a == b (vertical edge)
  double fallC0, fallC1;  // on [c, d]; zero when c == d
};
[[nodiscard]] CentroidTerm centroidTerm(const Term& t) noexcept;

// Exact: the aggregate of clipped piecewise-linear terms is piecewise linear;
// its breakpoints are the term vertices, the clip crossings and the crossings
// of overlapping edges. Integrates y*mu and mu over each linear piece in
// closed form. Terms with clip <= 0 are skipped; at most 32 terms take part.
// Gaussian terms are not allowed here (validate() refuses them for this mode).
[[nodiscard]] CentroidResult exactCentroid(std::span<const CentroidTerm> terms, std::span<const double> clip, double lo,
                                           double hi);
[[nodiscard]] CentroidResult exactCentroid(std::span<const Term> terms, std::span<const double> clip, double lo, double hi);

// exactCentroid() without its event sort, for evaluators' hot path: the same
// pieces integrated in the same order with the same arithmetic, so the same
// bits (tests/fis/test_fast_eval.cpp checks it). Each fired term's own
// breakpoints a <= xr <= xf <= d are already in order, so the sweep merges
// them as it goes. `fired`: bit i for term i, set where clip[i] > 0 (the other
// clip levels are not read). Needs at most 32 terms, each with a <= b <= c <= d
// (orderedForMergedCentroid).
[[nodiscard]] CentroidResult exactCentroidMerged(std::span<const CentroidTerm> terms, std::span<const double> clip,
                                                 std::uint32_t fired, double lo, double hi) noexcept;
[[nodiscard]] bool orderedForMergedCentroid(std::span<const CentroidTerm> terms) noexcept;

// Sampled: sum(y_k mu(y_k)) / sum(mu(y_k)) over n evenly spaced y_k from lo to
// hi inclusive -- MATLAB's discrete centroid (defuzz.m). area = the sum.
[[nodiscard]] CentroidResult sampledCentroid(std::span<const Term> terms, std::span<const double> clip, double lo, double hi,
                                             int n);

// Sampled, trapezoidal rule: trapz(y, y mu) / trapz(y, mu) over the same n
// points -- Octave's fuzzy-logic-toolkit (its defuzz.m centroid). The same
// sums with the two end samples weighted 1/2; area = trapz(y, mu).
[[nodiscard]] CentroidResult sampledTrapzCentroid(std::span<const Term> terms, std::span<const double> clip, double lo,
                                                  double hi, int n);

// The aggregate membership at y, for plots (rule viewer).
[[nodiscard]] double aggregateMembership(std::span<const Term> terms, std::span<const double> clip, double y) noexcept;

}  // namespace stepfis::fis
