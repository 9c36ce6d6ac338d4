#pragma once
// Over how many steps the fuzzy model's inputs (Eq. 6, 7) are taken. A
// detected step runs valley to valley of Vx, and the valleys sit near
// mid-stance, whose timing within a step varies from step to step in real
// gait (docs/signal-chain.md, "Step features over the stride"): a late valley
// makes one step long and the next short by the same amount, so consecutive
// step times alternate around the true cadence and each step's strength (a
// sum over its samples) follows its duration. Averaged with a neighbour, the
// shared valley's shift cancels. The steps' count, times and Weinberg
// feature are unchanged.

#include <optional>
#include <string_view>

#include "signal/step_features.h"

namespace stepfis::signal {

enum class StepFeatureSpan : unsigned char {
  Step,           // the paper: each step's own time and strength
  PreviousPair,   // the mean over the step and the one before (no delay)
  CentredStride,  // weights 1/4, 1/2, 1/4 over the step before, the step, the step after (one step's delay)
};

// "step", "pair", "centred" (the command-line names); nullopt for another.
inline constexpr const char* kStepFeatureSpanList = "step, pair, centred";  // for messages
[[nodiscard]] std::optional<StepFeatureSpan> parseStepFeatureSpan(std::string_view name) noexcept;
[[nodiscard]] const char* stepFeatureSpanName(StepFeatureSpan span) noexcept;

// A stage after the step detector, in stream order: steps in as the chain
// found them, steps out with frequencyHz and strengthG over the span.
// Neighbours count only when they share the step's valley (one ends where
// the other starts); a walk's first and last steps, and steps next to a pause
// or gap, use the neighbours they have. CentredStride holds each step until
// the next one arrives (or flush()).
class StepSpanFilter {
 public:
  explicit StepSpanFilter(StepFeatureSpan span) noexcept : span_(span) {}

  // A step found by the chain (initiation: it is a walk's initiation step);
  // returns the step that is complete now, if any, with its own flag.
  [[nodiscard]] std::optional<StepFeatures> push(const StepFeatures& step, bool initiation, bool* outInitiation) noexcept;
  // The held step, if any (the end of the stream).
  [[nodiscard]] std::optional<StepFeatures> flush(bool* outInitiation) noexcept;
  void reset() noexcept;

 private:
  [[nodiscard]] StepFeatures over(const StepFeatures& step, const StepFeatures* next) const noexcept;

  StepFeatureSpan span_;
  std::optional<StepFeatures> previous_;  // the last step handed on, its own features
  std::optional<StepFeatures> held_;      // CentredStride: waiting for its next step
  bool heldInitiation_ = false;
};

}  // namespace stepfis::signal
