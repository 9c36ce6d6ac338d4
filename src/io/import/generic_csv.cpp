#include "io/import/generic_csv.h"

#include <array>

#include "io/atomic_file.h"
#include "io/import/imported_stream.h"
#include "io/import/text_table.h"
#include "io/io_error.h"
#include "io/units.h"

namespace stepfis::io {

namespace {

// A column by header name or "#N" (1-based).
std::size_t resolveColumn(const std::string& spec, const std::vector<std::string_view>& header, const std::string& file, int line) {
  if (spec.size() > 1 && spec[0] == '#') {
    const auto n = toNumber(std::string_view(spec).substr(1));
    if (!n || *n < 1 || *n > static_cast<double>(header.size()))
      throw IoError(file, line, "", "column " + spec + " does not exist (the header has " + std::to_string(header.size()) + " columns)");
    return static_cast<std::size_t>(*n) - 1;
  }
  if (const auto c = findColumn(header, spec)) return *c;
  throw IoError(file, line, "", "no column '" + spec + "'; the header is \"" + joinCells(header) + "\"");
}

// The unit written in a column name: "acc_x (m/s^2)" / "gyr [rad/s]".
std::string unitOfName(std::string_view name) {
  for (const auto& [open, close] : {std::pair{'(', ')'}, {'[', ']'}}) {
    const std::size_t a = name.rfind(open), b = name.rfind(close);
    if (a != std::string_view::npos && b != std::string_view::npos && b > a) return std::string(trimCell(name.substr(a + 1, b - a - 1)));
  }
  return "";
}

template <typename Unit, typename Parse>
Unit unitFor(const std::optional<Unit>& option, std::string_view columnName, Parse parse, const std::string& what,
             const std::string& flag, const std::string& file, int line) {
  if (option) return *option;
  const std::string u = unitOfName(columnName);
  if (u.empty())
    throw IoError(file, line, "", "the " + what + " unit is not known (column '" + std::string(columnName) + "' names none): pass " + flag);
  try {
    return parse(u);
  } catch (const std::invalid_argument& e) {
    throw IoError(file, line, "", std::string(e.what()) + " (column '" + std::string(columnName) + "'): pass " + flag);
  }
}

}  // namespace

Recording readGenericCsv(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string file = path.string();
  if (!options.columns)
    throw IoError(file, 0, "", "not a format stepfis recognises: give the columns with --columns t=NAME,ax=NAME,ay=..,az=..,gx=..,gy=..,gz=.. "
                               "(and --accel-unit, --gyro-unit, --time-unit unless the names carry them)");
  const ColumnMap& map = *options.columns;
  const std::string text = readTextFile(path);
  const std::vector<TextLine> lines = splitLines(text);
  std::size_t h = 0;
  while (h < lines.size() && (trimCell(lines[h].text).empty() || trimCell(lines[h].text).front() == '#')) ++h;
  if (h >= lines.size()) throw IoError(file, 0, "", "no header row");
  const int headerLine = lines[h].number;
  const char delim = options.delimiter.value_or(guessDelimiter(lines[h].text));
  const auto header = splitCells(lines[h].text, delim, true);
  const std::array<const std::string*, 6> specs = {&map.ax, &map.ay, &map.az, &map.gx, &map.gy, &map.gz};
  std::array<std::size_t, 6> col{};
  for (int k = 0; k < 6; ++k) col[k] = resolveColumn(*specs[k], header, file, headerLine);
  std::optional<std::size_t> tCol;
  if (!map.t.empty()) tCol = resolveColumn(map.t, header, file, headerLine);
  if (!tCol && !options.rateHz) throw IoError(file, headerLine, "", "no time column in --columns (t=...): pass --rate HZ");

  const double aScale = accelScale(unitFor(options.accelUnit, header[col[0]], parseAccelUnit, "accelerometer", "--accel-unit g|m/s^2", file, headerLine));
  const double gScale = gyroScale(unitFor(options.gyroUnit, header[col[3]], parseGyroUnit, "gyroscope", "--gyro-unit deg/s|rad/s", file, headerLine));
  double tScale = 1.0;
  if (tCol) {
    const auto named = timeUnitInName(header[*tCol]);
    if (!options.timeUnit && !named)
      throw IoError(file, headerLine, "", "the time unit is not known (column '" + std::string(header[*tCol]) + "' names none): pass --time-unit s|ms|us|ns");
    tScale = timeScale(options.timeUnit ? *options.timeUnit : *named);
  }

  ImportSource source;
  source.vendor = "CSV";
  source.deviceId = options.deviceId.value_or("");
  source.originalFiles = {path.filename().string()};
  for (auto c : col) source.columns.emplace_back(header[c]);
  TriadColumns triads;
  for (std::size_t k = 0; k < 6; ++k) triads.index[k] = col[k], triads.name[k] = source.columns[k];
  triads.accelScale = aScale;
  triads.gyroScale = gScale;
  ImportedStream s;
  std::vector<std::string_view> cells;
  for (std::size_t i = h + 1; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    const std::string_view t = trimCell(line.text);
    if (t.empty() || t.front() == '#') continue;
    splitCellsInto(line.text, delim, cells);
    checkRowCells(cells, header.size(), i + 1 == lines.size(), false, file, line.number);
    appendTriadRow(s, cells, triads, file, line.number);
    if (tCol) s.t.push_back(requireNumber(cells[*tCol], file, line.number, header[*tCol]) * tScale);
  }
  if (s.accel.empty()) throw IoError(file, headerLine, "", "no samples after the header row");
  const RateChoice rate = chooseRate(options, {}, s.t, file);
  return finishImport(std::move(s), rate, std::move(source), path);
}

}  // namespace stepfis::io
