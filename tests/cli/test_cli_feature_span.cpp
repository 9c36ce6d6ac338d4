// A model tuned on step features over a span (stepfis tune --feature-span) is
// run with that span by every command without being told again; a
// --feature-span given wins; an unreadable record is refused naming the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;

namespace {

using stepfis::testing::CliRun;
using stepfis::testing::runStepfis;
using stepfis::testing::shellQuote;
using stepfis::testing::stepfisBinary;

const fs::path kDemo = fs::path(STEPFIS_SOURCE_DIR) / "recordings/demo-subject";
const fs::path kProfile = fs::path(STEPFIS_SOURCE_DIR) / "subject_profiles/demo-subject.json";
const std::string kWalk = shellQuote((kDemo / "design-60cm-1.5hz").string());

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

class CliFeatureSpan : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
    if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
    dir_ = stepfis::testing::testScratchDir("stepfis-cli-span-");
  }
  // A short tuning on one walk with the span: enough to get its record.
  std::string tunedOn(const std::string& span) {
    const fs::path out = dir_ / (span + ".json");
    const CliRun r = runStepfis("tune --quiet --profile " + shellQuote(kProfile.string()) + " --trials " + kWalk +
                                " --no-cv --ensemble 1 --max-evals 30 --feature-span " + span + " --out " +
                                shellQuote(out.string()));
    EXPECT_EQ(r.code, 0) << r.err;
    return shellQuote(out.string());
  }
  std::string steps(const std::string& model, const std::string& extra, CliRun* run = nullptr) {
    const CliRun r = runStepfis("steps " + kWalk + " --profile " + shellQuote(kProfile.string()) + " --model " + model +
                                " --json " + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    if (run) *run = r;
    return r.out;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(CliFeatureSpan, StepsRunATunedSpanWithoutTheFlagAndSaySoOnce) {
  const std::string model = tunedOn("pair");
  CliRun told;
  const std::string unflagged = steps(model, "", &told);
  EXPECT_EQ(unflagged, steps(model, "--feature-span pair"));
  EXPECT_NE(unflagged, steps(model, "--feature-span step"));
  EXPECT_EQ(lineCount(told.err), 1) << told.err;
  EXPECT_NE(told.err.find("'pair'"), std::string::npos) << told.err;
  EXPECT_EQ(told.err.find("warning"), std::string::npos) << told.err;
  // Asked for another span: the warning of a mismatch stays.
  CliRun asked;
  (void)steps(model, "--feature-span centred", &asked);
  EXPECT_NE(asked.err.find("warning"), std::string::npos) << asked.err;
}

TEST_F(CliFeatureSpan, PdrAndReportFollowTheRecordToo) {
  const std::string model = tunedOn("centred");
  const std::string pdr = "pdr " + kWalk + " --profile " + shellQuote(kProfile.string()) + " --model " + model + " --json";
  const CliRun unflagged = runStepfis(pdr);
  ASSERT_EQ(unflagged.code, 0) << unflagged.err;
  EXPECT_EQ(unflagged.out, runStepfis(pdr + " --feature-span centred").out);
  EXPECT_NE(unflagged.out, runStepfis(pdr + " --feature-span step").out);
  const std::string report = "report --quiet --profile " + shellQuote(kProfile.string()) + " --model " + model + " --json " + kWalk;
  const CliRun r = runStepfis(report);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, runStepfis(report + " --feature-span centred").out);
  EXPECT_NE(r.out, runStepfis(report + " --feature-span step").out);
}

TEST_F(CliFeatureSpan, TuneFromASpanModelTunesOnItsSpanAndRecordsIt) {
  const std::string start = tunedOn("pair");
  const fs::path out = dir_ / "again.json";
  const CliRun r = runStepfis("tune --quiet --profile " + shellQuote(kProfile.string()) + " --trials " + kWalk +
                              " --no-cv --ensemble 1 --max-evals 30 --model " + start + " --out " + shellQuote(out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("'pair'"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(stepfis::io::readTextFile(out));
  EXPECT_EQ(j.at("metadata").at("feature_span"), "pair");
}

TEST_F(CliFeatureSpan, AnOrdinaryModelRunsOnStepFeaturesWithoutANote) {
  const std::string model = shellQuote((fs::path(STEPFIS_SOURCE_DIR) / "fis_models/paper-target-subject.json").string());
  CliRun plain;
  EXPECT_EQ(steps(model, "", &plain), steps(model, "--feature-span step"));
  EXPECT_TRUE(plain.err.empty()) << plain.err;
}

TEST_F(CliFeatureSpan, AnUnreadableRecordIsRefusedNamingTheFieldAndTheValue) {
  auto j = nlohmann::json::parse(stepfis::io::readTextFile(fs::path(STEPFIS_SOURCE_DIR) / "fis_models/paper-target-subject.json"));
  j["metadata"]["feature_span"] = "stride";
  const fs::path bad = dir_ / "bad.json";
  std::ofstream(bad) << j.dump(2);
  const CliRun r = runStepfis("steps " + kWalk + " --profile " + shellQuote(kProfile.string()) + " --model " +
                              shellQuote(bad.string()));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("feature_span"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'stride'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
}
