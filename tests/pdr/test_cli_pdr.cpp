// stepfis pdr, run as a user would run it: JSON keys, the track CSV, the
// warnings for bad input, and usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/recording_writer.h"
#include "sim/simulate.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

using stepfis::testing::CliRun;
using stepfis::testing::runStepfis;
using stepfis::testing::stepfisBinary;
fs::path scratch() { return stepfis::testing::testScratchDir("stepfis-cli-pdr-"); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(CliPdr, JsonKeysTrackCsvAndLoopClosure) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.course = "loop:40";
  o.seed = 21;
  o.standingS = 5.0;
  const fs::path dir = scratch();
  io::writeRecording(sim::simulate(o).recording, dir / "loop");
  const CliRun r = runStepfis("pdr " + (dir / "loop").string() + " --json --length truth --out " + (dir / "track.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"step_count", "distance_m", "end_position_m", "loop_closure_m", "heading_change_deg", "track", "warnings"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["step_count"].get<int>(), 40);
  EXPECT_EQ(j["end_position_m"].size(), 2U);
  EXPECT_NEAR(j["heading_change_deg"].get<double>(), 360.0, 10.0);
  EXPECT_LT(j["loop_closure_percent"].get<double>(), 2.0);
  EXPECT_EQ(j["track"].size(), j["step_count"].get<std::size_t>() + 1);  // + the origin
  const auto& p = j["track"][1];
  for (const char* key : {"t", "x", "y", "heading_deg"}) EXPECT_TRUE(p.contains(key)) << key;
  const std::string csv = slurp(dir / "track.csv");
  EXPECT_EQ(csv.rfind("t,x_m,y_m,heading_deg,", 0), 0U);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), j["track"].size() + 1);
  fs::remove_all(dir);
}

TEST(CliPdr, NoStaticStartIsAWarningInTheOutput) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.course = "path:10,L90,10";
  o.standingS = 0.5;
  const fs::path dir = scratch();
  io::writeRecording(sim::simulate(o).recording, dir / "nostatic");
  const CliRun r = runStepfis("pdr " + (dir / "nostatic").string());
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("NOT ESTIMATED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the gyro bias could not be estimated"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(CliPdr, UsageErrors) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  EXPECT_EQ(runStepfis("pdr --help").code, 0);
  EXPECT_EQ(runStepfis("pdr").code, 2);
  EXPECT_EQ(runStepfis("pdr x --length bogus").code, 2);
  EXPECT_EQ(runStepfis("pdr /nonexistent/recording").code, 1);
}
