// Nothing silently wrong from the command line: an absurd sample, data in
// the wrong unit and calibrations or exports that cannot be right are errors
// that say why, not plausible-looking numbers with exit 0.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

class CliPlausibility : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(stepfis::testing::stepfisBinary())) GTEST_SKIP() << "stepfis not built";
    if (!fs::exists(kDemo)) GTEST_SKIP() << "no demo-subject recordings";
    dir_ = stepfis::testing::testScratchDir("stepfis-cli-plausibility-");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // A copy of a demo recording with every accelerometer cell multiplied by accelFactor
  // (and gyro by gyroFactor), or one row's ay replaced.
  fs::path copyScaled(const std::string& stem, double accelFactor, double gyroFactor = 1.0, int rowWithAy = -1,
                      const std::string& ay = "") {
    fs::copy_file(kDemo / (stem + ".json"), dir_ / (stem + ".json"), fs::copy_options::overwrite_existing);
    std::istringstream in(io::readTextFile(kDemo / (stem + ".csv")));
    std::string line, out;
    int row = -1;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') {
        out += line + "\n";
        continue;
      }
      std::vector<std::string> cells;
      std::stringstream ss(line);
      std::string c;
      while (std::getline(ss, c, ',')) cells.push_back(c);
      if (row++ < 0) {
        header = cells;
        out += line + "\n";
        continue;
      }
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string& h = header[i];
        char buf[64];
        if (h == "ax" || h == "ay" || h == "az") {
          std::snprintf(buf, sizeof buf, "%.6g", std::stod(cells[i]) * accelFactor);
          cells[i] = h == "ay" && row - 1 == rowWithAy ? ay : std::string(buf);
        } else if (h == "gx" || h == "gy" || h == "gz") {
          std::snprintf(buf, sizeof buf, "%.6g", std::stod(cells[i]) * gyroFactor);
          cells[i] = buf;
        }
      }
      for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
      out += "\n";
    }
    std::ofstream(dir_ / (stem + ".csv"), std::ios::binary) << out;
    return dir_ / stem;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(CliPlausibility, OneAbsurdSampleIsAnErrorWithItsLine) {
  const fs::path rec = copyScaled("design-60cm-1.5hz", 1.0, 1.0, 100, "1e20");
  for (const std::string cmd : {"inspect ", "steps "}) {
    const CliRun r = runStepfis(cmd + quote(rec.string()));
    EXPECT_NE(r.code, 0) << cmd << r.out;
    EXPECT_TRUE(contains(r.err, "design-60cm-1.5hz.csv:")) << r.err;
    EXPECT_TRUE(contains(r.err, "beyond any accelerometer")) << r.err;
  }
}

TEST_F(CliPlausibility, MetersPerSecondSquaredDeclaredAsGIsRefused) {
  const fs::path rec = copyScaled("design-60cm-1.5hz", 9.80665);
  const CliRun r = runStepfis("steps " + quote(rec.string()));
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.err, "are these m/s^2?")) << r.err;
  const CliRun pdr = runStepfis("pdr " + quote(rec.string()));
  EXPECT_NE(pdr.code, 0);
  EXPECT_TRUE(contains(pdr.err, "are these m/s^2?")) << pdr.err;
}

TEST_F(CliPlausibility, DegreesPerSecondDeclaredAsRadiansIsRefused) {
  const fs::path rec = copyScaled("free-course-1", 1.0, 1.0);
  // Declare the deg/s data as rad/s in the sidecar.
  std::string json = io::readTextFile(rec.string() + ".json");
  const auto unit = json.find("\"deg/s\"");
  ASSERT_NE(unit, std::string::npos);
  json.replace(unit, 7, "\"rad/s\"");
  std::ofstream(rec.string() + ".json", std::ios::binary) << json;
  const CliRun r = runStepfis("steps " + quote(rec.string()));
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.err, "are these deg/s?")) << r.err;
}

TEST_F(CliPlausibility, CalibrateRefusesDataInTheWrongUnit) {
  const fs::path rec = copyScaled("accel-calibration", 9.80665);
  const CliRun r = runStepfis("calibrate accel " + quote(rec.string()) + " --profile " + quote((dir_ / "p.json").string()));
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.err, "m/s^2")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "p.json"));
}

TEST_F(CliPlausibility, ExportCRefusesAHeaderBeyondItsErrorBound) {
  const fs::path model = dir_ / "m.json";
  io::saveModel(fis::paperTargetSubjectModel(), model);
  const CliRun r = runStepfis("export-c " + quote(model.string()) + " --variant lut --lut 2x2 --lut-spacing uniform --out " +
                              quote((dir_ / "m.h").string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.err, "beyond the variant's bound")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "m.h"));
  const CliRun ok = runStepfis("export-c " + quote(model.string()) + " --out " + quote((dir_ / "ok.h").string()));
  EXPECT_EQ(ok.code, 0) << ok.err;
}
