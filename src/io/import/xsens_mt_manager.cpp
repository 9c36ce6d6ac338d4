#include "io/import/xsens_mt_manager.h"

#include <algorithm>
#include <array>
#include <map>

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/sensor_placement.h"
#include "io/import/text_table.h"
#include "io/io_error.h"

namespace stepfis::io {

namespace fs = std::filesystem;

namespace {

constexpr double kSampleTimeFineHz = 10000.0;  // SampleTimeFine counts 100 us ticks
constexpr int kMaxGapReports = 10;

// "// Update Rate: 100.0Hz" and "//  DeviceId: 00B42D4B" -> {"update rate": "100.0Hz", "deviceid": "00B42D4B"}.
std::map<std::string, std::string> headerFields(const std::vector<TextLine>& lines, std::size_t& firstDataLine) {
  std::map<std::string, std::string> fields;
  std::size_t i = 0;
  for (; i < lines.size() && lines[i].text.rfind("//", 0) == 0; ++i) {
    const std::string_view body = lines[i].text.substr(2);
    const std::size_t colon = body.find(':');
    if (colon == std::string_view::npos) continue;
    fields[lowerCase(trimCell(body.substr(0, colon)))] = std::string(trimCell(body.substr(colon + 1)));
  }
  firstDataLine = i;
  return fields;
}

// "MT_01200E62_001-000_00B4778F.txt" -> "00B4778F": MT Manager ends the name with the device id.
std::string deviceIdFromName(const fs::path& file) {
  const std::string stem = file.stem().string();
  const std::size_t us = stem.rfind('_');
  return us == std::string::npos ? std::string() : stem.substr(us + 1);
}

std::vector<fs::path> exportsIn(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file() && lowerCase(e.path().extension().string()) == ".txt" && looksLikeXsensExport(e.path()))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<fs::path> placementFileFor(const fs::path& folder, const ImportOptions& options) {
  if (options.placementFile) return options.placementFile;
  if (fs::exists(folder / "sensorspec.json")) return folder / "sensorspec.json";
  return std::nullopt;
}

std::string listSites(const std::vector<Placement>& map) {
  std::string out;
  for (const auto& p : map) out += (out.empty() ? "" : ", ") + p.site + " = " + p.target;
  return out;
}

// The export of the waist sensor: by --device, else by the placement map, else the only one.
fs::path chooseSensorFile(const fs::path& input, const ImportOptions& options, std::vector<std::string>& notes) {
  const bool folder = fs::is_directory(input);
  const std::vector<fs::path> files = folder ? exportsIn(input) : std::vector<fs::path>{input};
  if (files.empty()) throw IoError(input.string(), 0, "", "no MT Manager export (.txt with '//' header lines) in this folder");
  if (options.deviceId) {
    for (const auto& f : files)
      if (lowerCase(deviceIdFromName(f)) == lowerCase(*options.deviceId)) return f;
    throw IoError(input.string(), 0, "", "no export of device " + *options.deviceId + (folder ? " in this folder" : " (the file is device " + deviceIdFromName(input) + ")"));
  }
  if (const auto mapFile = placementFileFor(folder ? input : input.parent_path(), options)) {
    const auto map = readPlacementMap(*mapFile);
    const auto waist = waistPlacement(map);
    if (!waist) throw IoError(mapFile->string(), 0, "", "no waist entry (lumbar, pelvis, waist, sacrum) in the placement map: " + listSites(map) + "; choose the sensor with --device");
    for (const auto& f : files)
      if (placementOf({*waist}, f.filename().string())) {
        notes.push_back("sensor chosen by " + mapFile->filename().string() + ": " + waist->site + " = " + waist->target);
        return f;
      }
    if (!folder && options.placementFile) {
      const auto site = placementOf(map, input.filename().string());
      throw IoError(input.string(), 0, "", "this export is the " + (site ? site->site : std::string("unlisted")) + " sensor in " +
                                               mapFile->string() + ", not the waist one (" + waist->target + ")");
    }
    if (folder) throw IoError(input.string(), 0, "", "the placement map's " + waist->site + " sensor " + waist->target + " is not in this folder");
  }
  if (files.size() == 1) return files.front();
  std::string ids;
  for (const auto& f : files) ids += (ids.empty() ? "" : ", ") + deviceIdFromName(f);
  throw IoError(input.string(), 0, "", "several sensors in this folder (" + ids + "): choose one with --device ID or --placement sensorspec.json");
}

// Unwraps the 16-bit PacketCounter and reports dropped packets as gaps.
std::vector<double> unwrapCounter(const std::vector<double>& raw, const std::vector<int>& lines, const std::string& file,
                                  std::vector<RecordingWarning>& warnings) {
  const bool sixteenBit = std::all_of(raw.begin(), raw.end(), [](double c) { return c >= 0 && c < 65536; });
  std::vector<double> out;
  out.reserve(raw.size());
  if (!raw.empty()) out.push_back(0.0);
  int reported = 0;
  long long dropped = 0;
  for (std::size_t k = 1; k < raw.size(); ++k) {
    long long d = static_cast<long long>(raw[k]) - static_cast<long long>(raw[k - 1]);
    if (sixteenBit && d <= 0) d += 65536;
    if (d <= 0) throw IoError(file, lines[k], "", "PacketCounter goes backwards (" + std::to_string(static_cast<long long>(raw[k])) + " after " + std::to_string(static_cast<long long>(raw[k - 1])) + ")");
    out.push_back(out.back() + static_cast<double>(d));
    if (d > 1) {
      dropped += d - 1;
      if (++reported <= kMaxGapReports)
        warnings.push_back({file + ":" + std::to_string(lines[k]), std::to_string(d - 1) + " packet(s) dropped (PacketCounter " +
                                                                       std::to_string(static_cast<long long>(raw[k - 1])) + " -> " + std::to_string(static_cast<long long>(raw[k])) +
                                                                       "): a gap in the samples, not filled"});
    }
  }
  if (reported > kMaxGapReports)
    warnings.push_back({file, std::to_string(reported) + " gaps in PacketCounter in all, " + std::to_string(dropped) + " packets dropped"});
  return out;
}

// SampleTimeFine unwrapped (32-bit) in ticks; empty when any row lacks it.
std::vector<double> fineTicks(const std::vector<std::optional<double>>& raw) {
  std::vector<double> out;
  if (raw.empty() || std::any_of(raw.begin(), raw.end(), [](const auto& v) { return !v; })) return out;
  out.reserve(raw.size());
  double offset = 0.0;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (k > 0 && *raw[k] < *raw[k - 1]) offset += 4294967296.0;
    out.push_back(*raw[k] + offset);
  }
  return out;
}

struct Columns {
  std::optional<std::size_t> counter, fine;
  std::array<std::size_t, 3> acc{}, gyr{};
};

Columns findColumns(const std::vector<std::string_view>& header, const std::string& file, int line) {
  Columns c;
  c.counter = findColumn(header, "PacketCounter");
  c.fine = findColumn(header, "SampleTimeFine");
  const char* axes[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    const auto a = findColumn(header, std::string("Acc_") + axes[i]);
    const auto g = findColumn(header, std::string("Gyr_") + axes[i]);
    if (!a) {
      const bool free = findColumn(header, "FreeAcc_X") || findColumn(header, "FreeAcc_E");
      throw IoError(file, line, "", std::string("no Acc_") + axes[i] + " column" +
                                        (free ? " (FreeAcc has gravity removed and is in earth axes: the method needs Acc, the specific force in sensor axes; re-export with Acc)" : "") +
                                        "; the header is \"" + joinCells(header) + "\"");
    }
    if (!g) throw IoError(file, line, "", std::string("no Gyr_") + axes[i] + " column: the step detector and heading need the gyroscope; re-export with Gyr (rate of turn); the header is \"" + joinCells(header) + "\"");
    c.acc[i] = *a;
    c.gyr[i] = *g;
  }
  return c;
}

bool missingValue(const std::vector<std::string_view>& cells, const Columns& col) {
  for (int k = 0; k < 3; ++k)
    for (const std::size_t c : {col.acc[k], col.gyr[k]})
      if (lowerCase(cells[c]) == "nan") return true;
  return false;
}

}  // namespace

bool looksLikeXsensExport(const fs::path& file) {
  return readFileHead(file, 8).rfind("//", 0) == 0;
}

Recording readXsensMtManager(const fs::path& input, const ImportOptions& options) {
  ImportSource source;
  source.vendor = "Xsens MT Manager";
  const fs::path path = chooseSensorFile(input, options, source.notes);
  const std::string file = path.string();
  const std::string text = readTextFile(path);
  const std::vector<TextLine> lines = splitLines(text);
  std::size_t i = 0;
  const auto fields = headerFields(lines, i);
  while (i < lines.size() && trimCell(lines[i].text).empty()) ++i;
  if (i >= lines.size()) throw IoError(file, static_cast<int>(lines.size()), "", "no column header after the '//' lines (truncated file?)");
  const int headerLine = lines[i].number;
  const char delim = options.delimiter.value_or(guessDelimiter(lines[i].text));
  const std::vector<std::string_view> header = splitCells(lines[i].text, delim, true);
  const Columns col = findColumns(header, file, headerLine);

  if (auto it = fields.find("deviceid"); it != fields.end()) source.deviceId = it->second;
  else source.deviceId = deviceIdFromName(path);
  if (auto it = fields.find("firmware version"); it != fields.end()) source.firmware = it->second;
  if (auto it = fields.find("productcode"); it != fields.end()) source.notes.push_back("product code " + it->second);
  source.originalFiles = {path.filename().string()};
  for (auto c : col.acc) source.columns.emplace_back(header[c]);
  for (auto c : col.gyr) source.columns.emplace_back(header[c]);
  TriadColumns triads;
  for (std::size_t k = 0; k < 3; ++k) triads.index[k] = col.acc[k], triads.index[k + 3] = col.gyr[k];
  for (std::size_t k = 0; k < 6; ++k) triads.name[k] = source.columns[k];
  triads.accelScale = accelScale(options.accelUnit.value_or(AccelUnit::MetersPerSecond2));
  triads.gyroScale = gyroScale(options.gyroUnit.value_or(GyroUnit::RadPerSecond));
  source.notes.push_back(std::string("Acc read as ") + (options.accelUnit == AccelUnit::G ? "g" : "m/s^2") + ", Gyr as " +
                         (options.gyroUnit == GyroUnit::DegPerSecond ? "deg/s" : "rad/s") +
                         (options.accelUnit || options.gyroUnit ? " (options)" : " (MT Manager's units; the export has no unit row)"));

  ImportedStream s;
  std::vector<double> counter;
  std::vector<std::optional<double>> fine;
  std::vector<std::string_view> cells;
  int nanRows = 0;
  for (++i; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (trimCell(line.text).empty()) continue;
    splitCellsInto(line.text, delim, cells);
    checkRowCells(cells, header.size(), i + 1 == lines.size(), false, file, line.number);
    if (col.counter && missingValue(cells, col)) {
      // MT Manager writes NaN for a packet whose data did not arrive: a gap (the counter keeps the time), not a value.
      if (nanRows++ == 0) s.warnings.push_back({file + ":" + std::to_string(line.number), "NaN in Acc/Gyr: the packet is left out as a gap"});
      continue;
    }
    appendTriadRow(s, cells, triads, file, line.number);
    if (col.counter) counter.push_back(requireNumber(cells[*col.counter], file, line.number, "PacketCounter"));
    if (col.fine) fine.push_back(toNumber(cells[*col.fine]));
  }
  if (s.accel.empty()) throw IoError(file, headerLine, "", "no samples after the header row");
  if (nanRows > 1) s.warnings.push_back({file, std::to_string(nanRows) + " packets with NaN in Acc/Gyr left out as gaps"});

  RateCandidates rates;
  if (auto it = fields.find("update rate"); it != fields.end()) rates.header = parseRateText(it->second);
  const std::vector<double> ticks = fineTicks(fine);
  if (const auto r = medianRateHz(ticks)) rates.sampleTimeFine = *r * kSampleTimeFineHz;
  const RateChoice rate = chooseRate(options, rates, {}, file);
  if (col.counter) {
    const std::vector<double> packets = unwrapCounter(counter, s.lines, file, s.warnings);
    for (const double packet : packets) s.t.push_back(packet / rate.hz);
    source.notes.push_back("time = unwrapped PacketCounter / rate");
  } else if (!ticks.empty()) {
    for (const double tick : ticks) s.t.push_back(tick / kSampleTimeFineHz);
    source.notes.push_back("time = SampleTimeFine / 10 kHz");
  }
  return finishImport(std::move(s), rate, std::move(source), path);
}

}  // namespace stepfis::io
