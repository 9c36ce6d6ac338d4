#include "evaluate/evaluate_summary.h"

#include <algorithm>
#include <cstdlib>

namespace stepfis::evaluate {

std::optional<double> EvaluationSummary::countAccuracyPercent() const {
  if (reference <= 0) return std::nullopt;
  return 100.0 * (1.0 - static_cast<double>(countError) / reference);
}

std::optional<double> EvaluationSummary::matchedPercent() const {
  if (referenceSteps <= 0) return std::nullopt;
  return 100.0 * matched / referenceSteps;
}

std::optional<double> EvaluationSummary::distanceErrorPercent() const {
  if (distanceRecordings == 0 || !(referenceDistanceM > 0.0)) return std::nullopt;
  return 100.0 * (estimatedDistanceM - referenceDistanceM) / referenceDistanceM;
}

namespace {
void add(EvaluationSummary& s, const RecordingEvaluation& r) {
  ++s.recordings;
  const StepEvaluation& st = r.steps;
  s.detected += st.detected;
  if (st.reference && st.detectedInWindow) {
    s.reference += *st.reference;
    s.detectedInWindow += *st.detectedInWindow;
    s.countError += std::abs(*st.detectedInWindow - *st.reference);
  }
  s.referenceSteps += st.referenceSteps;
  s.matched += st.matched;
  s.detectedInReferenced += st.detectedInReferenced;
  if (r.mounting.errorDeg) {
    ++s.mountingKnown;
    if (r.mounting.headingErrorDeg && *r.mounting.headingErrorDeg <= 5.0) ++s.forwardWithin5Deg;
    s.worstMountingErrorDeg = std::max(s.worstMountingErrorDeg.value_or(0.0), *r.mounting.errorDeg);
  }
  if (r.distance.referenceM && r.distance.estimatedM) {
    ++s.distanceRecordings;
    s.referenceDistanceM += *r.distance.referenceM;
    s.estimatedDistanceM += *r.distance.estimatedM;
  }
}
}  // namespace

std::vector<EvaluationSummary> summarize(const std::vector<RecordingEvaluation>& rows, GroupBy by) {
  std::vector<EvaluationSummary> out;
  for (const auto& r : rows) {
    const std::string& key = by == GroupBy::Folder ? r.folder : r.subject;
    auto it = std::find_if(out.begin(), out.end(), [&](const EvaluationSummary& s) { return s.group == key; });
    if (it == out.end()) {
      out.push_back(EvaluationSummary{});
      out.back().group = key;
      it = out.end() - 1;
    }
    add(*it, r);
  }
  return out;
}

}  // namespace stepfis::evaluate
