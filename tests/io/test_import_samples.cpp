// Every vendor sample in ../shared/datasets/vendor-samples imports (or is
// refused for the reason its README gives), with the rate, units and device
// the file states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "io/atomic_file.h"
#include "io/import/read_any.h"
#include "io/io_error.h"
#include "io/recording_reader.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

fs::path samples() { return fs::path(STEPFIS_SHARED_DIR) / "datasets" / "vendor-samples"; }

#define SKIP_WITHOUT_SAMPLES() \
  if (!fs::exists(samples())) GTEST_SKIP() << samples() << " not found (set STEPFIS_SHARED_DIR)"

double norm(const signal::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double medianAccelNorm(const io::Recording& r) {
  std::vector<double> n;
  for (const auto& s : r.samples) n.push_back(norm(s.accel));
  std::nth_element(n.begin(), n.begin() + static_cast<std::ptrdiff_t>(n.size() / 2), n.end());
  return n[n.size() / 2];
}

std::string refusal(const fs::path& p, const io::ImportOptions& o = {}) {
  try {
    (void)io::readAnyRecording(p, o);
  } catch (const io::IoError& e) {
    return e.what();
  }
  return "";
}

io::ImportOptions rate(double hz) {
  io::ImportOptions o;
  o.rateHz = hz;
  return o;
}

}  // namespace

TEST(ImportSamples, XsensOldHeaderTab) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path f = samples() / "xsens_mtmanager_txt" / "MT_012005D6_031-000_00B421AF.txt";
  EXPECT_EQ(io::detectFormat(f), io::VendorFormat::XsensMtManager);
  const io::Recording r = io::readAnyRecording(f);
  ASSERT_TRUE(r.info.importedFrom);
  EXPECT_EQ(r.samples.size(), 3369u);
  EXPECT_EQ(r.info.importedFrom->rateFrom, io::RateSource::Header);
  EXPECT_DOUBLE_EQ(r.info.importedFrom->rateHz, 100.0);
  EXPECT_EQ(r.info.importedFrom->deviceId, "00B421AF");
  EXPECT_EQ(r.info.importedFrom->firmware, "4.0.2");
  EXPECT_NEAR(medianAccelNorm(r), 1.0, 0.05);  // mostly at rest: |a| = 1 g after m/s^2 -> g
  EXPECT_NEAR(r.samples[1].t - r.samples[0].t, 0.01, 1e-12);
}

TEST(ImportSamples, XsensCommaWalkBothSensors) {
  SKIP_WITHOUT_SAMPLES();
  for (const char* name : {"S02-Trial-Walk-1-000_00B40C55.txt", "S02-Trial-Walk-1-000_00B40B91.txt"}) {
    const io::Recording r = io::readAnyRecording(samples() / "xsens_mtmanager_csv" / name);
    EXPECT_EQ(r.samples.size(), 2503u) << name;
    EXPECT_EQ(r.info.importedFrom->firmware, "4.3.4");
    EXPECT_NEAR(r.samples.back().t, 25.02, 1e-9) << name;  // PacketCounter 27626.. without drops
    EXPECT_NEAR(medianAccelNorm(r), 1.0, 0.05) << name;
  }
}

TEST(ImportSamples, Xsens2022WithoutRateIsRefusedThenTakesRateOption) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path tab = samples() / "xsens_mtmanager_txt" / "MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt";
  const fs::path comma = samples() / "xsens_mtmanager_csv" / "MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt";
  for (const fs::path& f : {tab, comma}) {
    EXPECT_NE(refusal(f).find("pass --rate"), std::string::npos) << f;
    const io::Recording r = io::readAnyRecording(f, rate(100));
    EXPECT_EQ(r.info.importedFrom->rateFrom, io::RateSource::Option);
    EXPECT_EQ(r.info.importedFrom->deviceId, "00B42D4B");
    EXPECT_EQ(r.info.importedFrom->firmware, "4.4.0");
  }
  // The comma file has all five packets; the tab file's first has Acc_X = NaN: left out as a gap, with its line.
  const io::Recording c = io::readAnyRecording(comma, rate(100));
  ASSERT_EQ(c.samples.size(), 5u);
  EXPECT_NEAR(c.samples[0].accel[2], 9.922524 / 9.80665, 1e-12);
  const io::Recording t = io::readAnyRecording(tab, rate(100));
  ASSERT_EQ(t.samples.size(), 4u);
  EXPECT_NEAR(t.samples[0].accel[2], 9.938693 / 9.80665, 1e-12);
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_EQ(t.warnings.front().where, tab.string() + ":14");
}

TEST(ImportSamples, XsensLumbarExportEqualsTheDatasetTrial) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path dir = samples() / "xsens_mtmanager_txt" / "movingreality-pp05-exported001";
  const fs::path ref = fs::path(STEPFIS_SHARED_DIR) / "datasets" / "movingreality-lumbar" / "mr-pp05-1Reg01.csv";
  EXPECT_NE(refusal(dir / "MT_01200E62_001-000_00B4778F.txt").find("pass --rate"), std::string::npos);
  const io::Recording want = io::readRecording(ref);
  // The file itself, and the folder with the sensor chosen by its sensorspec.json.
  for (const fs::path& in : {dir / "MT_01200E62_001-000_00B4778F.txt", dir}) {
    const io::Recording got = io::readAnyRecording(in, rate(100));
    ASSERT_EQ(got.samples.size(), want.samples.size()) << in;
    for (std::size_t k = 0; k < want.samples.size(); ++k) {
      ASSERT_EQ(got.samples[k].t, want.samples[k].t) << k;
      ASSERT_EQ(got.samples[k].accel, want.samples[k].accel) << k;
      ASSERT_EQ(got.samples[k].gyro, want.samples[k].gyro) << k;
    }
  }
  io::ImportOptions o = rate(100);
  o.placementFile = dir / "sensorspec.json";
  EXPECT_EQ(io::readAnyRecording(dir, o).info.importedFrom->deviceId, "00B4778F");
}

TEST(ImportSamples, MovellaDotFusionModeIsRefusedWithTheReason) {
  SKIP_WITHOUT_SAMPLES();
  for (const char* name : {"Pelvis_20210820_202113_836.csv", "RTibia_20210820_202113_825.csv"}) {
    const fs::path f = samples() / "movella_dot_csv" / name;
    EXPECT_EQ(io::detectFormat(f), io::VendorFormat::MovellaDot);
    const std::string why = refusal(f);
    EXPECT_NE(why.find("no Acc_X/Gyr_X"), std::string::npos) << why;
    EXPECT_NE(why.find("FreeAcc"), std::string::npos) << why;
    EXPECT_NE(why.find(":12:"), std::string::npos) << why;  // the header line
  }
}

TEST(ImportSamples, ApdmNamedLayoutNeedsASensorWhenNoneIsAtTheWaist) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path f = samples() / "apdm_csv" / "imuData01.csv";
  EXPECT_EQ(io::detectFormat(f), io::VendorFormat::ApdmCsv);
  EXPECT_NE(refusal(f).find("--device"), std::string::npos);
  io::ImportOptions o;
  o.deviceId = "Static";
  const io::Recording r = io::readAnyRecording(f, o);
  EXPECT_EQ(r.samples.size(), 1024u);
  EXPECT_EQ(r.info.importedFrom->rateFrom, io::RateSource::Header);
  EXPECT_DOUBLE_EQ(r.info.importedFrom->rateHz, 128.0);
  EXPECT_NEAR(r.samples[0].accel[2], 9.804986382 / 9.80665, 1e-9);
  EXPECT_NEAR(r.samples[0].gyro[2], -0.008972442 * 180.0 / M_PI, 1e-9);
}

TEST(ImportSamples, ApdmFormat7ChoosesTheLumbarSensor) {
  SKIP_WITHOUT_SAMPLES();
  const io::Recording r = io::readAnyRecording(samples() / "apdm_csv" / "apdm_format7.csv");
  EXPECT_EQ(r.samples.size(), 3u);
  EXPECT_EQ(r.info.importedFrom->deviceId, "5718 (Lumbar)");
  EXPECT_EQ(r.info.importedFrom->rateFrom, io::RateSource::Timestamps);
  EXPECT_NEAR(r.info.importedFrom->rateHz, 128.0, 0.1);  // 7812 us steps
  EXPECT_NEAR(r.samples[0].accel[0], -9.982604 / 9.80665, 1e-9);
}

TEST(ImportSamples, ShimmerCalibratedImportsUncalibratedIsRefused) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path dir = samples() / "shimmer_consensys_csv";
  const io::Recording r = io::readAnyRecording(dir / "pyshimmer_triaxcal_calibrated.csv");
  EXPECT_EQ(r.samples.size(), 2149u);
  EXPECT_EQ(r.info.importedFrom->deviceId, "Shimmer_952D");
  EXPECT_NEAR(r.info.importedFrom->rateHz, 32768.0 / 448.0, 0.05);
  EXPECT_NEAR(r.samples[0].accel[0], -1.8637842870225032 / 9.80665, 1e-12);  // Accel_WR chosen
  EXPECT_NEAR(r.samples[0].gyro[0], -565.3051084816477, 1e-9);               // deg/s as written
  const std::string why = refusal(dir / "pyshimmer_triaxcal_uncalibrated.csv");
  EXPECT_NE(why.find("uncalibrated"), std::string::npos) << why;
  EXPECT_NE(why.find(":3:"), std::string::npos) << why;  // the units row
}

TEST(ImportSamples, PhyphoxPairFromFolderOrFile) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path dir = samples() / "phone_phyphox";
  EXPECT_EQ(io::detectFormat(dir), io::VendorFormat::Phyphox);
  EXPECT_EQ(io::detectFormat(dir / "Gyroscope.csv"), io::VendorFormat::Phyphox);
  const io::Recording r = io::readAnyRecording(dir / "Accelerometer.csv");
  EXPECT_GT(r.samples.size(), 10500u);
  EXPECT_NEAR(r.info.importedFrom->rateHz, 100.7, 0.5);
  EXPECT_NEAR(medianAccelNorm(r), 1.0, 0.1);
}

TEST(ImportSamples, SensorLoggerAndroidUsesTotalAcceleration) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path dir = samples() / "phone_sensorlogger" / "eth_android_2023-03-17";
  EXPECT_EQ(io::detectFormat(dir), io::VendorFormat::SensorLogger);
  const io::Recording r = io::readAnyRecording(dir);
  EXPECT_EQ(r.info.importedFrom->originalFiles.front(), "TotalAcceleration.csv");
  EXPECT_EQ(r.info.importedFrom->deviceId, "SM-A520F");
  EXPECT_NEAR(r.info.importedFrom->rateHz, 50.0, 1.0);
  EXPECT_NEAR(medianAccelNorm(r), 1.0, 0.05);
  EXPECT_GT(r.samples[0].accel[2], 0.9);  // lying face up at the start: +1 g on z (specific force)
}

TEST(ImportSamples, SensorLoggerIosUncalibratedIsNegatedToSpecificForce) {
  SKIP_WITHOUT_SAMPLES();
  for (const char* set : {"parabiomech_ios_2025-12-01", "simorxb_ios_uncalibrated"}) {
    const fs::path dir = samples() / "phone_sensorlogger" / set;
    const io::Recording r = io::readAnyRecording(dir);
    EXPECT_EQ(r.info.importedFrom->originalFiles.front(), "AccelerometerUncalibrated.csv") << set;
    EXPECT_NEAR(r.info.importedFrom->rateHz, 100.0, 2.0) << set;
    EXPECT_NEAR(medianAccelNorm(r), 1.0, 0.1) << set;
  }
  // Core Motion's gravity points down; the specific force at rest points up: opposite on average.
  const fs::path dir = samples() / "phone_sensorlogger" / "parabiomech_ios_2025-12-01";
  const io::Recording r = io::readAnyRecording(dir);
  io::ImportOptions o;
  o.columns = io::ColumnMap{"time", "x", "y", "z", "x", "y", "z"};
  o.accelUnit = io::AccelUnit::MetersPerSecond2;
  o.gyroUnit = io::GyroUnit::RadPerSecond;
  o.timeUnit = io::TimeUnit::Nanoseconds;
  const io::Recording gravity = io::readAnyRecording(dir / "Gravity.csv", o);
  signal::Vec3 a{}, g{};
  for (const auto& s : r.samples)
    for (int i = 0; i < 3; ++i) a[i] += s.accel[i];
  for (const auto& s : gravity.samples)
    for (int i = 0; i < 3; ++i) g[i] += s.accel[i];
  EXPECT_LT(a[0] * g[0] + a[1] * g[1] + a[2] * g[2], 0.0);
}

namespace {

// A copy of `file` in `dir` with its last row cut in the middle, as an interrupted copy leaves it.
fs::path truncatedCopy(const fs::path& file, const fs::path& dir, int& lastLine) {
  std::string text = io::readTextFile(file);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::size_t start = text.rfind('\n') + 1;
  text.resize(start + (text.size() - start) / 2);
  lastLine = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  fs::create_directories(dir);
  std::ofstream(dir / file.filename(), std::ios::binary) << text;
  return dir / file.filename();
}

}  // namespace

TEST(ImportSamples, TruncatedSamplesAreRefusedAtTheirLastLine) {
  SKIP_WITHOUT_SAMPLES();
  const fs::path scratch = fs::temp_directory_path() / ("stepfis-import-truncated-" + std::to_string(::getpid()));
  const std::vector<std::pair<fs::path, io::ImportOptions>> cases = {
      {samples() / "xsens_mtmanager_txt" / "MT_012005D6_031-000_00B421AF.txt", {}},
      {samples() / "xsens_mtmanager_csv" / "S02-Trial-Walk-1-000_00B40C55.txt", {}},
      {samples() / "apdm_csv" / "imuData01.csv", [] { io::ImportOptions o; o.deviceId = "Static"; return o; }()},
      {samples() / "shimmer_consensys_csv" / "pyshimmer_triaxcal_calibrated.csv", {}},
  };
  for (const auto& [file, options] : cases) {
    int lastLine = 0;
    const fs::path cut = truncatedCopy(file, scratch / file.parent_path().filename(), lastLine);
    try {
      (void)io::readAnyRecording(cut, options);
      ADD_FAILURE() << cut << " was not refused";
    } catch (const io::IoError& e) {
      EXPECT_EQ(e.file(), cut.string());
      EXPECT_EQ(e.line(), lastLine) << e.what();
      EXPECT_NE(e.problem().find("truncated file"), std::string::npos) << e.what();
    }
  }
  // A phone logger's stream: the refusal names the stream's file.
  const fs::path logger = scratch / "logger";
  fs::create_directories(logger);
  const fs::path src = samples() / "phone_sensorlogger" / "eth_android_2023-03-17";
  fs::copy_file(src / "Gyroscope.csv", logger / "Gyroscope.csv", fs::copy_options::overwrite_existing);
  int lastLine = 0;
  const fs::path cut = truncatedCopy(src / "TotalAcceleration.csv", logger, lastLine);
  try {
    (void)io::readAnyRecording(logger);
    ADD_FAILURE() << logger << " was not refused";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.file(), cut.string());
    EXPECT_EQ(e.line(), lastLine) << e.what();
  }
  fs::remove_all(scratch);
}
