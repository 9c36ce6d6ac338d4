#pragma once
// The grid of the lut and q15 variants: where the nodes lie on each input
// axis, and which values the table holds at them.
//
// The engine's surface has kinks (derivative jumps) along the lines where an
// input term has a vertex; bilinear interpolation across a kink is only
// first-order accurate, so by default every vertex is a node. Between the
// vertices the surface is strongly curved in places (a centroid moves fast
// where a clip level is small) and has further kinks that run diagonally
// through the cells (where min() switches between a rule's two memberships,
// or max() between two rules). So the other nodes are spread by the
// interpolation error itself (equidistribution), and the table holds values
// fitted to minimise the worst bilinear error instead of the surface's
// samples (a minimax fit: on a convex stretch it halves the error).

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "fis/engine.h"
#include "fis/variable.h"

namespace stepfis::cexport {

enum class LutSpacing : unsigned char {
  Uniform,   // evenly spaced nodes (the cell is found by one multiply), sampled values
  Vertices,  // a node on every term vertex, the rest spread by the error, fitted values (gridNodes, fittedValues)
};

[[nodiscard]] std::string_view toString(LutSpacing spacing) noexcept;
[[nodiscard]] std::optional<LutSpacing> parseLutSpacing(std::string_view text) noexcept;

// The distinct vertices of the variable's terms strictly inside (min, max)
// (triangle a, b, c; trapezoid a..d), ascending, plus min and max. Vertices
// closer together than 1e-6 of the range count as one. Empty if the variable
// has a gaussian term (no vertices: such an axis is spaced uniformly).
[[nodiscard]] std::vector<double> termVertices(const fis::Variable& v);

// `samples` ascending nodes from v.min to v.max (both exact). Vertices: every
// vertex of termVertices(), then each remaining node goes, one at a time, to
// the interval whose sub-spacing is widest (lowest index on ties), which
// minimises the widest cell. Throws ExportError if there are more vertices
// than samples.
[[nodiscard]] std::vector<double> axisNodes(const fis::Variable& v, int samples, LutSpacing spacing);

struct GridNodes {
  std::vector<double> frequency;  // Hz, ascending, from min to max
  std::vector<double> strength;   // g
};

// The nodes of a rows x cols table. Uniform: evenly spaced. Vertices: the
// terms' vertices (termVertices(); an axis with a gaussian term is spaced
// evenly) and, between them, nodes placed by equidistribution: starting from
// axisNodes(), the bilinear error of the sampled surface is measured on a
// fixed reference grid (up to 513 points a side, vertices included), and each
// axis is re-spaced so that every cell gets an equal share of the integral of
// sqrt(error) / width, a vertex interval getting as many cells as its share
// (kLutPlacementRounds rounds, damped; the round with the smallest worst error
// wins). Deterministic. Throws ExportError if there are more vertices than samples.
[[nodiscard]] GridNodes gridNodes(const fis::Engine& engine, int rows, int cols, LutSpacing spacing);
inline constexpr int kLutPlacementRounds = 24;

// Tables of up to this many nodes hold fitted values (fittedValues); larger
// ones, whose cells are small enough anyway, hold the surface's samples (the
// fit's cost grows with nodes x bandwidth).
inline constexpr int kMaxFittedNodes = 65 * 65;
[[nodiscard]] constexpr bool holdsFittedValues(LutSpacing spacing, int rows, int cols) noexcept {
  return spacing == LutSpacing::Vertices && rows * cols <= kMaxFittedNodes;
}

// Table values (row-major, frequency x strength) for bilinear interpolation on
// the given nodes that minimise the worst |interpolant - engine| over every
// cell cut into kLutFitParts x kLutFitParts parts: Lawson's iteratively
// reweighted least squares (kLutFitRounds rounds), started from the samples;
// the round with the smallest worst error wins. They are not the engine's
// output at the nodes. Deterministic.
[[nodiscard]] std::vector<double> fittedValues(const fis::Engine& engine, const std::vector<double>& frequencies,
                                               const std::vector<double>& strengths);
inline constexpr int kLutFitParts = 8;
inline constexpr int kLutFitRounds = 30;

// The fit itself, on any points: node values (row-major) of the bilinear
// interpolant on the grid `frequencies` x `strengths` that minimise
// max |interpolant(pf[k], ps[k]) - pz[k]|, starting from `start`, and the
// worst error they reach on the points.
struct MinimaxFit {
  std::vector<double> values;
  double worstError = 0.0;
};
[[nodiscard]] MinimaxFit minimaxBilinear(std::span<const double> frequencies, std::span<const double> strengths,
                                         std::span<const double> pf, std::span<const double> ps,
                                         std::span<const double> pz, std::span<const double> start, int rounds);

// The bilinear interpolant of `values` (row-major) on the grid at (f, s),
// both within the grid; in double, as the fit and the placement see it.
[[nodiscard]] double bilinearAt(std::span<const double> frequencies, std::span<const double> strengths,
                                std::span<const double> values, double f, double s) noexcept;

}  // namespace stepfis::cexport
