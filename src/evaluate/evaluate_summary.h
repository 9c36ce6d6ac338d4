#pragma once
// Totals over evaluated recordings: per folder (what `stepfis evaluate`
// prints under the rows) or per subject (leave-one-person-out reports).

#include <optional>
#include <string>
#include <vector>

#include "evaluate/evaluate_recording.h"

namespace stepfis::evaluate {

struct EvaluationSummary {
  std::string group;  // the folder or subject
  int recordings = 0;
  // Step counts over the recordings that have a reference_step_count and a
  // walk window: their reference, detections inside the window, and the sum
  // of |inside - reference| (a step too many is as wrong as one missed).
  int reference = 0, detectedInWindow = 0, countError = 0;
  int detected = 0;  // every detection, every recording
  int referenceSteps = 0, matched = 0, detectedInReferenced = 0;
  // Mounting: recordings with a known mounting, the worst error, how many
  // within 5 degrees (the heading error: forward in the horizontal plane).
  int mountingKnown = 0, forwardWithin5Deg = 0;
  std::optional<double> worstMountingErrorDeg;
  // Distance: recordings with both figures, their sums.
  int distanceRecordings = 0;
  double referenceDistanceM = 0.0, estimatedDistanceM = 0.0;

  // 100 (1 - countError / reference); nullopt without a reference.
  [[nodiscard]] std::optional<double> countAccuracyPercent() const;
  [[nodiscard]] std::optional<double> matchedPercent() const;
  [[nodiscard]] std::optional<double> distanceErrorPercent() const;
};

enum class GroupBy { Folder, Subject };

// One summary per group, in order of first appearance.
[[nodiscard]] std::vector<EvaluationSummary> summarize(const std::vector<RecordingEvaluation>& rows, GroupBy by);

}  // namespace stepfis::evaluate
