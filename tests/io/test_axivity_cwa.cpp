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
#include "subject/process.h"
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
              time.size(), errA, errG, errT, subject::resolveSampleRate(rec).value);
  // Values: within half a least significant bit (the file's resolution).
  EXPECT_LT(errA, 0.5 * accelLsb) << "accel max error " << errA << " g";
  EXPECT_LT(errG, 0.5 * gyroLsb) << "gyro max error " << errG << " deg/s";
  // Times: the reference places samples from the whole-second timestamps; this
  // reader also uses the 1/32768 s fraction the block carries, so the two
  // differ by up to about one sample period (measured 16.6 ms); 2 periods allowed.
  EXPECT_LT(errT, 0.020) << "time max difference " << errT << " s";
  // The device clock runs the 100 Hz nominal rate at about 98.4 Hz.
  EXPECT_NEAR(subject::resolveSampleRate(rec).value, 98.4, 0.2);
  EXPECT_EQ(rec.info.raw.at("imported_from").at("device_id"), "6011802");

  // The chain runs on it resampled to 100 Hz, and says so.
  const subject::ProcessedRecording r = subject::processRecording(rec, subject::Subject{});
  EXPECT_DOUBLE_EQ(r.sampleRateHz(), 100.0);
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
  EXPECT_NEAR(subject::resolveSampleRate(rec).value, 100.0, 2.0);
  std::vector<double> norm;
  for (const auto& s : rec.samples) norm.push_back(std::hypot(s.accel[0], s.accel[1], s.accel[2]));
  std::nth_element(norm.begin(), norm.begin() + static_cast<std::ptrdiff_t>(norm.size() / 2), norm.end());
  EXPECT_NEAR(norm[norm.size() / 2], 1.0, 0.1) << "median |a| in g";
  for (const auto& s : rec.samples) ASSERT_EQ(s.gyro, (signal::Vec3{0, 0, 0}));

  // The step chain refuses it, naming the missing gyroscope.
  try {
    (void)subject::processRecording(rec, subject::Subject{});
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
  EXPECT_NEAR(subject::resolveSampleRate(rec).value, 100.0, 3.0);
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


// --- synthetic files for the layouts the samples do not have -----------------

void put16(std::vector<std::uint8_t>& b, std::size_t at, unsigned v) {
  b[at] = static_cast<std::uint8_t>(v & 0xff);
  b[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xff);
}
void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  put16(b, at, v & 0xffff);
  put16(b, at + 2, v >> 16);
}

std::vector<std::uint8_t> header(unsigned hardware, unsigned rateCode = 0x4a) {
  std::vector<std::uint8_t> h(1024, 0xff);
  put16(h, 0, 0x444D);
  put16(h, 2, 1020);
  h[4] = static_cast<std::uint8_t>(hardware);
  put16(h, 5, 1234);
  put16(h, 11, 0xffff);
  h[35] = 0x00;
  h[36] = static_cast<std::uint8_t>(rateCode);
  h[41] = 42;
  return h;
}

// 2020-01-02 03:04:05 packed, + seconds.
std::uint32_t packedTime(unsigned sec) { return (20u << 26) | (1u << 22) | (2u << 17) | (3u << 12) | (4u << 6) | sec; }

void appendBlock(std::vector<std::uint8_t>& file, std::uint32_t sequence, unsigned sec, unsigned numAxesBps, unsigned light,
                 const std::vector<std::int16_t>& values, std::uint32_t packedCount = 0, const std::vector<std::uint32_t>& packed = {},
                 unsigned rateCode = 0x4a) {
  std::vector<std::uint8_t> b(512, 0);
  put16(b, 0, 0x5841);
  put16(b, 2, 508);
  put16(b, 4, 0);  // no fraction
  put32(b, 10, sequence);
  put32(b, 14, packedTime(sec));
  put16(b, 18, light);
  b[24] = static_cast<std::uint8_t>(rateCode);  // 0x4a: 100 Hz
  b[25] = static_cast<std::uint8_t>(numAxesBps);
  put16(b, 26, 0);  // the timestamp is valid at sample 0
  const unsigned axes = numAxesBps >> 4;
  const std::size_t count = packed.empty() ? values.size() / axes : packedCount;
  put16(b, 28, static_cast<unsigned>(count));
  for (std::size_t i = 0; i < values.size(); ++i) put16(b, 30 + 2 * i, static_cast<std::uint16_t>(values[i]));
  for (std::size_t i = 0; i < packed.size(); ++i) put32(b, 30 + 4 * i, packed[i]);
  std::uint16_t sum = 0;
  for (std::size_t k = 0; k < 510; k += 2) sum = static_cast<std::uint16_t>(sum + le16(&b[k]));
  put16(b, 510, static_cast<std::uint16_t>(0x10000 - sum));
  file.insert(file.end(), b.begin(), b.end());
}

TEST(AxivityCwa, Ax3UnpackedAndPackedExponentDecode) {
  std::vector<std::uint8_t> f = header(0x17);
  std::vector<std::int16_t> v;
  for (int k = 0; k < 80; ++k) v.insert(v.end(), {static_cast<std::int16_t>(k), static_cast<std::int16_t>(-256), 256});
  appendBlock(f, 0, 5, 0x32, 0, v);
  // Packed: x = -1, y = +5, z = -512, exponent 2 -> -4, 20, -2048 (1/256 g).
  const std::uint32_t word = (2u << 30) | (0x200u << 20) | (5u << 10) | 0x3ffu;
  appendBlock(f, 1, 6, 0x30, 0, {}, 120, std::vector<std::uint32_t>(120, word));
  // Two configurations in one file are refused; each on its own reads.
  EXPECT_THROW((void)io::parseAxivityCwa(f, "mixed.cwa", {}), io::IoError);
  std::vector<std::uint8_t> unpacked(f.begin(), f.begin() + 1536), packed = header(0x17);
  packed.insert(packed.end(), f.begin() + 1536, f.end());
  const io::Recording u = io::parseAxivityCwa(unpacked, "u.cwa", {});
  ASSERT_EQ(u.samples.size(), 80u);
  EXPECT_FALSE(u.hasGyroscope);
  EXPECT_DOUBLE_EQ(u.samples[7].accel[0], 7.0 / 256);
  EXPECT_DOUBLE_EQ(u.samples[7].accel[1], -1.0);
  EXPECT_DOUBLE_EQ(u.samples[7].accel[2], 1.0);
  EXPECT_NEAR(u.samples[1].t, 0.01, 1e-12);  // a single block: the nominal 100 Hz
  const io::Recording p = io::parseAxivityCwa(packed, "p.cwa", {});
  ASSERT_EQ(p.samples.size(), 120u);
  EXPECT_DOUBLE_EQ(p.samples[3].accel[0], -4.0 / 256);
  EXPECT_DOUBLE_EQ(p.samples[3].accel[1], 20.0 / 256);
  EXPECT_DOUBLE_EQ(p.samples[3].accel[2], -2048.0 / 256);
}

TEST(AxivityCwa, NineAxisBlocksAndTimesBetweenBlocks) {
  std::vector<std::uint8_t> f = header(0x64, 0x48);  // 25 Hz
  // AX6 scale bits: accel n = 3 (1/2048 g), gyro n = 3 (8000 / 8 = 1000 deg/s).
  const unsigned light = (3u << 13) | (3u << 10);
  for (std::uint32_t b = 0; b < 2; ++b) {
    std::vector<std::int16_t> v;
    for (int k = 0; k < 26; ++k) v.insert(v.end(), {100, -100, 32, 2048, 0, -2048, 7, 8, 9});
    appendBlock(f, b, 10 + b, 0x92, light, v, 0, {}, 0x48);  // 26 samples at 25 Hz, blocks one second apart
  }
  const io::Recording r = io::parseAxivityCwa(f, "nine.cwa", {});
  ASSERT_EQ(r.samples.size(), 52u);
  EXPECT_TRUE(r.hasGyroscope);
  ASSERT_TRUE(r.hasMagnetometer);
  EXPECT_DOUBLE_EQ(r.samples[0].gyro[0], 100 * 1000.0 / 32768);
  EXPECT_DOUBLE_EQ(r.samples[0].accel[0], 1.0);
  EXPECT_DOUBLE_EQ(r.samples[0].accel[2], -1.0);
  EXPECT_DOUBLE_EQ(r.magnetometer[0][2], 9.0);
  // The first block's samples spread over the second between the two timestamps.
  EXPECT_NEAR(r.samples[1].t, 1.0 / 26, 1e-9);
  EXPECT_NEAR(r.samples[26].t, 1.0, 1e-9);
  EXPECT_NEAR(r.samples[51].t - r.samples[50].t, 1.0 / 25, 1e-9);  // the last block: nominal rate
  EXPECT_EQ(r.info.raw.at("start_time_utc"), "2020-01-02T03:04:10.000Z");
}

}  // namespace
}  // namespace stepfis
