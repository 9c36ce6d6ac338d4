// Axivity .cwa reader on the vendor samples (../shared/datasets/vendor-samples/axivity_cwa).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/import/axivity_cwa.h"
#include "io/io_error.h"
#include "io/recording_reader.h"
#include "io/recording_writer.h"
#include "signal/process_recording.h"
#include "support/temp_dir.h"

namespace stepfis {
namespace {

const std::filesystem::path kDir = std::filesystem::path(STEPFIS_SHARED_DIR) / "datasets/vendor-samples/axivity_cwa";

std::vector<std::uint8_t> bytesOf(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t le32(const std::uint8_t* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24); }
std::uint16_t le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

// The members of a .npz (a zip of .npy files), stored uncompressed as numpy's savez writes them.
std::map<std::string, std::vector<std::uint8_t>> zipMembers(const std::vector<std::uint8_t>& z) {
  std::size_t eocd = z.size() - 22;
  while (eocd > 0 && le32(&z[eocd]) != 0x06054b50) --eocd;
  if (le32(&z[eocd]) != 0x06054b50) throw std::runtime_error("npz: no end of central directory");
  std::size_t cd = le32(&z[eocd + 16]);
  const int n = le16(&z[eocd + 10]);
  std::map<std::string, std::vector<std::uint8_t>> out;
  for (int i = 0; i < n; ++i) {
    if (le32(&z[cd]) != 0x02014b50) throw std::runtime_error("npz: bad central directory");
    const int method = le16(&z[cd + 10]);
    const std::uint32_t size = le32(&z[cd + 20]);
    const int nameLen = le16(&z[cd + 28]), extraLen = le16(&z[cd + 30]), commentLen = le16(&z[cd + 32]);
    const std::uint32_t local = le32(&z[cd + 42]);
    const std::string name(reinterpret_cast<const char*>(&z[cd + 46]), static_cast<std::size_t>(nameLen));
    if (method != 0) throw std::runtime_error("npz: member " + name + " is compressed");
    const std::size_t data = local + 30 + le16(&z[local + 26]) + le16(&z[local + 28]);
    out[name].assign(z.begin() + static_cast<std::ptrdiff_t>(data), z.begin() + static_cast<std::ptrdiff_t>(data + size));
    cd += 46 + static_cast<std::size_t>(nameLen + extraLen + commentLen);
  }
  return out;
}

// A little-endian float64 .npy array, flattened in C order.
std::vector<double> npyDoubles(const std::vector<std::uint8_t>& b) {
  if (b.size() < 10 || std::memcmp(b.data(), "\x93NUMPY", 6) != 0) throw std::runtime_error("not a .npy");
  const bool v1 = b[6] == 1;
  const std::size_t headerLen = v1 ? le16(&b[8]) : le32(&b[8]);
  const std::size_t start = (v1 ? 10 : 12) + headerLen;
  const std::string header(reinterpret_cast<const char*>(&b[v1 ? 10 : 12]), headerLen);
  if (header.find("'<f8'") == std::string::npos || header.find("'fortran_order': False") == std::string::npos)
    throw std::runtime_error("npy: expected C-order <f8, got " + header);
  std::vector<double> v((b.size() - start) / 8);
  std::memcpy(v.data(), &b[start], v.size() * 8);
  return v;
}

TEST(AxivityCwa, Ax6SampleMatchesItsDecodedReference) {
  const auto cwa = kDir / "skdh_ax6_sample.cwa";
  if (!std::filesystem::exists(cwa)) GTEST_SKIP() << "vendor samples not found under " << kDir;
  const io::Recording rec = io::readAxivityCwa(cwa, {});
  const auto npz = zipMembers(bytesOf(kDir / "skdh_ax6_data.npz"));
  const std::vector<double> accel = npyDoubles(npz.at("accel.npy")), gyro = npyDoubles(npz.at("gyro.npy")),
                            time = npyDoubles(npz.at("time.npy"));
  ASSERT_EQ(rec.samples.size(), time.size());
  ASSERT_EQ(accel.size(), 3 * time.size());
  EXPECT_TRUE(rec.hasGyroscope);
  const double start = rec.info.raw.at("start_time_unix_s").get<double>();
  const double accelLsb = 1.0 / 2048, gyroLsb = 2000.0 / 32768;
  double errA = 0, errG = 0, errT = 0;
  for (std::size_t k = 0; k < time.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      errA = std::max(errA, std::abs(rec.samples[k].accel[i] - accel[3 * k + i]));
      errG = std::max(errG, std::abs(rec.samples[k].gyro[i] - gyro[3 * k + i]));
    }
    errT = std::max(errT, std::abs(rec.samples[k].t + start - time[k]));
  }
  std::printf("skdh AX6: %zu samples; max |error| accel %.3g g, gyro %.3g deg/s, time %.4f s; %.3f Hz measured\n",
              time.size(), errA, errG, errT, signal::measuredSampleRate(rec));
  // Values: within half a least significant bit (the file's resolution).
  EXPECT_LT(errA, 0.5 * accelLsb) << "accel max error " << errA << " g";
  EXPECT_LT(errG, 0.5 * gyroLsb) << "gyro max error " << errG << " deg/s";
  // Times: the reference places samples from the whole-second timestamps; this
  // reader also uses the 1/32768 s fraction the block carries, so the two
  // differ by up to about one sample period (measured 16.6 ms); 2 periods allowed.
  EXPECT_LT(errT, 0.020) << "time max difference " << errT << " s";
  // The device clock runs the 100 Hz nominal rate at about 98.4 Hz.
  EXPECT_NEAR(signal::measuredSampleRate(rec), 98.4, 0.2);
  EXPECT_EQ(rec.info.raw.at("imported_from").at("device_id"), "6011802");

  // The chain runs on it resampled to 100 Hz, and says so.
  const signal::ProcessResult r = signal::processRecording(rec, {});
  EXPECT_DOUBLE_EQ(r.sampleRateHz, 100.0);
  bool said = false;
  for (const auto& w : r.warnings) said = said || w.find("resampled to 100 Hz") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(AxivityCwa, Ax3PackedWalkImportsWithoutGyroscope) {
  const auto cwa = kDir / "openmovement_example-610-steps.cwa";
  if (!std::filesystem::exists(cwa)) GTEST_SKIP() << "vendor samples not found under " << kDir;
  io::Recording rec = io::readAxivityCwa(cwa, {});
  EXPECT_EQ(rec.samples.size(), 71400u);
  EXPECT_FALSE(rec.hasGyroscope);
  EXPECT_NEAR(signal::measuredSampleRate(rec), 100.0, 2.0);
  std::vector<double> norm;
  for (const auto& s : rec.samples) norm.push_back(std::hypot(s.accel[0], s.accel[1], s.accel[2]));
  std::nth_element(norm.begin(), norm.begin() + static_cast<std::ptrdiff_t>(norm.size() / 2), norm.end());
  EXPECT_NEAR(norm[norm.size() / 2], 1.0, 0.1) << "median |a| in g";
  for (const auto& s : rec.samples) ASSERT_EQ(s.gyro, (signal::Vec3{0, 0, 0}));

  // The step chain refuses it, naming the missing gyroscope.
  try {
    (void)signal::processRecording(rec, {});
    FAIL() << "processRecording ran on a recording without a gyroscope";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no gyroscope"), std::string::npos) << e.what();
  }

  // Written as an accelerometer-only trial (no gx, gy, gz; "gyroscope": false) and read back.
  testing::TempDir dir;
  rec.info.subject = "ax3";
  io::writeRecording(rec, dir.path() / "walk");
  std::ifstream csv(dir.path() / "walk.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,ax,ay,az");
  const io::Recording back = io::readRecording(dir.path() / "walk.csv");
  EXPECT_FALSE(back.hasGyroscope);
  for (const auto& w : back.warnings) EXPECT_EQ(w.message.find("column g"), std::string::npos) << w.message;
  EXPECT_EQ(back.samples.size(), rec.samples.size());
  EXPECT_NEAR(back.samples[5000].accel[2], rec.samples[5000].accel[2], 1e-5);
}

TEST(AxivityCwa, GgirAx6FileImports) {
  const auto cwa = kDir / "GGIRread_ax6_testfile.cwa";
  if (!std::filesystem::exists(cwa)) GTEST_SKIP() << "vendor samples not found under " << kDir;
  const io::Recording rec = io::readAxivityCwa(cwa, {});
  EXPECT_EQ(rec.samples.size(), 11320u);
  EXPECT_TRUE(rec.hasGyroscope);
  EXPECT_DOUBLE_EQ(rec.info.raw.at("imported_from").at("gyro_lsb_dps").get<double>(), 250.0 / 32768);
  EXPECT_NEAR(signal::measuredSampleRate(rec), 100.0, 3.0);
}

TEST(AxivityCwa, TruncatedAndCorruptedFilesAreRefusedNamingTheBlock) {
  const auto cwa = kDir / "skdh_ax6_sample.cwa";
  if (!std::filesystem::exists(cwa)) GTEST_SKIP() << "vendor samples not found under " << kDir;
  std::vector<std::uint8_t> bytes = bytesOf(cwa);
  const std::size_t blocks = (bytes.size() - 1024) / 512;

  std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 100);
  try {
    (void)io::parseAxivityCwa(cut, "cut.cwa", {});
    FAIL() << "a truncated file was read";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.file(), "cut.cwa");
    EXPECT_EQ(e.field(), "block " + std::to_string(blocks - 1) + " (byte offset " + std::to_string(1024 + 512 * (blocks - 1)) + ")");
    EXPECT_NE(e.problem().find("truncated"), std::string::npos) << e.what();
  }

  std::vector<std::uint8_t> bad = bytes;
  bad[1024 + 5 * 512 + 100] ^= 0x10;  // one bit of a sample in block 5
  try {
    (void)io::parseAxivityCwa(bad, "bad.cwa", {});
    FAIL() << "a block with a wrong checksum was read";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.field(), "block 5 (byte offset 3584)");
    EXPECT_NE(e.problem().find("checksum"), std::string::npos) << e.what();
  }

  std::vector<std::uint8_t> header(bytes.begin(), bytes.begin() + 1000);
  EXPECT_THROW((void)io::parseAxivityCwa(header, "short.cwa", {}), io::IoError);
  std::vector<std::uint8_t> notCwa = bytes;
  notCwa[0] = 'X';
  EXPECT_THROW((void)io::parseAxivityCwa(notCwa, "x.cwa", {}), io::IoError);
}

}  // namespace
}  // namespace stepfis
