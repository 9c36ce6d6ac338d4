#pragma once
// The tuning options recommended for a subject's design walks (marker-paced
// walks of about 20 steps at the design step lengths and cadences), for
// estimating walks of about 50 steps (docs/tuning.md): rule search with
// monotone consequents, a pull of 5 towards the starting model, squared
// error, surface smoothness 3, gait-transient steps at weight 0.36, and the
// median of an 8-member ensemble. `stepfis tune --recommended`, the
// workbench's Recommended button, the tests and the benchmark use this one
// definition; the CLI help and the button's tooltip list it through
// recommendedSettings().

#include <string>
#include <vector>

#include "tuning/tune_options_check.h"
#include "tuning/tuner.h"

namespace stepfis::tuning {

[[nodiscard]] TuneOptions recommendedOptions();

// A field recommendedOptions() sets otherwise than TuneOptions{}, with its
// value as text ("5", "0.36"; empty for a switch that is turned on).
struct OptionSetting {
  TuneOptionField field;
  std::string value;
};

// The settings in which recommendedOptions() differs from the defaults.
[[nodiscard]] std::vector<OptionSetting> recommendedSettings();

// The settings joined: each field by `name`, then " " and its value when it
// has one, separated by `separator` ("--rules --monotone --pull 5 ...").
[[nodiscard]] std::string joinSettings(const std::vector<OptionSetting>& settings, const TuneOptionNamer& name,
                                       const std::string& separator);

}  // namespace stepfis::tuning
