// stepfis evaluate, run as a user would run it: a folder of recordings with
// references gives a row each and a summary; bad arguments are refused.
#include <gtest/gtest.h>

#include <filesystem>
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
using stepfis::testing::shellQuote;
using stepfis::testing::stepfisBinary;

// Two simulated walks and a calibration recording (left out) in one folder.
fs::path walksFolder() {
  const fs::path dir = stepfis::testing::testScratchDir("stepfis-cli-evaluate-") / "walks";
  fs::create_directories(dir);
  for (int seed : {4, 9}) {
    sim::SimulationOptions o;
    o.kind = io::RecordingKind::Free;
    o.steps = 24;
    o.seed = static_cast<std::uint64_t>(seed);
    o.mounting = signal::parseSensorToBody("+z,-y,+x");
    io::writeRecording(sim::simulate(o).recording, dir / ("walk" + std::to_string(seed)));
  }
  sim::SimulationOptions c;
  c.kind = io::RecordingKind::AccelCalibration;
  io::writeRecording(sim::simulate(c).recording, dir / "accel-calibration");
  return dir;
}

}  // namespace

TEST(CliEvaluate, FolderGivesARowPerWalkAndASummary) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path dir = walksFolder();
  const CliRun r = runStepfis("evaluate " + shellQuote(dir.string()) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("recordings").size(), 2U);
  const auto& row = j.at("recordings").at(0);
  EXPECT_EQ(row.at("recording"), "walk4");
  EXPECT_EQ(row.at("steps").at("reference"), 24);
  EXPECT_EQ(row.at("steps").at("matched_against"), "true_steps");
  EXPECT_EQ(row.at("mounting").at("source"), "sidecar");
  EXPECT_TRUE(row.at("distance").at("estimated_m").is_number());
  const auto& sum = j.at("summaries").at(0);
  EXPECT_EQ(sum.at("group"), "walks");
  EXPECT_EQ(sum.at("recordings"), 2);
  EXPECT_EQ(sum.at("reference"), 48);
  EXPECT_GE(sum.at("count_accuracy_percent").get<double>(), 90.0);
}

TEST(CliEvaluate, EstimatedMountingIsScoredAgainstTheSidecar) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path dir = walksFolder();
  const CliRun r = runStepfis("evaluate " + shellQuote((dir / "walk4.csv").string()) + " --estimate-mounting --csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("recording,folder,subject,reference,", 0), 0U) << r.out;
  EXPECT_NE(r.out.find("\nwalk4,walks,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(",estimated,"), std::string::npos) << r.out;
  const CliRun table = runStepfis("evaluate " + shellQuote(dir.string()));
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("folder walks: 2 recording(s)"), std::string::npos) << table.out;
}

TEST(CliEvaluate, RefusesWhatItCannotScore) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path empty = stepfis::testing::testScratchDir("stepfis-cli-evaluate-") / "empty";
  fs::create_directories(empty);
  CliRun r = runStepfis("evaluate " + shellQuote(empty.string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no recording with a reference"), std::string::npos) << r.err;
  r = runStepfis("evaluate");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing RECORDING_OR_DIR"), std::string::npos) << r.err;
  r = runStepfis("evaluate x --json --csv");
  EXPECT_EQ(r.code, 2);
  r = runStepfis("evaluate --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("usage: stepfis evaluate"), std::string::npos);
}
