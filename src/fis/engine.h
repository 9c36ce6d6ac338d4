#pragma once
// The fuzzy model as a value: inputs, one output, a rule list and the
// defuzzifier. Evaluation lives in Evaluator; checks in validate().

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fis/rule.h"
#include "fis/tuning_walk.h"
#include "fis/variable.h"

namespace stepfis::fis {

enum class DefuzzMode : unsigned char {
  CentroidExact,         // closed-form centroid of the piecewise-linear aggregate
  CentroidSampled,       // sum(y mu) / sum(mu) over `samples` points: MATLAB's defuzz
  CentroidSampledTrapz,  // trapz(y, y mu) / trapz(y, mu) over `samples` points: Octave's
                         // fuzzy-logic-toolkit (the two end samples weigh 1/2)
};

// The names used in model files ("centroid-exact", "centroid-sampled",
// "centroid-sampled-trapz").
[[nodiscard]] constexpr std::string_view toString(DefuzzMode mode) noexcept {
  switch (mode) {
    case DefuzzMode::CentroidExact: return "centroid-exact";
    case DefuzzMode::CentroidSampled: return "centroid-sampled";
    case DefuzzMode::CentroidSampledTrapz: return "centroid-sampled-trapz";
  }
  return "unknown";
}

[[nodiscard]] constexpr std::optional<DefuzzMode> defuzzModeFromString(std::string_view name) noexcept {
  for (DefuzzMode m : {DefuzzMode::CentroidExact, DefuzzMode::CentroidSampled, DefuzzMode::CentroidSampledTrapz})
    if (toString(m) == name) return m;
  return std::nullopt;
}

// For error messages: the accepted names, comma separated.
inline constexpr std::string_view kDefuzzModeNames = "centroid-exact, centroid-sampled or centroid-sampled-trapz";

[[nodiscard]] constexpr bool isSampled(DefuzzMode mode) noexcept { return mode != DefuzzMode::CentroidExact; }

struct Defuzzifier {
  DefuzzMode mode = DefuzzMode::CentroidExact;
  int samples = 101;  // used by the sampled modes; 101 reproduces MATLAB and Octave
  friend bool operator==(const Defuzzifier&, const Defuzzifier&) = default;
};

struct ModelMetadata {
  std::string name;
  std::string subject;
  std::string notes;
  std::string provenance;
  std::map<std::string, std::string> extra;  // kept on rewrite
  std::vector<TuningWalk> tuningWalks;       // the walks it was tuned on; empty: not recorded
  friend bool operator==(const ModelMetadata&, const ModelMetadata&) = default;
};

struct Engine {
  ModelMetadata metadata;
  std::vector<Variable> inputs;
  Variable output;
  std::vector<Rule> rules;
  Defuzzifier defuzzifier;

  [[nodiscard]] int inputCount() const noexcept { return static_cast<int>(inputs.size()); }
  friend bool operator==(const Engine&, const Engine&) = default;
};

}  // namespace stepfis::fis
