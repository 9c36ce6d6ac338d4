#pragma once
// The signal chain's settings a recording command takes from its command
// line (--feature-span), read into a signal::SignalConfig: the same for
// tune, steps, pdr, evaluate and report, so that a model tuned on a span is
// run with it.

#include <string>

#include "cli/cli_args.h"
#include "fis/engine.h"
#include "signal/signal_config.h"
#include "subject/subject.h"

namespace stepfis::cli {

// Help text of the option, for the commands' --help.
inline constexpr const char* kFeatureSpanHelp =
    "  --feature-span S   the steps' frequency and strength over: 'step' (the paper),\n"
    "                     'pair' (the step and the one before) or 'centred' (1/4,\n"
    "                     1/2, 1/4 over the steps before and after); default: the\n"
    "                     span the model was tuned on (tune records it in the\n"
    "                     model), else 'step'\n";

// Only what the command line says (Step without --feature-span). Throws
// UsageError for an unknown span. Options a command does not accept are
// simply absent from `args`.
[[nodiscard]] signal::SignalConfig signalConfigFromArgs(const Args& args);

// The chain `model` is run with: the span by subject::featureSpanFor
// (--feature-span, else the model's record, else Step). A span taken from the
// record is said once on stderr; a --feature-span other than the record gets
// a warning (subject::featureSpanMismatch). An unreadable record throws,
// naming `modelName`.
[[nodiscard]] signal::SignalConfig signalConfigFor(const Args& args, const fis::Engine& model, const std::string& modelName,
                                                   const char* command);
// The same for a resolved model, named by its file (else the built-in model's label).
[[nodiscard]] signal::SignalConfig signalConfigFor(const Args& args, const subject::ModelChoice& model, const char* command);

}  // namespace stepfis::cli
