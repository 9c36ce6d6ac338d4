#include "io/import/import_target.h"

#include "io/io_error.h"

namespace stepfis::io {

namespace fs = std::filesystem;

fs::path importTarget(const fs::path& outDir, const Recording& imported) {
  const fs::path& input = imported.csvPath;
  const fs::path p = input.has_filename() ? input : input.parent_path();
  return outDir / (fs::is_directory(p) ? p.filename().string() : p.stem().string());
}

void refuseExistingTrial(const fs::path& stem) {
  for (const char* ext : {".csv", ".json"}) {
    fs::path target = stem;
    target += ext;
    if (fs::exists(target)) throw IoError(target.string(), 0, "", "exists; nothing was written (import elsewhere or remove it)");
  }
}

}  // namespace stepfis::io
