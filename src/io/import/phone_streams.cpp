#include "io/import/phone_streams.h"

#include <cstdio>

#include "io/atomic_file.h"
#include "io/import/text_table.h"
#include "io/io_error.h"

namespace stepfis::io {

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

}  // namespace

TimedTriads readTimedTriads(const std::filesystem::path& path, const std::array<std::string, 4>& names, double timeScale,
                            double valueScale) {
  const std::string file = path.string();
  const std::string text = readTextFile(path);
  const std::vector<TextLine> lines = splitLines(text);
  if (lines.empty()) throw IoError(file, 0, "", "empty file");
  const char delim = guessDelimiter(lines[0].text);
  const auto header = splitCells(lines[0].text, delim, true);
  std::array<std::size_t, 4> col{};
  for (int k = 0; k < 4; ++k) {
    const auto c = findColumn(header, names[k]);
    if (!c) throw IoError(file, lines[0].number, "", "no column '" + names[k] + "'; the header is \"" + joinCells(header) + "\"");
    col[k] = *c;
  }
  TimedTriads out;
  out.file = path;
  for (int k = 1; k < 4; ++k) out.columns.emplace_back(header[col[k]]);
  out.t.reserve(lines.size());
  out.v.reserve(lines.size());
  out.lines.reserve(lines.size());
  std::vector<std::string_view> cells;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (trimCell(line.text).empty()) continue;
    splitCellsInto(line.text, delim, cells);
    checkRowCells(cells, header.size(), i + 1 == lines.size(), true, file, line.number);
    const double t = requireNumber(cells[col[0]], file, line.number, header[col[0]]) * timeScale;
    if (!out.t.empty() && !(t > out.t.back()))
      throw IoError(file, line.number, "", "time does not increase (previous sample at line " + std::to_string(out.lines.back()) + ")");
    signal::Vec3 v{};
    for (int k = 0; k < 3; ++k) v[k] = requireNumber(cells[col[k + 1]], file, line.number, header[col[k + 1]]) * valueScale;
    out.t.push_back(t);
    out.v.push_back(v);
    out.lines.push_back(line.number);
  }
  if (out.t.size() < 2) throw IoError(file, lines.back().number, "", "fewer than two samples");
  return out;
}

ImportedStream alignOnAccelClock(const TimedTriads& a, const TimedTriads& g, double maxGapS) {
  const double start = std::max(a.t.front(), g.t.front());
  const double end = std::min(a.t.back(), g.t.back());
  if (!(end > start))
    throw IoError(a.file.string(), 0, "", "does not overlap in time with " + g.file.filename().string() + " (accelerometer " +
                                              seconds(a.t.front()) + ".." + seconds(a.t.back()) + ", gyroscope " +
                                              seconds(g.t.front()) + ".." + seconds(g.t.back()) + ")");
  ImportedStream s;
  s.linesFile = a.file;
  std::size_t j = 0;  // g.t[j] <= t < g.t[j + 1]
  int gyroGaps = 0;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    const double t = a.t[k];
    if (t < start || t > end) continue;
    while (j + 2 < g.t.size() && g.t[j + 1] <= t) ++j;
    const double t0 = g.t[j], t1 = g.t[j + 1];
    if (t1 - t0 > maxGapS && gyroGaps++ < 10)
      s.warnings.push_back({g.file.string() + ":" + std::to_string(g.lines[j + 1]),
                            "gyroscope gap of " + seconds(t1 - t0) + ": the samples across it are interpolated over the gap"});
    const double w = (t - t0) / (t1 - t0);
    signal::Vec3 gv{};
    for (int i = 0; i < 3; ++i) gv[i] = g.v[j][i] + w * (g.v[j + 1][i] - g.v[j][i]);
    s.t.push_back(t);
    s.accel.push_back(a.v[k]);
    s.gyro.push_back(gv);
    s.lines.push_back(a.lines[k]);
  }
  const double cut = (start - std::min(a.t.front(), g.t.front())) + (std::max(a.t.back(), g.t.back()) - end);
  if (cut > 0.0)
    s.warnings.push_back({a.file.string(), "kept the common time span of accelerometer and gyroscope (" + seconds(end - start) +
                                               "); " + seconds(cut) + " covered by only one of them dropped"});
  return s;
}

}  // namespace stepfis::io
