#include "tuning/objective.h"

#include "tuning/anchor_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stepfis::tuning {

double robustLoss(double r, const std::optional<double>& delta) noexcept {
  if (!delta) return r * r;
  const double a = std::abs(r);
  return a <= *delta ? r * r : 2.0 * *delta * a - *delta * *delta;
}

namespace {

// The p-quantile (0..1) of v (copied: nth_element reorders).
double quantile(std::vector<double> v, double p) {
  const auto k = static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

std::vector<std::pair<double, double>> Objective::gather(const std::vector<TrialData>& trials, const ObjectiveOptions& options) {
  std::vector<std::pair<double, double>> in;
  for (const TrialData& t : trials)
    for (const signal::StepFeatures& s : t.steps) in.emplace_back(s.frequencyHz, s.strengthG);
  if (options.smoothnessWeight > 0.0 || options.anchorWeight > 0.0) {
    const auto grid = inputGrid(trials, options.smoothnessGrid, options.smoothnessStrengthPower, options.gridCover);
    in.insert(in.end(), grid.begin(), grid.end());
  }
  return in;
}

InputBox inputBoxOf(const fis::Engine& model) {
  const fis::Variable& f = model.inputs.at(0);
  const fis::Variable& g = model.inputs.at(1);
  return {f.min, f.max, g.min, g.max};
}

std::vector<std::pair<double, double>> Objective::inputGrid(const std::vector<TrialData>& trials, int n, double strengthPower,
                                                            const std::optional<InputBox>& cover) {
  if (n < 3 || n > 200)  // checked before the grid is allocated
    throw TrainingDataError("the smoothness grid must have 3 to 200 points a side, got " + std::to_string(n));
  std::vector<double> f;
  std::vector<double> g;
  for (const TrialData& t : trials)
    for (std::size_t i = 0; i < t.steps.size(); ++i) {
      const bool hasTarget = i < t.targetCm.size() && !std::isnan(t.targetCm[i]);
      if (hasTarget || t.truth == TruthKind::DistanceOnly) {
        f.push_back(t.steps[i].frequencyHz);
        g.push_back(t.steps[i].strengthG);
      }
    }
  std::vector<std::pair<double, double>> grid;
  if (f.size() < 2) return grid;
  double f0 = quantile(f, 0.02), f1 = quantile(f, 0.98);
  double g0 = quantile(g, 0.02), g1 = quantile(g, 0.98);
  if (cover) {
    f0 = std::min(f0, cover->frequencyLoHz);
    f1 = std::max(f1, cover->frequencyHiHz);
    g0 = std::min(g0, cover->strengthLoG);
    g1 = std::max(g1, cover->strengthHiG);
  }
  g0 = std::max(g0, 1e-3 * g1);  // geometric spacing needs g0 > 0
  const auto strengthAt = [&](double t) {  // t in [0, 1]
    if (strengthPower <= 0.0) return g0 * std::pow(g1 / g0, t);
    const double u0 = std::pow(g0, strengthPower), u1 = std::pow(g1, strengthPower);
    return std::pow(u0 + (u1 - u0) * t, 1.0 / strengthPower);
  };
  grid.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      grid.emplace_back(f0 + (f1 - f0) * i / (n - 1), strengthAt(static_cast<double>(j) / (n - 1)));
  return grid;
}

double Objective::roughness(std::span<const double> grid) const noexcept {
  const int n = options_.smoothnessGrid;
  if (grid.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n)) return 0.0;
  const auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * n + i)]; };
  double sum = 0.0;
  int count = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 1; i + 1 < n; ++i, ++count) {
      const double d = at(i - 1, j) - 2.0 * at(i, j) + at(i + 1, j);
      sum += d * d;
    }
  for (int j = 1; j + 1 < n; ++j)
    for (int i = 0; i < n; ++i, ++count) {
      const double d = at(i, j - 1) - 2.0 * at(i, j) + at(i, j + 1);
      sum += d * d;
    }
  return count > 0 ? sum / count : 0.0;
}

double Objective::anchorDeparture(std::span<const double> grid) const noexcept {
  if (anchor_.empty() || grid.size() != anchor_.size()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) sum += anchorShare_[i] * (grid[i] - anchor_[i]) * (grid[i] - anchor_[i]);
  return sum / static_cast<double>(grid.size());
}

double stepWeight(std::size_t i, std::size_t n, const ObjectiveOptions& options) noexcept {
  const bool transient = i < static_cast<std::size_t>(options.initiationSteps) ||
                         i + static_cast<std::size_t>(options.terminationSteps) >= n;
  return transient ? options.transientWeight : 1.0;
}

std::vector<AnchorPoint> anchorPoints(const std::vector<TrialData>& trials, const ObjectiveOptions& options) {
  std::vector<AnchorPoint> points;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const TrialData& t = trials[k];
    const std::size_t n = std::min(t.targetCm.size(), t.steps.size());
    for (std::size_t i = 0; i < n; ++i)
      points.push_back({t.steps[i].frequencyHz, t.steps[i].strengthG, t.targetCm[i], stepWeight(i, t.targetCm.size(), options),
                        static_cast<int>(k)});
  }
  return points;
}

std::optional<AnchorSurface> subjectAnchor(const std::vector<TrialData>& trials, const ObjectiveOptions& options) {
  return fitAnchorSurface(anchorPoints(trials, options));
}

// The anchor surface's values at the grid points. Each grid point's share of
// the anchor term grows with its distance d (in grid cells) from the nearest
// step with a target, 1 - exp(-(d / anchorReachCells)^2): where steps hold
// the surface the data decide, in the gaps between them the anchor does.
void Objective::fitAnchor(const std::vector<TrialData>& trials) {
  const std::vector<AnchorPoint> points = anchorPoints(trials, options_);
  const auto anchor = fitAnchorSurface(points);
  const int n = options_.smoothnessGrid;
  const auto grid = inputGrid(trials, n, options_.smoothnessStrengthPower, options_.gridCover);
  if (!anchor || grid.empty()) return;
  const double power = options_.smoothnessStrengthPower;
  const auto axis = [power](double g) { return power > 0.0 ? std::pow(g, power) : std::log(g); };
  const double f0 = grid.front().first, f1 = grid[static_cast<std::size_t>(n - 1)].first;
  const double u0 = axis(grid.front().second), u1 = axis(grid.back().second);
  const double cellF = (f1 - f0) / (n - 1), cellU = (u1 - u0) / (n - 1);
  for (const auto& [f, g] : grid) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const AnchorPoint& p : points) {
      if (!std::isfinite(p.targetCm) || !(p.weight > 0.0) || !(p.strengthG > 0.0)) continue;
      const double di = cellF > 0.0 ? (p.frequencyHz - f) / cellF : 0.0;
      const double dj = cellU > 0.0 ? (axis(p.strengthG) - axis(g)) / cellU : 0.0;
      nearest = std::min(nearest, di * di + dj * dj);
    }
    anchor_.push_back(anchor->lengthCm(f, g));
    anchorShare_.push_back(1.0 - std::exp(-nearest / (options_.anchorReachCells * options_.anchorReachCells)));
  }
}

Objective::Objective(const std::vector<TrialData>& trials, ObjectiveOptions options)
    : options_(std::move(options)), predictor_(gather(trials, options_), options_.threads) {
  for (const TrialData& t : trials) stepCount_ += t.steps.size();
  if (!(options_.smoothnessWeight >= 0.0 && std::isfinite(options_.smoothnessWeight)))
    throw TrainingDataError("the smoothness weight must be >= 0, got " + std::to_string(options_.smoothnessWeight));
  if (options_.huberDeltaCm && !(*options_.huberDeltaCm > 0.0))
    throw TrainingDataError("the Huber delta must be > 0 cm, got " + std::to_string(*options_.huberDeltaCm));
  if (!(options_.transientWeight >= 0.0 && options_.transientWeight <= 1.0))
    throw TrainingDataError("the transient-step weight must be in [0, 1], got " + std::to_string(options_.transientWeight));
  if (options_.initiationSteps < 0 || options_.terminationSteps < 0)
    throw TrainingDataError("the numbers of initiation and termination steps must be >= 0");
  std::size_t at = 0;
  for (const TrialData& t : trials) {
    const auto n = t.targetCm.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = stepWeight(i, n, options_);
      target_.push_back(t.targetCm[i]);
      weight_.push_back(w);
      if (!std::isnan(t.targetCm[i])) terms_ += w;
    }
    if (t.truth == TruthKind::DistanceOnly && t.referenceDistanceM) {
      distanceTrials_.push_back({at, at + t.steps.size(), *t.referenceDistanceM * 100.0});
      terms_ += static_cast<double>(t.steps.size());
    }
    at += t.steps.size();
  }
  if (terms_ == 0.0)
    throw TrainingDataError("no trial has a step-length or distance reference to tune against (or every step with one has weight 0)");
  if (!(options_.anchorWeight >= 0.0 && std::isfinite(options_.anchorWeight)))
    throw TrainingDataError("the anchor weight must be >= 0, got " + std::to_string(options_.anchorWeight));
  if (options_.anchorWeight > 0.0) fitAnchor(trials);
}

double Objective::dataLoss(const fis::Engine& candidate) {
  ++evaluations_;
  const std::span<const double> all = predictor_.predict(candidate);
  const std::span<const double> pred = all.first(stepCount_);
  double sum = 0.0;
  for (std::size_t i = 0; i < pred.size(); ++i)
    if (!std::isnan(target_[i])) sum += weight_[i] * robustLoss(pred[i] - target_[i], options_.huberDeltaCm);
  for (const DistanceTrial& d : distanceTrials_) {
    double total = 0.0;
    for (std::size_t i = d.begin; i < d.end; ++i) total += pred[i];
    const auto n = static_cast<double>(d.end - d.begin);
    sum += n * robustLoss((total - d.referenceCm) / n, options_.huberDeltaCm);
  }
  const std::span<const double> grid = all.subspan(stepCount_);
  const double smooth = options_.smoothnessWeight > 0.0 ? options_.smoothnessWeight * roughness(grid) : 0.0;
  const double anchored = options_.anchorWeight > 0.0 ? options_.anchorWeight * anchorDeparture(grid) : 0.0;
  return sum / terms_ + smooth + anchored;
}

double Objective::pull(std::span<const double> x, std::span<const double> x0, std::span<const double> lower,
                       std::span<const double> upper) const noexcept {
  if (options_.pullWeight == 0.0 || x.empty()) return 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double z = (x[i] - x0[i]) / (upper[i] - lower[i]);
    s += z * z;
  }
  return options_.pullWeight * s / static_cast<double>(x.size());
}

}  // namespace stepfis::tuning
