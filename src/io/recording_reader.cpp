#include "io/recording_reader.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/json_fields.h"
#include "io/recording_checks.h"
#include "io/units.h"
#include "signal/mounting.h"

namespace stepfis::io {

namespace {

// Beyond any IMU's range (the widest parts measure +-400 g and +-40,000 deg/s):
// such a value is a corrupt cell, not a measurement, and is refused.
constexpr double kMaxAccelG = 1000.0;
constexpr double kMaxGyroDps = 50000.0;
// Inertial sensors are sampled at a few Hz to tens of kHz.
constexpr double kMinSampleRateHz = 1.0;
constexpr double kMaxSampleRateHz = 100000.0;

// --- sidecar ---------------------------------------------------------------

std::string describeFormat(const std::string& format) {
  if (format.rfind("stepfis-profile/", 0) == 0) return " (this is a subject profile, not a recording sidecar)";
  if (format.rfind("stepfis-fis/", 0) == 0) return " (this is a fuzzy model file, not a recording sidecar)";
  if (format.rfind("stepfis-trial/", 0) == 0) return " (a newer or unknown version of the recording format)";
  return " (not a stepfis recording sidecar)";
}

// --- CSV -------------------------------------------------------------------

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
  return out;
}

struct Line {
  int number;
  std::string_view text;
};

// Data lines (header first), with their 1-based physical line numbers; comments and blank lines skipped.
std::vector<Line> dataLines(std::string_view text) {
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  std::vector<Line> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view t = trim(line);
    if (!t.empty() && t.front() != '#') lines.push_back({number, line});
    start = end + 1;
  }
  return lines;
}

// Parses one numeric cell; throws naming line and column.
double parseCell(std::string_view cell, const std::string& file, int line, const std::string& column) {
  if (cell.empty()) throw IoError(file, line, "", "empty cell in column '" + column + "'");
  double v = 0.0;
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec == std::errc::result_out_of_range)
    throw IoError(file, line, "", "value " + quoteExcerpt(cell) + " in column '" + column + "' is out of range");
  if (ec != std::errc() || ptr != end)
    throw IoError(file, line, "", quoteExcerpt(cell) + " in column '" + column + "' is not a number");
  if (std::isnan(v)) throw IoError(file, line, "", "NaN in column '" + column + "' (missing values are not accepted; cut the recording or fill the gap explicitly)");
  if (std::isinf(v)) throw IoError(file, line, "", "infinite value " + quoteExcerpt(cell) + " in column '" + column + "'");
  return v;
}

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

RecordingPaths recordingPaths(const std::filesystem::path& p) {
  std::filesystem::path stem = p;
  const std::string ext = lower(p.extension().string());
  if (ext == ".csv" || ext == ".json") stem.replace_extension();
  std::filesystem::path csv = stem, json = stem;
  csv += ".csv";
  json += ".json";
  return {csv, json};
}

namespace {

// What the sidecar is and whose walk it is: format, subject, kind.
void readIdentity(const JsonFields& sc, TrialInfo& info) {
  const auto format = sc.string("format");
  if (!format) sc.fail("format", "missing required field (expected \"" + std::string(kTrialFormat) + "\")");
  if (*format != kTrialFormat)
    sc.fail("format", "is \"" + *format + "\", expected \"" + std::string(kTrialFormat) + "\"" + describeFormat(*format));

  const auto subject = sc.string("subject");
  if (!subject) sc.fail("subject", "missing required field");
  if (subject->empty()) sc.fail("subject", "must not be empty");
  info.subject = *subject;

  const auto kindText = sc.string("kind");
  if (!kindText) sc.fail("kind", "missing required field (" + std::string(recordingKindList()) + ")");
  const std::optional<RecordingKind> kind = parseRecordingKind(*kindText);
  if (!kind) sc.fail("kind", "is \"" + *kindText + "\"; expected " + std::string(recordingKindList()));
  info.kind = *kind;
}

// How to read the samples: rate, units, mounting.
void readSensor(const JsonFields& sc, TrialInfo& info) {
  info.sampleRateHz = sc.number("sample_rate_hz", true);
  if (info.sampleRateHz && (*info.sampleRateHz < kMinSampleRateHz || *info.sampleRateHz > kMaxSampleRateHz))
    sc.fail("sample_rate_hz", "is " + shortNumber(*info.sampleRateHz) + " Hz; an inertial recording is sampled at " +
                                  shortNumber(kMinSampleRateHz) + " .. " + shortNumber(kMaxSampleRateHz) + " Hz");
  if (auto u = sc.string("accel_unit")) {
    if (*u != "g" && *u != "m/s^2") sc.fail("accel_unit", "is \"" + *u + "\"; expected \"g\" or \"m/s^2\"");
    info.accelUnit = *u;
  }
  if (auto u = sc.string("gyro_unit")) {
    if (*u != "deg/s" && *u != "rad/s") sc.fail("gyro_unit", "is \"" + *u + "\"; expected \"deg/s\" or \"rad/s\"");
    info.gyroUnit = *u;
  }
  if (auto m = sc.string("sensor_to_body")) {
    try {
      info.sensorToBody = signal::parseSensorToBody(*m);
    } catch (const signal::MountingError& e) {
      sc.fail("sensor_to_body", e.what());
    }
  }
}

// What the walk is known to be: markers, metronome, counted steps, distance, window.
void readWalkReference(const JsonFields& sc, TrialInfo& info) {
  info.markerStepLengthCm = sc.number("marker_step_length_cm", true);
  if (info.kind == RecordingKind::Marker && !info.markerStepLengthCm)
    sc.fail("marker_step_length_cm", "missing: required for kind \"marker\" (the step length the floor markers impose)");
  info.cadenceHz = sc.number("cadence_hz", true);
  if (const auto* v = sc.find("reference_step_count")) {
    if (!v->is_number_integer() && !(v->is_number() && std::floor(v->get<double>()) == v->get<double>()))
      sc.fail("reference_step_count", std::string("must be a whole number, not ") + (v->is_number() ? v->dump() : jsonTypeName(*v)));
    const double n = v->get<double>();
    if (n < 0 || n > 1e9) sc.fail("reference_step_count", "must be >= 0, not " + v->dump());
    info.referenceStepCount = static_cast<int>(n);
  }
  info.referenceDistanceM = sc.number("reference_distance_m", false, true);
  info.closedLoop = sc.boolean("closed_loop").value_or(false);
  if (const auto* v = sc.find("walk_window_s")) {
    if (!v->is_array() || v->size() != 2) sc.fail("walk_window_s", "must be [start, end] in seconds");
    const double a = sc.checkNumber((*v)[0], "walk_window_s[0]", false, false);
    const double b = sc.checkNumber((*v)[1], "walk_window_s[1]", false, false);
    if (!(b > a)) sc.fail("walk_window_s", "end must be after start, not " + v->dump());
    info.walkWindowS = std::array<double, 2>{a, b};
  }
}

void readTrueSteps(const JsonFields& sc, TrialInfo& info) {
  const auto* v = sc.find("true_steps");
  if (!v) return;
  if (!v->is_array()) sc.fail("true_steps", std::string("must be an array of steps, not ") + jsonTypeName(*v));
  for (std::size_t i = 0; i < v->size(); ++i) {
    const auto& step = (*v)[i];
    const std::string name = "true_steps[" + std::to_string(i) + "]";
    if (!step.is_object()) sc.fail(name, std::string("must be an object {t_start, t_end, length_cm}, not ") + jsonTypeName(step));
    TrueStep ts;
    for (const char* key : {"t_start", "t_end", "length_cm"})
      if (!step.contains(key) || step.at(key).is_null()) sc.fail(name + "." + key, "missing");
    ts.tStart = sc.checkNumber(step.at("t_start"), name + ".t_start", false, false);
    ts.tEnd = sc.checkNumber(step.at("t_end"), name + ".t_end", false, false);
    ts.lengthCm = sc.checkNumber(step.at("length_cm"), name + ".length_cm", false, true);
    if (!(ts.tEnd > ts.tStart)) sc.fail(name, "t_end must be after t_start");
    info.trueSteps.push_back(ts);
  }
}

}  // namespace

TrialInfo parseTrialInfo(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw IoError(file, 0, "", std::string("the sidecar must be a JSON object, not ") + jsonTypeName(j));
  const JsonFields sc(j, file);
  TrialInfo info;
  info.raw = j;
  // The fields are checked in this order: the first problem is the one reported.
  readIdentity(sc, info);
  readSensor(sc, info);
  readWalkReference(sc, info);
  readTrueSteps(sc, info);
  info.trueStepsComplete = sc.boolean("true_steps_complete");
  info.turntableRateDps = sc.number("turntable_rate_dps");
  if (info.kind == RecordingKind::GyroCalibration && !info.turntableRateDps)
    sc.fail("turntable_rate_dps", "missing: required for kind \"gyro-calibration\" (the known rotation rate)");
  info.subjectHeightCm = sc.number("subject_height_cm", true);
  info.subjectMassKg = sc.number("subject_mass_kg", true);
  info.notes = sc.string("notes").value_or("");
  info.source = sc.string("source").value_or("");
  return info;
}

TrialInfo parseTrialInfoText(std::string_view jsonText, const std::string& file) {
  if (trim(jsonText).empty()) throw IoError(file, 0, "", "empty file");
  const nlohmann::json j = parseJsonText(jsonText, file);
  return parseTrialInfo(j, file);
}

namespace {

constexpr const char* kAccel[3] = {"ax", "ay", "az"};
constexpr const char* kGyro[3] = {"gx", "gy", "gz"};
constexpr const char* kMag[3] = {"mx", "my", "mz"};

// The header row: column names (lower case, quotes dropped) to their index.
struct CsvHeader {
  std::vector<std::string_view> cells;
  int line = 0;
  std::map<std::string, std::size_t> column;
  [[nodiscard]] bool has(const std::string& name) const { return column.count(name) > 0; }
};

CsvHeader readHeader(const Line& first, const std::string& file) {
  CsvHeader h;
  h.cells = splitCells(first.text);
  h.line = first.number;
  for (std::size_t i = 0; i < h.cells.size(); ++i) {
    const std::string name = lower(h.cells[i]);
    if (name.empty()) continue;
    if (!h.column.emplace(name, i).second) throw IoError(file, h.line, "", "column " + quoteExcerpt(name) + " appears twice in the header");
  }
  return h;
}

// An accelerometer-only trial says so in its sidecar ("gyroscope": false) and has no gx, gy, gz.
bool sidecarHasGyroscope(const TrialInfo& info, const std::filesystem::path& jsonName) {
  const auto gyroField = info.raw.find("gyroscope");
  if (gyroField != info.raw.end() && !gyroField->is_boolean())
    throw IoError(jsonName.string(), 0, "gyroscope", "must be true or false");
  return gyroField == info.raw.end() || gyroField->get<bool>();
}

// Refuses a header that lacks a needed column or has part of the magnetometer;
// sets rec.hasMagnetometer and warns of a time column the reader ignores.
void checkColumns(const CsvHeader& h, bool hasT, const std::string& file, Recording& rec) {
  std::vector<std::string> missing;
  for (const char* c : {"ax", "ay", "az", "gx", "gy", "gz"})
    if (!h.has(c) && (rec.hasGyroscope || c[0] == 'a')) missing.push_back(c);
  if (!hasT && !rec.info.sampleRateHz) missing.insert(missing.begin(), "t");
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    std::string got;
    for (const auto& c : h.cells) got += (got.empty() ? "" : ",") + std::string(c);
    throw IoError(file, h.line, "", "missing column" + std::string(missing.size() > 1 ? "s " : " ") + list +
                                        (hasT || rec.info.sampleRateHz ? "" : " (t may be left out only when the sidecar gives sample_rate_hz)") +
                                        "; the header is " + quoteExcerpt(got, 120));
  }
  const int magCount = static_cast<int>(h.column.count("mx") + h.column.count("my") + h.column.count("mz"));
  if (magCount != 0 && magCount != 3)
    throw IoError(file, h.line, "", "magnetometer columns incomplete: mx, my and mz go together");
  rec.hasMagnetometer = magCount == 3;
  if (!hasT) {
    // Legal (sample_rate_hz is given), but a time column under another name is then ignored: say so.
    for (const char* name : {"time", "timestamp", "time_s", "t_s", "t [s]", "time [s]", "seconds"})
      if (h.has(name))
        rec.warnings.push_back({file + ":" + std::to_string(h.line),
                                std::string("column '") + name + "' is not 't' and is ignored: sample times are k / sample_rate_hz"});
  }
}

// Where each sample value is in a row, and the factors to g and deg/s.
struct SampleColumns {
  bool hasT = false;
  std::size_t t = 0;
  std::array<std::size_t, 3> accel{}, gyro{}, mag{};
  double accelScale = 1.0, gyroScale = 1.0;
};

SampleColumns sampleColumns(const CsvHeader& h, bool hasT, const Recording& rec) {
  SampleColumns cols;
  cols.hasT = hasT;
  cols.accelScale = rec.info.accelUnit == "m/s^2" ? kGPerMps2 : 1.0;
  cols.gyroScale = rec.info.gyroUnit == "rad/s" ? kDegPerRad : 1.0;
  cols.t = hasT ? h.column.at("t") : 0;
  for (std::size_t i = 0; i < 3; ++i) {
    cols.accel[i] = h.column.at(kAccel[i]);
    if (rec.hasGyroscope) cols.gyro[i] = h.column.at(kGyro[i]);
    if (rec.hasMagnetometer) cols.mag[i] = h.column.at(kMag[i]);
  }
  return cols;
}

void checkRowWidth(std::size_t cells, std::size_t headerCells, bool lastRow, const std::string& file, int line) {
  if (cells < headerCells) {
    if (lastRow)
      throw IoError(file, line, "", "truncated file: the last row has " + std::to_string(cells) + " of " +
                                        std::to_string(headerCells) + " cells");
    throw IoError(file, line, "", "row has " + std::to_string(cells) + " cells, the header has " + std::to_string(headerCells));
  }
  if (cells > headerCells)
    throw IoError(file, line, "", "row has " + std::to_string(cells) + " cells, the header has " + std::to_string(headerCells));
}

// Sample k of the recording from its row: t (or k / rate), accel and gyro in g and deg/s.
signal::ImuSample parseSample(const std::vector<std::string_view>& cells, const SampleColumns& cols, const Recording& rec,
                              std::size_t k, const std::string& file, int line) {
  signal::ImuSample s;
  s.t = cols.hasT ? parseCell(cells[cols.t], file, line, "t") : static_cast<double>(k) / *rec.info.sampleRateHz;
  for (std::size_t i = 0; i < 3; ++i) {
    s.accel[i] = parseCell(cells[cols.accel[i]], file, line, kAccel[i]) * cols.accelScale;
    if (rec.hasGyroscope) s.gyro[i] = parseCell(cells[cols.gyro[i]], file, line, kGyro[i]) * cols.gyroScale;
    if (!(std::abs(s.accel[i]) <= kMaxAccelG))
      throw IoError(file, line, "", quoteExcerpt(cells[cols.accel[i]]) + " in column '" + kAccel[i] + "' is " +
                                        shortNumber(s.accel[i]) + " g, beyond any accelerometer's range (+-" +
                                        shortNumber(kMaxAccelG) + " g): a corrupt value?");
    if (!(std::abs(s.gyro[i]) <= kMaxGyroDps))
      throw IoError(file, line, "", quoteExcerpt(cells[cols.gyro[i]]) + " in column '" + kGyro[i] + "' is " +
                                        shortNumber(s.gyro[i]) + " deg/s, beyond any gyroscope's range (+-" +
                                        shortNumber(kMaxGyroDps) + " deg/s): a corrupt value?");
  }
  return s;
}

// Empty or NaN magnetometer cells: how many, and the line of the first.
struct MissingMagnetometer {
  int count = 0;
  int firstLine = 0;
};

signal::Vec3 parseMagnetometer(const std::vector<std::string_view>& cells, const SampleColumns& cols,
                               const std::string& file, int line, MissingMagnetometer& missing) {
  signal::Vec3 m{};
  for (std::size_t i = 0; i < 3; ++i) {
    // The magnetometer is not used by the method: a missing value is kept as NaN and reported, not fatal.
    const std::string_view c = cells[cols.mag[i]];
    double v = std::nan("");
    const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
    if (c.empty() || ec != std::errc() || ptr != c.data() + c.size() || !std::isfinite(v)) {
      if (c.empty() || c == "nan" || c == "NaN" || c == "NAN") {
        v = std::nan("");
        if (missing.count++ == 0) missing.firstLine = line;
      } else {
        throw IoError(file, line, "", quoteExcerpt(c) + " in column '" + kMag[i] + "' is not a number");
      }
    }
    m[i] = v;
  }
  return m;
}

void checkTimeIncreases(double t, double prev, std::string_view tCell, int prevLine, const std::string& file, int line) {
  if (t == prev)
    throw IoError(file, line, "", "time t = " + quoteExcerpt(tCell) + " s repeats the previous sample (line " +
                                      std::to_string(prevLine) + "): t must be strictly increasing");
  if (t < prev)
    throw IoError(file, line, "", "time goes backwards: t = " + quoteExcerpt(tCell) + " s after " + shortNumber(prev) +
                                      " s (line " + std::to_string(prevLine) + "): t must be strictly increasing");
}

// The samples of the data rows, checked; returns each sample's line number.
std::vector<int> readSamples(const std::vector<Line>& lines, const CsvHeader& h, const SampleColumns& cols,
                             const std::string& file, Recording& rec) {
  std::vector<int> sampleLines;
  rec.samples.reserve(lines.size() - 1);
  sampleLines.reserve(lines.size() - 1);
  MissingMagnetometer magMissing;
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const Line& line = lines[li];
    const std::vector<std::string_view> cells = splitCells(line.text);
    checkRowWidth(cells.size(), h.cells.size(), li + 1 == lines.size(), file, line.number);
    const std::size_t k = rec.samples.size();
    const signal::ImuSample s = parseSample(cells, cols, rec, k, file, line.number);
    if (rec.hasMagnetometer) rec.magnetometer.push_back(parseMagnetometer(cells, cols, file, line.number, magMissing));
    if (k > 0 && cols.hasT) checkTimeIncreases(s.t, rec.samples.back().t, cells[cols.t], sampleLines.back(), file, line.number);
    rec.samples.push_back(s);
    sampleLines.push_back(line.number);
  }
  if (magMissing.count > 0)
    rec.warnings.push_back({file + ":" + std::to_string(magMissing.firstLine),
                            std::to_string(magMissing.count) + " empty or NaN magnetometer cells (kept as NaN; the magnetometer is not used by the method)"});
  return sampleLines;
}

// Sidecar consistency that is suspicious but not wrong.
void warnWalkWindowOutsideSamples(const std::filesystem::path& jsonName, Recording& rec) {
  if (rec.info.walkWindowS && !rec.samples.empty()) {
    const auto [a, b] = *rec.info.walkWindowS;
    if (a < rec.samples.front().t - 1e-9 || b > rec.samples.back().t + 1e-9)
      rec.warnings.push_back({jsonName.string() + ": field 'walk_window_s'",
                              "the walk window [" + shortNumber(a) + ", " + shortNumber(b) + "] s reaches outside the samples [" +
                                  shortNumber(rec.samples.front().t) + ", " + shortNumber(rec.samples.back().t) + "] s"});
  }
}

}  // namespace

Recording parseRecording(std::string_view csvText, std::string_view jsonText, const std::filesystem::path& csvName,
                         const std::filesystem::path& jsonName) {
  Recording rec;
  rec.csvPath = csvName;
  rec.jsonPath = jsonName;
  rec.info = parseTrialInfoText(jsonText, jsonName.string());
  const std::string file = csvName.string();

  const std::vector<Line> lines = dataLines(csvText);
  if (lines.empty()) throw IoError(file, 0, "", trim(csvText).empty() ? "empty file" : "no header row (only comments)");
  const CsvHeader header = readHeader(lines.front(), file);
  rec.hasGyroscope = sidecarHasGyroscope(rec.info, jsonName);
  const bool hasT = header.has("t");
  checkColumns(header, hasT, file, rec);
  if (lines.size() == 1) throw IoError(file, header.line, "", "no samples (only the header row)");

  const std::vector<int> sampleLines = readSamples(lines, header, sampleColumns(header, hasT, rec), file, rec);
  auto checks = checkSamples(rec.samples, hasT ? rec.info.sampleRateHz : std::nullopt, file, sampleLines, {}, rec.hasGyroscope);
  rec.warnings.insert(rec.warnings.end(), checks.begin(), checks.end());
  warnWalkWindowOutsideSamples(jsonName, rec);
  return rec;
}

Recording readRecording(const std::filesystem::path& p) {
  const RecordingPaths paths = recordingPaths(p);
  // Read the sidecar first: it says how to read the samples.
  const std::string json = readTextFile(paths.json);
  const std::string csv = readTextFile(paths.csv);
  return parseRecording(csv, json, paths.csv, paths.json);
}

}  // namespace stepfis::io
