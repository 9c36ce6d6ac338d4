#pragma once
// Per-subject tuning: NLopt over the term parameters (ParameterMap), and,
// optionally, a discrete search over the rule consequents, alternating.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fis/engine.h"
#include "tuning/objective.h"
#include "tuning/parameter_map.h"
#include "tuning/progress.h"
#include "tuning/trial_data.h"

namespace stepfis::tuning {


// How the pull's cross-validation (TuneOptions::pullCandidates) leaves walks
// out: one trial at a time, or one marker length's walks at a time (a free
// walk's steps lie between the design lengths: leaving a length out asks for
// that interpolation).
enum class PullFolds : unsigned char { Trials, Lengths };

// "trials" / "lengths": the option's words (CLI, study tools, reports).
[[nodiscard]] inline std::string_view pullFoldsName(PullFolds f) noexcept {
  return f == PullFolds::Lengths ? "lengths" : "trials";
}
[[nodiscard]] inline std::optional<PullFolds> parsePullFolds(std::string_view text) noexcept {
  if (text == "trials") return PullFolds::Trials;
  if (text == "lengths") return PullFolds::Lengths;
  return std::nullopt;
}

struct TuneOptions {
  std::string algorithm = "LN_BOBYQA";  // see availableAlgorithms()
  long maxEvaluations = 3000;           // objective evaluations in all (NLopt and rule search)
  double maxTimeS = 0.0;                // wall-clock limit for the whole tuning; 0: none
  double relativeTolerance = 1e-7;      // NLopt ftol_rel (and xtol_rel)
  unsigned seed = 1;                    // nlopt::srand, for the stochastic algorithms
  ParameterMapOptions map;
  ObjectiveOptions objective;
  bool searchRules = false;  // also search the rule table's consequents
  bool monotone = false;     // rule search: keep length non-decreasing in strength, non-increasing in frequency
  int rounds = 3;            // continuous / rule-search alternations when searchRules
  // Multi-start: the whole search (NLopt and rule rounds) is run `starts`
  // times, the first from the starting model, the others from it with every
  // parameter moved by up to +-startSpread of its box (uniform, seeded by
  // `seed`), and the lowest J wins. maxEvaluations and maxTimeS are per
  // start. The pull always pulls towards the starting model.
  int starts = 1;
  double startSpread = 0.1;
  // Ensemble: the whole search runs `ensemble` times, the first from the
  // starting model, the others from it with every parameter moved by up to
  // +-memberSpread of its box; the members' step-length surfaces are combined
  // (their median at the trials' steps and on a distillGrid x distillGrid grid
  // over them) and one model is fitted to that, from the member closest to it.
  // One run's figures move with rounding-level changes (docs/tuning.md,
  // "Ensemble"); the combined surface moves much less. maxEvaluations and
  // maxTimeS are per member and for the fit. Not combined with starts > 1.
  int ensemble = 1;
  double memberSpread = 0.01;
  int distillGrid = 16;
  // Each member's evaluation budget (0: maxEvaluations, as the fit's). Members
  // stopped early scatter less between the design lengths than members run to
  // the full budget, which end in many nearby optima (docs/tuning.md,
  // "Stability: what moves").
  long memberEvaluations = 0;
  // How the members' step lengths are combined at each point: their mean
  // with this fraction dropped from each end (tuning/trimmed_mean.h); 0.5 is
  // the median. Where the members' values fall in two groups, the median
  // jumps between them with the count on each side.
  double ensembleTrim = 0.5;
  // The fit to the members' surface runs from this many of the members
  // closest to it (in parallel, as the members), and the fit nearest the
  // surface is the result: one fit ends in one of many nearby optima.
  int fitStarts = 1;
  // Threads the starts or the ensemble's members run on (each member on one
  // thread, its objective then on one too); 0: one per hardware thread.
  // The members are independent and seeded by their index, so the result is
  // the same for any number (byte for byte in the model file).
  int workers = 0;
  // A departure from a prior (a population model as the start): first the
  // length and strength scales (tuning/scale_fit.h) are fitted and the search
  // starts from, and is pulled towards, the scaled prior. With scalesOnly the
  // scaled prior is the result (no term moves): for very few walks.
  bool fitScales = false;
  bool scalesOnly = false;
  // The pull chosen by cross-validation: when not empty, each candidate
  // weight is scored by leave-one-trial-out on the trials (each fold one
  // member, the same options otherwise; the left-out trial's data term of J),
  // and the lowest score's weight replaces objective.pullWeight.
  std::vector<double> pullCandidates;
  PullFolds pullFolds = PullFolds::Trials;
  // The grids (smoothness, anchor, ensemble) cover the starting model's input
  // ranges as well as the steps' (ObjectiveOptions::gridCover).
  bool gridOverModel = false;
  // Staged tuning from the subject's own law: the anchor surface
  // (tuning/anchor_surface.h) fitted on the trials, the start fitted to it
  // over the trials' operating region (tuning/law_fit.h), then the usual
  // search from that copy and pulled towards it (pullWeight, or the pull
  // chosen by pullCandidates: each fold makes its own law and copy from the
  // trials it keeps).
  // With lawOnly the copy is the result (stages 1 and 2): on development
  // people stage 3 took the free walks further from the law at any pull
  // (docs/tuning.md, "Can the fuzzy structure follow the law?").
  bool lawFirst = false;
  bool lawOnly = false;
};

struct TuneResult {
  fis::Engine model;               // passes fis::validate()
  std::vector<double> parameters;  // the map's vector for `model`
  std::vector<std::string> parameterNames;
  double startObjective = 0.0;     // J of the starting model (cm^2)
  double finalObjective = 0.0;
  long evaluations = 0;
  int ruleChanges = 0;             // cells whose consequent the rule search changed
  bool cancelled = false;          // stopped by the progress sink; `model` is the best so far
  std::string stopReason;          // NLopt's last reason, or "cancelled"
  double seconds = 0.0;
  double projectionError = 0.0;    // see ParameterMap::projectionError
  // With an ensemble: the RMS over the fit's points of the members' deviation
  // from their median (or trimmed mean, TuneOptions::ensembleTrim) (how much the runs disagree), and of the returned
  // model's deviation from it (how well one model holds it), cm.
  double ensembleSpreadCm = 0.0;
  double distillationErrorCm = 0.0;
  // With fitScales: the fitted length and strength scales (else 1).
  double lengthScale = 1.0;
  double strengthScale = 1.0;
  // With pullCandidates: the pull used and each candidate's CV score (cm^2).
  double pullWeight = 0.0;
  std::vector<double> pullScores;
  // With lawFirst: the RMS of the law's copy minus the law over the operating region (cm).
  double lawDepartureCm = 0.0;
};

// The one check of a TuneOptions (tune() calls it; the CLI and the workbench
// call it before starting, to report bad options at once). Throws
// std::invalid_argument naming the option (and its CLI flag).

// Throws std::invalid_argument for an invalid starting model, a model that is
// not a two-input table model when the rule search is on, an unknown
// algorithm, or bad options; TrainingDataError for unusable trials.
[[nodiscard]] TuneResult tune(const fis::Engine& start, const std::vector<TrialData>& trials, const TuneOptions& options,
                              ProgressSink& progress);

}  // namespace stepfis::tuning
