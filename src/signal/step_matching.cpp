#include "signal/step_matching.h"

#include <algorithm>
#include <limits>

namespace stepfis::signal {

std::vector<int> matchStepsToTruth(const std::vector<StepFeatures>& detected, const std::vector<TrueStep>& truth) {
  std::vector<int> match(detected.size(), -1);
  std::vector<bool> used(truth.size(), false);
  for (std::size_t d = 0; d < detected.size(); ++d) {
    const double t = detected[d].tEnd;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (used[k] || t < truth[k].tStart || t >= truth[k].tEnd) continue;
      used[k] = true;
      match[d] = static_cast<int>(k);
      break;
    }
  }
  return match;
}

std::vector<double> coveredTrueLengthCm(const std::vector<StepFeatures>& detected, const std::vector<TrueStep>& truth) {
  std::vector<double> out(detected.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t d = 0; d < detected.size(); ++d) {
    const double ds = detected[d].tStart;
    const double de = detected[d].tEnd;
    double covered = 0.0;
    double length = 0.0;
    for (const TrueStep& t : truth) {
      const double overlap = std::min(de, t.tEnd) - std::max(ds, t.tStart);
      if (overlap <= 0.0 || !(t.tEnd > t.tStart)) continue;
      covered += overlap;
      length += t.lengthCm * overlap / (t.tEnd - t.tStart);
    }
    if (de > ds && covered >= 0.5 * (de - ds)) out[d] = length;
  }
  return out;
}

}  // namespace stepfis::signal
