// APDM Opal .h5 reader on files generated here to APDM's published layouts
// (no real .h5 sample could be obtained; see docs/import/apdm-h5.md).
#include <gtest/gtest.h>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "io/import/apdm_h5.h"
#include "io/io_error.h"
#include "support/temp_dir.h"

namespace stepfis {
namespace {

constexpr double kG = 9.80665;
constexpr std::size_t kN = 256;
constexpr double kRate = 128.0;
constexpr std::uint64_t kStartUs = 1'600'000'000'000'000ull;

// A known signal per sensor: accel (m/s^2) and gyro (rad/s) differ by sensor index.
double accelValue(int sensor, std::size_t k, int axis) { return (axis == 2 ? kG : 0.0) + 0.1 * sensor + 0.01 * axis + 1e-3 * static_cast<double>(k); }
double gyroValue(int sensor, std::size_t k, int axis) { return 0.2 * std::sin(0.05 * static_cast<double>(k) + axis) + 0.01 * sensor; }

void writeMatrix(hid_t loc, const char* name, int sensor, bool gyro, std::size_t rows = kN) {
  std::vector<float> v(rows * 3);  // APDM stores single precision
  for (std::size_t k = 0; k < rows; ++k)
    for (int i = 0; i < 3; ++i) v[3 * k + i] = static_cast<float>(gyro ? gyroValue(sensor, k, i) : accelValue(sensor, k, i));
  const hsize_t dims[2] = {rows, 3};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t d = H5Dcreate2(loc, name, H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
}

void writeTime(hid_t loc, const char* name) {
  std::vector<std::uint64_t> t(kN);
  for (std::size_t k = 0; k < kN; ++k) t[k] = kStartUs + static_cast<std::uint64_t>(std::llround(static_cast<double>(k) * 1e6 / kRate));
  const hsize_t dims[1] = {kN};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t d = H5Dcreate2(loc, name, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  H5Dclose(d);
  H5Sclose(space);
}

void writeStringAttr(hid_t obj, const char* name, const std::vector<std::string>& values, bool scalar) {
  std::size_t len = 1;
  for (const auto& s : values) len = std::max(len, s.size() + 1);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, len);
  std::vector<char> buf(len * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), buf.begin() + static_cast<std::ptrdiff_t>(i * len));
  const hsize_t dims[1] = {values.size()};
  const hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, buf.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

// The same as a variable-length string (HDF5 writers differ in which they use).
void writeVlenStringAttr(hid_t obj, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = value.c_str();
  H5Awrite(a, type, &p);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

void writeNumberAttr(hid_t obj, const char* name, std::uint32_t v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, name, H5T_STD_U32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_UINT32, &v);
  H5Aclose(a);
  H5Sclose(space);
}

struct Sensor {
  std::string id, label;
};

// Format 5: /Sensors/<id>/{Accelerometer,Gyroscope,Time,Configuration}.
void writeV5(const std::string& path, const std::vector<Sensor>& sensors, std::size_t gyroRows = kN, bool vlenLabels = false) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  writeNumberAttr(f, "FileFormatVersion", 5);
  const hid_t root = H5Gcreate2(f, "Sensors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const hid_t g = H5Gcreate2(root, sensors[i].id.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    writeMatrix(g, "Accelerometer", static_cast<int>(i), false);
    writeMatrix(g, "Gyroscope", static_cast<int>(i), true, gyroRows);
    writeMatrix(g, "Magnetometer", static_cast<int>(i), false);
    writeTime(g, "Time");
    const hid_t c = H5Gcreate2(g, "Configuration", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (vlenLabels)
      writeVlenStringAttr(c, "Label 0", sensors[i].label);
    else
      writeStringAttr(c, "Label 0", {sensors[i].label}, true);
    writeNumberAttr(c, "Sample Rate", static_cast<std::uint32_t>(kRate));
    H5Gclose(c);
    H5Gclose(g);
  }
  H5Gclose(root);
  H5Fclose(f);
}

// The older layout: CaseIdList / MonitorLabelList on the root, /<id>/Calibrated/...
void writeOld(const std::string& path, const std::vector<Sensor>& sensors) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  writeNumberAttr(f, "FileFormatVersion", 3);
  std::vector<std::string> ids, labels;
  for (const auto& s : sensors) ids.push_back(s.id), labels.push_back(s.label);
  writeStringAttr(f, "CaseIdList", ids, false);
  writeStringAttr(f, "MonitorLabelList", labels, false);
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const hid_t g = H5Gcreate2(f, sensors[i].id.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    writeNumberAttr(g, "SampleRate", static_cast<std::uint32_t>(kRate));
    writeTime(g, "Time");
    const hid_t c = H5Gcreate2(g, "Calibrated", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    writeMatrix(c, "Accelerometers", static_cast<int>(i), false);
    writeMatrix(c, "Gyroscopes", static_cast<int>(i), true);
    H5Gclose(c);
    H5Gclose(g);
  }
  H5Fclose(f);
}

const std::vector<Sensor> kSet = {{"XI-000101", "Right Foot"}, {"XI-000102", "Lumbar"}, {"XI-000103", "Sternum"}};

void expectSensor(const io::Recording& rec, int sensor) {
  ASSERT_EQ(rec.samples.size(), kN);
  for (std::size_t k : {std::size_t{0}, std::size_t{17}, kN - 1}) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(rec.samples[k].accel[i], accelValue(sensor, k, i) / kG, 1e-6) << "sample " << k;
      EXPECT_NEAR(rec.samples[k].gyro[i], gyroValue(sensor, k, i) * 180.0 / std::numbers::pi, 1e-4) << "sample " << k;
    }
    EXPECT_NEAR(rec.samples[k].t, static_cast<double>(k) / kRate, 1e-6);
  }
  ASSERT_TRUE(rec.info.sampleRateHz);
  EXPECT_DOUBLE_EQ(*rec.info.sampleRateHz, kRate);
  EXPECT_DOUBLE_EQ(rec.info.raw.at("start_time_unix_s").get<double>(), static_cast<double>(kStartUs) * 1e-6);
}

TEST(ApdmH5, FormatFiveDefaultsToTheLumbarSensor) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "v5.h5").string();
  writeV5(file, kSet);
  const io::Recording rec = io::readApdmH5(file, {});
  expectSensor(rec, 1);
  EXPECT_EQ(rec.info.raw.at("imported_from").at("device_id"), "XI-000102");
  EXPECT_EQ(rec.info.raw.at("imported_from").at("label"), "Lumbar");
  EXPECT_TRUE(rec.hasMagnetometer);
}

TEST(ApdmH5, VariableLengthLabelsRead) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "vlen.h5").string();
  writeV5(file, kSet, kN, true);
  const io::Recording rec = io::readApdmH5(file, {});
  expectSensor(rec, 1);
  EXPECT_EQ(rec.info.raw.at("imported_from").at("label"), "Lumbar");
}

TEST(ApdmH5, SensorChosenByIdOrLabel) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "v5.h5").string();
  writeV5(file, kSet);
  io::ImportOptions byId;
  byId.deviceId = "XI-000103";
  expectSensor(io::readApdmH5(file, byId), 2);
  io::ImportOptions byLabel;
  byLabel.deviceId = "right foot";
  expectSensor(io::readApdmH5(file, byLabel), 0);
}

TEST(ApdmH5, OlderLayoutReads) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "old.h5").string();
  writeOld(file, kSet);
  const io::Recording rec = io::readApdmH5(file, {});
  expectSensor(rec, 1);
  EXPECT_FALSE(rec.hasMagnetometer);
}

TEST(ApdmH5, NoLumbarSensorIsRefusedListingTheLabels) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "feet.h5").string();
  writeV5(file, {{"XI-1", "Left Foot"}, {"XI-2", "Right Foot"}});
  try {
    (void)io::readApdmH5(file, {});
    FAIL() << "a file without a lumbar sensor was read";
  } catch (const io::IoError& e) {
    EXPECT_NE(e.problem().find("XI-1 (\"Left Foot\")"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("XI-2 (\"Right Foot\")"), std::string::npos) << e.what();
  }
  io::ImportOptions none;
  none.deviceId = "Lumbar";
  EXPECT_THROW((void)io::readApdmH5(file, none), io::IoError);
}

TEST(ApdmH5, BrokenFilesAreRefused) {
  testing::TempDir dir;
  const std::string shortGyro = (dir.path() / "short.h5").string();
  writeV5(shortGyro, {{"XI-9", "Lumbar"}}, kN - 10);
  try {
    (void)io::readApdmH5(shortGyro, {});
    FAIL() << "datasets of different lengths were read";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.field(), "XI-9");
    EXPECT_NE(e.problem().find("differ in length"), std::string::npos) << e.what();
  }
  const auto text = dir.path() / "text.h5";
  { std::FILE* f = std::fopen(text.string().c_str(), "w"); std::fputs("not hdf5\n", f); std::fclose(f); }
  EXPECT_THROW((void)io::readApdmH5(text, {}), io::IoError);
  EXPECT_THROW((void)io::readApdmH5(dir.path() / "missing.h5", {}), io::IoError);
}

}  // namespace
}  // namespace stepfis
