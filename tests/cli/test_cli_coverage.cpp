// A tuned model carries its tuning walks, and `stepfis steps`, `pdr` and
// `report` say where a walk lies against them (tuning/walk_coverage.h): the
// demo's validation walks on the design lengths, its free walks between the
// 60 and 90 cm walks; a model without tuning walks prints what it always did.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/model_file.h"
#include "support/cli_run.h"
#include "support/text.h"

namespace fs = std::filesystem;
using namespace stepfis;
using stepfis::testing::contains;
using stepfis::testing::runStepfis;
constexpr auto quote = stepfis::testing::shellQuote;

namespace {

const fs::path kRoot = fs::path(STEPFIS_SOURCE_DIR);
const fs::path kDemo = kRoot / "recordings/demo-subject";
const fs::path kProfile = kRoot / "subject_profiles/demo-subject.json";

class CliCoverage : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  void SetUp() override {
    if (!fs::exists(stepfis::testing::stepfisBinary())) GTEST_SKIP() << "stepfis not built";
    if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
    if (dir_.empty()) tuneOnce();
    ASSERT_TRUE(tuned_) << tuneError_;
  }
  // Once for the suite, from inside the first test (runStepfis names its scratch folder after the test).
  static void tuneOnce() {
    dir_ = stepfis::testing::testScratchDir("stepfis-cli-coverage-");
    // Where the walks lie depends on the trials, not on how well the search did: a short tuning will do.
    std::string design;
    for (const auto& f : fs::directory_iterator(kDemo))
      if (f.path().extension() == ".csv" && f.path().stem().string().rfind("design-", 0) == 0)
        design += " " + quote(f.path().string());
    const auto r = runStepfis("tune --quiet --profile " + quote(kProfile.string()) + " --trials" + design +
                              " --no-cv --ensemble 1 --max-evals 40 --out " + quote((dir_ / "tuned.json").string()));
    tuned_ = r.code == 0;
    tuneError_ = r.err;
  }
  static std::string tuned() { return quote((dir_ / "tuned.json").string()); }
  static nlohmann::json stepsJson(const std::string& stem, const std::string& model) {
    const auto r = runStepfis("steps " + quote((kDemo / (stem + ".csv")).string()) + " --profile " + quote(kProfile.string()) +
                              " --model " + model + " --json");
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  static inline fs::path dir_;
  static inline bool tuned_ = false;
  static inline std::string tuneError_;
};

}  // namespace

TEST_F(CliCoverage, TheTunedModelRecordsItsElevenDesignWalks) {
  const fis::Engine m = io::loadModel(dir_ / "tuned.json");
  ASSERT_EQ(m.metadata.tuningWalks.size(), 11U);
  EXPECT_NEAR(m.metadata.tuningWalks.front().lengthCm, 30.0, 1.0);
  EXPECT_NEAR(m.metadata.tuningWalks.back().lengthCm, 90.0, 1.5);
}

TEST_F(CliCoverage, StepsPlacesValidationWalksOnTheirLengthsAndFreeWalksBetween) {
  for (const auto& [stem, length] : {std::pair{"validation-30.5cm-1", 30.0}, {"validation-61cm-2", 60.0}, {"validation-91.5cm-3", 90.0}}) {
    const auto c = stepsJson(stem, tuned()).at("tuning_coverage");
    EXPECT_EQ(c.at("kind"), "on_length") << stem << ": " << c.dump();
    EXPECT_NEAR(c.at("near_length_cm").get<double>(), length, 1.5) << stem;
    EXPECT_TRUE(c.at("held_by_tuning_walks").get<bool>());
  }
  const auto c = stepsJson("free-course-1", tuned()).at("tuning_coverage");
  EXPECT_EQ(c.at("kind"), "between_lengths") << c.dump();
  EXPECT_NEAR(c.at("near_length_cm").get<double>(), 60.0, 1.5);
  EXPECT_NEAR(c.at("other_length_cm").get<double>(), 90.0, 1.5);
  EXPECT_GT(c.at("position").get<double>(), 0.1);
  EXPECT_LT(c.at("position").get<double>(), 0.6);
  EXPECT_FALSE(c.at("held_by_tuning_walks").get<bool>());
}

TEST_F(CliCoverage, PdrAndReportSayItInWords) {
  const auto pdr = runStepfis("pdr " + quote((kDemo / "free-course-2.csv").string()) + " --profile " + quote(kProfile.string()) +
                              " --model " + tuned());
  ASSERT_EQ(pdr.code, 0) << pdr.err;
  EXPECT_TRUE(contains(pdr.out, "coverage:   steady steps")) << pdr.out;
  EXPECT_TRUE(contains(pdr.out, "between the 60 and 90 cm tuning walks")) << pdr.out;
  const auto report = runStepfis("report --profile " + quote(kProfile.string()) + " --model " + tuned() + " " +
                                 quote((kDemo / "validation-61cm-1.json").string()) + " " +
                                 quote((kDemo / "free-course-1.json").string()));
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_TRUE(contains(report.out, "Against the model's tuning walks (30, 60 and 90 cm), 1 of 2 trials on their lengths:")) << report.out;
  EXPECT_TRUE(contains(report.out, "- free-course-1: steady steps")) << report.out;
}

TEST_F(CliCoverage, AModelWithoutTuningWalksPrintsNoCoverage) {
  const auto j = stepsJson("free-course-1", quote((kRoot / "fis_models/paper-target-subject.json").string()));
  EXPECT_FALSE(j.contains("tuning_coverage"));
  const auto pdr = runStepfis("pdr " + quote((kDemo / "free-course-1.csv").string()) + " --profile " + quote(kProfile.string()));
  ASSERT_EQ(pdr.code, 0) << pdr.err;
  EXPECT_FALSE(contains(pdr.out, "coverage:")) << pdr.out;
}
