#include "io/import/apdm_csv.h"

#include <array>

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/sensor_placement.h"
#include "io/import/text_table.h"
#include "io/io_error.h"
#include "io/units.h"

namespace stepfis::io {

namespace {

// One sensor of the file and where its triads are.
struct ApdmSensor {
  std::string label, id;
  std::array<std::optional<std::size_t>, 3> acc, gyr;
  std::string accUnit, gyrUnit;
};

struct ApdmLayout {
  std::vector<ApdmSensor> sensors;
  std::size_t timeColumn = 0;
  double timeScale = 1.0;          // to seconds
  std::optional<double> rateHz;    // the "Sample Rate:" line
  std::size_t firstDataLine = 0;   // index into lines
  std::size_t cellCount = 0;
};

int axisIndex(std::string_view axis) {
  const std::string a = lowerCase(axis);
  return a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
}

ApdmSensor& sensorNamed(std::vector<ApdmSensor>& sensors, const std::string& label, const std::string& id) {
  for (auto& s : sensors)
    if (s.label == label && s.id == id) return s;
  sensors.push_back({label, id, {}, {}, "", ""});
  return sensors.back();
}

void place(ApdmSensor& s, std::string_view quantity, std::string_view axis, std::size_t column, std::string_view unit) {
  const std::string q = lowerCase(quantity);
  const int k = axisIndex(axis);
  if (k < 0) return;
  if (q == "acceleration" || q == "accelerometer") s.acc[k] = column, s.accUnit = std::string(unit);
  if (q == "angular velocity" || q == "gyroscope") s.gyr[k] = column, s.gyrUnit = std::string(unit);
}

// "Test Name:" layout: names "Sensor/Quantity/Axis" and a units row.
ApdmLayout namedLayout(const std::vector<TextLine>& lines, std::size_t header, const std::string& file) {
  ApdmLayout L;
  for (std::size_t i = 0; i < header; ++i) {
    const auto cells = splitCells(lines[i].text, ',');
    if (cells.size() > 1 && lowerCase(cells[0]) == "sample rate:") L.rateHz = parseRateText(cells[1]);
  }
  const auto names = splitCells(lines[header].text, ',', true);
  if (header + 1 >= lines.size()) throw IoError(file, lines[header].number, "", "no units row after the names row (truncated file?)");
  const auto units = splitCells(lines[header + 1].text, ',', true);
  L.cellCount = names.size();
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string_view n = names[c];
    const std::size_t a = n.find('/'), b = n.rfind('/');
    if (a == std::string_view::npos || a == b) continue;
    place(sensorNamed(L.sensors, std::string(n.substr(0, a)), ""), n.substr(a + 1, b - a - 1), n.substr(b + 1), c,
          c < units.size() ? units[c] : std::string_view());
  }
  const auto t = findColumn(names, "Time");
  if (!t) throw IoError(file, lines[header].number, "", "no Time column; the header is \"" + joinCells(names) + "\"");
  L.timeColumn = *t;
  const std::string tUnit = *t < units.size() ? lowerCase(units[*t]) : "";
  L.timeScale = tUnit == "ms" ? 1e-3 : tUnit == "us" ? 1e-6 : 1.0;
  L.firstDataLine = header + 2;
  return L;
}

// "Format=7" layout: ids + labels, quantities (carried right over blanks), axes.
ApdmLayout format7Layout(const std::vector<TextLine>& lines, std::size_t first, const std::string& file) {
  if (first + 3 >= lines.size()) throw IoError(file, lines.back().number, "", "Format=7 header needs 3 rows and data (truncated file?)");
  const auto ids = splitCells(lines[first].text, ',', true);
  const auto quantities = splitCells(lines[first + 1].text, ',', true);
  const auto axes = splitCells(lines[first + 2].text, ',', true);
  ApdmLayout L;
  L.cellCount = axes.size();
  std::string id, label, quantity;
  for (std::size_t c = 1; c < axes.size(); ++c) {
    if (c < ids.size() && !ids[c].empty() && toNumber(ids[c])) {
      id = std::string(ids[c]);
      label = c + 3 < ids.size() ? std::string(ids[c + 3]) : id;
    }
    if (c < quantities.size() && !quantities[c].empty()) quantity = std::string(quantities[c]);
    if (!id.empty()) place(sensorNamed(L.sensors, label, id), quantity, axes[c], c, "");
  }
  L.timeColumn = 0;
  L.timeScale = 1e-6;  // microseconds since the Unix epoch
  L.firstDataLine = first + 3;
  return L;
}

const ApdmSensor& chooseSensor(const ApdmLayout& L, const ImportOptions& options, const std::string& file,
                               std::vector<std::string>& notes) {
  std::string list;
  for (const auto& s : L.sensors) list += (list.empty() ? "" : ", ") + s.label + (s.id.empty() ? "" : " (" + s.id + ")");
  if (L.sensors.empty()) throw IoError(file, 0, "", "no sensor with acceleration columns found");
  if (options.deviceId) {
    for (const auto& s : L.sensors)
      if (lowerCase(s.label) == lowerCase(*options.deviceId) || s.id == *options.deviceId) return s;
    throw IoError(file, 0, "", "no sensor " + *options.deviceId + " in the file; it has " + list);
  }
  std::vector<Placement> byLabel;
  for (const auto& s : L.sensors) byLabel.push_back({s.label, s.label});
  if (const auto w = waistPlacement(byLabel)) {
    notes.push_back("sensor " + w->site + " chosen as the waist sensor of " + list);
    for (const auto& s : L.sensors)
      if (s.label == w->site) return s;
  }
  if (L.sensors.size() == 1) return L.sensors.front();
  throw IoError(file, 0, "", "several sensors (" + list + ") and none is at the waist (Lumbar, Sacrum, Pelvis): choose one with --device LABEL");
}

double unitScale(const std::string& unit, bool accel, const std::string& file, int line, const std::string& column) {
  const std::string u = lowerCase(unit);
  if (accel && (u == "m/s^2" || u == "m/s2")) return kGPerMps2;
  if (accel && u == "g") return 1.0;
  if (!accel && u == "rad/s") return kDegPerRad;
  if (!accel && (u == "deg/s" || u == "dps")) return 1.0;
  throw IoError(file, line, "", "column '" + column + "' has unit '" + unit + "'; expected " + (accel ? "m/s^2 or g" : "rad/s or deg/s"));
}

}  // namespace

bool looksLikeApdmCsv(std::string_view head) {
  return head.rfind("Format=", 0) == 0 || head.rfind("Test Name:", 0) == 0 ||
         (head.find("Sample Rate:") != std::string_view::npos && head.find("/Acceleration/") != std::string_view::npos);
}

Recording readApdmCsv(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string file = path.string();
  const std::string text = readTextFile(path);
  const std::vector<TextLine> lines = splitLines(text);
  if (lines.empty()) throw IoError(file, 0, "", "empty file");
  ApdmLayout L;
  bool format7 = lines[0].text.rfind("Format=", 0) == 0;
  if (format7) {
    L = format7Layout(lines, 0, file);
  } else {
    std::size_t h = 0;
    while (h < lines.size() && lines[h].text.rfind("Time,", 0) != 0) ++h;
    if (h >= lines.size()) throw IoError(file, 0, "", "no names row starting with 'Time,'");
    L = namedLayout(lines, h, file);
  }
  ImportSource source;
  source.vendor = "APDM";
  const ApdmSensor& sensor = chooseSensor(L, options, file, source.notes);
  const int headerLine = lines[L.firstDataLine - 1].number;
  for (int k = 0; k < 3; ++k)
    if (!sensor.acc[k] || !sensor.gyr[k])
      throw IoError(file, headerLine, "", "sensor " + sensor.label + " lacks its acceleration or angular velocity " + "XYZ"[k] + " column");
  source.deviceId = sensor.id.empty() ? sensor.label : sensor.id + " (" + sensor.label + ")";
  source.originalFiles = {path.filename().string()};
  for (const char* q : {"Acceleration/", "Angular Velocity/"})
    for (const char* a : {"X", "Y", "Z"}) source.columns.push_back(sensor.label + "/" + q + a);
  double aScale = kGPerMps2, gScale = kDegPerRad;
  if (format7) {
    source.notes.push_back("no units row: APDM's SI units assumed (m/s^2, rad/s); time in microseconds since the Unix epoch");
    if (options.accelUnit) aScale = accelScale(*options.accelUnit);
    if (options.gyroUnit) gScale = gyroScale(*options.gyroUnit);
  } else {
    aScale = unitScale(sensor.accUnit, true, file, headerLine, sensor.label + "/Acceleration");
    gScale = unitScale(sensor.gyrUnit, false, file, headerLine, sensor.label + "/Angular Velocity");
  }

  TriadColumns triads;
  for (std::size_t k = 0; k < 3; ++k) triads.index[k] = *sensor.acc[k], triads.index[k + 3] = *sensor.gyr[k];
  for (std::size_t k = 0; k < 6; ++k) triads.name[k] = source.columns[k];
  triads.accelScale = aScale;
  triads.gyroScale = gScale;
  ImportedStream s;
  std::vector<std::string_view> cells;
  for (std::size_t i = L.firstDataLine; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (trimCell(line.text).empty()) continue;
    splitCellsInto(line.text, ',', cells);
    checkRowCells(cells, L.cellCount, i + 1 == lines.size(), true, file, line.number);
    appendTriadRow(s, cells, triads, file, line.number);
    s.t.push_back(requireNumber(cells[L.timeColumn], file, line.number, "Time") * L.timeScale);
  }
  if (s.accel.empty()) throw IoError(file, headerLine, "", "no samples after the header rows");
  RateCandidates rates;
  rates.header = L.rateHz;
  const RateChoice rate = chooseRate(options, rates, s.t, file);
  return finishImport(std::move(s), rate, std::move(source), path);
}

}  // namespace stepfis::io
