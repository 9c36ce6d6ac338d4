#include "tuning/tune_options_check.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tuning/algorithms.h"

namespace stepfis::tuning {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

using Problem = std::optional<TuneOptionProblem>;

Problem outside(TuneOptionField field, const TuneOptionNamer& name, std::string_view what, const std::string& limits) {
  return TuneOptionProblem{field, name(field) + " must be " + std::string(what) + " in " + limits};
}

Problem checkInteger(long value, IntegerLimits limits, TuneOptionField field, const TuneOptionNamer& name) {
  if (withinLimits(value, limits)) return std::nullopt;
  return outside(field, name, "an integer", describeLimits(limits));
}

Problem checkNumber(double value, NumberLimits limits, TuneOptionField field, const TuneOptionNamer& name) {
  if (withinLimits(value, limits)) return std::nullopt;
  return outside(field, name, "a number", describeLimits(limits));
}

Problem checkAlgorithm(const std::string& algorithm, const TuneOptionNamer& name) {
  try {
    (void)findAlgorithm(algorithm);
  } catch (const std::invalid_argument& e) {
    return TuneOptionProblem{TuneOptionField::Algorithm, name(TuneOptionField::Algorithm) + ": " + e.what()};
  }
  return std::nullopt;
}

// Each field on its own, in the order the CLI help lists them.
Problem checkFields(const TuneOptions& o, const TuneOptionNamer& name) {
  using F = TuneOptionField;
  if (auto p = checkAlgorithm(o.algorithm, name)) return p;
  if (auto p = checkInteger(o.maxEvaluations, kMaxEvaluationsLimits, F::MaxEvaluations, name)) return p;
  if (auto p = checkNumber(o.maxTimeS, kMaxTimeLimitsS, F::MaxTime, name)) return p;
  if (auto p = checkInteger(static_cast<long>(o.seed), kSeedLimits, F::Seed, name)) return p;
  if (auto p = checkNumber(o.map.minWidth, kMinWidthLimits, F::MinWidth, name)) return p;
  if (o.objective.huberDeltaCm)
    if (auto p = checkNumber(*o.objective.huberDeltaCm, kHuberDeltaLimitsCm, F::HuberDelta, name)) return p;
  if (auto p = checkNumber(o.objective.pullWeight, kPullLimits, F::Pull, name)) return p;
  if (auto p = checkNumber(o.objective.transientWeight, kTransientWeightLimits, F::TransientWeight, name)) return p;
  if (auto p = checkNumber(o.objective.smoothnessWeight, kSmoothnessLimits, F::Smoothness, name)) return p;
  if (auto p = checkNumber(o.objective.smoothnessStrengthPower, kStrengthSpacingLimits, F::StrengthSpacing, name)) return p;
  if (auto p = checkNumber(o.objective.anchorWeight, kAnchorLimits, F::Anchor, name)) return p;
  if (auto p = checkInteger(o.rounds, kRoundsLimits, F::Rounds, name)) return p;
  if (auto p = checkInteger(o.starts, kStartsLimits, F::Starts, name)) return p;
  if (auto p = checkNumber(o.startSpread, kSpreadLimits, F::StartSpread, name)) return p;
  if (auto p = checkInteger(o.ensemble, kEnsembleLimits, F::Ensemble, name)) return p;
  if (auto p = checkNumber(o.memberSpread, kSpreadLimits, F::MemberSpread, name)) return p;
  if (auto p = checkInteger(o.memberEvaluations, kMemberEvaluationsLimits, F::MemberEvaluations, name)) return p;
  if (auto p = checkNumber(o.ensembleTrim, kEnsembleTrimLimits, F::EnsembleTrim, name)) return p;
  if (auto p = checkInteger(o.fitStarts, kFitStartsLimits, F::FitStarts, name)) return p;
  if (o.ensemble > 1)
    if (auto p = checkInteger(o.distillGrid, kDistillGridLimits, F::DistillGrid, name)) return p;
  if (auto p = checkInteger(o.workers, kWorkersLimits, F::Workers, name)) return p;
  for (double w : o.pullCandidates)
    if (auto p = checkNumber(w, kPullLimits, F::PullCandidates, name)) return p;
  return std::nullopt;
}

// Fields that are each fine but do not go together.
Problem checkCombinations(const TuneOptions& o, const TuneOptionNamer& name) {
  using F = TuneOptionField;
  if (o.ensemble > 1 && o.starts > 1)
    return TuneOptionProblem{F::Ensemble, name(F::Ensemble) + " and " + name(F::Starts) + " do not combine: give one"};
  if (o.memberEvaluations > 0 && o.ensemble < 2)
    return TuneOptionProblem{F::MemberEvaluations,
                             name(F::MemberEvaluations) + " needs an ensemble (" + name(F::Ensemble) + " 2 or more)"};
  if (o.scalesOnly && !o.fitScales)
    return TuneOptionProblem{F::ScalesOnly, name(F::ScalesOnly) + " needs the scales fitted (--fit-scales)"};
  if (o.lawOnly && !o.lawFirst)
    return TuneOptionProblem{F::LawOnly, name(F::LawOnly) + " needs the staged tuning (" + name(F::LawFirst) + ")"};
  if (o.lawFirst && o.scalesOnly)
    return TuneOptionProblem{F::LawFirst, name(F::LawFirst) + " and " + name(F::ScalesOnly) + " do not combine: give one"};
  if (o.monotone && !o.searchRules)
    return TuneOptionProblem{F::Monotone,
                             name(F::Monotone) + " needs " + name(F::SearchRules) + " (it constrains the rule search)"};
  return std::nullopt;
}

}  // namespace

std::string tuneOptionName(TuneOptionField field) {
  switch (field) {
    case TuneOptionField::Algorithm: return "algorithm";
    case TuneOptionField::MaxEvaluations: return "evaluation limit";
    case TuneOptionField::MaxTime: return "time limit (s)";
    case TuneOptionField::Seed: return "seed";
    case TuneOptionField::MinWidth: return "minimum peak spacing";
    case TuneOptionField::HuberDelta: return "Huber delta (cm)";
    case TuneOptionField::Pull: return "pull";
    case TuneOptionField::TransientWeight: return "transient-step weight";
    case TuneOptionField::Smoothness: return "smoothness";
    case TuneOptionField::StrengthSpacing: return "strength spacing power";
    case TuneOptionField::Anchor: return "anchor weight";
    case TuneOptionField::SearchRules: return "rule search";
    case TuneOptionField::Monotone: return "monotone";
    case TuneOptionField::Rounds: return "rule-search rounds";
    case TuneOptionField::Starts: return "starts";
    case TuneOptionField::StartSpread: return "start spread";
    case TuneOptionField::Ensemble: return "ensemble";
    case TuneOptionField::MemberSpread: return "member spread";
    case TuneOptionField::MemberEvaluations: return "evaluations per member";
    case TuneOptionField::EnsembleTrim: return "ensemble trim";
    case TuneOptionField::FitStarts: return "fit starts";
    case TuneOptionField::DistillGrid: return "ensemble grid";
    case TuneOptionField::Workers: return "worker threads";
    case TuneOptionField::ScalesOnly: return "scales only";
    case TuneOptionField::PullCandidates: return "pull candidates";
    case TuneOptionField::LawFirst: return "law first";
    case TuneOptionField::LawOnly: return "law only";
    case TuneOptionField::PullFolds: return "pull CV folds";
    case TuneOptionField::FreeWeights: return "free rule weights";
  }
  return "option";
}

std::string cliOptionName(TuneOptionField field) {
  switch (field) {
    case TuneOptionField::Algorithm: return "--algorithm";
    case TuneOptionField::MaxEvaluations: return "--max-evals";
    case TuneOptionField::MaxTime: return "--max-time";
    case TuneOptionField::Seed: return "--seed";
    case TuneOptionField::MinWidth: return "--min-width";
    case TuneOptionField::HuberDelta: return "--huber";
    case TuneOptionField::Pull: return "--pull";
    case TuneOptionField::TransientWeight: return "--transient-weight";
    case TuneOptionField::Smoothness: return "--smoothness";
    case TuneOptionField::StrengthSpacing: return "--strength-power";
    case TuneOptionField::Anchor: return "--anchor";
    case TuneOptionField::SearchRules: return "--rules";
    case TuneOptionField::Monotone: return "--monotone";
    case TuneOptionField::Starts: return "--starts";
    case TuneOptionField::Ensemble: return "--ensemble";
    case TuneOptionField::MemberEvaluations: return "--member-evals";
    case TuneOptionField::EnsembleTrim: return "--ensemble-trim";
    case TuneOptionField::FitStarts: return "--fit-starts";
    case TuneOptionField::Workers: return "--workers";
    case TuneOptionField::ScalesOnly: return "--scales-only";
    case TuneOptionField::PullCandidates: return "--pull-cv";
    case TuneOptionField::LawFirst: return "--law-first";
    case TuneOptionField::LawOnly: return "--law-only";
    case TuneOptionField::PullFolds: return "--pull-cv-folds";
    case TuneOptionField::FreeWeights: return "--free-weights";
    case TuneOptionField::Rounds:
    case TuneOptionField::StartSpread:
    case TuneOptionField::MemberSpread:
    case TuneOptionField::DistillGrid: break;  // not on the command line
  }
  return tuneOptionName(field);
}

std::optional<TuneOptionProblem> validateTuneOptions(const TuneOptions& options, const TuneOptionNamer& name) {
  if (auto p = checkFields(options, name)) return p;
  return checkCombinations(options, name);
}

std::string describeLimits(IntegerLimits limits) {
  return "[" + std::to_string(limits.min) + ", " + std::to_string(limits.max) + "]";
}

std::string describeLimits(NumberLimits limits) {
  return (limits.minIncluded ? "[" : "(") + number(limits.min) + ", " + number(limits.max) + (limits.maxIncluded ? "]" : ")");
}

bool withinLimits(long value, IntegerLimits limits) { return value >= limits.min && value <= limits.max; }

bool withinLimits(double value, NumberLimits limits) {
  if (!std::isfinite(value)) return false;
  const bool aboveMin = limits.minIncluded ? value >= limits.min : value > limits.min;
  const bool belowMax = limits.maxIncluded ? value <= limits.max : value < limits.max;
  return aboveMin && belowMax;
}

std::vector<double> parseWeightList(std::string_view text) {
  std::vector<double> weights;
  const auto trimmed = [](std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
  };
  if (trimmed(text).empty()) return weights;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = text.find(',', begin);
    const std::string_view item = trimmed(text.substr(begin, comma == std::string_view::npos ? comma : comma - begin));
    double v = 0.0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size())
      throw std::invalid_argument("'" + std::string(item) + "' is not a number");
    weights.push_back(v);
    if (comma == std::string_view::npos) return weights;
    begin = comma + 1;
  }
}

std::string weightListText(const std::vector<double>& weights) {
  std::string text;
  for (double w : weights) text += (text.empty() ? "" : ",") + number(w);
  return text;
}

}  // namespace stepfis::tuning
