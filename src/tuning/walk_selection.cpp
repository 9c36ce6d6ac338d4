#include "tuning/walk_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "tuning/median.h"

namespace stepfis::tuning {

std::vector<std::vector<std::size_t>> lengthGroups(const std::vector<TrialData>& trials) {
  std::vector<std::pair<double, std::size_t>> marked;
  for (std::size_t i = 0; i < trials.size(); ++i)
    if (trials[i].markerStepLengthCm && trials[i].stepCount() > 0) marked.emplace_back(*trials[i].markerStepLengthCm, i);
  std::stable_sort(marked.begin(), marked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<std::size_t>> groups;
  double groupStart = 0.0;
  for (const auto& [length, index] : marked) {
    if (groups.empty() || length > groupStart * (1.0 + kSameMarkerLengthTolerance)) {
      groups.emplace_back();
      groupStart = length;
    }
    groups.back().push_back(index);
  }
  return groups;
}

double walkStepFrequencyHz(const TrialData& trial) {
  std::vector<double> f;
  f.reserve(trial.steps.size());
  for (const signal::StepFeatures& s : trial.steps) f.push_back(s.frequencyHz);
  return median(std::move(f));
}

std::vector<std::size_t> onePerLength(const std::vector<TrialData>& trials) {
  std::vector<std::size_t> chosen;
  const auto groups = lengthGroups(trials);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::pair<double, std::size_t>> byFrequency;
    for (std::size_t i : groups[g]) byFrequency.emplace_back(walkStepFrequencyHz(trials[i]), i);
    // Stable: equal frequencies keep list order.
    std::stable_sort(byFrequency.begin(), byFrequency.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const double q = groups.size() > 1 ? static_cast<double>(g) / static_cast<double>(groups.size() - 1) : 0.5;
    chosen.push_back(byFrequency[static_cast<std::size_t>(std::lround(q * static_cast<double>(byFrequency.size() - 1)))].second);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace stepfis::tuning
