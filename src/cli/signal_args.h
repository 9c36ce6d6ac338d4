#pragma once
// The signal chain's settings a recording command takes from its command
// line (--feature-span), read into a signal::SignalConfig: the same for
// tune, steps and pdr, so a model tuned on a span is run with it.

#include "cli/cli_args.h"
#include "fis/engine.h"
#include "signal/signal_config.h"

namespace stepfis::cli {

// Help text of the option, for the commands' --help.
inline constexpr const char* kFeatureSpanHelp =
    "  --feature-span S   the steps' frequency and strength over: 'step' (the paper,\n"
    "                     default), 'pair' (the step and the one before) or 'centred'\n"
    "                     (1/4, 1/2, 1/4 over the steps before and after); tune\n"
    "                     records it in the model, steps and pdr warn when a model is\n"
    "                     run on another span than it was tuned on\n";

// Throws UsageError for an unknown span. Options a command does not accept
// are simply absent from `args`.
[[nodiscard]] signal::SignalConfig signalConfigFromArgs(const Args& args);

// A warning on stderr when `model` is for another span than `config`
// computes (subject::featureSpanMismatch).
void warnOnFeatureSpanMismatch(const fis::Engine& model, const signal::SignalConfig& config, const char* command);

}  // namespace stepfis::cli
