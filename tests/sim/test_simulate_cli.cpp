// `stepfis simulate` end to end: files written, readable, deterministic; bad
// options refused with exit code 2.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/atomic_file.h"
#include "io/recording_reader.h"
#include "support/cli_run.h"

namespace stepfis {
namespace {

const std::filesystem::path& kBin = testing::stepfisBinary();

int run(const std::string& args) { return testing::runStepfis("simulate " + args).code; }

class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kBin)) GTEST_SKIP() << "no stepfis binary at " << kBin;
    dir_ = std::filesystem::temp_directory_path() / ("stepfis-sim-cli-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

TEST_F(SimulateCli, WritesAReadableDeterministicRecording) {
  const auto a = dir_ / "a", b = dir_ / "b";
  const std::string opts = " --step-length-cm 45 --cadence-hz 1.6 --steps 12 --seed 9 --mounting +z,-y,+x";
  ASSERT_EQ(run("--out " + a.string() + opts), 0);
  ASSERT_EQ(run("--out " + b.string() + opts), 0);
  EXPECT_EQ(io::readTextFile(a.string() + ".csv"), io::readTextFile(b.string() + ".csv"));
  EXPECT_EQ(io::readTextFile(a.string() + ".json"), io::readTextFile(b.string() + ".json"));
  const auto rec = io::readRecording(a);
  EXPECT_EQ(rec.info.kind, io::RecordingKind::Marker);
  EXPECT_EQ(rec.info.trueSteps.size(), 12u);
  EXPECT_EQ(signal::formatSensorToBody(*rec.info.sensorToBody), "+z,-y,+x");
  EXPECT_EQ(*rec.info.markerStepLengthCm, 45.0);
  EXPECT_EQ(rec.info.source, "stepfis simulator v1, seed 9");
}

TEST_F(SimulateCli, AddsTrialsToAProfile) {
  const auto profile = dir_ / "p.json";
  ASSERT_EQ(run("--out " + (dir_ / "t1").string() + " --subject s1 --profile " + profile.string()), 0);
  ASSERT_EQ(run("--out " + (dir_ / "t2").string() + " --subject s1 --kind static --profile " + profile.string()), 0);
  ASSERT_EQ(run("--out " + (dir_ / "t2").string() + " --subject s1 --kind static --profile " + profile.string()), 0);
  const auto j = nlohmann::json::parse(io::readTextFile(profile));
  EXPECT_EQ(j["id"], "s1");
  ASSERT_EQ(j["trials"].size(), 2u);  // no duplicate
  EXPECT_EQ(j["trials"][0], "t1");
  // A trial of another subject is refused, and nothing of it is written.
  const std::string before = io::readTextFile(profile);
  EXPECT_NE(run("--out " + (dir_ / "t3").string() + " --subject other --profile " + profile.string()), 0);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t3.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t3.json"));
  EXPECT_EQ(io::readTextFile(profile), before);
  // A profile that cannot be written: the recording is not written either.
  EXPECT_NE(run("--out " + (dir_ / "t4").string() + " --subject s1 --profile " + (dir_ / "no-such-dir" / "p.json").string()), 0);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t4.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t4.json"));
}

TEST_F(SimulateCli, RefusesBadOptions) {
  const std::string out = " --out " + (dir_ / "x").string();
  EXPECT_EQ(run("--help"), 0);
  EXPECT_EQ(run(""), 2);  // --out missing
  EXPECT_EQ(run(out + " --kind jog"), 2);
  EXPECT_EQ(run(out + " --mounting +x,+y,-z"), 2);
  EXPECT_EQ(run(out + " --seed -1"), 2);
  EXPECT_EQ(run(out + " --step-length-cm 500"), 2);
  EXPECT_EQ(run(out + " --course loop:abc"), 2);
  EXPECT_EQ(run(out + " --cadence-hz nan"), 2);
  EXPECT_EQ(run(out + " --bogus 1"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.csv"));
}

}  // namespace
}  // namespace stepfis
