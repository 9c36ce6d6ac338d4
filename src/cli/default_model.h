#pragma once
// The shipped step-length model the commands fall back on.

#include <filesystem>
#include <optional>

namespace stepfis::cli {

// fis_models/paper-target-subject.json beside the program: <prefix>/bin/stepfis
// -> <prefix>/../fis_models (the build tree: build/bin/../../fis_models) or an
// installed share folder; nullopt when neither exists.
[[nodiscard]] std::optional<std::filesystem::path> defaultModelPath();

}  // namespace stepfis::cli
