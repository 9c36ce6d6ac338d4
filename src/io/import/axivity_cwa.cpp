#include "io/import/axivity_cwa.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <vector>

#include "io/io_error.h"

namespace stepfis::io {

namespace {

constexpr std::size_t kHeaderBytes = 1024;
constexpr std::size_t kBlockBytes = 512;
constexpr std::size_t kSampleBytes = 480;    // raw sample area of a data block
constexpr std::size_t kSampleOffset = 30;

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::int16_t s16(const std::uint8_t* p) { return static_cast<std::int16_t>(u16(p)); }

std::string hex(unsigned v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%0*X", digits, v);
  return buf;
}

// The packed RTC value YYYYYYMM MMDDDDDh hhhhmmmm mmssssss (year from 2000), as Unix seconds.
std::optional<double> unpackTimestamp(std::uint32_t v) {
  using namespace std::chrono;
  const year_month_day ymd{year{static_cast<int>((v >> 26) & 0x3f) + 2000}, month{(v >> 22) & 0x0f},
                           day{(v >> 17) & 0x1f}};
  const unsigned h = (v >> 12) & 0x1f, m = (v >> 6) & 0x3f, s = v & 0x3f;
  if (v == 0 || !ymd.ok() || h > 23 || m > 59 || s > 59) return std::nullopt;
  const auto t = sys_days{ymd} + hours{h} + minutes{m} + seconds{s};
  return static_cast<double>(duration_cast<seconds>(t.time_since_epoch()).count());
}

// Sampling rate code: 3200 / 2^(15 - low nibble) Hz.
double rateFromCode(std::uint8_t code) { return 3200.0 / static_cast<double>(1u << (15 - (code & 0x0f))); }

struct Header {
  unsigned hardwareType = 0;
  std::uint32_t deviceId = 0;
  std::uint32_t sessionId = 0;
  unsigned sensorConfig = 0;
  double nominalRateHz = 0.0;
  unsigned firmware = 0;
  [[nodiscard]] bool isAx6() const { return hardwareType == 0x64; }
};

Header parseHeader(std::span<const std::uint8_t> b, const std::string& file) {
  if (b.size() < kHeaderBytes)
    throw IoError(file, 0, "header", "the file has " + std::to_string(b.size()) +
                                         " bytes, less than the 1024-byte header: not a .cwa recording or truncated");
  const std::uint8_t* p = b.data();
  if (u16(p) != 0x444D) throw IoError(file, 0, "header", "does not start with \"MD\" (found " + hex(u16(p), 4) + "): not a .cwa file");
  if (u16(p + 2) != 1020) throw IoError(file, 0, "header", "header length " + std::to_string(u16(p + 2)) + ", expected 1020");
  Header h;
  h.hardwareType = p[4];
  const std::uint16_t upper = u16(p + 11);
  h.deviceId = u16(p + 5) | (upper == 0xffff ? 0u : static_cast<std::uint32_t>(upper) << 16);
  h.sessionId = u32(p + 7);
  h.sensorConfig = p[35];
  h.nominalRateHz = rateFromCode(p[36]);
  h.firmware = p[41];
  return h;
}

// What one data block says about its samples.
struct BlockLayout {
  unsigned axes = 3;        // 3: accel; 6: gyro then accel; 9: gyro, accel, magnetometer
  unsigned packing = 2;     // 0: 3 x 10-bit + exponent in 32 bits; 2: 16-bit signed
  double rateHz = 0.0;
  double accelLsbG = 1.0 / 256;
  double gyroLsbDps = 0.0;  // 0: no gyroscope
  [[nodiscard]] bool operator==(const BlockLayout&) const = default;
};

struct Block {
  BlockLayout layout;
  std::uint32_t sequence = 0;
  // Time of the block's sample 0: wholeUnixS + offsetS, kept apart so that
  // differences between blocks keep sub-microsecond precision.
  double wholeUnixS = 0.0;
  double offsetS = 0.0;
  std::size_t count = 0;
};

std::string where(std::size_t index) {
  return "block " + std::to_string(index) + " (byte offset " + std::to_string(kHeaderBytes + index * kBlockBytes) + ")";
}

// Gyro full scale: 8000 / 2^n deg/s, from the block's scale bits, else the header's sensor configuration.
double gyroLsb(unsigned blockBits, const Header& h) {
  unsigned n = blockBits;
  if (n == 0 && h.sensorConfig != 0x00 && h.sensorConfig != 0xff) n = h.sensorConfig & 0x0f;
  if (n == 0) return 0.0;
  return 8000.0 / static_cast<double>(1u << n) / 32768.0;
}

Block parseBlockHeader(const std::uint8_t* p, std::size_t index, const Header& h, const std::string& file) {
  const std::string at = where(index);
  if (u16(p) != 0x5841) throw IoError(file, 0, at, "not a data block: starts with " + hex(u16(p), 4) + ", expected \"AX\"");
  if (u16(p + 2) != 508) throw IoError(file, 0, at, "block length " + std::to_string(u16(p + 2)) + ", expected 508");
  std::uint16_t sum = 0;
  for (std::size_t k = 0; k < kBlockBytes; k += 2) sum = static_cast<std::uint16_t>(sum + u16(p + k));
  if (sum != 0) throw IoError(file, 0, at, "checksum fails (16-bit word sum " + hex(sum, 4) + ", expected 0x0000): the block is corrupted");

  Block b;
  b.sequence = u32(p + 10);
  const std::uint16_t light = u16(p + 18);
  b.layout.rateHz = rateFromCode(p[24]);
  b.layout.axes = p[25] >> 4;
  b.layout.packing = p[25] & 0x0f;
  b.count = u16(p + 28);
  if (b.layout.axes != 3 && b.layout.axes != 6 && b.layout.axes != 9)
    throw IoError(file, 0, at, "unknown axis count " + std::to_string(b.layout.axes) + " (expected 3, 6 or 9)");
  if (!(b.layout.packing == 2 || (b.layout.packing == 0 && b.layout.axes == 3)))
    throw IoError(file, 0, at, "unknown sample packing " + hex(p[25], 2));
  const std::size_t bytesPerSample = b.layout.packing == 0 ? 4 : 2 * b.layout.axes;
  if (b.count * bytesPerSample > kSampleBytes)
    throw IoError(file, 0, at, std::to_string(b.count) + " samples do not fit in a block (" + std::to_string(kSampleBytes / bytesPerSample) + " at most)");
  // Packed values are in 1/256 g; unpacked ones in 1/2^(8+n) g, n the top 3 scale bits.
  b.layout.accelLsbG = b.layout.packing == 0 ? 1.0 / 256 : 1.0 / static_cast<double>(1u << (8 + (light >> 13)));
  if (b.layout.axes >= 6) {
    b.layout.gyroLsbDps = gyroLsb((light >> 10) & 0x07, h);
    if (b.layout.gyroLsbDps == 0.0) throw IoError(file, 0, at, "gyroscope samples without a gyroscope range (scale bits and header both 0)");
  }

  const auto whole = unpackTimestamp(u32(p + 14));
  if (!whole) throw IoError(file, 0, at, "invalid timestamp " + hex(u32(p + 14), 8));
  // The whole-second timestamp is valid at sample timestampOffset; when the top bit of
  // deviceFractional is set, the time is whole + fraction, and the device lowered the offset by
  // the whole samples that the fraction spans (so readers ignoring the fraction stay within a
  // sample): that shift is undone here.
  double offset = s16(p + 26);
  double t = *whole;
  const std::uint16_t fractional = u16(p + 4);
  if (fractional & 0x8000) {
    const std::uint32_t frac16 = static_cast<std::uint32_t>(fractional & 0x7fff) << 1;
    t += frac16 / 65536.0;  // exact in a double at this magnitude (16 fraction bits)
    offset += static_cast<double>((frac16 * static_cast<std::uint32_t>(b.layout.rateHz)) >> 16);
  }
  b.wholeUnixS = *whole;
  b.offsetS = t - *whole - offset / b.layout.rateHz;
  return b;
}

signal::Vec3 unpackPacked(std::uint32_t v) {
  const int exponent = static_cast<int>(v >> 30);
  auto axis = [&](int shift) {
    int x = static_cast<int>((v >> shift) & 0x3ff);
    if (x & 0x200) x -= 0x400;  // 10-bit two's complement
    return static_cast<double>(x * (1 << exponent));
  };
  return {axis(0), axis(10), axis(20)};
}

void appendSamples(const std::uint8_t* p, const Block& b, Recording& rec) {
  const std::uint8_t* d = p + kSampleOffset;
  const BlockLayout& L = b.layout;
  for (std::size_t i = 0; i < b.count; ++i) {
    signal::ImuSample s;
    if (L.packing == 0) {
      const signal::Vec3 a = unpackPacked(u32(d + 4 * i));
      for (int k = 0; k < 3; ++k) s.accel[k] = a[k] * L.accelLsbG;
    } else {
      const std::uint8_t* q = d + 2 * L.axes * i;
      const std::uint8_t* acc = L.axes == 3 ? q : q + 6;  // 6 and 9 axes: gyro first
      for (int k = 0; k < 3; ++k) s.accel[k] = s16(acc + 2 * k) * L.accelLsbG;
      if (L.axes >= 6)
        for (int k = 0; k < 3; ++k) s.gyro[k] = s16(q + 2 * k) * L.gyroLsbDps;
      if (L.axes == 9) {
        signal::Vec3 m;
        for (int k = 0; k < 3; ++k) m[k] = s16(q + 12 + 2 * k);
        rec.magnetometer.push_back(m);
      }
    }
    rec.samples.push_back(s);
  }
}

// Block-to-block times, in seconds from the first block's whole second:
// samples spread evenly between consecutive blocks' first-sample times (the
// device clock's real rate); the nominal rate after a sequence jump or an
// implausible spacing, and in the last block. Returns that whole second (Unix s).
double assignTimes(const std::vector<Block>& blocks, Recording& rec, const std::string& file) {
  const double base = blocks.front().wholeUnixS;
  auto start = [base](const Block& b) { return (b.wholeUnixS - base) + b.offsetS; };
  std::size_t k = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = blocks[i];
    const double nominal = static_cast<double>(b.count) / b.layout.rateHz;
    double span = nominal;
    if (i + 1 < blocks.size() && blocks[i + 1].sequence == b.sequence + 1) {
      const double next = start(blocks[i + 1]) - start(b);
      if (next > 0.5 * nominal && next < 1.5 * nominal) span = next;
    }
    if (i > 0 && blocks[i - 1].sequence + 1 != b.sequence)
      rec.warnings.push_back({file + ": " + where(i), "sequence jumps from " + std::to_string(blocks[i - 1].sequence) + " to " +
                                                         std::to_string(b.sequence) + " (blocks missing: a gap)"});
    for (std::size_t j = 0; j < b.count; ++j, ++k)
      rec.samples[k].t = start(b) + span * static_cast<double>(j) / static_cast<double>(b.count);
  }
  return base;
}

std::string utcText(double unixS) {
  const std::time_t t = static_cast<std::time_t>(std::floor(unixS));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%06.3fZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec + (unixS - std::floor(unixS)));
  return buf;
}

void describeSource(const Header& h, const BlockLayout& L, const std::string& file, double startUnix, Recording& rec) {
  const std::string model = h.isAx6() ? "AX6" : "AX3";
  nlohmann::json columns = nlohmann::json::array({"accel x", "accel y", "accel z"});
  if (L.gyroLsbDps > 0) columns.insert(columns.end(), {"gyro x", "gyro y", "gyro z"});
  rec.info.raw["imported_from"] = {
      {"vendor", "Axivity " + model},
      {"device_id", std::to_string(h.deviceId)},
      {"firmware", std::to_string(h.firmware)},
      {"original_files", {std::filesystem::path(file).filename().string()}},
      {"columns", columns},
      {"sample_rate_hz", L.rateHz},
      {"rate_from", "timestamps"},
      {"session_id", h.sessionId},
      {"accel_lsb_g", L.accelLsbG},
  };
  if (L.gyroLsbDps > 0) rec.info.raw["imported_from"]["gyro_lsb_dps"] = L.gyroLsbDps;
  rec.info.raw["start_time_unix_s"] = startUnix;
  rec.info.raw["start_time_utc"] = utcText(startUnix);
  if (!rec.hasGyroscope) rec.info.raw["gyroscope"] = false;
  rec.info.source = "Axivity " + model + " device " + std::to_string(h.deviceId) + ", firmware " +
                    std::to_string(h.firmware) + ", file " + std::filesystem::path(file).filename().string();
}

}  // namespace

Recording parseAxivityCwa(std::span<const std::uint8_t> bytes, const std::string& file, const ImportOptions& options) {
  const Header h = parseHeader(bytes, file);
  const std::size_t dataBytes = bytes.size() - kHeaderBytes;
  const std::size_t nBlocks = dataBytes / kBlockBytes;
  if (dataBytes % kBlockBytes != 0)
    throw IoError(file, 0, where(nBlocks), "truncated: the last data block has " + std::to_string(dataBytes % kBlockBytes) + " of 512 bytes");
  if (nBlocks == 0) throw IoError(file, 0, "", "no data blocks after the header (an empty recording)");

  Recording rec;
  rec.csvPath = file;
  rec.info.kind = RecordingKind::Free;
  std::vector<Block> blocks;
  blocks.reserve(nBlocks);
  for (std::size_t i = 0; i < nBlocks; ++i) {
    const std::uint8_t* p = bytes.data() + kHeaderBytes + i * kBlockBytes;
    Block b = parseBlockHeader(p, i, h, file);
    if (!blocks.empty() && !(b.layout == blocks.front().layout))
      throw IoError(file, 0, where(i), "the sensor configuration (rate, axes, packing or range) changes here; split the file or import it in parts");
    if (b.count == 0) continue;
    appendSamples(p, b, rec);
    blocks.push_back(b);
  }
  if (blocks.empty()) throw IoError(file, 0, "", "no samples in any data block");
  const BlockLayout& L = blocks.front().layout;
  rec.hasGyroscope = L.gyroLsbDps > 0;
  rec.hasMagnetometer = L.axes == 9;
  const double base = assignTimes(blocks, rec, file);
  const double first = rec.samples.front().t;
  for (auto& s : rec.samples) s.t -= first;
  const double startUnix = base + first;
  for (std::size_t k = 1; k < rec.samples.size(); ++k)
    if (!(rec.samples[k].t > rec.samples[k - 1].t))
      throw IoError(file, 0, "sample " + std::to_string(k), "the block timestamps go backwards (the device clock was reset?)");
  if (options.rateHz) {
    for (std::size_t k = 0; k < rec.samples.size(); ++k) rec.samples[k].t = static_cast<double>(k) / *options.rateHz;
    rec.warnings.push_back({file, "sample times are k / " + std::to_string(*options.rateHz) + " Hz (--rate), not the block timestamps"});
  }
  rec.info.sampleRateHz = options.rateHz ? *options.rateHz : L.rateHz;
  describeSource(h, L, file, startUnix, rec);
  if (options.rateHz) rec.info.raw["imported_from"]["rate_from"] = "option";
  return rec;
}

Recording readAxivityCwa(const std::filesystem::path& file, const ImportOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file.string(), 0, "", "cannot open the file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(file.string(), 0, "", "read error");
  return parseAxivityCwa(bytes, file.string(), options);
}

}  // namespace stepfis::io
