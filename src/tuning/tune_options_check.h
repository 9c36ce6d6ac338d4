#pragma once
// The limits of every tuning option and the one check of a TuneOptions:
// `stepfis tune`, the workbench's tuning panel and tune() itself call
// validateTuneOptions(), and the panel's spin boxes take their ranges from the
// constants below. A problem is reported for one field; each caller names the
// field its own way (the CLI by its option, the panel by its label).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tuning/tuner.h"

namespace stepfis::tuning {

// The options a caller can set, one per checked TuneOptions member.
enum class TuneOptionField {
  Algorithm,
  MaxEvaluations,
  MaxTime,
  Seed,
  MinWidth,
  HuberDelta,
  Pull,
  TransientWeight,
  Smoothness,
  StrengthSpacing,
  Anchor,
  SearchRules,
  Monotone,
  Rounds,
  Starts,
  StartSpread,
  Ensemble,
  MemberSpread,
  MemberEvaluations,
  EnsembleTrim,
  FitStarts,
  DistillGrid,
  Workers,
  ScalesOnly,
  PullCandidates,
  LawFirst,
  LawOnly,
  PullFolds,
  FreeWeights,
};

struct IntegerLimits {
  long min;
  long max;
};

// [min, max], or (min, max] / [min, max) where an end is excluded.
struct NumberLimits {
  double min;
  double max;
  bool minIncluded = true;
  bool maxIncluded = true;
};

inline constexpr IntegerLimits kMaxEvaluationsLimits{1, 100'000'000};
inline constexpr NumberLimits kMaxTimeLimitsS{0.0, 7.0 * 24 * 3600};  // 0: no limit
inline constexpr IntegerLimits kSeedLimits{0, 2'147'483'647};
// A peak spacing of half the range leaves no room for a third term; whether a
// smaller one fits a variable's terms is ParameterMap's check.
inline constexpr NumberLimits kMinWidthLimits{0.0, 0.5, true, false};
inline constexpr NumberLimits kHuberDeltaLimitsCm{0.0, 1000.0, false, true};  // when set
inline constexpr NumberLimits kPullLimits{0.0, 1e6};
inline constexpr NumberLimits kTransientWeightLimits{0.0, 1.0};
inline constexpr NumberLimits kSmoothnessLimits{0.0, 1e6};
inline constexpr NumberLimits kStrengthSpacingLimits{0.0, 1.0};  // 0: geometric
inline constexpr NumberLimits kAnchorLimits{0.0, 1e6};
inline constexpr IntegerLimits kRoundsLimits{1, 1000};
inline constexpr IntegerLimits kStartsLimits{1, 1000};
inline constexpr NumberLimits kSpreadLimits{0.0, 1.0};  // startSpread and memberSpread
inline constexpr IntegerLimits kEnsembleLimits{1, 100};
inline constexpr IntegerLimits kMemberEvaluationsLimits{0, 100'000'000};  // 0: maxEvaluations
inline constexpr NumberLimits kEnsembleTrimLimits{0.0, 0.5};  // 0.5: the median
inline constexpr IntegerLimits kFitStartsLimits{1, 100};
inline constexpr IntegerLimits kDistillGridLimits{3, 200};  // checked only with an ensemble
inline constexpr IntegerLimits kWorkersLimits{0, 256};      // 0: one thread per core

struct TuneOptionProblem {
  TuneOptionField field;
  std::string message;  // names the field (and any other it clashes with)
};

using TuneOptionNamer = std::function<std::string(TuneOptionField)>;

// The command-line option ("--starts"); fields without one get the words of
// tuneOptionName().
[[nodiscard]] std::string cliOptionName(TuneOptionField field);
// Plain words ("starts", "minimum peak spacing"), for library errors.
[[nodiscard]] std::string tuneOptionName(TuneOptionField field);

// The first problem in `options`, or nullopt when every field is within its
// limits and the fields combine.
[[nodiscard]] std::optional<TuneOptionProblem> validateTuneOptions(const TuneOptions& options,
                                                                   const TuneOptionNamer& name = cliOptionName);

// "[1, 1000]", "[0, 0.5)": the interval as the messages write it.
[[nodiscard]] std::string describeLimits(IntegerLimits limits);
[[nodiscard]] std::string describeLimits(NumberLimits limits);

// "5,1000,1e5" (spaces allowed around each item): the pull candidates as the
// CLI's --pull-cv and the panel's field take them. Throws
// std::invalid_argument "'x' is not a number" naming the first bad item;
// an empty text gives no weights (the caller says what it needs). The values'
// limits are validateTuneOptions()'s to check.
[[nodiscard]] std::vector<double> parseWeightList(std::string_view text);
// The list back as the CLI writes it ("5,1000,100000").
[[nodiscard]] std::string weightListText(const std::vector<double>& weights);

// Whether `value` lies within the limits.
[[nodiscard]] bool withinLimits(long value, IntegerLimits limits);
[[nodiscard]] bool withinLimits(double value, NumberLimits limits);

}  // namespace stepfis::tuning
