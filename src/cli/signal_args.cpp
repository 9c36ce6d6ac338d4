#include "cli/signal_args.h"

#include <cstdio>
#include <string>

#include "subject/model_feature_span.h"

namespace stepfis::cli {

signal::SignalConfig signalConfigFromArgs(const Args& args) {
  signal::SignalConfig config;
  if (const auto name = args.get("feature-span")) {
    const auto span = signal::parseStepFeatureSpan(*name);
    if (!span) throw UsageError("--feature-span is one of " + std::string(signal::kStepFeatureSpanList) + ", not '" + *name + "'");
    config.featureSpan = *span;
  }
  return config;
}

void warnOnFeatureSpanMismatch(const fis::Engine& model, const signal::SignalConfig& config, const char* command) {
  if (const auto why = subject::featureSpanMismatch(model, config.featureSpan))
    std::fprintf(stderr, "stepfis %s: warning: %s\n", command, why->c_str());
}

}  // namespace stepfis::cli
