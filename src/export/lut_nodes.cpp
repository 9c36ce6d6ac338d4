#include "export/lut_nodes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "export/export_error.h"
#include "fis/evaluator.h"

namespace stepfis::cexport {

std::string_view toString(LutSpacing spacing) noexcept {
  switch (spacing) {
    case LutSpacing::Uniform: return "uniform";
    case LutSpacing::Vertices: return "vertices";
  }
  return "unknown";
}

std::optional<LutSpacing> parseLutSpacing(std::string_view text) noexcept {
  for (LutSpacing s : {LutSpacing::Uniform, LutSpacing::Vertices})
    if (text == toString(s)) return s;
  return std::nullopt;
}

std::vector<double> termVertices(const fis::Variable& v) {
  std::vector<double> inside;
  for (const fis::Term& t : v.terms) {
    if (!t.isPiecewiseLinear()) return {};
    for (int k = 0; k < t.parameterCount(); ++k) {
      const double x = t.params[static_cast<std::size_t>(k)];
      if (x > v.min && x < v.max) inside.push_back(x);
    }
  }
  std::sort(inside.begin(), inside.end());
  const double tolerance = 1e-6 * (v.max - v.min);
  std::vector<double> out{v.min};
  for (double x : inside)
    if (x - out.back() > tolerance) out.push_back(x);
  if (v.max - out.back() <= tolerance) out.pop_back();
  out.push_back(v.max);
  return out;
}

std::vector<double> axisNodes(const fis::Variable& v, int samples, LutSpacing spacing) {
  std::vector<double> anchors = spacing == LutSpacing::Vertices ? termVertices(v) : std::vector<double>{};
  if (anchors.empty()) anchors = {v.min, v.max};
  const int intervals = static_cast<int>(anchors.size()) - 1;
  if (intervals + 1 > samples)
    throw ExportError("--lut: input '" + v.name + "' has " + std::to_string(intervals + 1) +
                      " distinct term vertices (range ends included), more than the " + std::to_string(samples) +
                      " samples asked for; ask for at least that many or use --lut-spacing uniform");
  // parts[i]: cells interval i is cut into. Each extra node goes where the
  // widest cell is, so the widest cell ends as narrow as it can.
  std::vector<int> parts(static_cast<std::size_t>(intervals), 1);
  for (int extra = samples - (intervals + 1); extra > 0; --extra) {
    std::size_t widest = 0;
    double widestCell = -1.0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const double cell = (anchors[i + 1] - anchors[i]) / parts[i];
      if (cell > widestCell) {
        widestCell = cell;
        widest = i;
      }
    }
    ++parts[widest];
  }
  std::vector<double> nodes;
  nodes.reserve(static_cast<std::size_t>(samples));
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (int k = 0; k < parts[i]; ++k) nodes.push_back(anchors[i] + (anchors[i + 1] - anchors[i]) * k / parts[i]);
  nodes.push_back(v.max);
  return nodes;
}

}  // namespace stepfis::cexport

namespace stepfis::cexport {

namespace {

using Axis = std::vector<double>;

// The cell of x: the largest i <= nodes.size() - 2 with nodes[i] <= x.
std::size_t cellOf(std::span<const double> nodes, double x) noexcept {
  const auto it = std::upper_bound(nodes.begin() + 1, nodes.end() - 1, x);
  return static_cast<std::size_t>(it - nodes.begin()) - 1;
}

// One point's place in the grid: the cell and the four bilinear weights of
// its corners (00, 01 = next strength, 10 = next frequency, 11).
struct Stencil {
  std::size_t corner = 0;  // row-major index of corner 00
  double w[4] = {0.0, 0.0, 0.0, 0.0};
};

Stencil stencilAt(std::span<const double> fn, std::span<const double> sn, double f, double s) noexcept {
  const std::size_t i = cellOf(fn, f);
  const std::size_t j = cellOf(sn, s);
  const double u = (f - fn[i]) / (fn[i + 1] - fn[i]);
  const double v = (s - sn[j]) / (sn[j + 1] - sn[j]);
  Stencil st;
  st.corner = i * sn.size() + j;
  st.w[0] = (1.0 - u) * (1.0 - v);
  st.w[1] = (1.0 - u) * v;
  st.w[2] = u * (1.0 - v);
  st.w[3] = u * v;
  return st;
}

std::size_t cornerIndex(const Stencil& st, int c, std::size_t cols) noexcept {
  return st.corner + (c >= 2 ? cols : 0) + static_cast<std::size_t>(c & 1);
}

double apply(const Stencil& st, std::span<const double> values, std::size_t cols) noexcept {
  double p = 0.0;
  for (int c = 0; c < 4; ++c) p += st.w[c] * values[cornerIndex(st, c, cols)];
  return p;
}

// Each cell cut into `parts` equal parts.
Axis subdivided(std::span<const double> nodes, int parts) {
  Axis x;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
    for (int k = 0; k < parts; ++k) x.push_back(nodes[i] + (nodes[i + 1] - nodes[i]) * k / parts);
  x.push_back(nodes.back());
  return x;
}

// Fixed reference points of one axis for the placement: evenly spaced, about
// 8 per cell of the final grid (257 .. 513), plus the vertices.
Axis referenceAxis(const fis::Variable& v, const Axis& vertices, int samples) {
  const int even = std::min(513, std::max(257, 8 * (samples - 1) + 1));
  Axis x = vertices;
  const double tolerance = 1e-6 * (v.max - v.min);
  for (int k = 0; k < even; ++k) {
    const double p = v.min + (v.max - v.min) * k / (even - 1);
    const auto near = std::lower_bound(vertices.begin(), vertices.end(), p - tolerance);
    if (near == vertices.end() || *near - p > tolerance) x.push_back(p);
  }
  std::sort(x.begin(), x.end());
  return x;
}

// New nodes for one axis from the worst error of each current cell: the
// density rho = sqrt(error) / width (constant per cell; the error of a
// curved stretch falls like width^2, so equal shares of its integral give
// equal errors) is equidistributed, the anchors (vertices) staying nodes and
// each anchor interval getting cells in proportion to its share (largest
// share per cell first), then mixed with the old nodes (damping).
Axis equidistributed(const Axis& nodes, const std::vector<double>& cellError, const Axis& anchors) {
  constexpr double kDamping = 0.3;  // weight of the old nodes
  const std::size_t n = nodes.size();
  std::vector<double> rho(n - 1);
  double least = 0.0;
  for (double e : cellError) least = std::max(least, e);
  least = std::max(least * 1e-3, 1e-9);  // cells with (nearly) no error still get some nodes
  for (std::size_t i = 0; i + 1 < n; ++i) rho[i] = std::sqrt(std::max(cellError[i], least)) / (nodes[i + 1] - nodes[i]);
  std::vector<double> cumulative(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) cumulative[i + 1] = cumulative[i] + rho[i] * (nodes[i + 1] - nodes[i]);
  const auto massAt = [&](double x) {
    const std::size_t i = cellOf(nodes, x);
    return cumulative[i] + rho[i] * (x - nodes[i]);
  };
  const auto positionOf = [&](double mass) {
    const auto it = std::upper_bound(cumulative.begin() + 1, cumulative.end() - 1, mass);
    const auto i = static_cast<std::size_t>(it - cumulative.begin()) - 1;
    return nodes[i] + (mass - cumulative[i]) / rho[i];
  };
  const std::size_t intervals = anchors.size() - 1;
  std::vector<double> share(intervals);
  for (std::size_t a = 0; a < intervals; ++a) share[a] = massAt(anchors[a + 1]) - massAt(anchors[a]);
  std::vector<int> parts(intervals, 1);
  for (std::size_t used = intervals; used + 1 < n; ++used) {
    std::size_t best = 0;
    for (std::size_t a = 1; a < intervals; ++a)
      if (share[a] / parts[a] > share[best] / parts[best]) best = a;
    ++parts[best];
  }
  Axis out;
  for (std::size_t a = 0; a < intervals; ++a) {
    const double m0 = massAt(anchors[a]);
    const double m1 = massAt(anchors[a + 1]);
    out.push_back(anchors[a]);
    for (int k = 1; k < parts[a]; ++k) out.push_back(positionOf(m0 + (m1 - m0) * k / parts[a]));
  }
  out.push_back(anchors.back());
  // Damping: where an interval keeps its number of cells, mix with the old
  // nodes (an interval that gains or loses cells takes the new ones as they are).
  std::size_t k = 0;
  for (std::size_t a = 0; a < intervals; ++a) {
    const auto first = std::lower_bound(nodes.begin(), nodes.end(), anchors[a]);
    const auto last = std::lower_bound(nodes.begin(), nodes.end(), anchors[a + 1]);
    if (last - first == parts[a])
      for (int q = 1; q < parts[a]; ++q)
        out[k + static_cast<std::size_t>(q)] =
            (1.0 - kDamping) * out[k + static_cast<std::size_t>(q)] + kDamping * *(first + q);
    k += static_cast<std::size_t>(parts[a]);
  }
  return out;
}

std::vector<double> sampled(fis::Evaluator& evaluator, const Axis& fn, const Axis& sn) {
  std::vector<double> z;
  z.reserve(fn.size() * sn.size());
  for (double x : fn)
    for (double y : sn) z.push_back(evaluator.stepLength(x, y));
  return z;
}

}  // namespace

double bilinearAt(std::span<const double> frequencies, std::span<const double> strengths,
                  std::span<const double> values, double f, double s) noexcept {
  return apply(stencilAt(frequencies, strengths, f, s), values, strengths.size());
}

GridNodes gridNodes(const fis::Engine& engine, int rows, int cols, LutSpacing spacing) {
  const fis::Variable& f = engine.inputs.at(0);
  const fis::Variable& s = engine.inputs.at(1);
  GridNodes best{axisNodes(f, rows, spacing), axisNodes(s, cols, spacing)};
  if (spacing == LutSpacing::Uniform) return best;
  const Axis fVertices = termVertices(f);
  const Axis sVertices = termVertices(s);
  // A gaussian axis has no vertices: it stays evenly spaced (axisNodes did that).
  const bool moveF = !fVertices.empty() && rows > static_cast<int>(fVertices.size());
  const bool moveS = !sVertices.empty() && cols > static_cast<int>(sVertices.size());
  if (!moveF && !moveS) return best;
  const Axis fRef = referenceAxis(f, fVertices.empty() ? Axis{f.min, f.max} : fVertices, rows);
  const Axis sRef = referenceAxis(s, sVertices.empty() ? Axis{s.min, s.max} : sVertices, cols);
  fis::Evaluator evaluator(engine);
  const std::vector<double> zRef = sampled(evaluator, fRef, sRef);
  GridNodes g = best;
  double bestError = INFINITY;
  for (int round = 0; round < kLutPlacementRounds; ++round) {
    const std::vector<double> z = sampled(evaluator, g.frequency, g.strength);
    std::vector<double> fError(g.frequency.size() - 1, 0.0);
    std::vector<double> sError(g.strength.size() - 1, 0.0);
    double worst = 0.0;
    std::vector<std::size_t> sCell(sRef.size());
    for (std::size_t q = 0; q < sRef.size(); ++q) sCell[q] = cellOf(g.strength, sRef[q]);
    for (std::size_t p = 0; p < fRef.size(); ++p) {
      const std::size_t i = cellOf(g.frequency, fRef[p]);
      for (std::size_t q = 0; q < sRef.size(); ++q) {
        const double e = std::fabs(bilinearAt(g.frequency, g.strength, z, fRef[p], sRef[q]) - zRef[p * sRef.size() + q]);
        fError[i] = std::max(fError[i], e);
        sError[sCell[q]] = std::max(sError[sCell[q]], e);
        worst = std::max(worst, e);
      }
    }
    if (worst < bestError) {
      bestError = worst;
      best = g;
    }
    if (moveF) g.frequency = equidistributed(g.frequency, fError, fVertices);
    if (moveS) g.strength = equidistributed(g.strength, sError, sVertices);
  }
  return best;
}

namespace {

// The weighted least-squares normal equations of the bilinear fit: per node
// the 3x3 stencil of its neighbours (offset (di, dj) in {-1, 0, 1}^2 -> 0..8)
// into `normal` (n x 9), and the right-hand side.
void accumulateNormalEquations(const std::vector<Stencil>& stencils, const std::vector<double>& weight,
                               std::span<const double> pz, std::size_t cols, std::vector<double>& normal,
                               Eigen::VectorXd& rhs) {
  std::fill(normal.begin(), normal.end(), 0.0);
  rhs.setZero();
  for (std::size_t k = 0; k < stencils.size(); ++k) {
    const Stencil& st = stencils[k];
    for (int a = 0; a < 4; ++a) {
      const std::size_t ia = cornerIndex(st, a, cols);
      rhs[static_cast<Eigen::Index>(ia)] += weight[k] * st.w[a] * pz[k];
      for (int b = 0; b < 4; ++b) {
        // offset of corner b from corner a: (di, dj) in {-1, 0, 1}^2 -> 0..8
        const int di = (b >> 1) - (a >> 1);
        const int dj = (b & 1) - (a & 1);
        normal[ia * 9 + static_cast<std::size_t>((di + 1) * 3 + dj + 1)] += weight[k] * st.w[a] * st.w[b];
      }
    }
  }
}

// The dense per-node stencils as a sparse matrix, the diagonal nudged by
// 1e-12 of its largest entry (so it stays definite).
Eigen::SparseMatrix<double> normalMatrixOf(const std::vector<double>& normal, Eigen::Index n, std::size_t cols,
                                           std::vector<Eigen::Triplet<double>>& triplets) {
  triplets.clear();
  double diagonal = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) diagonal = std::max(diagonal, normal[static_cast<std::size_t>(i) * 9 + 4]);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto row = static_cast<std::size_t>(i) / cols;
    const auto col = static_cast<std::size_t>(i) % cols;
    for (int o = 0; o < 9; ++o) {
      const double a = normal[static_cast<std::size_t>(i) * 9 + static_cast<std::size_t>(o)];
      const int di = o / 3 - 1;
      const int dj = o % 3 - 1;
      // Every neighbour inside the grid, zero or not: the pattern stays the same each round.
      if ((di < 0 && row == 0) || (dj < 0 && col == 0) || (dj > 0 && col + 1 == cols)) continue;
      const auto j = static_cast<Eigen::Index>(static_cast<std::ptrdiff_t>(i) + di * static_cast<std::ptrdiff_t>(cols) + dj);
      if (j >= n) continue;
      triplets.emplace_back(i, j, o == 4 ? a + 1e-12 * diagonal : a);
    }
  }
  Eigen::SparseMatrix<double> normalMatrix(n, n);
  normalMatrix.setFromTriplets(triplets.begin(), triplets.end());
  return normalMatrix;
}

// Lawson's update: each weight times its point's error, normalised, floored
// at 1e-7 of the largest. False when every error is 0 (an exact fit).
bool reweight(std::vector<double>& weight, const std::vector<double>& errors) {
  const std::size_t m = weight.size();
  double sum = 0.0;
  for (std::size_t k = 0; k < m; ++k) sum += weight[k] *= errors[k];
  if (!(sum > 0.0)) return false;
  double top = 0.0;
  for (std::size_t k = 0; k < m; ++k) top = std::max(top, weight[k] /= sum);
  for (std::size_t k = 0; k < m; ++k) weight[k] = std::max(weight[k], 1e-7 * top);
  return true;
}

}  // namespace

MinimaxFit minimaxBilinear(std::span<const double> frequencies, std::span<const double> strengths,
                           std::span<const double> pf, std::span<const double> ps, std::span<const double> pz,
                           std::span<const double> start, int rounds) {
  const std::size_t cols = strengths.size();
  const auto n = static_cast<Eigen::Index>(frequencies.size() * cols);
  const std::size_t m = pz.size();
  std::vector<Stencil> stencils(m);
  for (std::size_t k = 0; k < m; ++k) stencils[k] = stencilAt(frequencies, strengths, pf[k], ps[k]);
  const auto maxError = [&](std::span<const double> values, std::vector<double>* errors) {
    double mx = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      const double e = std::fabs(apply(stencils[k], values, cols) - pz[k]);
      if (errors != nullptr) (*errors)[k] = e;
      mx = std::max(mx, e);
    }
    return mx;
  };
  std::vector<double> errors(m);
  MinimaxFit best{{start.begin(), start.end()}, 0.0};
  best.worstError = maxError(best.values, &errors);
  // Lawson: weighted least squares, each point's weight multiplied by its
  // error after every round; it converges to the minimax solution. Weights
  // are floored so that no node loses all its points (the normal matrix
  // stays definite).
  std::vector<double> weight(m, 1.0);
  // The normal matrix has the 3x3 stencil of the grid: accumulate it densely
  // per node and offset, then hand it to a sparse Cholesky.
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  Eigen::VectorXd rhs(n);
  std::vector<double> normal(static_cast<std::size_t>(n) * 9);
  for (int round = 0; round < rounds; ++round) {
    accumulateNormalEquations(stencils, weight, pz, cols, normal, rhs);
    const Eigen::SparseMatrix<double> normalMatrix = normalMatrixOf(normal, n, cols, triplets);
    if (!analysed) {
      solver.analyzePattern(normalMatrix);
      analysed = true;
    }
    solver.factorize(normalMatrix);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd x = solver.solve(rhs);
    std::vector<double> values(x.data(), x.data() + n);
    const double e = maxError(values, &errors);
    if (e < best.worstError) best = {std::move(values), e};
    if (!reweight(weight, errors)) break;  // exact fit
  }
  return best;
}

std::vector<double> fittedValues(const fis::Engine& engine, const std::vector<double>& frequencies,
                                 const std::vector<double>& strengths) {
  fis::Evaluator evaluator(engine);
  const Axis fx = subdivided(frequencies, kLutFitParts);
  const Axis sx = subdivided(strengths, kLutFitParts);
  std::vector<double> pf;
  std::vector<double> ps;
  pf.reserve(fx.size() * sx.size());
  ps.reserve(fx.size() * sx.size());
  for (double x : fx)
    for (double y : sx) {
      pf.push_back(x);
      ps.push_back(y);
    }
  const std::vector<double> pz = sampled(evaluator, fx, sx);
  return minimaxBilinear(frequencies, strengths, pf, ps, pz, sampled(evaluator, frequencies, strengths), kLutFitRounds)
      .values;
}

}  // namespace stepfis::cexport
