#pragma once
// A model tuned on step features over a span (signal::StepFeatureSpan, the
// opt-in `--feature-span`) records it in its file (metadata "feature_span"),
// so that it is not run on other features without a word: its lengths are
// off by what the span changes (docs/signal-chain.md, "Step features over
// the stride"). A file without the key is for the paper's per-step features.

#include <optional>
#include <string>

#include "fis/engine.h"
#include "signal/step_feature_span.h"

namespace stepfis::subject {

inline constexpr const char* kFeatureSpanKey = "feature_span";

// Writes the span into the model's metadata (removes it for Step).
void recordFeatureSpan(fis::Engine& model, signal::StepFeatureSpan span);

// The span `model` is run with: `requested` (--feature-span, the panel's
// choice) when given, else the span its file records, else Step. Throws
// std::invalid_argument naming the field and the value for a record that is
// not a span's name.
[[nodiscard]] signal::StepFeatureSpan featureSpanFor(const fis::Engine& model,
                                                     std::optional<signal::StepFeatureSpan> requested = std::nullopt);

// Why running `model` on features over `used` gives other lengths than it was
// made to give; nullopt when the spans agree.
[[nodiscard]] std::optional<std::string> featureSpanMismatch(const fis::Engine& model, signal::StepFeatureSpan used);

}  // namespace stepfis::subject
