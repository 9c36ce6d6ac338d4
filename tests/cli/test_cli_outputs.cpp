// Nothing lost from the command line: multi-output commands write all or
// nothing, an output never replaces an input (by inode, whatever its name),
// saves go through symlinks, and a FIFO given as an input is refused at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>

#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "support/cli_run.h"
#include "support/text.h"

namespace fs = std::filesystem;
using namespace stepfis;
using stepfis::testing::CliRun;
using stepfis::testing::runStepfis;
constexpr auto quote = stepfis::testing::shellQuote;

namespace {

const fs::path kDemo = fs::path(STEPFIS_SOURCE_DIR) / "recordings/demo-subject";

using stepfis::testing::contains;

class CliOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(stepfis::testing::stepfisBinary())) GTEST_SKIP() << "stepfis not built: " << stepfis::testing::stepfisBinary();
    dir_ = stepfis::testing::testScratchDir("stepfis-cli-outputs-");
    model_ = dir_ / "model.json";
    io::saveModel(fis::paperTargetSubjectModel(), model_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string p(const std::string& name) const { return quote((dir_ / name).string()); }
  void copyDemo(const std::string& stem) {
    fs::copy_file(kDemo / (stem + ".csv"), dir_ / (stem + ".csv"));
    fs::copy_file(kDemo / (stem + ".json"), dir_ / (stem + ".json"));
  }
  fs::path dir_, model_;
};

}  // namespace

TEST_F(CliOutputs, TuneWritesNoOutputWhenALaterOneFails) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-60cm-1.5hz");
  ASSERT_EQ(runStepfis("profile new --id tester --out " + p("profile.json")).code, 0);
  std::ofstream(dir_ / "t.json") << "precious";
  const CliRun r = runStepfis("tune --quiet --profile " + p("profile.json") + " --trials " + p("design-60cm-1.5hz") +
                              " --no-cv --ensemble 1 --max-evals 50 --out " + p("t.json") + " --report " + p("missing-dir/r.md"));
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(contains(r.err, "missing-dir/r.md")) << r.err;
  EXPECT_EQ(io::readTextFile(dir_ / "t.json"), "precious");
}

TEST_F(CliOutputs, TuneRefusesAnOutputThatIsItsProfileOrTrial) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-60cm-1.5hz");
  ASSERT_EQ(runStepfis("profile new --id tester --out " + p("profile.json")).code, 0);
  const std::string before = io::readTextFile(dir_ / "profile.json");
  fs::create_hard_link(dir_ / "profile.json", dir_ / "other-name.json");
  const std::string base = "tune --quiet --profile " + p("profile.json") + " --trials " + p("design-60cm-1.5hz") +
                           " --no-cv --max-evals 20 --out ";
  for (const char* out : {"profile.json", "other-name.json", "design-60cm-1.5hz.json"}) {
    const CliRun r = runStepfis(base + p(out));
    EXPECT_NE(r.code, 0) << out;
    EXPECT_TRUE(contains(r.err, "same file as the input")) << r.err;
  }
  const CliRun both = runStepfis(base + p("profile.json") + " --update-profile");
  EXPECT_NE(both.code, 0);
  EXPECT_TRUE(contains(both.err, "two outputs")) << both.err;
  EXPECT_EQ(io::readTextFile(dir_ / "profile.json"), before);
}

TEST_F(CliOutputs, ModelCommandsRefuseToOverwriteTheirModel) {
  const std::string before = io::readTextFile(model_);
  fs::create_symlink("model.json", dir_ / "alias.json");
  const std::vector<std::string> commands = {
      "surface " + p("model.json") + " --out " + p("alias.json"),
      "export-c " + p("model.json") + " --out " + p("alias.json"),
      "convert " + p("model.json") + " " + p("alias.json"),
      "convert " + p("alias.json") + " " + p("model.json"),
  };
  for (const auto& c : commands) {
    const CliRun r = runStepfis(c);
    EXPECT_NE(r.code, 0) << c;
    EXPECT_TRUE(contains(r.err, "same file as the input")) << c << ": " << r.err;
  }
  EXPECT_EQ(io::readTextFile(model_), before);
}

TEST_F(CliOutputs, ReportAndPdrRefuseToOverwriteAnInput) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-60cm-1.5hz");
  ASSERT_EQ(runStepfis("profile new --id tester --out " + p("profile.json")).code, 0);
  const std::string model = io::readTextFile(model_);
  const std::string csv = io::readTextFile(dir_ / "design-60cm-1.5hz.csv");
  CliRun r = runStepfis("report --quiet --profile " + p("profile.json") + " --model " + p("model.json") + " " +
                        p("design-60cm-1.5hz") + " --out " + p("model.json"));
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(contains(r.err, "same file as the input")) << r.err;
  r = runStepfis("pdr " + p("design-60cm-1.5hz") + " --model " + p("model.json") + " --out " + p("design-60cm-1.5hz.csv"));
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(contains(r.err, "same file as the input")) << r.err;
  EXPECT_EQ(io::readTextFile(model_), model);
  EXPECT_EQ(io::readTextFile(dir_ / "design-60cm-1.5hz.csv"), csv);
}

TEST_F(CliOutputs, CalibrateWritesThroughAProfileSymlinkAndKeepsItsMode) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("accel-calibration");
  ASSERT_EQ(runStepfis("profile new --id demo --out " + p("real.json")).code, 0);
  ::chmod((dir_ / "real.json").c_str(), 0640);
  fs::create_symlink("real.json", dir_ / "link.json");
  const std::string before = io::readTextFile(dir_ / "real.json");
  const CliRun r = runStepfis("calibrate accel " + p("accel-calibration") + " --profile " + p("link.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_NE(io::readTextFile(dir_ / "real.json"), before);
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "real.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST_F(CliOutputs, AFifoAsModelOrProfileIsRefusedAtOnce) {
  ASSERT_EQ(::mkfifo((dir_ / "pipe.json").c_str(), 0644), 0);
  CliRun r = runStepfis("eval " + p("pipe.json") + " --freq 1.5 --strength 10");
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(contains(r.err, "FIFO")) << r.err;
  r = runStepfis("profile show " + p("pipe.json"));
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(contains(r.err, "FIFO")) << r.err;
}
