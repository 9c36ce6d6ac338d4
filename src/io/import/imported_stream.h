#pragma once
// What every vendor reader hands over before it becomes an io::Recording:
// samples already in g and deg/s, their source lines, and the rate
// candidates the file offers. The rate rule and the finishing steps (time
// from zero, checks, provenance) live here once for every format.

#include <filesystem>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/import/import_options.h"
#include "io/recording.h"
#include "signal/imu_sample.h"

namespace stepfis::io {

struct ImportedStream {
  std::vector<double> t;             // s, any origin; empty: times come from the rate (t = k / rate)
  std::vector<signal::Vec3> accel;   // g
  std::vector<signal::Vec3> gyro;    // deg/s
  std::vector<int> lines;            // source line of each sample (for messages)
  std::filesystem::path linesFile;   // the file `lines` refer to, when not the recording's own path
  std::vector<RecordingWarning> warnings;
};

// Where a reader finds ax, ay, az, gx, gy, gz in a row, their names (for
// messages) and the scales to g and deg/s.
struct TriadColumns {
  std::array<std::size_t, 6> index{};
  std::array<std::string, 6> name;
  double accelScale = 1.0;
  double gyroScale = 1.0;
};

// Appends the row's sample (accel, gyro, line); throws IoError naming the line and column of a bad cell.
void appendTriadRow(ImportedStream& stream, const std::vector<std::string_view>& cells, const TriadColumns& columns,
                    const std::string& file, int line);

// The rates a file offers besides its timestamps.
struct RateCandidates {
  std::optional<double> header;          // an "Update Rate" / "Sample Rate" line
  std::optional<double> sampleTimeFine;  // measured from a sample counter clock (Xsens SampleTimeFine)
};

struct RateChoice {
  double hz = 0.0;
  RateSource from = RateSource::Timestamps;
};

// Median sample interval -> rate; nullopt with fewer than two increasing times.
[[nodiscard]] std::optional<double> medianRateHz(std::span<const double> t);

// The one rate rule of every importer: --rate, else the file's header, else
// SampleTimeFine, else the timestamps. None: IoError asking for --rate.
[[nodiscard]] RateChoice chooseRate(const ImportOptions& options, const RateCandidates& candidates,
                                    std::span<const double> t, const std::string& file);

// The recording: t from zero (k / rate when the stream has no times), time
// strictly increasing (else IoError with the line), the reader's checks run
// against the chosen rate, kind "free" and subject "unknown" until the caller
// says otherwise, and the provenance in info.importedFrom / info.source.
[[nodiscard]] Recording finishImport(ImportedStream stream, const RateChoice& rate, ImportSource source,
                                     const std::filesystem::path& original);

// Xsens-style "Update Rate: 100.0Hz" / "60Hz" / "128" -> 100, 60, 128.
[[nodiscard]] std::optional<double> parseRateText(std::string_view text);

// The source time unit of a header name: "Time (s)", "t [ms]", "..._ms" ... nullopt when none is named.
[[nodiscard]] std::optional<TimeUnit> timeUnitInName(std::string_view name);

}  // namespace stepfis::io
