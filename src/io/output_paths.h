#pragma once
// Outputs must not replace a command's inputs (nor each other): a tuned model
// written over the profile it came from destroys the profile. Sameness is by
// device and inode, so another name, a hard link or a symlink is caught too.

#include <filesystem>
#include <span>

namespace stepfis::io {

// True when both name one existing file (same st_dev and st_ino).
[[nodiscard]] bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws IoError naming the output when an output is the same file as an
// input, or two outputs name the same file. Outputs that do not exist yet are
// compared by their absolute, normalised path.
void refuseOutputsOverInputs(std::span<const std::filesystem::path> outputs,
                             std::span<const std::filesystem::path> inputs);

}  // namespace stepfis::io
