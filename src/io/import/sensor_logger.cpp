#include "io/import/sensor_logger.h"

#include <cmath>
#include <map>

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/phone_streams.h"
#include "io/import/text_table.h"
#include "io/io_error.h"
#include "io/units.h"

namespace stepfis::io {

namespace fs = std::filesystem;

namespace {

const std::array<std::string, 4> kColumns = {"time", "x", "y", "z"};
constexpr double kNanoseconds = 1e-9;

// Metadata.csv: one header row, one value row.
std::map<std::string, std::string> readMetadata(const fs::path& folder) {
  std::map<std::string, std::string> out;
  const fs::path file = folder / "Metadata.csv";
  if (!fs::exists(file)) return out;
  const std::string text = readTextFile(file);
  const auto lines = splitLines(text);
  if (lines.size() < 2) return out;
  const auto keys = splitCells(lines[0].text, ',');
  const auto values = splitCells(lines[1].text, ',');
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) out[lowerCase(keys[i])] = std::string(values[i]);
  return out;
}

std::string get(const std::map<std::string, std::string>& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? std::string() : it->second;
}

// Median |a| of the stream, for telling g from m/s^2 when Metadata.csv is absent.
double medianNorm(const TimedTriads& s) {
  std::vector<double> n;
  for (const auto& v : s.v) n.push_back(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  std::nth_element(n.begin(), n.begin() + static_cast<std::ptrdiff_t>(n.size() / 2), n.end());
  return n[n.size() / 2];
}

// AccelerometerUncalibrated: unit and sign by platform (iOS: g, Core Motion's sign).
TimedTriads readUncalibratedAccel(const fs::path& file, const std::string& platform, const ImportOptions& options,
                                  std::vector<std::string>& notes) {
  TimedTriads s = readTimedTriads(file, kColumns, kNanoseconds, 1.0);
  std::string p = lowerCase(platform);
  if (p.empty()) {
    const double norm = medianNorm(s);
    if (options.accelUnit) p = *options.accelUnit == AccelUnit::G ? "ios" : "android";
    else if (norm > 0.5 && norm < 2.0) p = "ios";
    else if (norm > 5.0 && norm < 20.0) p = "android";
    else throw IoError(file.string(), 0, "", "no Metadata.csv and the median |a| (" + std::to_string(norm) + ") is neither about 1 g nor 9.8 m/s^2: pass --accel-unit");
    notes.push_back("no Metadata.csv: AccelerometerUncalibrated read as " + std::string(p == "ios" ? "iOS (g, Core Motion sign)" : "Android (m/s^2)") +
                    (options.accelUnit ? " (--accel-unit)" : " from its median magnitude"));
  }
  // Core Motion reports acceleration (at rest face up z = -1 g); the format wants specific force (+1 g).
  const double scale = p == "ios" ? -1.0 : kGPerMps2;
  for (auto& v : s.v)
    for (double& x : v) x *= scale;
  notes.push_back(p == "ios" ? "AccelerometerUncalibrated (iOS, g) negated to specific force" : "AccelerometerUncalibrated read as m/s^2");
  return s;
}

}  // namespace

bool looksLikeSensorLoggerFolder(const fs::path& folder) {
  if (!fs::is_directory(folder)) return false;
  for (const char* f : {"TotalAcceleration.csv", "AccelerometerUncalibrated.csv", "Accelerometer.csv"}) {
    if (!fs::exists(folder / f)) continue;
    if (readFileHead(folder / f, 64).rfind("time,seconds_elapsed", 0) == 0) return true;
  }
  return false;
}

Recording readSensorLogger(const fs::path& input, const ImportOptions& options) {
  const fs::path folder = fs::is_directory(input) ? input : input.parent_path();
  const auto meta = readMetadata(folder);
  ImportSource source;
  source.vendor = "Sensor Logger";
  source.deviceId = get(meta, "device name");
  source.firmware = get(meta, "platform").empty() ? "" : get(meta, "platform") + " app " + get(meta, "appversion");
  if (get(meta, "standardisation") == "true")
    throw IoError((folder / "Metadata.csv").string(), 2, "standardisation", "standardised exports are not read yet: export with standardisation off");
  TimedTriads accel;
  if (fs::exists(folder / "TotalAcceleration.csv")) {
    accel = readTimedTriads(folder / "TotalAcceleration.csv", kColumns, kNanoseconds, kGPerMps2);
    source.notes.push_back("TotalAcceleration.csv (with gravity, m/s^2) chosen over Accelerometer.csv (gravity removed)");
  } else if (fs::exists(folder / "AccelerometerUncalibrated.csv")) {
    accel = readUncalibratedAccel(folder / "AccelerometerUncalibrated.csv", get(meta, "platform"), options, source.notes);
    source.notes.push_back("AccelerometerUncalibrated.csv (with gravity) chosen over Accelerometer.csv (gravity removed)");
  } else {
    throw IoError(folder.string(), 0, "", fs::exists(folder / "Accelerometer.csv")
                                              ? "only Accelerometer.csv, which has gravity removed: record TotalAcceleration or AccelerometerUncalibrated too"
                                              : "no TotalAcceleration.csv or AccelerometerUncalibrated.csv in this folder");
  }
  const char* gyroName = fs::exists(folder / "Gyroscope.csv") ? "Gyroscope.csv" : "GyroscopeUncalibrated.csv";
  if (!fs::exists(folder / gyroName)) throw IoError(folder.string(), 0, "", "no Gyroscope.csv or GyroscopeUncalibrated.csv in this folder");
  const TimedTriads gyro = readTimedTriads(folder / gyroName, kColumns, kNanoseconds, kDegPerRad);
  source.originalFiles = {accel.file.filename().string(), gyroName};
  for (const auto& c : accel.columns) source.columns.push_back(accel.file.stem().string() + "." + c);
  for (const auto& c : gyro.columns) source.columns.push_back(fs::path(gyroName).stem().string() + "." + c);
  source.notes.push_back("gyroscope linearly interpolated at the accelerometer's sample times (own clocks, common span)");

  ImportedStream s = alignOnAccelClock(accel, gyro);
  RateCandidates rates;
  // sampleRateMs is "a|b|c" per sensor in Metadata's sensors order: it is what was asked for, the timestamps say what came.
  const RateChoice rate = chooseRate(options, rates, s.t, folder.string());
  return finishImport(std::move(s), rate, std::move(source), folder);
}

}  // namespace stepfis::io
