#pragma once
// The workbench's words for a step-feature span (signal::StepFeatureSpan):
// the tuning panel's choice, the Validation panel and the status lines.

#include <QString>

#include "signal/step_feature_span.h"

namespace stepfis::ui {

// "the step", "the step pair", "the centred stride".
[[nodiscard]] QString featureSpanText(signal::StepFeatureSpan span);
// What the span averages, in plain words (tooltips).
[[nodiscard]] QString featureSpanHelp(signal::StepFeatureSpan span);

}  // namespace stepfis::ui
