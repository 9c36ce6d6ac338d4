#include "signal/step_feature_span.h"

#include <cmath>

namespace stepfis::signal {

namespace {
// Consecutive steps share a valley (split pieces of one interval too, to rounding).
bool adjacent(const StepFeatures& a, const StepFeatures& b) noexcept { return std::abs(b.tStart - a.tEnd) < 1e-6; }
}  // namespace

std::optional<StepFeatureSpan> parseStepFeatureSpan(std::string_view name) noexcept {
  if (name == "step") return StepFeatureSpan::Step;
  if (name == "pair") return StepFeatureSpan::PreviousPair;
  if (name == "centred") return StepFeatureSpan::CentredStride;
  return std::nullopt;
}

const char* stepFeatureSpanName(StepFeatureSpan span) noexcept {
  switch (span) {
    case StepFeatureSpan::PreviousPair: return "pair";
    case StepFeatureSpan::CentredStride: return "centred";
    case StepFeatureSpan::Step: break;
  }
  return "step";
}

StepFeatures StepSpanFilter::over(const StepFeatures& step, const StepFeatures* next) const noexcept {
  // The step weighs as much as its neighbours together in the centred stride.
  const double self = span_ == StepFeatureSpan::CentredStride ? 2.0 : 1.0;
  double w = self, t = self / step.frequencyHz, g = self * step.strengthG;
  const auto add = [&](const StepFeatures& n) {
    w += 1.0;
    t += 1.0 / n.frequencyHz;
    g += n.strengthG;
  };
  if (previous_ && adjacent(*previous_, step)) add(*previous_);
  if (next && adjacent(step, *next)) add(*next);
  StepFeatures out = step;
  out.frequencyHz = w / t;  // Eq. 6 on the span's mean step time
  out.strengthG = g / w;    // Eq. 7, the span's mean per step
  return out;
}

std::optional<StepFeatures> StepSpanFilter::push(const StepFeatures& step, bool initiation, bool* outInitiation) noexcept {
  std::optional<StepFeatures> out;
  bool outInit = initiation;
  switch (span_) {
    case StepFeatureSpan::Step:
      out = step;
      break;
    case StepFeatureSpan::PreviousPair:
      out = over(step, nullptr);
      previous_ = step;
      break;
    case StepFeatureSpan::CentredStride:
      if (held_) {
        out = over(*held_, &step);
        outInit = heldInitiation_;
        previous_ = held_;
      }
      held_ = step;
      heldInitiation_ = initiation;
      break;
  }
  if (out && outInitiation) *outInitiation = outInit;
  return out;
}

std::optional<StepFeatures> StepSpanFilter::flush(bool* outInitiation) noexcept {
  if (!held_) return std::nullopt;
  const StepFeatures out = over(*held_, nullptr);
  if (outInitiation) *outInitiation = heldInitiation_;
  previous_ = held_;
  held_.reset();
  return out;
}

void StepSpanFilter::reset() noexcept {
  previous_.reset();
  held_.reset();
  heldInitiation_ = false;
}

}  // namespace stepfis::signal
