#pragma once
// What the user may tell an importer that the vendor file does not say, and
// the vendor formats stepfis reads (read_any.h dispatches on VendorFormat).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace stepfis::io {

enum class VendorFormat {
  StepfisTrial,    // <stem>.csv + <stem>.json (FORMATS.md)
  XsensMtManager,  // MT Manager text export ("//" header lines), one file or a folder of one set
  MovellaDot,      // Movella / Xsens DOT app CSV
  ApdmCsv,         // APDM Motion Studio CSV (both layouts)
  ApdmH5,          // APDM Opal HDF5
  AxivityCwa,      // Axivity AX3 / AX6 binary
  Shimmer,         // Shimmer Consensys CSV (names row + units row)
  SensorLogger,    // Sensor Logger (Kelvin Choi) folder of CSVs
  Phyphox,         // phyphox Accelerometer.csv + Gyroscope.csv
  GenericCsv,      // any CSV through a column map
};

[[nodiscard]] std::string_view vendorFormatName(VendorFormat f);

enum class AccelUnit { G, MetersPerSecond2 };
enum class GyroUnit { DegPerSecond, RadPerSecond };
enum class TimeUnit { Seconds, Milliseconds, Microseconds, Nanoseconds };

// Source columns for a generic CSV: a header name or a 1-based column number
// ("#3"). An empty `t` means no time column (the rate then gives the times).
struct ColumnMap {
  std::string t, ax, ay, az, gx, gy, gz;
};

struct ImportOptions {
  std::optional<double> rateHz;                       // --rate: overrides any rate the file gives
  std::optional<std::string> deviceId;                // --device: which sensor of a set / multi-sensor file
  std::optional<std::filesystem::path> placementFile; // --placement: e.g. a set's sensorspec.json
  std::optional<ColumnMap> columns;                   // --columns (generic CSV)
  std::optional<AccelUnit> accelUnit;                 // --accel-unit: when the file does not say
  std::optional<GyroUnit> gyroUnit;                   // --gyro-unit
  std::optional<TimeUnit> timeUnit;                   // --time-unit (generic CSV)
  std::optional<char> delimiter;                      // --delimiter (generic CSV); default: guessed from the header
};

// "t=time,ax=acc_x,...": every key of t, ax..gz at most once, ax..gz required.
// Throws std::invalid_argument naming the bad entry.
[[nodiscard]] ColumnMap parseColumnMap(std::string_view text);
// "g" | "m/s^2"; "deg/s" | "rad/s"; "s" | "ms" | "us" | "ns". Throw std::invalid_argument.
[[nodiscard]] AccelUnit parseAccelUnit(std::string_view text);
[[nodiscard]] GyroUnit parseGyroUnit(std::string_view text);
[[nodiscard]] TimeUnit parseTimeUnit(std::string_view text);
// Scale to g, deg/s and s.
[[nodiscard]] double accelScale(AccelUnit u);
[[nodiscard]] double gyroScale(GyroUnit u);
[[nodiscard]] double timeScale(TimeUnit u);

}  // namespace stepfis::io
