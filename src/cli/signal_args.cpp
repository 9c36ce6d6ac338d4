#include "cli/signal_args.h"

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "subject/model_feature_span.h"

namespace stepfis::cli {

namespace {

std::optional<signal::StepFeatureSpan> requestedSpan(const Args& args) {
  const auto name = args.get("feature-span");
  if (!name) return std::nullopt;
  const auto span = signal::parseStepFeatureSpan(*name);
  if (!span) throw UsageError("--feature-span is one of " + std::string(signal::kStepFeatureSpanList) + ", not '" + *name + "'");
  return span;
}

signal::StepFeatureSpan spanOf(const fis::Engine& model, std::optional<signal::StepFeatureSpan> requested,
                               const std::string& modelName) {
  try {
    return subject::featureSpanFor(model, requested);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(modelName + ": " + e.what());
  }
}

}  // namespace

signal::SignalConfig signalConfigFromArgs(const Args& args) {
  signal::SignalConfig config;
  if (const auto span = requestedSpan(args)) config.featureSpan = *span;
  return config;
}

signal::SignalConfig signalConfigFor(const Args& args, const fis::Engine& model, const std::string& modelName,
                                     const char* command) {
  const std::optional<signal::StepFeatureSpan> requested = requestedSpan(args);
  signal::SignalConfig config;
  config.featureSpan = spanOf(model, requested, modelName);
  if (requested) {
    if (const auto why = subject::featureSpanMismatch(model, config.featureSpan))
      std::fprintf(stderr, "stepfis %s: warning: %s\n", command, why->c_str());
  } else if (config.featureSpan != signal::StepFeatureSpan::Step) {
    std::fprintf(stderr, "stepfis %s: step features over '%s', the span the model %s was tuned on (--feature-span overrides)\n",
                 command, signal::stepFeatureSpanName(config.featureSpan), modelName.c_str());
  }
  return config;
}

signal::SignalConfig signalConfigFor(const Args& args, const subject::ModelChoice& model, const char* command) {
  return signalConfigFor(args, model.engine, model.file.empty() ? model.label() : model.file.string(), command);
}

}  // namespace stepfis::cli
