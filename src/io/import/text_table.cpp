#include "io/import/text_table.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "io/io_error.h"

namespace stepfis::io {

std::vector<TextLine> splitLines(std::string_view text) {
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  std::vector<TextLine> lines;
  lines.reserve(text.size() / 48 + 1);
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({++number, line});
    start = end + 1;
  }
  return lines;
}

std::string_view trimCell(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

void splitCellsInto(std::string_view line, char delimiter, std::vector<std::string_view>& cells) {
  cells.clear();
  if (delimiter == ' ') {
    // Runs of spaces separate one cell.
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      const std::size_t j = line.find_first_of(" \t", i);
      cells.push_back(trimCell(line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i)));
      i = j == std::string_view::npos ? line.size() : j;
    }
    return;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t d = line.find(delimiter, start);
    cells.push_back(trimCell(line.substr(start, d == std::string_view::npos ? std::string_view::npos : d - start)));
    if (d == std::string_view::npos) break;
    start = d + 1;
  }
}

std::vector<std::string_view> splitCells(std::string_view line, char delimiter, bool dropTrailingEmpty) {
  std::vector<std::string_view> cells;
  splitCellsInto(line, delimiter, cells);
  if (dropTrailingEmpty && cells.size() > 1 && cells.back().empty()) cells.pop_back();
  return cells;
}

void checkRowCells(std::vector<std::string_view>& cells, std::size_t want, bool lastLine, bool allowExtra,
                   const std::string& file, int line) {
  if (cells.size() > want && cells.back().empty()) cells.pop_back();
  if (cells.size() == want || (allowExtra && cells.size() > want)) return;
  throw IoError(file, line, "", std::string(lastLine && cells.size() < want ? "truncated file: the last row has " : "row has ") +
                                    std::to_string(cells.size()) + " cells, the header has " + std::to_string(want));
}

std::string readFileHead(const std::filesystem::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file.string(), 0, "", "cannot be opened");
  std::string out(bytes, '\0');
  in.read(out.data(), static_cast<std::streamsize>(bytes));
  out.resize(static_cast<std::size_t>(in.gcount()));
  if (out.size() >= 3 && out.compare(0, 3, "\xEF\xBB\xBF") == 0) out.erase(0, 3);
  return out;
}

char guessDelimiter(std::string_view header) {
  for (char c : {'\t', ',', ';'})
    if (header.find(c) != std::string_view::npos) return c;
  return ' ';
}

std::optional<double> toNumber(std::string_view cell) {
  if (cell.empty()) return std::nullopt;
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (*begin == '+') ++begin;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

double requireNumber(std::string_view cell, const std::string& file, int line, std::string_view column) {
  if (const auto v = toNumber(cell)) return *v;
  const std::string col(column);
  if (cell.empty()) throw IoError(file, line, "", "empty cell in column '" + col + "'");
  return [&]() -> double {
    throw IoError(file, line, "", "'" + std::string(cell) + "' in column '" + col + "' is not a number");
  }();
}

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<std::size_t> findColumn(const std::vector<std::string_view>& header, std::string_view name) {
  const std::string n = lowerCase(name);
  for (std::size_t i = 0; i < header.size(); ++i)
    if (lowerCase(header[i]) == n) return i;
  return std::nullopt;
}

std::string joinCells(const std::vector<std::string_view>& cells, std::string_view separator) {
  std::string out;
  for (const auto& c : cells) {
    if (!out.empty()) out += separator;
    out += c;
  }
  return out;
}

}  // namespace stepfis::io
