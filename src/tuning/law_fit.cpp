#include "tuning/law_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "fis/evaluator.h"
#include "tuning/objective.h"
#include "tuning/tuner.h"

namespace stepfis::tuning {

namespace {

using Point = std::pair<double, double>;

double cross(const Point& o, const Point& a, const Point& b) noexcept {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}

// Andrew's monotone chain: the convex hull, counter-clockwise.
std::vector<Point> convexHull(std::vector<Point> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Point> h(2 * p.size());
  std::size_t k = 0;
  for (const Point& q : p) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0.0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double segmentDistance(const Point& p, const Point& a, const Point& b) noexcept {
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(((p.first - a.first) * dx + (p.second - a.second) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.first - a.first - t * dx, p.second - a.second - t * dy);
}

// The trials with the targets of gait initiation and termination steps
// removed: those steps are weak and slow for their length and stretch the
// region far below the steady steps, where the law goes negative.
std::vector<TrialData> steadySteps(const std::vector<TrialData>& trials) {
  ObjectiveOptions counting;
  counting.transientWeight = 0.0;
  std::vector<TrialData> steady = trials;
  for (TrialData& t : steady)
    for (std::size_t i = 0; i < t.targetCm.size(); ++i)
      if (stepWeight(i, t.targetCm.size(), counting) == 0.0) t.targetCm[i] = NAN;
  return steady;
}

}  // namespace

bool LawRegion::contains(double frequencyHz, double strengthG) const noexcept {
  const double p = kAnchorStrengthPower;
  const double u0 = std::pow(strengthLoG, p), u1 = std::pow(strengthHiG, p);
  const Point q{(frequencyHz - frequencyLoHz) / (frequencyHiHz - frequencyLoHz), (std::pow(strengthG, p) - u0) / (u1 - u0)};
  if (q.first < -1e-9 || q.first > 1.0 + 1e-9 || q.second < -1e-9 || q.second > 1.0 + 1e-9) return false;
  if (hull.size() < 3) return true;
  bool inside = true;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point& a = hull[i];
    const Point& b = hull[(i + 1) % hull.size()];
    if (cross(a, b, q) < 0.0) inside = false;
    nearest = std::min(nearest, segmentDistance(q, a, b));
  }
  return inside || nearest <= margin + 1e-12;
}

LawRegion operatingRegion(const std::vector<TrialData>& trials, double margin) {
  const std::vector<TrialData> steady = steadySteps(trials);
  // The smoothness grid's corners are the steps' 2nd and 98th percentiles.
  const auto corners = Objective::inputGrid(steady, 3, kAnchorStrengthPower);
  if (corners.empty()) throw TrainingDataError("fewer than 2 steady steps with a target: no operating region");
  const double p = kAnchorStrengthPower;
  const double f0 = corners.front().first, f1 = corners.back().first;
  const double u0 = std::pow(corners.front().second, p), u1 = std::pow(corners.back().second, p);
  const double df = margin * (f1 - f0), du = margin * (u1 - u0);
  LawRegion r;
  r.frequencyLoHz = std::max(f0 - df, 0.5 * f0);
  r.frequencyHiHz = f1 + df;
  r.strengthLoG = std::pow(std::max(u0 - du, 0.5 * u0), 1.0 / p);
  r.strengthHiG = std::pow(u1 + du, 1.0 / p);
  if (!(r.frequencyHiHz > r.frequencyLoHz && r.strengthHiG > r.strengthLoG)) return r;
  std::vector<Point> inBox;
  const double bu0 = std::pow(r.strengthLoG, p), bu1 = std::pow(r.strengthHiG, p);
  for (const TrialData& t : steady)
    for (std::size_t i = 0; i < t.steps.size() && i < t.targetCm.size(); ++i)
      if (!std::isnan(t.targetCm[i]) && t.steps[i].strengthG > 0.0)
        inBox.emplace_back((t.steps[i].frequencyHz - r.frequencyLoHz) / (r.frequencyHiHz - r.frequencyLoHz),
                           (std::pow(t.steps[i].strengthG, p) - bu0) / (bu1 - bu0));
  r.hull = convexHull(std::move(inBox));
  r.margin = margin;
  return r;
}

std::vector<std::pair<double, double>> regionGrid(const LawRegion& region, int n) {
  const double p = kAnchorStrengthPower;
  const double u0 = std::pow(region.strengthLoG, p), u1 = std::pow(region.strengthHiG, p);
  std::vector<std::pair<double, double>> grid;
  if (n < 2) return grid;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double s = static_cast<double>(i) / (n - 1), t = static_cast<double>(j) / (n - 1);
      const double f = region.frequencyLoHz + (region.frequencyHiHz - region.frequencyLoHz) * s;
      const double g = std::pow(u0 + (u1 - u0) * t, 1.0 / p);
      if (region.contains(f, g)) grid.emplace_back(f, g);
    }
  return grid;
}

TrialData lawTrial(const AnchorSurface& law, const std::vector<std::pair<double, double>>& grid) {
  TrialData t;
  t.name = "subject law";
  t.truth = TruthKind::TrueSteps;
  for (const auto& [f, g] : grid) {
    signal::StepFeatures s;
    s.frequencyHz = f;
    s.strengthG = g;
    t.steps.push_back(s);
    t.targetCm.push_back(law.lengthCm(f, g));
  }
  t.matchedSteps = t.stepCount();
  return t;
}

std::pair<double, double> lawDeparture(const fis::Engine& model, const AnchorSurface& law,
                                       const std::vector<std::pair<double, double>>& grid) {
  fis::Evaluator ev(model);
  double sum = 0.0, worst = 0.0;
  for (const auto& [f, g] : grid) {
    const double d = ev.stepLength(f, g) - law.lengthCm(f, g);
    sum += d * d;
    worst = std::max(worst, std::abs(d));
  }
  return {grid.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(grid.size())), worst};
}

LawFit fitModelToLaw(const fis::Engine& start, const AnchorSurface& law, const LawRegion& region, const TuneOptions& options,
                     ProgressSink& progress, int n) {
  const auto grid = regionGrid(region, n);
  TuneOptions fit = options;
  fit.objective = ObjectiveOptions{};  // the squared error alone, every grid point alike
  fit.objective.threads = options.objective.threads;
  fit.starts = 1;
  fit.fitScales = fit.scalesOnly = false;
  fit.pullCandidates.clear();
  fit.lawFirst = fit.lawOnly = false;
  fit.gridOverModel = false;  // the law's grid is the region
  const TuneResult r = tune(start, {lawTrial(law, grid)}, fit, progress);
  LawFit out{r.model, 0.0, 0.0, r.ruleChanges, r.evaluations};
  std::tie(out.rmsCm, out.maxCm) = lawDeparture(r.model, law, grid);
  return out;
}

}  // namespace stepfis::tuning
