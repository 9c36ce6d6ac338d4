#pragma once
// Atomic saves: write to a temporary file beside the target, flush, then
// rename over it, so that a failed or interrupted save leaves the old file.
// A symlink is written through (its target is replaced, the link stays) and
// an existing file keeps its permission bits.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace stepfis::io {

// Throws IoError naming the file on any failure; the target is untouched then.
void writeFileAtomically(const std::filesystem::path& target, std::string_view contents);

// Whole file as text; throws IoError naming the file if it cannot be read or
// is not a regular file (a FIFO, device or socket is refused without blocking).
[[nodiscard]] std::string readTextFile(const std::filesystem::path& path);

// Several outputs of one command, all or none: add() collects them, commit()
// writes every temporary file first and renames them over their targets only
// when all were written; if any write fails, no target has changed.
class OutputBatch {
 public:
  void add(const std::filesystem::path& target, std::string contents);
  // Throws IoError naming the file that failed.
  void commit();
  [[nodiscard]] bool empty() const noexcept { return outputs_.empty(); }

 private:
  struct Output {
    std::filesystem::path target;
    std::string contents;
  };
  std::vector<Output> outputs_;
};

}  // namespace stepfis::io
