#pragma once
// Runs the built `stepfis` as a user would (tests of the CLI), and gives each
// test a folder of its own (ctest runs the tests of one binary in parallel
// processes). Needs STEPFIS_BIN_DIR (tests/CMakeLists.txt) and GoogleTest.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace stepfis::testing {

inline const std::filesystem::path& stepfisBinary() {
  static const std::filesystem::path bin = std::filesystem::path(STEPFIS_BIN_DIR) / "stepfis";
  return bin;
}

// <temp>/<prefix><pid>-<the running test's name>, created. The pid keeps two
// runs of the same test (two build trees on one machine) apart.
inline std::filesystem::path testScratchDir(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

// A path or argument for /bin/sh, single-quoted.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliRun {
  int code = -1;    // exit code, -1 if it did not exit normally
  std::string out;  // stdout
  std::string err;  // stderr
};

// `stepfis ARGS` (ARGS as the shell splits them), stdout and stderr captured.
inline CliRun runStepfis(const std::string& args) {
  const auto dir = testScratchDir("stepfis-run-");
  const auto out = dir / "stdout.txt";
  const auto err = dir / "stderr.txt";
  const std::string cmd = shellQuote(stepfisBinary().string()) + " " + args + " >" + shellQuote(out.string()) + " 2>" +
                          shellQuote(err.string());
  const int status = std::system(cmd.c_str());
  const auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace stepfis::testing
