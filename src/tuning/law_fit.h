#pragma once
// The fuzzy model made to *be* a subject's step-length law (the anchor
// surface, tuning/anchor_surface.h) over the subject's operating region: the
// model's terms (and, with the rule search, its consequents) fitted by least
// squares to the law on a dense grid over the region the subject's steps
// occupy. It measures whether the Mamdani structure can follow the law at all,
// and it is the start of the staged tuning (TuneOptions::lawFirst).

#include <utility>
#include <vector>

#include "fis/engine.h"
#include "tuning/anchor_surface.h"
#include "tuning/objective.h"
#include "tuning/progress.h"
#include "tuning/trial_data.h"

namespace stepfis::tuning {

struct TuneOptions;

// Where a subject walks, in (frequency, u = g^kAnchorStrengthPower), the
// law's own axes: the convex hull of the steady steps, widened by `margin`
// times the box's size, clipped to the box of the steps' 2nd to 98th
// percentiles (also widened by `margin`). A person's steps form a band (fast
// steps are strong), so the box's corners are places nobody walks where the
// law leaves the output's range; the hull keeps the gaps between the design
// lengths, where the law is needed.
struct LawRegion : InputBox {  // the box, and the hull within it
  // The hull's corners counter-clockwise, in box coordinates (0..1 each way);
  // empty: the whole box.
  std::vector<std::pair<double, double>> hull;
  double margin = 0.0;  // in box coordinates

  [[nodiscard]] bool contains(double frequencyHz, double strengthG) const noexcept;
};

inline constexpr double kLawRegionMargin = 0.05;
inline constexpr int kLawGrid = 24;
// The fit's evaluation budget in the staged tuning (at least): 3000 left the
// copy 0.2 points further from the law's free-walk error (development people).
inline constexpr long kLawFitEvaluations = 10000;

// The region of the steps that have a target (or belong to a distance-only
// trial). Throws TrainingDataError with fewer than 2 such steps.
[[nodiscard]] LawRegion operatingRegion(const std::vector<TrialData>& trials, double margin = kLawRegionMargin);

// The points of an n x n grid over the box (frequency evenly, strength evenly
// in u) that lie in the region.
[[nodiscard]] std::vector<std::pair<double, double>> regionGrid(const LawRegion& region, int n);

// One trial whose steps are the grid points and whose per-step targets are
// the law there (every point weight 1 in J).
[[nodiscard]] TrialData lawTrial(const AnchorSurface& law, const std::vector<std::pair<double, double>>& grid);

struct LawFit {
  fis::Engine model;
  double rmsCm = 0.0;  // model - law over the grid
  double maxCm = 0.0;  // largest |model - law| on the grid
  int ruleChanges = 0;
  long evaluations = 0;
};

// |model - law| over a grid: RMS and max (cm).
[[nodiscard]] std::pair<double, double> lawDeparture(const fis::Engine& model, const AnchorSurface& law,
                                                     const std::vector<std::pair<double, double>>& grid);

// The start's terms (and consequents, when options.searchRules) fitted to the
// law on an n x n grid over `region`: the squared error alone (no pull,
// smoothness or anchor term), with options' map, algorithm, rule search,
// monotonicity, budget and ensemble (one run unless options.ensemble > 1).
[[nodiscard]] LawFit fitModelToLaw(const fis::Engine& start, const AnchorSurface& law, const LawRegion& region,
                                   const TuneOptions& options, ProgressSink& progress, int n = kLawGrid);

}  // namespace stepfis::tuning
