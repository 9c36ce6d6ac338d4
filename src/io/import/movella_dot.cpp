#include "io/import/movella_dot.h"

#include <array>
#include <map>

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/text_table.h"
#include "io/io_error.h"

namespace stepfis::io {

namespace {

constexpr double kFineTicksPerSecond = 1e6;  // DOT SampleTimeFine: 1 MHz

std::string fieldOr(const std::map<std::string, std::string>& f, const std::string& key) {
  const auto it = f.find(key);
  return it == f.end() ? std::string() : it->second;
}

[[noreturn]] void refuseFusionMode(const std::string& file, int line, const std::string& mode,
                                   const std::vector<std::string_view>& header) {
  throw IoError(file, line, "",
                "this DOT export has no Acc_X/Gyr_X (measurement mode \"" + mode + "\"; columns " + joinCells(header) +
                    "): FreeAcc is the acceleration in earth axes with gravity removed and there is no rate of turn, so "
                    "neither step detection, the step features nor the heading can be computed. Record again in a mode "
                    "with calibrated inertial data (Acc and Gyr, e.g. the DOT app's custom mode with rate quantities) and export those");
}

}  // namespace

bool looksLikeMovellaDot(std::string_view head) {
  const std::string h = lowerCase(head.substr(0, 400));
  return h.find("devicetag:") != std::string::npos || (h.find("firmwareversion:") != std::string::npos && h.find("outputrate:") != std::string::npos);
}

Recording readMovellaDot(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string file = path.string();
  const std::string text = readTextFile(path);
  const std::vector<TextLine> lines = splitLines(text);
  std::map<std::string, std::string> fields;
  std::size_t i = 0;
  // "Key:,value" lines until the column header (the first line naming PacketCounter).
  for (; i < lines.size(); ++i) {
    const std::string_view l = lines[i].text;
    if (lowerCase(l).find("packetcounter") != std::string::npos) break;
    const std::size_t colon = l.find(':');
    if (colon == std::string_view::npos) continue;
    std::string_view value = l.substr(colon + 1);
    if (!value.empty() && value.front() == ',') value.remove_prefix(1);
    fields[lowerCase(trimCell(l.substr(0, colon)))] = std::string(trimCell(value));
  }
  if (i >= lines.size()) throw IoError(file, static_cast<int>(lines.size()), "", "no column header (PacketCounter,SampleTimeFine,...) found");
  const int headerLine = lines[i].number;
  const std::vector<std::string_view> header = splitCells(lines[i].text, ',', true);
  std::array<std::optional<std::size_t>, 6> col;
  const char* names[6] = {"Acc_X", "Acc_Y", "Acc_Z", "Gyr_X", "Gyr_Y", "Gyr_Z"};
  for (int k = 0; k < 6; ++k) col[k] = findColumn(header, names[k]);
  for (const auto& c : col)
    if (!c) refuseFusionMode(file, headerLine, fieldOr(fields, "measurement mode"), header);
  const auto fineCol = findColumn(header, "SampleTimeFine");

  ImportSource source;
  source.vendor = "Movella DOT";
  source.deviceId = fieldOr(fields, "devicetag");
  source.firmware = fieldOr(fields, "firmwareversion");
  source.originalFiles = {path.filename().string()};
  for (const char* n : names) source.columns.emplace_back(n);
  source.notes.push_back("Acc read as m/s^2, Gyr as deg/s (DOT user manual); time = SampleTimeFine / 1 MHz");
  TriadColumns triads;
  for (std::size_t k = 0; k < 6; ++k) triads.index[k] = *col[k], triads.name[k] = names[k];
  triads.accelScale = accelScale(options.accelUnit.value_or(AccelUnit::MetersPerSecond2));
  triads.gyroScale = gyroScale(options.gyroUnit.value_or(GyroUnit::DegPerSecond));

  ImportedStream s;
  std::vector<std::string_view> cells;
  double wrap = 0.0, previousFine = -1.0;
  for (++i; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (trimCell(line.text).empty()) continue;
    splitCellsInto(line.text, ',', cells);
    checkRowCells(cells, header.size(), i + 1 == lines.size(), true, file, line.number);
    appendTriadRow(s, cells, triads, file, line.number);
    if (fineCol) {
      const double fine = requireNumber(cells[*fineCol], file, line.number, "SampleTimeFine");
      if (previousFine >= 0 && fine < previousFine) wrap += 4294967296.0;
      previousFine = fine;
      s.t.push_back((fine + wrap) / kFineTicksPerSecond);
    }
  }
  if (s.accel.empty()) throw IoError(file, headerLine, "", "no samples after the header row");
  RateCandidates rates;
  rates.header = parseRateText(fieldOr(fields, "outputrate"));
  const RateChoice rate = chooseRate(options, rates, s.t, file);
  return finishImport(std::move(s), rate, std::move(source), path);
}

}  // namespace stepfis::io
