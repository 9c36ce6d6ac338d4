#include "cli/signal_args.h"

namespace stepfis::cli {

signal::SignalConfig signalConfigFromArgs(const Args& args) {
  signal::SignalConfig config;
  if (const auto name = args.get("feature-span")) {
    const auto span = signal::parseStepFeatureSpan(*name);
    if (!span) throw UsageError("--feature-span is 'step', 'pair' or 'centred', not '" + *name + "'");
    config.featureSpan = *span;
  }
  return config;
}

}  // namespace stepfis::cli
