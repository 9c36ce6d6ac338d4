// stepfis eval / surface / convert, run as a user would run them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "support/cli_run.h"
#include "support/text.h"

using namespace stepfis;

namespace {

const std::filesystem::path kModel = std::filesystem::path(STEPFIS_SOURCE_DIR) / "fis_models" / "paper-target-subject.json";
const std::filesystem::path kData = std::filesystem::path(STEPFIS_SOURCE_DIR) / "tests" / "data";

std::filesystem::path scratch() { return stepfis::testing::testScratchDir("stepfis-cli-model-"); }

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using stepfis::testing::CliRun;
using stepfis::testing::runStepfis;
constexpr auto quote = stepfis::testing::shellQuote;

using stepfis::testing::contains;

}  // namespace

class CliModel : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(stepfis::testing::stepfisBinary())) GTEST_SKIP() << "stepfis binary not built at " << stepfis::testing::stepfisBinary();
  }
  void TearDown() override { std::filesystem::remove_all(scratch()); }
};

TEST_F(CliModel, EvalPrintsThePlainStepLength) {
  const CliRun r = runStepfis("eval " + quote(kModel.string()) + " --freq 1.8 --strength 12");
  ASSERT_EQ(r.code, 0) << r.err;
  fis::Evaluator ev(fis::paperTargetSubjectModel());
  const double want = ev.stepLength(1.8, 12.0);
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line: " << r.out;
  EXPECT_NEAR(std::stod(r.out), want, 1e-8) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CliModel, EvalJsonHasFiringStrengthsAndFlags) {
  const CliRun r = runStepfis("eval " + quote(kModel.string()) + " --freq 5 --strength 12 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("rules").size(), 35U);
  double maxFiring = 0.0;
  for (const auto& rule : j.at("rules")) maxFiring = std::max(maxFiring, rule.at("firing").get<double>());
  EXPECT_GT(maxFiring, 0.0);
  EXPECT_TRUE(j.at("inputs")[0].at("clamped").get<bool>());
  EXPECT_DOUBLE_EQ(j.at("inputs")[0].at("used").get<double>(), 3.0);
  EXPECT_FALSE(j.at("inputs")[1].at("clamped").get<bool>());
  EXPECT_FALSE(j.at("no_rule_fired").get<bool>());
  fis::Evaluator ev(fis::paperTargetSubjectModel());
  EXPECT_NEAR(j.at("value").get<double>(), ev.stepLength(3.0, 12.0), 1e-12);
  EXPECT_TRUE(contains(r.err, "clamped")) << r.err;
}

TEST_F(CliModel, EvalRefusesNanAndInfinity) {
  for (const char* bad : {"nan", "inf", "-inf", "abc"}) {
    const CliRun r = runStepfis("eval " + quote(kModel.string()) + " --freq " + bad + " --strength 12");
    EXPECT_NE(r.code, 0) << bad;
    EXPECT_TRUE(r.out.empty()) << "printed a number for " << bad << ": " << r.out;
    EXPECT_TRUE(contains(r.err, "--freq")) << r.err;
  }
  const CliRun s = runStepfis("eval " + quote(kModel.string()) + " --freq 1.5 --strength nan --json");
  EXPECT_NE(s.code, 0);
  EXPECT_TRUE(contains(s.err, "--strength")) << s.err;
}

TEST_F(CliModel, EvalFlagsNoRuleFired) {
  auto e = fis::paperTargetSubjectModel();
  e.rules.resize(1);  // only "VL frequency and VW strength"
  const auto dir = scratch();
  io::saveModel(e, dir / "one-rule.json");
  const CliRun r = runStepfis("eval " + quote((dir / "one-rule.json").string()) + " --freq 2.5 --strength 20 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("no_rule_fired").get<bool>());
  EXPECT_TRUE(contains(r.err, "no rule fires")) << r.err;
}

TEST_F(CliModel, BadModelFilesGiveClearErrors) {
  struct Case {
    std::string file, words;
  };
  const Case cases[] = {
      {"model-truncated.json", "model-truncated.json:"},
      {"model-garbage.json", "model-garbage.json:1"},
      {"model-wrong-format.json", "unsupported format"},
      {"model-empty-rules.json", "no rules"},
      {"model-truncated.fis", "truncated"},
      {"model-sugeno.fis", "gbellmf"},
      {"no-such-model.json", "no such file"},
  };
  for (const Case& c : cases) {
    const CliRun r = runStepfis("eval " + quote((kData / c.file).string()) + " --freq 1.5 --strength 10");
    EXPECT_EQ(r.code, 1) << c.file << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.file << " printed " << r.out;
    EXPECT_TRUE(contains(r.err, c.words)) << c.file << ": " << r.err;
  }
}

TEST_F(CliModel, SurfaceWritesTheGrid) {
  const auto dir = scratch();
  const auto csv = dir / "surface.csv";
  std::filesystem::remove(csv);
  const CliRun r = runStepfis("surface " + quote(kModel.string()) + " --grid 41x21 --out " + quote(csv.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frequency_hz,strength_g,step_length_cm");
  fis::Evaluator ev(fis::paperTargetSubjectModel());
  int rows = 0;
  double f = 0, s = 0, v = 0;
  char c1 = 0, c2 = 0;
  while (in >> f >> c1 >> s >> c2 >> v) {
    ++rows;
    EXPECT_NEAR(v, ev.stepLength(f, s), 1e-6);
  }
  EXPECT_EQ(rows, 41 * 21);
  EXPECT_DOUBLE_EQ(f, 3.0);  // the last row is the far corner
  EXPECT_DOUBLE_EQ(s, 25.0);
  for (const auto& file : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(file.path().filename().string().find(".surface.csv.tmp"), std::string::npos) << "temporary left behind";
}

TEST_F(CliModel, SurfaceRejectsBadGrid) {
  const CliRun r = runStepfis("surface " + quote(kModel.string()) + " --grid 41 --out /tmp/x.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "41x41")) << r.err;
}

TEST_F(CliModel, ConvertJsonToFisAndBack) {
  const auto dir = scratch();
  const CliRun a = runStepfis("convert " + quote(kModel.string()) + " " + quote((dir / "p.fis").string()));
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_TRUE(contains(a.err, "101-point plain sum")) << a.err;  // says the exact mode is not what MATLAB computes
  const CliRun b = runStepfis("convert " + quote((dir / "p.fis").string()) + " " + quote((dir / "p.json").string()));
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(slurp(dir / "p.json"), slurp(kModel));
}

TEST_F(CliModel, ConvertRefusesUnsupportedFis) {
  const auto dir = scratch();
  std::filesystem::remove(dir / "x.json");
  const CliRun r = runStepfis("convert " + quote((kData / "model-sugeno.fis").string()) + " " + quote((dir / "x.json").string()));
  EXPECT_EQ(r.code, 1);
  for (const char* w : {"sugeno", "prod", "bisector", "gbellmf", "NumOutputs=2"}) EXPECT_TRUE(contains(r.err, w)) << w << ": " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

TEST_F(CliModel, EveryCommandHasHelp) {
  for (const char* cmd : {"eval", "surface", "convert"}) {
    const CliRun r = runStepfis(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_TRUE(contains(r.out, std::string("usage: stepfis ") + cmd)) << r.out;
  }
  const CliRun r = runStepfis("eval");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "MODEL")) << r.err;
}
