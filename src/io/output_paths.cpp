#include "io/output_paths.h"

#include <sys/stat.h>

#include "io/io_error.h"

namespace stepfis::io {

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

namespace {
bool sameTarget(const std::filesystem::path& a, const std::filesystem::path& b) {
  if (sameFile(a, b)) return true;
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(a, ea), ea);
  const auto cb = std::filesystem::weakly_canonical(std::filesystem::absolute(b, eb), eb);
  return !ea && !eb && ca == cb;
}
}  // namespace

void refuseOutputsOverInputs(std::span<const std::filesystem::path> outputs,
                             std::span<const std::filesystem::path> inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (const auto& in : inputs)
      if (sameFile(outputs[i], in))
        throw IoError(outputs[i].string(), 0, "",
                      "is the same file as the input " + in.string() + "; refusing to overwrite an input (choose another output)");
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (sameTarget(outputs[i], outputs[j]))
        throw IoError(outputs[i].string(), 0, "", "is given as two outputs (also as " + outputs[j].string() + "): choose two files");
  }
}

}  // namespace stepfis::io
