#include "io/import/imported_stream.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/import/text_table.h"
#include "io/io_error.h"
#include "io/recording_checks.h"

namespace stepfis::io {

std::optional<double> medianRateHz(std::span<const double> t) {
  std::vector<double> dt;
  dt.reserve(t.size());
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] > t[k - 1]) dt.push_back(t[k] - t[k - 1]);
  if (dt.empty()) return std::nullopt;
  auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  return 1.0 / *mid;
}

void appendTriadRow(ImportedStream& stream, const std::vector<std::string_view>& cells, const TriadColumns& c,
                    const std::string& file, int line) {
  signal::Vec3 a{}, g{};
  for (std::size_t k = 0; k < 3; ++k) {
    a[k] = requireNumber(cells[c.index[k]], file, line, c.name[k]) * c.accelScale;
    g[k] = requireNumber(cells[c.index[k + 3]], file, line, c.name[k + 3]) * c.gyroScale;
  }
  stream.accel.push_back(a);
  stream.gyro.push_back(g);
  stream.lines.push_back(line);
}

RateChoice chooseRate(const ImportOptions& options, const RateCandidates& c, std::span<const double> t,
                      const std::string& file) {
  if (options.rateHz) return {*options.rateHz, RateSource::Option};
  if (c.header) return {*c.header, RateSource::Header};
  if (c.sampleTimeFine) return {*c.sampleTimeFine, RateSource::SampleTimeFine};
  if (const auto m = medianRateHz(t)) return {*m, RateSource::Timestamps};
  throw IoError(file, 0, "",
                "the sample rate is not in the file (no rate line, no usable time stamps or SampleTimeFine): "
                "pass --rate HZ");
}

Recording finishImport(ImportedStream stream, const RateChoice& rate, ImportSource source,
                       const std::filesystem::path& original) {
  const std::string file = original.string();
  if (stream.accel.empty()) throw IoError(file, 0, "", "no samples");
  Recording rec;
  rec.csvPath = original;
  rec.samples.resize(stream.accel.size());
  const double t0 = stream.t.empty() ? 0.0 : stream.t.front();
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    auto& s = rec.samples[k];
    s.t = stream.t.empty() ? static_cast<double>(k) / rate.hz : stream.t[k] - t0;
    s.accel = stream.accel[k];
    s.gyro = stream.gyro[k];
    if (k > 0 && !(s.t > rec.samples[k - 1].t))
      throw IoError(stream.linesFile.empty() ? file : stream.linesFile.string(), stream.lines[k], "",
                    std::string(s.t == rec.samples[k - 1].t ? "time repeats" : "time goes backwards") +
                        " (previous sample at line " + std::to_string(stream.lines[k - 1]) + "): time must increase");
  }
  source.rateHz = rate.hz;
  source.rateFrom = rate.from;
  rec.info.subject = "unknown";
  rec.info.kind = RecordingKind::Free;
  rec.info.sampleRateHz = rate.hz;
  rec.info.source = source.vendor + " export " + original.filename().string();
  rec.info.importedFrom = std::move(source);
  rec.warnings = std::move(stream.warnings);
  auto checks = checkSamples(rec.samples, rate.hz, stream.linesFile.empty() ? file : stream.linesFile.string(), stream.lines);
  rec.warnings.insert(rec.warnings.end(), checks.begin(), checks.end());
  return rec;
}

std::optional<double> parseRateText(std::string_view text) {
  text = trimCell(text);
  std::size_t end = 0;
  while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
  const auto v = toNumber(text.substr(0, end));
  if (!v || *v <= 0.0) return std::nullopt;
  return v;
}

std::optional<TimeUnit> timeUnitInName(std::string_view name) {
  const std::string n = lowerCase(name);
  for (const auto& [tag, unit] : {std::pair{"(s)", TimeUnit::Seconds}, {"[s]", TimeUnit::Seconds},
                                  {"(ms)", TimeUnit::Milliseconds}, {"[ms]", TimeUnit::Milliseconds},
                                  {"(us)", TimeUnit::Microseconds}, {"[us]", TimeUnit::Microseconds},
                                  {"(ns)", TimeUnit::Nanoseconds}, {"[ns]", TimeUnit::Nanoseconds}})
    if (n.find(tag) != std::string::npos) return unit;
  return std::nullopt;
}

}  // namespace stepfis::io
