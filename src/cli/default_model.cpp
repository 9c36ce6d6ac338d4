#include "cli/default_model.h"

#include <system_error>

namespace stepfis::cli {

std::optional<std::filesystem::path> defaultModelPath() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const fs::path bin = exe.parent_path();
  for (const fs::path& candidate : {bin / ".." / ".." / "fis_models" / "paper-target-subject.json",
                                    bin / ".." / "share" / "stepfis" / "fis_models" / "paper-target-subject.json"}) {
    if (fs::exists(candidate, ec)) return fs::weakly_canonical(candidate, ec);
  }
  return std::nullopt;
}

}  // namespace stepfis::cli
