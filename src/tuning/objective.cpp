#include "tuning/objective.h"

#include <cmath>

namespace stepfis::tuning {

double robustLoss(double r, const std::optional<double>& delta) noexcept {
  if (!delta) return r * r;
  const double a = std::abs(r);
  return a <= *delta ? r * r : 2.0 * *delta * a - *delta * *delta;
}

std::vector<std::pair<double, double>> Objective::gather(const std::vector<TrialData>& trials) {
  std::vector<std::pair<double, double>> in;
  for (const TrialData& t : trials)
    for (const signal::StepFeatures& s : t.steps) in.emplace_back(s.frequencyHz, s.strengthG);
  return in;
}

Objective::Objective(const std::vector<TrialData>& trials, ObjectiveOptions options)
    : options_(std::move(options)), predictor_(gather(trials), options_.threads) {
  if (options_.huberDeltaCm && !(*options_.huberDeltaCm > 0.0))
    throw TrainingDataError("the Huber delta must be > 0 cm, got " + std::to_string(*options_.huberDeltaCm));
  if (!(options_.transientWeight >= 0.0 && options_.transientWeight <= 1.0))
    throw TrainingDataError("the transient-step weight must be in [0, 1], got " + std::to_string(options_.transientWeight));
  if (options_.initiationSteps < 0 || options_.terminationSteps < 0)
    throw TrainingDataError("the numbers of initiation and termination steps must be >= 0");
  std::size_t at = 0;
  for (const TrialData& t : trials) {
    const auto n = t.targetCm.size();
    for (std::size_t i = 0; i < n; ++i) {
      const bool transient = i < static_cast<std::size_t>(options_.initiationSteps) ||
                             i + static_cast<std::size_t>(options_.terminationSteps) >= n;
      const double w = transient ? options_.transientWeight : 1.0;
      target_.push_back(t.targetCm[i]);
      weight_.push_back(w);
      if (!std::isnan(t.targetCm[i])) terms_ += w;
    }
    if (t.truth == TruthKind::DistanceOnly && t.referenceDistanceM) {
      distanceTrials_.push_back({at, at + t.steps.size(), *t.referenceDistanceM * 100.0});
      terms_ += static_cast<double>(t.steps.size());
    }
    at += t.steps.size();
  }
  if (terms_ == 0.0)
    throw TrainingDataError("no trial has a step-length or distance reference to tune against (or every step with one has weight 0)");
}

double Objective::dataLoss(const fis::Engine& candidate) {
  ++evaluations_;
  const std::span<const double> pred = predictor_.predict(candidate);
  double sum = 0.0;
  for (std::size_t i = 0; i < pred.size(); ++i)
    if (!std::isnan(target_[i])) sum += weight_[i] * robustLoss(pred[i] - target_[i], options_.huberDeltaCm);
  for (const DistanceTrial& d : distanceTrials_) {
    double total = 0.0;
    for (std::size_t i = d.begin; i < d.end; ++i) total += pred[i];
    const auto n = static_cast<double>(d.end - d.begin);
    sum += n * robustLoss((total - d.referenceCm) / n, options_.huberDeltaCm);
  }
  return sum / terms_;
}

double Objective::pull(std::span<const double> x, std::span<const double> x0, std::span<const double> lower,
                       std::span<const double> upper) const noexcept {
  if (options_.pullWeight == 0.0 || x.empty()) return 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double z = (x[i] - x0[i]) / (upper[i] - lower[i]);
    s += z * z;
  }
  return options_.pullWeight * s / static_cast<double>(x.size());
}

}  // namespace stepfis::tuning
