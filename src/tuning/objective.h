#pragma once
// What the tuner minimises over a subject's trials:
//
//   J = ( sum over steps with a per-step target   w_i rho(L_est - L_target)
//       + sum over distance-only trials  N * rho((sum L_est - D_ref) / N) )
//       / (sum of the weights)
//     + pull * mean over parameters ((x - x0) / (ub - lb))^2
//
// in cm^2, w_i = 1 except for gait initiation / termination steps
// (ObjectiveOptions::transientWeight). rho is the square, or Huber's loss (quadratic within +-delta,
// linear beyond, scaled to match r^2 inside) so that a few gait-initiation
// steps do not dominate. A distance-only trial counts as N steps whose mean
// error is the trial's; the pull keeps the model near its start when the data
// say little.

#include <optional>
#include <span>
#include <vector>

#include "fis/engine.h"
#include "tuning/anchor_surface.h"
#include "tuning/step_predictor.h"
#include "tuning/trial_data.h"

namespace stepfis::tuning {

// A rectangle of the inputs (frequency in Hz, strength in g).
struct InputBox {
  double frequencyLoHz = 0.0;
  double frequencyHiHz = 0.0;
  double strengthLoG = 0.0;
  double strengthHiG = 0.0;
};

// The model's input ranges (its frequency and strength variables' min and max).
[[nodiscard]] InputBox inputBoxOf(const fis::Engine& model);

struct ObjectiveOptions {
  std::optional<double> huberDeltaCm;  // robust loss; none: squared error
  double pullWeight = 0.0;             // weight of the L2 pull towards the start (cm^2 per unit)
  int threads = 2;
  // Gait initiation and termination: the first `initiationSteps` and the last
  // `terminationSteps` detected steps of every trial with per-step targets
  // count with this weight (1: like any step). A walk from standing starts
  // with a weight shift and a short, weak first step and ends with a slow
  // closing step; their (frequency, strength) fall among the steady steps of
  // other step lengths, which two inputs cannot tell apart. In 20-step design
  // walks they are a quarter of the steps and bias the steady state that long
  // walks consist of (docs/tuning.md).
  double transientWeight = 1.0;
  int initiationSteps = 2;
  int terminationSteps = 1;
  // Smoothness of the step-length surface: smoothnessWeight * the mean over a
  // smoothnessGrid x smoothnessGrid grid spanning the steps' inputs (2nd to
  // 98th percentile of frequency and strength) of the squared second
  // differences along each input (cm^2; 0: off). Strength is spaced
  // geometrically: step length grows about linearly with log strength
  // (30 / 60 / 90 cm at about 3.6 / 10 / 25 g on the demo subject), so the
  // surface's genuine bend is not penalised. Between the design walks'
  // cadences the data do not say how the surface bends; this prefers the
  // model that bends least there, so that walks between them are interpolated
  // the same way whatever path the optimiser took (and the same way is not
  // always right: between the 60 and 90 cm design walks the demo subject's
  // surface comes out ~4 cm high, docs/tuning.md).
  double smoothnessWeight = 0.0;
  int smoothnessGrid = 12;
  // How the smoothness grid spaces strength: 0 geometrically (evenly in
  // log g), p > 0 evenly in g^p. A surface linear along each grid axis has no
  // roughness, so this picks the shape the surface takes between the design
  // lengths, where no step holds it (docs/tuning.md, "Between the design lengths").
  double smoothnessStrengthPower = 0.0;
  // Pull of the surface towards the subject's anchor surface (tuning/
  // anchor_surface.h, fitted on the same steps and weights): anchorWeight *
  // the mean over the smoothness grid of the squared difference, each grid
  // point weighted by 1 - exp(-(d / anchorReachCells)^2), d its distance in
  // grid cells from the nearest step with a target: the anchor holds the
  // surface in the gaps between the walks, not where steps do (cm^2 per cm^2;
  // 0: off).
  double anchorWeight = 0.0;
  double anchorReachCells = 1.0;
  // The smoothness, anchor and ensemble grids span the tuning steps' inputs;
  // with a cover they span the smallest box holding both. A walk unlike every
  // tuning walk (a daily-life walk's slow, weak steps against short straight
  // walks) then lies on the grids, where the anchor and the smoothness hold the
  // surface, instead of where nothing does (docs/tuning.md, "Measured: mobgap-lab").
  std::optional<InputBox> gridCover;
};

// A step's weight in J: 1, or transientWeight for the first initiationSteps
// and the last terminationSteps of a trial's n targets.
[[nodiscard]] double stepWeight(std::size_t i, std::size_t n, const ObjectiveOptions& options) noexcept;

// The steps with their targets and weights as J sees them, for the anchor
// surface; and the subject's anchor surface fitted on them.
[[nodiscard]] std::vector<AnchorPoint> anchorPoints(const std::vector<TrialData>& trials, const ObjectiveOptions& options);
[[nodiscard]] std::optional<AnchorSurface> subjectAnchor(const std::vector<TrialData>& trials, const ObjectiveOptions& options);

// rho(r): r^2, or Huber's with the given delta (2*delta*|r| - delta^2 beyond it).
[[nodiscard]] double robustLoss(double residual, const std::optional<double>& huberDelta) noexcept;

class Objective {
 public:
  // Throws TrainingDataError when the trials give nothing to fit.
  Objective(const std::vector<TrialData>& trials, ObjectiveOptions options);

  // The data term of J for a valid candidate model.
  [[nodiscard]] double dataLoss(const fis::Engine& candidate);
  // The pull term for a parameter vector.
  [[nodiscard]] double pull(std::span<const double> x, std::span<const double> x0, std::span<const double> lower,
                            std::span<const double> upper) const noexcept;
  [[nodiscard]] long evaluations() const noexcept { return evaluations_; }
  [[nodiscard]] const ObjectiveOptions& options() const noexcept { return options_; }
  [[nodiscard]] std::size_t stepCount() const noexcept { return stepCount_; }

  // The (frequency, strength) points J evaluates the model at: every step of
  // the trials, then, with smoothnessWeight or anchorWeight > 0, the smoothness grid.
  [[nodiscard]] static std::vector<std::pair<double, double>> gather(const std::vector<TrialData>& trials,
                                                                     const ObjectiveOptions& options);
  // An n x n grid over the inputs of the steps with a target (or of
  // distance-only trials): frequency linearly, strength geometrically, each
  // from its 2nd to its 98th percentile; row-major, frequency fastest. Empty
  // with fewer than 2 such steps. Throws TrainingDataError unless 3 <= n <= 200.
  // The smoothness term's grid, and the ensemble's fit (TuneOptions::ensemble).
  // strengthPower > 0: strength evenly in g^strengthPower instead. With a
  // cover, the grid spans the smallest box holding the percentiles' and it.
  [[nodiscard]] static std::vector<std::pair<double, double>> inputGrid(const std::vector<TrialData>& trials, int n,
                                                                        double strengthPower = 0.0,
                                                                        const std::optional<InputBox>& cover = std::nullopt);

 private:
  struct DistanceTrial {
    std::size_t begin;
    std::size_t end;
    double referenceCm;
  };
  [[nodiscard]] double roughness(std::span<const double> grid) const noexcept;
  [[nodiscard]] double anchorDeparture(std::span<const double> grid) const noexcept;
  void fitAnchor(const std::vector<TrialData>& trials);

  ObjectiveOptions options_;
  StepPredictor predictor_;
  std::vector<double> target_;  // per step (all trials, concatenated); NaN: none
  std::vector<double> weight_;  // per step: 1, or transientWeight for initiation / termination steps
  std::vector<DistanceTrial> distanceTrials_;
  std::vector<double> anchor_;       // the anchor surface at the grid points; empty: no anchor term
  std::vector<double> anchorShare_;  // per grid point: how far it is from the steps, 0..1
  std::size_t stepCount_ = 0;
  double terms_ = 0.0;
  long evaluations_ = 0;
};

}  // namespace stepfis::tuning
