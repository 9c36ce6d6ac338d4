#include "tuning/recommended_options.h"

#include <cstdio>
#include <optional>

namespace stepfis::tuning {

TuneOptions recommendedOptions() {
  TuneOptions o;
  o.searchRules = true;
  o.monotone = true;
  o.objective.pullWeight = 5.0;  // squared error: chosen over Huber 4 / 8 cm and pulls 1 / 20 by the CV
  // The surface bends least where no design walk says how it bends.
  o.objective.smoothnessWeight = 3.0;
  // Gait initiation and termination (3 of a 20-step design walk) weighted so
  // that they count as much as in a 50-step walk: 3w / (17 + 3w) = 3 / 50.
  o.objective.transientWeight = 0.36;
  // One run's result moves with rounding-level changes; the median of eight
  // hardly does (docs/tuning.md, "Ensemble").
  o.ensemble = 8;
  return o;
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A field's value as the settings write it; nullopt for a switch that is off.
std::optional<std::string> valueText(const TuneOptions& o, TuneOptionField field) {
  using F = TuneOptionField;
  switch (field) {
    case F::Algorithm: return o.algorithm;
    case F::MaxEvaluations: return std::to_string(o.maxEvaluations);
    case F::MaxTime: return number(o.maxTimeS);
    case F::Seed: return std::to_string(o.seed);
    case F::MinWidth: return number(o.map.minWidth);
    case F::HuberDelta:
      if (!o.objective.huberDeltaCm) return std::nullopt;
      return number(*o.objective.huberDeltaCm);
    case F::Pull: return number(o.objective.pullWeight);
    case F::TransientWeight: return number(o.objective.transientWeight);
    case F::Smoothness: return number(o.objective.smoothnessWeight);
    case F::StrengthSpacing: return number(o.objective.smoothnessStrengthPower);
    case F::Anchor: return number(o.objective.anchorWeight);
    case F::SearchRules: return o.searchRules ? std::optional<std::string>("") : std::nullopt;
    case F::Monotone: return o.monotone ? std::optional<std::string>("") : std::nullopt;
    case F::Rounds: return std::to_string(o.rounds);
    case F::Starts: return std::to_string(o.starts);
    case F::StartSpread: return number(o.startSpread);
    case F::Ensemble: return std::to_string(o.ensemble);
    case F::MemberSpread: return number(o.memberSpread);
    case F::MemberEvaluations: return std::to_string(o.memberEvaluations);
    case F::EnsembleTrim: return number(o.ensembleTrim);
    case F::FitStarts: return std::to_string(o.fitStarts);
    case F::DistillGrid: return std::to_string(o.distillGrid);
    case F::Workers: return std::to_string(o.workers);
    case F::ScalesOnly: return o.scalesOnly ? std::optional<std::string>("") : std::nullopt;
    case F::LawFirst: return o.lawFirst ? std::optional<std::string>("") : std::nullopt;
    case F::LawOnly: return o.lawOnly ? std::optional<std::string>("") : std::nullopt;
    case F::PullFolds: return std::string(pullFoldsName(o.pullFolds));
    case F::FreeWeights: return o.map.freeWeights ? std::optional<std::string>("") : std::nullopt;
    case F::PullCandidates: {
      if (o.pullCandidates.empty()) return std::nullopt;
      return weightListText(o.pullCandidates);
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<OptionSetting> recommendedSettings() {
  using F = TuneOptionField;
  // The order a reader meets them in: the rule search, then the objective, then the runs.
  constexpr F kOrder[] = {F::SearchRules, F::Monotone, F::HuberDelta, F::Pull,      F::Smoothness, F::StrengthSpacing, F::Anchor, F::TransientWeight,
                          F::Ensemble,    F::MemberEvaluations, F::EnsembleTrim, F::FitStarts, F::Starts,   F::Algorithm,  F::MinWidth,  F::MaxEvaluations, F::MaxTime,
                          F::Seed,        F::Rounds,   F::StartSpread, F::MemberSpread, F::DistillGrid};
  const TuneOptions defaults;
  const TuneOptions recommended = recommendedOptions();
  std::vector<OptionSetting> out;
  for (const F field : kOrder) {
    const auto value = valueText(recommended, field);
    if (value && value != valueText(defaults, field)) out.push_back({field, *value});
  }
  return out;
}

std::string joinSettings(const std::vector<OptionSetting>& settings, const TuneOptionNamer& name, const std::string& separator) {
  std::string out;
  for (const OptionSetting& s : settings) {
    if (!out.empty()) out += separator;
    out += name(s.field);
    if (!s.value.empty()) out += " " + s.value;
  }
  return out;
}

}  // namespace stepfis::tuning
