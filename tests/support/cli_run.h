#pragma once
// Runs the built `stepfis` as a user would (tests of the CLI), and gives each
// test a folder of its own (ctest runs the tests of one binary in parallel
// processes). Needs STEPFIS_BIN_DIR (tests/CMakeLists.txt) and GoogleTest.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace stepfis::testing {

inline const std::filesystem::path& stepfisBinary() {
  static const std::filesystem::path bin = std::filesystem::path(STEPFIS_BIN_DIR) / "stepfis";
  return bin;
}

struct CliRun {
  int code = -1;    // exit code, -1 if it did not exit normally
  std::string out;  // stdout (stderr is dropped)
};

inline CliRun runStepfis(const std::string& args) {
  CliRun r;
  const std::string cmd = stepfisBinary().string() + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// <temp>/<prefix><pid>-<the running test's name>, created. The pid keeps two
// runs of the same test (two build trees on one machine) apart.
inline std::filesystem::path testScratchDir(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace stepfis::testing
