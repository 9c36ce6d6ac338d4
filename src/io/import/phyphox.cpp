#include "io/import/phyphox.h"

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/phone_streams.h"
#include "io/import/text_table.h"
#include "io/io_error.h"
#include "io/units.h"

namespace stepfis::io {

namespace fs = std::filesystem;

namespace {

struct PhyphoxHeader {
  std::array<std::string, 4> names;  // time, x, y, z as written
  std::string unit;                  // of x (y and z must agree)
  double timeScale = 1.0;
};

// "X (m/s^2)" -> "m/s^2".
std::string unitInName(std::string_view name) {
  const std::size_t a = name.rfind('('), b = name.rfind(')');
  if (a == std::string_view::npos || b == std::string_view::npos || b < a) return "";
  return std::string(name.substr(a + 1, b - a - 1));
}

PhyphoxHeader readHeader(const fs::path& file) {
  const std::string text = readFileHead(file, 1024);
  const auto lines = splitLines(text);
  if (lines.empty()) throw IoError(file.string(), 0, "", "empty file");
  const auto cells = splitCells(lines[0].text, guessDelimiter(lines[0].text));
  if (cells.size() < 4) throw IoError(file.string(), 1, "", "expected \"Time (s)\",\"X (...)\",\"Y (...)\",\"Z (...)\"; the header is \"" + joinCells(cells) + "\"");
  PhyphoxHeader h;
  for (int k = 0; k < 4; ++k) h.names[k] = std::string(cells[k]);
  const auto tUnit = timeUnitInName(h.names[0]);
  if (!tUnit) throw IoError(file.string(), 1, "", "time column '" + h.names[0] + "' names no unit such as (s)");
  h.timeScale = timeScale(*tUnit);
  h.unit = unitInName(h.names[1]);
  for (int k = 2; k < 4; ++k)
    if (unitInName(h.names[k]) != h.unit) throw IoError(file.string(), 1, "", "columns '" + h.names[1] + "' and '" + h.names[k] + "' name different units");
  if (h.unit.empty()) throw IoError(file.string(), 1, "", "column '" + h.names[1] + "' names no unit such as (m/s^2) or (rad/s)");
  return h;
}

fs::path folderOf(const fs::path& p) { return fs::is_directory(p) ? p : p.parent_path(); }

}  // namespace

bool looksLikePhyphoxFolder(const fs::path& p) {
  const fs::path folder = folderOf(p);
  if (!fs::exists(folder / "Accelerometer.csv") || !fs::exists(folder / "Gyroscope.csv")) return false;
  return readFileHead(folder / "Accelerometer.csv", 64).rfind("\"Time (s)\"", 0) == 0;
}

Recording readPhyphox(const fs::path& input, const ImportOptions& options) {
  const fs::path folder = folderOf(input);
  const fs::path accelFile = folder / "Accelerometer.csv", gyroFile = folder / "Gyroscope.csv";
  for (const auto& f : {accelFile, gyroFile})
    if (!fs::exists(f))
      throw IoError(f.string(), 0, "", fs::exists(folder / "Linear Accelerometer.csv") && f == accelFile
                                           ? "missing; 'Linear Accelerometer.csv' has gravity removed and is not used: export 'Acceleration with g'"
                                           : "missing: phyphox needs Accelerometer.csv and Gyroscope.csv side by side");
  const PhyphoxHeader ha = readHeader(accelFile), hg = readHeader(gyroFile);
  double aScale = 0.0, gScale = 0.0;
  if (ha.unit == "m/s^2" || ha.unit == "m/s²") aScale = kGPerMps2;
  else if (ha.unit == "g") aScale = 1.0;
  else throw IoError(accelFile.string(), 1, "", "acceleration unit '" + ha.unit + "' is not m/s^2 or g");
  if (hg.unit == "rad/s") gScale = kDegPerRad;
  else if (hg.unit == "deg/s" || hg.unit == "°/s") gScale = 1.0;
  else throw IoError(gyroFile.string(), 1, "", "angular rate unit '" + hg.unit + "' is not rad/s or deg/s");
  const TimedTriads accel = readTimedTriads(accelFile, ha.names, ha.timeScale, aScale);
  const TimedTriads gyro = readTimedTriads(gyroFile, hg.names, hg.timeScale, gScale);

  ImportSource source;
  source.vendor = "phyphox";
  source.originalFiles = {"Accelerometer.csv", "Gyroscope.csv"};
  for (const auto& c : accel.columns) source.columns.push_back("Accelerometer." + c);
  for (const auto& c : gyro.columns) source.columns.push_back("Gyroscope." + c);
  source.notes.push_back("gyroscope linearly interpolated at the accelerometer's sample times (own clocks, common span)");
  ImportedStream s = alignOnAccelClock(accel, gyro);
  const RateChoice rate = chooseRate(options, {}, s.t, folder.string());
  return finishImport(std::move(s), rate, std::move(source), folder);
}

}  // namespace stepfis::io
