#include "io/import/shimmer_csv.h"

#include <array>

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/text_table.h"
#include "io/io_error.h"
#include "io/units.h"

namespace stepfis::io {

namespace {

// The first column whose name ends with one of `suffixes` (case-insensitive), tried in order.
std::optional<std::size_t> columnEnding(const std::vector<std::string_view>& names, std::initializer_list<std::string_view> suffixes) {
  for (const auto suffix : suffixes) {
    const std::string s = lowerCase(suffix);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string n = lowerCase(names[i]);
      if (n.size() >= s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0) return i;
    }
  }
  return std::nullopt;
}

double shimmerUnitScale(std::string_view unit, bool accel, const std::string& file, int line, std::string_view column) {
  const std::string u = lowerCase(unit);
  if (accel && (u == "m/(s^2)" || u == "m/s^2" || u == "m/s2")) return kGPerMps2;
  if (accel && u == "g") return 1.0;
  if (!accel && (u == "deg/s" || u == "degrees/s")) return 1.0;
  if (!accel && u == "rad/s") return kDegPerRad;
  const std::string what = u.empty() || u == "no_units" ? "no unit (an uncalibrated export: raw ADC counts)" : "unit '" + std::string(unit) + "'";
  throw IoError(file, line, "", "column '" + std::string(column) + "' has " + what + "; export calibrated (_CAL) data in " +
                                    (accel ? "m/(s^2)" : "deg/s") + " from Consensys");
}

}  // namespace

bool looksLikeShimmerCsv(std::string_view head) {
  return head.find("Shimmer_") != std::string_view::npos || head.find("_Timestamp_Unix_CAL") != std::string_view::npos;
}

Recording readShimmerCsv(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string file = path.string();
  const std::string text = readTextFile(path);
  const std::vector<TextLine> lines = splitLines(text);
  std::size_t i = 0;
  char delim = ',';
  if (!lines.empty() && lowerCase(trimCell(lines[0].text)).rfind("sep=", 0) == 0) {
    const std::string_view sep = trimCell(lines[0].text);
    if (sep.size() > 4) delim = sep[4];
    i = 1;
  }
  if (i + 1 >= lines.size()) throw IoError(file, static_cast<int>(lines.size()), "", "needs a names row and a units row (truncated file?)");
  const int namesLine = lines[i].number, unitsLine = lines[i + 1].number;
  const auto names = splitCells(lines[i].text, delim, true);
  const auto units = splitCells(lines[i + 1].text, delim, true);
  const auto tCol = columnEnding(names, {"_Timestamp_Unix_CAL", "_TimestampSync_Unix_CAL", "_Timestamp_CAL"});
  if (!tCol) throw IoError(file, namesLine, "", "no timestamp column (<Device>_Timestamp_Unix_CAL); the header is \"" + joinCells(names) + "\"");
  std::array<std::optional<std::size_t>, 6> col;
  const char* axes[3] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k) {
    const std::string ax = axes[k];
    col[k] = columnEnding(names, {"_Accel_WR_" + ax + "_CAL", "_Accel_LN_" + ax + "_CAL", "_Accel_" + ax + "_CAL",
                                  "_Accel_WR_" + ax + "_UNCAL", "_Accel_LN_" + ax + "_UNCAL"});
    col[k + 3] = columnEnding(names, {"_Gyro_" + ax + "_CAL", "_Gyro_" + ax + "_UNCAL"});
    if (!col[k] || !col[k + 3])
      throw IoError(file, namesLine, "", std::string("no ") + (col[k] ? "Gyro_" : "Accel_") + ax + "_CAL column; the header is \"" + joinCells(names) + "\"");
  }
  for (std::size_t c : {*tCol, *col[0], *col[3]})
    if (c >= units.size()) throw IoError(file, unitsLine, "", "the units row is shorter than the names row");
  const double aScale = shimmerUnitScale(units[*col[0]], true, file, unitsLine, names[*col[0]]);
  const double gScale = shimmerUnitScale(units[*col[3]], false, file, unitsLine, names[*col[3]]);
  const std::string tUnit = lowerCase(units[*tCol]);
  if (tUnit != "ms" && tUnit != "s") throw IoError(file, unitsLine, "", "timestamp unit '" + std::string(units[*tCol]) + "' is not ms or s");
  const double tScale = tUnit == "ms" ? 1e-3 : 1.0;

  ImportSource source;
  source.vendor = "Shimmer Consensys";
  const std::string_view first = names[*tCol];
  source.deviceId = std::string(first.substr(0, first.find("_Timestamp")));
  source.originalFiles = {path.filename().string()};
  for (const auto& c : col) source.columns.emplace_back(names[*c]);
  const bool wideRange = lowerCase(names[*col[0]]).find("_accel_wr_") != std::string::npos;
  if (wideRange) source.notes.push_back("wide-range accelerometer (Accel_WR) chosen over the low-noise one (Accel_LN, +/-2 g)");

  TriadColumns triads;
  for (std::size_t k = 0; k < 6; ++k) triads.index[k] = *col[k], triads.name[k] = std::string(names[*col[k]]);
  triads.accelScale = aScale;
  triads.gyroScale = gScale;
  ImportedStream s;
  std::vector<std::string_view> cells;
  for (std::size_t li = i + 2; li < lines.size(); ++li) {
    const TextLine& line = lines[li];
    if (trimCell(line.text).empty()) continue;
    splitCellsInto(line.text, delim, cells);
    checkRowCells(cells, names.size(), li + 1 == lines.size(), true, file, line.number);
    appendTriadRow(s, cells, triads, file, line.number);
    s.t.push_back(requireNumber(cells[*tCol], file, line.number, names[*tCol]) * tScale);
  }
  if (s.accel.empty()) throw IoError(file, unitsLine, "", "no samples after the units row");
  const RateChoice rate = chooseRate(options, {}, s.t, file);
  return finishImport(std::move(s), rate, std::move(source), path);
}

}  // namespace stepfis::io
