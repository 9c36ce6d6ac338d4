// Importers on files generated here: variants without a real sample (DOT
// with Acc/Gyr, MT Manager counter wrap and SampleTimeFine, generic CSV) and
// broken files (truncated, mis-columned, unit-less), which are refused with
// file, line and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/import/read_any.h"
#include "io/io_error.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

fs::path scratch() { return stepfis::testing::testScratchDir("stepfis-import-"); }

fs::path write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

// The IoError of an import, or nothing.
std::optional<io::IoError> refusal(const fs::path& p, const io::ImportOptions& o = {}) {
  try {
    (void)io::readAnyRecording(p, o);
  } catch (const io::IoError& e) {
    return e;
  }
  return std::nullopt;
}

const char* kXsensHeader =
    "// General information: \n//  MT Manager version: 2019.2.0 \n// Device information: \n//  DeviceId: 00B4AAAA\n"
    "//  Firmware Version: 4.6.0\n// Coordinate system: ENU\n";

std::string xsensRow(int counter, const std::string& fine, double az = 9.80665) {
  return std::to_string(counter) + "\t" + fine + "\t0.1\t0.2\t" + std::to_string(az) + "\t0.01\t0.02\t0.03\n";
}

}  // namespace

TEST(ImportGenerated, XsensCounterWrapsAndDroppedPacketsAreGaps) {
  std::string text = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
  for (int c : {65534, 65535, 0, 1, 3, 4}) text += xsensRow(c, "");
  const fs::path f = write(scratch() / "MT_x_00B4AAAA.txt", text);
  io::ImportOptions o;
  o.rateHz = 100;
  const io::Recording r = io::readAnyRecording(f, o);
  ASSERT_EQ(r.samples.size(), 6u);
  EXPECT_NEAR(r.samples[2].t, 0.02, 1e-12);  // 65535 -> 0 is one packet
  EXPECT_NEAR(r.samples[4].t, 0.05, 1e-12);  // 1 -> 3: one packet dropped
  bool reported = false;
  for (const auto& w : r.warnings)
    if (w.where == f.string() + ":12" && w.message.find("1 packet(s) dropped") != std::string::npos) reported = true;
  EXPECT_TRUE(reported) << "no dropped-packet warning naming line 12";
  EXPECT_NEAR(r.samples[0].gyro[0], 0.01 * 180.0 / M_PI, 1e-12);
  EXPECT_NEAR(r.samples[0].accel[2], 1.0, 1e-6);
}

TEST(ImportGenerated, XsensRateFromSampleTimeFineWhenNoRateLine) {
  std::string text = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
  for (int k = 0; k < 20; ++k) text += xsensRow(k, std::to_string(1000000 + 50 * k));  // 50 ticks of 100 us = 200 Hz
  const io::Recording r = io::readAnyRecording(write(scratch() / "MT_x_00B4AAAA.txt", text));
  EXPECT_EQ(r.info.importedFrom->rateFrom, io::RateSource::SampleTimeFine);
  EXPECT_NEAR(r.info.importedFrom->rateHz, 200.0, 1e-9);
  // --rate wins over every rate in the file.
  io::ImportOptions o;
  o.rateHz = 100;
  EXPECT_EQ(io::readAnyRecording(write(scratch() / "MT_x_00B4AAAA.txt", text), o).info.importedFrom->rateFrom, io::RateSource::Option);
}

TEST(ImportGenerated, XsensTruncatedLastRowIsRefusedWithItsLine) {
  std::string text = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
  text += xsensRow(0, "") + xsensRow(1, "") + "2\t\t0.1\t0.2";
  const fs::path f = write(scratch() / "MT_x_00B4AAAA.txt", text);
  io::ImportOptions o;
  o.rateHz = 100;
  const auto e = refusal(f, o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), f.string());
  EXPECT_EQ(e->line(), 10);
  EXPECT_NE(e->problem().find("truncated"), std::string::npos) << e->what();
}

TEST(ImportGenerated, XsensWithoutGyroscopeIsRefusedNamingTheColumn) {
  const std::string text = std::string(kXsensHeader) + "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\n0\t1\t2\t3\n";
  const auto e = refusal(write(scratch() / "MT_x_00B4AAAA.txt", text));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 7);
  EXPECT_NE(e->problem().find("no Gyr_X column"), std::string::npos) << e->what();
}

TEST(ImportGenerated, XsensNotANumberNamesLineAndColumn) {
  std::string text = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
  text += xsensRow(0, "") + "1\t\t0.1\t0,2\t9.8\t0\t0\t0\n";
  io::ImportOptions o;
  o.rateHz = 100;
  const auto e = refusal(write(scratch() / "MT_x_00B4AAAA.txt", text), o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 9);
  EXPECT_NE(e->problem().find("Acc_Y"), std::string::npos) << e->what();
}

TEST(ImportGenerated, XsensNaNPacketIsAGapNotAValue) {
  std::string text = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
  text += xsensRow(0, "") + "1\t\t0.1\tNaN\t9.8\t0\t0\t0\n" + xsensRow(2, "");
  io::ImportOptions o;
  o.rateHz = 100;
  const fs::path f = write(scratch() / "MT_x_00B4AAAA.txt", text);
  const io::Recording r = io::readAnyRecording(f, o);
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_NEAR(r.samples[1].t, 0.02, 1e-12);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.front().where, f.string() + ":9");
}

TEST(ImportGenerated, XsensSetNeedsADeviceOrAPlacementMap) {
  const fs::path dir = scratch() / "set";
  std::string text = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n" + xsensRow(0, "") + xsensRow(1, "");
  write(dir / "MT_x_00B40001.txt", text);
  write(dir / "MT_x_00B40002.txt", text);
  io::ImportOptions o;
  o.rateHz = 100;
  const auto e = refusal(dir, o);
  ASSERT_TRUE(e);
  EXPECT_NE(e->problem().find("00B40001, 00B40002"), std::string::npos) << e->what();
  o.deviceId = "00b40002";
  EXPECT_EQ(io::readAnyRecording(dir, o).info.importedFrom->originalFiles.front(), "MT_x_00B40002.txt");
  o.deviceId.reset();
  write(dir / "sensorspec.json", R"({"leftfoot": "00B40001.txt", "pelvis": "00B40002.txt"})");
  EXPECT_EQ(io::readAnyRecording(dir, o).info.importedFrom->originalFiles.front(), "MT_x_00B40002.txt");
  // A single file that the map names a foot is not taken as the waist sensor.
  o.placementFile = dir / "sensorspec.json";
  const auto foot = refusal(dir / "MT_x_00B40001.txt", o);
  ASSERT_TRUE(foot);
  EXPECT_NE(foot->problem().find("leftfoot"), std::string::npos) << foot->what();
}

// Movella's published export layout for the custom modes with calibrated inertial data:
// Acc in m/s^2, Gyr in deg/s, SampleTimeFine in microseconds (DOT user manual).
TEST(ImportGenerated, MovellaDotWithAccAndGyr) {
  std::string text = "sep=,\nDeviceTag:,Waist\nFirmwareVersion:,2.0.0\nAppVersion:,2021.0\nOutputRate:,120Hz\n"
                     "Measurement Mode:,Custom Mode 4\n\nPacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n";
  for (int k = 0; k < 10; ++k)
    text += std::to_string(k + 1) + "," + std::to_string((4294960000LL + 8333LL * k) % 4294967296LL) + ",0,0,9.80665,10,0,-5\n";
  const io::Recording r = io::readAnyRecording(write(scratch() / "Waist.csv", text));
  ASSERT_EQ(r.samples.size(), 10u);
  EXPECT_EQ(r.info.importedFrom->deviceId, "Waist");
  EXPECT_EQ(r.info.importedFrom->rateFrom, io::RateSource::Header);
  EXPECT_DOUBLE_EQ(r.info.importedFrom->rateHz, 120.0);
  EXPECT_NEAR(r.samples[9].t, 9 * 8333e-6, 1e-9);  // SampleTimeFine wrapped at 2^32 between rows 1 and 2
  EXPECT_NEAR(r.samples[0].accel[2], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.samples[0].gyro[0], 10.0);
}

TEST(ImportGenerated, GenericCsvThroughAColumnMap) {
  const fs::path f = write(scratch() / "log.csv", "# my logger\nms;AX;AY;AZ;GX;GY;GZ\n0;0;0;1;0;0;90\n10;0;0;1;0;0;90\n20;0;0;1;0;0;90\n");
  io::ImportOptions o;
  o.columns = io::parseColumnMap("t=ms,ax=AX,ay=AY,az=AZ,gx=#5,gy=GY,gz=GZ");
  o.accelUnit = io::AccelUnit::G;
  o.gyroUnit = io::GyroUnit::DegPerSecond;
  // The time unit is not in the header: refused until given.
  const auto e = refusal(f, o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 2);
  EXPECT_NE(e->problem().find("--time-unit"), std::string::npos) << e->what();
  o.timeUnit = io::TimeUnit::Milliseconds;
  const io::Recording r = io::readAnyRecording(f, o);
  EXPECT_NEAR(r.info.importedFrom->rateHz, 100.0, 1e-6);
  EXPECT_DOUBLE_EQ(r.samples[2].t, 0.02);
  EXPECT_DOUBLE_EQ(r.samples[1].gyro[2], 90.0);
}

TEST(ImportGenerated, UnitlessGenericCsvIsRefused) {
  const fs::path f = write(scratch() / "log.csv", "t (s),ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n0.01,0,0,1,0,0,0\n");
  io::ImportOptions o;
  o.columns = io::parseColumnMap("t=t (s),ax=ax,ay=ay,az=az,gx=gx,gy=gy,gz=gz");
  const auto e = refusal(f, o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), f.string());
  EXPECT_EQ(e->line(), 1);
  EXPECT_NE(e->problem().find("--accel-unit"), std::string::npos) << e->what();
}

TEST(ImportGenerated, MisColumnedRowIsRefusedWithItsLine) {
  const fs::path f = write(scratch() / "log.csv", "t [s],ax [g],ay [g],az [g],gx [deg/s],gy [deg/s],gz [deg/s]\n0,0,0,1,0,0,0\n0.01,0,0,1,0,0\n0.02,0,0,1,0,0,0\n");
  io::ImportOptions o;
  o.columns = io::parseColumnMap("t=t [s],ax=ax [g],ay=ay [g],az=az [g],gx=gx [deg/s],gy=gy [deg/s],gz=gz [deg/s]");
  const auto e = refusal(f, o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 3);
  EXPECT_NE(e->problem().find("row has 6 cells, the header has 7"), std::string::npos) << e->what();
}

TEST(ImportGenerated, PhoneLoggerWithoutGravityIsRefused) {
  const fs::path dir = scratch() / "logger";
  write(dir / "Accelerometer.csv", "time,seconds_elapsed,z,y,x\n1000000000,0,0,0,0\n1010000000,0.01,0,0,0\n");
  write(dir / "Gyroscope.csv", "time,seconds_elapsed,z,y,x\n1000000000,0,0,0,0\n1010000000,0.01,0,0,0\n");
  EXPECT_EQ(io::detectFormat(dir), io::VendorFormat::SensorLogger);
  const auto e = refusal(dir);
  ASSERT_TRUE(e);
  EXPECT_NE(e->problem().find("gravity removed"), std::string::npos) << e->what();
}

TEST(ImportGenerated, PhoneStreamsAreAlignedOnTheAccelerometerClock) {
  const fs::path dir = scratch() / "logger";
  // Accelerometer at 0, 10, ..., 90 ms; gyroscope at 5, 25, 45, ... ms ramping 0, 2, 4, ... rad/s.
  std::string acc = "time,seconds_elapsed,z,y,x\n", gyr = acc;
  for (int k = 0; k < 10; ++k) acc += std::to_string(1000000000LL + 10000000LL * k) + ",0,9.80665,0,0\n";
  for (int k = 0; k < 5; ++k) gyr += std::to_string(1005000000LL + 20000000LL * k) + ",0," + std::to_string(2 * k) + ",0,0\n";
  write(dir / "TotalAcceleration.csv", acc);
  write(dir / "Gyroscope.csv", gyr);
  const io::Recording r = io::readAnyRecording(dir);
  // Common span 5..85 ms: the accelerometer samples at 10..80 ms.
  ASSERT_EQ(r.samples.size(), 8u);
  EXPECT_NEAR(r.samples[0].t, 0.0, 1e-12);
  EXPECT_NEAR(r.samples[0].gyro[2], 0.5 * 180.0 / M_PI, 1e-6);  // at 10 ms: a quarter of the way from 0 to 2 rad/s
  EXPECT_NEAR(r.samples[0].accel[2], 1.0, 1e-12);
}

TEST(ImportGenerated, FailedImportWritesNothingAndNothingIsOverwritten) {
  const auto bin = stepfis::testing::stepfisBinary();
  if (!fs::exists(bin)) GTEST_SKIP() << bin << " not built";
  const fs::path dir = scratch();
  std::string good = std::string(kXsensHeader) + "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
  for (int k = 0; k < 50; ++k) good += xsensRow(k, "");
  const fs::path a = write(dir / "in" / "MT_a_00B40001.txt", good);
  const fs::path b = write(dir / "in" / "MT_b_00B40002.txt", good + "50\t\t0.1");
  const fs::path out = dir / "out";
  using stepfis::testing::shellQuote;
  auto r = stepfis::testing::runStepfis("import " + shellQuote(a.string()) + " " + shellQuote(b.string()) + " --rate 100 --out " + shellQuote(out.string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("MT_b_00B40002.txt:58"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a failed import wrote something";
  r = stepfis::testing::runStepfis("import " + shellQuote(a.string()) + " --rate 100 --subject s1 --out " + shellQuote(out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "MT_a_00B40001.json"));
  const auto before = fs::last_write_time(out / "MT_a_00B40001.csv");
  r = stepfis::testing::runStepfis("import " + shellQuote(a.string()) + " --rate 100 --out " + shellQuote(out.string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(out / "MT_a_00B40001.csv"), before);
}
