// `stepfis tune` and `stepfis report` as a new user would meet them: each bad
// input is a clear error with a non-zero exit, and no input file changes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

const fs::path kDemo = fs::path(STEPFIS_SOURCE_DIR) / "recordings/demo-subject";

using stepfis::testing::CliRun;
using stepfis::testing::runStepfis;

std::string slurp(const fs::path& p) { return fs::exists(p) ? io::readTextFile(p) : std::string("<absent>"); }

class CliTune : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(stepfis::testing::stepfisBinary())) GTEST_SKIP() << "stepfis binary not built: " << stepfis::testing::stepfisBinary();
    dir_ = fs::temp_directory_path() / ("stepfis-cli-tune-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(runStepfis("profile new --id tester --out " + (dir_ / "profile.json").string()).code, 0);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // Snapshot of every file in the folder (except our captured output).
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> s;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename() != "stdout.txt" && e.path().filename() != "stderr.txt") s[e.path().filename()] = slurp(e.path());
    return s;
  }
  void copyDemo(const std::string& stem, const std::string& as) {
    fs::copy_file(kDemo / (stem + ".csv"), dir_ / (as + ".csv"));
    fs::copy_file(kDemo / (stem + ".json"), dir_ / (as + ".json"));
  }
  fs::path dir_;
};

}  // namespace

TEST_F(CliTune, ProfileWithNoTrials) {
  const auto before = snapshot();
  const CliRun r = runStepfis("tune --quiet --profile " + (dir_ / "profile.json").string() + " --out " + (dir_ / "tuned.json").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("lists no trials"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
  EXPECT_FALSE(fs::exists(dir_ / "tuned.json"));
}

TEST_F(CliTune, TrialWithNoDetectedSteps) {
  // Ten seconds of standing still, labelled as a marker walk.
  std::ostringstream csv;
  csv << "t,ax,ay,az,gx,gy,gz\n";
  for (int i = 0; i < 1000; ++i) csv << i * 0.01 << ",0,0,1,0,0,0\n";
  io::writeFileAtomically(dir_ / "standing.csv", csv.str());
  io::writeFileAtomically(dir_ / "standing.json", R"({"format": "stepfis-trial/1", "subject": "tester", "kind": "marker",
    "sample_rate_hz": 100, "sensor_to_body": "+x,+y,+z", "marker_step_length_cm": 60})");
  const auto before = snapshot();
  const CliRun r = runStepfis("tune --quiet --profile " + (dir_ / "profile.json").string() + " --trials " + (dir_ / "standing.json").string() +
                        " --out " + (dir_ / "tuned.json").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("'standing'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("detected no steps"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
}

TEST_F(CliTune, ContradictoryReferences) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-60cm-1.5hz", "walk");
  auto side = nlohmann::json::parse(io::readTextFile(dir_ / "walk.json"));
  side["reference_distance_m"] = 3.0 * side["reference_distance_m"].get<double>();
  io::writeFileAtomically(dir_ / "walk.json", side.dump(2));
  const auto before = snapshot();
  const CliRun r = runStepfis("tune --quiet --profile " + (dir_ / "profile.json").string() + " --trials " + (dir_ / "walk").string() +
                        " --out " + (dir_ / "tuned.json").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("contradictory references"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'walk'"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
}

TEST_F(CliTune, ModelWithADifferentStructure) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-60cm-1.5hz", "walk");
  fis::Engine oneInput = fis::paperTargetSubjectModel();
  oneInput.inputs.pop_back();
  for (auto& rule : oneInput.rules) rule.antecedents.pop_back();
  io::saveModel(oneInput, dir_ / "one-input.json");
  fis::Engine trapezoids = fis::paperTargetSubjectModel();
  trapezoids.inputs[1].terms[3] = fis::Term::trapezoid("M", 10, 12, 14, 17);
  io::saveModel(trapezoids, dir_ / "trapezoid.json");
  const auto before = snapshot();
  const std::string common = "tune --quiet --profile " + (dir_ / "profile.json").string() + " --trials " + (dir_ / "walk").string() +
                             " --out " + (dir_ / "tuned.json").string() + " --model ";
  CliRun r = runStepfis(common + (dir_ / "one-input.json").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("two-input"), std::string::npos) << r.err;
  r = runStepfis(common + (dir_ / "trapezoid.json").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("only triangular terms can be tuned"), std::string::npos) << r.err;
  r = runStepfis("report --quiet --profile " + (dir_ / "profile.json").string() + " --model " + (dir_ / "one-input.json").string() + " " +
              (dir_ / "walk").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("two-input"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
}

TEST_F(CliTune, UnknownAlgorithmName) {
  const auto before = snapshot();
  const CliRun r = runStepfis("tune --quiet --profile " + (dir_ / "profile.json").string() + " --out " + (dir_ / "tuned.json").string() +
                        " --algorithm BFGS");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown algorithm 'BFGS'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("LN_BOBYQA"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("GN_MLSL_LDS"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
}

TEST_F(CliTune, TunesReportsAndUpdatesTheProfileOnlyWhenAsked) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-30cm-1.5hz", "a");
  copyDemo("design-60cm-1.5hz", "b");
  copyDemo("design-90cm-1.5hz", "c");
  const std::string profile = (dir_ / "profile.json").string();
  const std::string base = "tune --quiet --profile " + profile + " --trials " + (dir_ / "a").string() + " " + (dir_ / "b").string() +
                           " " + (dir_ / "c").string() + " --max-evals 400 --out " + (dir_ / "tuned.json").string() +
                           " --report " + (dir_ / "report.json").string();
  const std::string profileBefore = slurp(dir_ / "profile.json");
  CliRun r = runStepfis(base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "profile.json"), profileBefore);  // no --update-profile: untouched
  EXPECT_NO_THROW((void)io::loadModel(dir_ / "tuned.json"));
  const auto rep = nlohmann::json::parse(io::readTextFile(dir_ / "report.json"));
  EXPECT_EQ(rep["trials"].size(), 3u);
  EXPECT_TRUE(rep.contains("cv_fuzzy"));
  r = runStepfis(base + " --no-cv --update-profile");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto prof = nlohmann::json::parse(io::readTextFile(dir_ / "profile.json"));
  EXPECT_NEAR(prof["weinberg_k"].get<double>(), rep["weinberg_k"].get<double>(), 1e-9);
  r = runStepfis("report --quiet --csv --profile " + profile + " --model " + (dir_ / "tuned.json").string() + " " + (dir_ / "b").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2);
}

TEST_F(CliTune, RecommendedIsTheDocumentedOptionSetAndSmoothnessIsChecked) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-30cm-1.5hz", "a");
  copyDemo("design-90cm-1.5hz", "b");
  const std::string base = "tune --quiet --no-cv --profile " + (dir_ / "profile.json").string() + " --trials " +
                           (dir_ / "a").string() + " " + (dir_ / "b").string() + " --max-evals 300 --out ";
  CliRun r = runStepfis(base + (dir_ / "recommended.json").string() + " --recommended");
  ASSERT_EQ(r.code, 0) << r.err;
  r = runStepfis(base + (dir_ / "explicit.json").string() +
                 " --rules --monotone --pull 5 --smoothness 3 --transient-weight 0.36 --ensemble 8");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "recommended.json"), slurp(dir_ / "explicit.json"));
  // Another smoothness takes another path; the options reach the report's note.
  r = runStepfis(base + (dir_ / "smooth.json").string() + " --recommended --smoothness 1 --report " + (dir_ / "smooth.md").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(dir_ / "smooth.json"), slurp(dir_ / "recommended.json"));
  const std::string note = slurp(dir_ / "smooth.md");
  EXPECT_NE(note.find("smoothness 1"), std::string::npos) << note;
  EXPECT_NE(note.find("ensemble of 8 members"), std::string::npos) << note;
  EXPECT_NE(note.find("differ from their median by"), std::string::npos) << note;
  // --starts beside --recommended replaces its ensemble; both given is an error.
  r = runStepfis(base + (dir_ / "starts.json").string() + " --recommended --starts 2 --max-evals 100");
  ASSERT_EQ(r.code, 0) << r.err;
  r = runStepfis(base + (dir_ / "both.json").string() + " --recommended --starts 2 --ensemble 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--ensemble and --starts"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "both.json"));
  r = runStepfis(base + (dir_ / "zero.json").string() + " --ensemble 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--ensemble"), std::string::npos) << r.err;
  const auto before = snapshot();
  r = runStepfis(base + (dir_ / "bad.json").string() + " --smoothness -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--smoothness"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
}
// A trial whose mounting is estimated with low confidence is refused, with how
// to give the mounting; with the profile's sensor_to_body it is taken.
TEST_F(CliTune, LowConfidenceMountingIsRefused) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-30cm-1.0hz", "slow");  // 1 Hz steps of 30 cm: too little gait for the estimate
  auto side = nlohmann::json::parse(io::readTextFile(dir_ / "slow.json"));
  const std::string mounting = side.at("sensor_to_body");
  side.erase("sensor_to_body");
  io::writeFileAtomically(dir_ / "slow.json", side.dump(2));
  const auto before = snapshot();
  const std::string args = " --trials " + (dir_ / "slow.json").string() + " --out " + (dir_ / "tuned.json").string();
  const CliRun r = runStepfis("tune --quiet --profile " + (dir_ / "profile.json").string() + args);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("'slow'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("low confidence"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--sensor-to-body"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
  ASSERT_EQ(runStepfis("profile new --id tester --sensor-to-body " + mounting + " --out " + (dir_ / "given.json").string()).code, 0);
  const CliRun given = runStepfis("tune --quiet --profile " + (dir_ / "given.json").string() + args);
  EXPECT_EQ(given.err.find("low confidence"), std::string::npos) << given.err;
}

// --workers changes how long, not what: the model file is byte-identical.
// --fit-scales reaches the report; bad worker counts are refused.
TEST_F(CliTune, WorkersGiveTheSameFileAndScalesReachTheReport) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  copyDemo("design-30cm-1.5hz", "a");
  copyDemo("design-90cm-1.5hz", "b");
  const std::string base = "tune --quiet --no-cv --profile " + (dir_ / "profile.json").string() + " --trials " +
                           (dir_ / "a").string() + " " + (dir_ / "b").string() + " --max-evals 200 --recommended --ensemble 3 --out ";
  CliRun r = runStepfis(base + (dir_ / "one.json").string() + " --workers 1");
  ASSERT_EQ(r.code, 0) << r.err;
  r = runStepfis(base + (dir_ / "two.json").string() + " --workers 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "one.json"), slurp(dir_ / "two.json"));
  r = runStepfis(base + (dir_ / "scaled.json").string() + " --fit-scales --report " + (dir_ / "scaled.md").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(dir_ / "scaled.md").find("Scaled the starting model first"), std::string::npos);
  r = runStepfis(base + (dir_ / "bad.json").string() + " --workers -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--workers"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
}

// --one-per-length keeps one marker walk per design length (tuning::onePerLength,
// the workbench's '3 walks' rule: the cadence rising with the length).
TEST_F(CliTune, OnePerLengthTunesOnOneWalkPerDesignLength) {
  if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
  for (const char* stem : {"design-30cm-1.0hz", "design-30cm-1.5hz", "design-30cm-2.0hz", "design-60cm-1.5hz",
                           "design-90cm-1.0hz", "design-90cm-2.0hz"})
    copyDemo(stem, stem);
  const std::string profile = (dir_ / "profile.json").string();
  const std::string base = "tune --quiet --no-cv --max-evals 200 --profile " + profile + " --out " +
                           (dir_ / "tuned.json").string() + " --report " + (dir_ / "report.json").string() + " --trials ";
  CliRun r = runStepfis(base + dir_.string() + " --one-per-length");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> names;
  const auto report = nlohmann::json::parse(io::readTextFile(dir_ / "report.json"));
  for (const auto& t : report["trials"]) names.push_back(t["trial"]);
  std::sort(names.begin(), names.end());
  // 30 cm (the shortest): the slowest of 1.0 / 1.5 / 2.0 Hz; 60 cm: its only walk; 90 cm (the longest): the faster.
  EXPECT_EQ(names, (std::vector<std::string>{"design-30cm-1.0hz", "design-60cm-1.5hz", "design-90cm-2.0hz"}));

  fs::remove(dir_ / "tuned.json");
  r = runStepfis(base + (dir_ / "design-30cm-1.0hz").string() + " " + (dir_ / "design-30cm-2.0hz").string() +
                 " --one-per-length");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("at least 2 lengths"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "tuned.json"));
}
