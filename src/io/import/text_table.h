#pragma once
// The text handling every vendor CSV reader shares: physical lines with their
// numbers (BOM and CR dropped), cells split on one delimiter (spaces and
// quotes trimmed), numbers parsed with errors naming file, line and column.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stepfis::io {

struct TextLine {
  int number;  // 1-based physical line
  std::string_view text;
};

// Every line, blank ones included; `text` must outlive the result.
[[nodiscard]] std::vector<TextLine> splitLines(std::string_view text);
[[nodiscard]] std::string_view trimCell(std::string_view s);
// Cells of one line; a trailing empty cell after a final delimiter is dropped
// when `dropTrailingEmpty` (Shimmer and APDM write one).
[[nodiscard]] std::vector<std::string_view> splitCells(std::string_view line, char delimiter, bool dropTrailingEmpty = false);
void splitCellsInto(std::string_view line, char delimiter, std::vector<std::string_view>& out);
// A data row must have `want` cells (a trailing empty cell after a final
// delimiter is dropped first); fewer is an error ("truncated file" on the last
// line), more is one unless `allowExtra`. Throws IoError naming the line.
void checkRowCells(std::vector<std::string_view>& cells, std::size_t want, bool lastLine, bool allowExtra,
                   const std::string& file, int line);
// The first `bytes` of a file (a UTF-8 BOM dropped), for telling formats apart
// without reading it whole; IoError when it cannot be opened.
[[nodiscard]] std::string readFileHead(const std::filesystem::path& file, std::size_t bytes = 4096);
// Tab, comma, semicolon, else space: whichever the header row holds.
[[nodiscard]] char guessDelimiter(std::string_view headerLine);
// nullopt when the cell is empty, "NaN" or not a number.
[[nodiscard]] std::optional<double> toNumber(std::string_view cell);
// A finite number or an IoError "file:line: 'x' in column 'c' is not a number".
[[nodiscard]] double requireNumber(std::string_view cell, const std::string& file, int line, std::string_view column);
[[nodiscard]] std::string lowerCase(std::string_view s);
// Index of the header cell equal to `name` (case-insensitive).
[[nodiscard]] std::optional<std::size_t> findColumn(const std::vector<std::string_view>& header, std::string_view name);
// "a,b,c" of the header, for messages.
[[nodiscard]] std::string joinCells(const std::vector<std::string_view>& cells, std::string_view separator = ",");

}  // namespace stepfis::io
