#pragma once
// Where a walk lies against the walks a model was tuned on.
//
// A model tuned on 30 / 60 / 90 cm design walks is held by their steps; a free
// walk of 67 cm steps lies between the 60 and 90 cm walks, where the surface is
// the model's interpolation and not the subject's data (on the simulated demo
// subject marker walks at the free walks' length and cadence are as far off
// as the free walks: docs/tuning.md, "Between the design lengths, measured
// with marker walks"). The tool says so instead of letting the figure pass as
// tuned: `stepfis steps`, `pdr`, `report` and the workbench call walkCoverage.
//
// The rule, from the tuning walks alone (nothing fitted on outcomes):
//  - tuning walks within kSameMarkerLengthTolerance of a length are one
//    design length; at a walk's cadence each length's walks give a strength,
//    linearly in ln g between its walks' cadences, for cadences within their
//    range widened by kCadenceMarginSpreads of their step-to-step sd;
//  - the walk is *on* a length when its median ln g lies within
//    kOnLengthSpreads of that length's step-to-step sd of ln g: most of its
//    steps then fall among steps the model was fitted to;
//  - else between the two lengths whose strengths bracket it, or below the
//    shortest / above the longest, or outside every length's cadence range.

#include <span>
#include <string>
#include <vector>

#include "fis/tuning_walk.h"
#include "signal/step_features.h"
#include "tuning/trial_data.h"

namespace stepfis::tuning {

inline constexpr double kOnLengthSpreads = 1.0;
inline constexpr double kCadenceMarginSpreads = 2.0;
// Fewer steady steps than this say too little about a walk's median.
inline constexpr int kMinCoverageSteps = 5;

// The tuning walks of a model: one per trial with per-step targets and at
// least kMinCoverageSteps steady steps (gait initiation and termination left
// out as ObjectiveOptions counts them), ordered by length.
[[nodiscard]] std::vector<fis::TuningWalk> summarizeTuningWalks(const std::vector<TrialData>& trials);

// The design lengths of a model's tuning walks (walks within
// kSameMarkerLengthTolerance are one length, its walks' mean), shortest first;
// and the same as words: "30, 60 and 90 cm".
[[nodiscard]] std::vector<double> tuningLengthsCm(std::span<const fis::TuningWalk> tuningWalks);
[[nodiscard]] std::string tuningLengthsText(std::span<const fis::TuningWalk> tuningWalks);

enum class CoverageKind : unsigned char {
  OnLength,        // among the steps of one design length's walks
  BetweenLengths,  // between two design lengths: the model interpolates
  BelowShortest,   // weaker than the shortest length's walks: extrapolation
  AboveLongest,    // stronger than the longest length's walks: extrapolation
  OutsideCadence,  // no design length was walked at this cadence
  Unknown,         // the model records no tuning walks, or the walk too few steps
};

struct WalkCoverage {
  CoverageKind kind = CoverageKind::Unknown;
  double frequencyHz = 0.0;    // the walk's steady steps' median
  double strengthG = 0.0;      // the walk's steady steps' median
  double nearLengthCm = 0.0;   // the nearest design length (OnLength, Between, Below, Above)
  double otherLengthCm = 0.0;  // Between: the other bracketing length
  double position = 0.0;       // Between: 0 at the shorter length, 1 at the longer (in ln g)
  double spreads = 0.0;        // distance from nearLengthCm's walks in their step-to-step sds of ln g
  int steps = 0;               // steady steps the medians are of

  [[nodiscard]] bool heldByTuningWalks() const noexcept { return kind == CoverageKind::OnLength; }
};

// A walk's steady steps (all but the first two and the last) against the tuning walks.
[[nodiscard]] WalkCoverage walkCoverage(std::span<const fis::TuningWalk> tuningWalks,
                                        std::span<const signal::StepFeatures> walkSteps);
// A point (frequency, strength) against them; steps = how many steps it stands for.
[[nodiscard]] WalkCoverage pointCoverage(std::span<const fis::TuningWalk> tuningWalks, double frequencyHz,
                                         double strengthG, int steps);

// One sentence for users, e.g. "steady steps (1.79 Hz, 13.6 g) between the
// 60 and 90 cm tuning walks (38 % of the way, 2.4 step spreads from the
// 60 cm walks): the model interpolates there, no tuning walk holds it".
[[nodiscard]] std::string coverageText(const WalkCoverage& coverage);
// A short label for tables: "on 60 cm", "60-90 cm (38 %)", "below 30 cm", ...
[[nodiscard]] std::string coverageLabel(const WalkCoverage& coverage);
[[nodiscard]] std::string_view coverageKindName(CoverageKind kind) noexcept;

}  // namespace stepfis::tuning
