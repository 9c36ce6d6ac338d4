#pragma once
// Which walks to tune on when a user has few: one marker walk per design
// length ("3-walk tuning": 30, 60 and 90 cm). The CLI and the workbench's
// tuning panel call the same rule.

#include <cstddef>
#include <vector>

#include "tuning/trial_data.h"

namespace stepfis::tuning {

// Marker lengths within this fraction of a group's shortest are one design
// length: 30 and 30.5 cm markers are the same length laid out twice.
inline constexpr double kSameMarkerLengthTolerance = 0.05;

// Groups of indices into `trials` with the same marker length (within
// kSameMarkerLengthTolerance), shortest length first; walks without a marker
// length or steps are in none.
[[nodiscard]] std::vector<std::vector<std::size_t>> lengthGroups(const std::vector<TrialData>& trials);

// A walk's step frequency (Hz): the median of its detected steps' (Eq. 6); NaN without steps.
[[nodiscard]] double walkStepFrequencyHz(const TrialData& trial);

// Indices into `trials`, ascending, of one walk per marker length present
// (lengths grouped by kSameMarkerLengthTolerance), with the cadence rising with
// the length as it does in natural walking: the shortest length's slowest walk,
// the longest length's fastest, a length between them the walk at the same
// fraction of its own walks sorted by step frequency (the middle one for the
// middle of three lengths; equal frequencies keep list order). Three walks at
// one cadence leave the model's frequency axis unconstrained; free walking
// lies near this diagonal (docs/tuning.md: on 16 development people 3-walk
// free-walk error 1.45 % against 2.61 % with each length's median walk).
// Walks without a marker length or steps are never chosen.
[[nodiscard]] std::vector<std::size_t> onePerLength(const std::vector<TrialData>& trials);

}  // namespace stepfis::tuning
