// stepfis import on the raw MT Manager export of a walk that is also in the
// movingreality-lumbar dataset: the imported trial gives the same steps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"

namespace fs = std::filesystem;

namespace {

using stepfis::testing::runStepfis;
using stepfis::testing::shellQuote;
using stepfis::testing::stepfisBinary;

fs::path shared() { return fs::path(STEPFIS_SHARED_DIR) / "datasets"; }

nlohmann::json stepsOf(const fs::path& trial) {
  const auto r = runStepfis("steps " + shellQuote(trial.string()) + " --json");
  EXPECT_EQ(r.code, 0) << r.err;
  return nlohmann::json::parse(r.out).at("steps");
}

}  // namespace

TEST(CliImport, XsensLumbarExportGivesTheDatasetTrialsSteps) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path raw = shared() / "vendor-samples" / "xsens_mtmanager_txt" / "movingreality-pp05-exported001";
  const fs::path ref = shared() / "movingreality-lumbar" / "mr-pp05-1Reg01.csv";
  if (!fs::exists(raw) || !fs::exists(ref)) GTEST_SKIP() << shared() << " not found (set STEPFIS_SHARED_DIR)";
  const fs::path out = stepfis::testing::testScratchDir("stepfis-cli-import-");
  fs::remove_all(out / "trials");
  const auto r = runStepfis("import " + shellQuote((raw / "MT_01200E62_001-000_00B4778F.txt").string()) +
                            " --rate 100 --subject mr-pp05 --out " + shellQuote((out / "trials").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path imported = out / "trials" / "MT_01200E62_001-000_00B4778F.csv";
  const nlohmann::json got = stepsOf(imported), want = stepsOf(ref);
  ASSERT_GT(want.size(), 100u);
  EXPECT_EQ(got, want);
  const auto side = nlohmann::json::parse(std::ifstream(out / "trials" / "MT_01200E62_001-000_00B4778F.json"));
  EXPECT_EQ(side.at("imported_from").at("device_id"), "00B4778F");
  EXPECT_EQ(side.at("imported_from").at("rate_from"), "option");
  EXPECT_EQ(side.at("imported_from").at("columns").at(3), "Gyr_X");
}
