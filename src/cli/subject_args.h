#pragma once
// The options every recording command shares (--profile, --sensor-to-body,
// --model, --weinberg-k), read into a subject::Subject: the rules that use
// them live in src/subject, the same for the CLI and the workbench.

#include "cli/cli_args.h"
#include "subject/subject.h"

namespace stepfis::cli {

// Throws UsageError for a --sensor-to-body that is not a rotation or a
// --weinberg-k that is not a positive number; io::IoError for a bad profile.
// Options a command does not accept are simply absent from `args`.
[[nodiscard]] subject::Subject subjectFromArgs(const Args& args);

}  // namespace stepfis::cli
