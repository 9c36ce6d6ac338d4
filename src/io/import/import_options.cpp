#include "io/import/import_options.h"

#include <stdexcept>

#include "io/units.h"

namespace stepfis::io {

std::string_view vendorFormatName(VendorFormat f) {
  switch (f) {
    case VendorFormat::StepfisTrial: return "stepfis trial";
    case VendorFormat::XsensMtManager: return "Xsens MT Manager";
    case VendorFormat::MovellaDot: return "Movella DOT";
    case VendorFormat::ApdmCsv: return "APDM CSV";
    case VendorFormat::ApdmH5: return "APDM HDF5";
    case VendorFormat::AxivityCwa: return "Axivity CWA";
    case VendorFormat::Shimmer: return "Shimmer Consensys";
    case VendorFormat::SensorLogger: return "Sensor Logger";
    case VendorFormat::Phyphox: return "phyphox";
    case VendorFormat::GenericCsv: return "CSV";
  }
  return "CSV";
}

ColumnMap parseColumnMap(std::string_view text) {
  ColumnMap map;
  bool seen[7] = {};
  std::string* slots[7] = {&map.t, &map.ax, &map.ay, &map.az, &map.gx, &map.gy, &map.gz};
  static constexpr std::string_view kKeys[7] = {"t", "ax", "ay", "az", "gx", "gy", "gz"};
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view entry = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    start = comma == std::string_view::npos ? text.size() + 1 : comma + 1;
    if (entry.empty()) continue;
    const std::size_t eq = entry.find('=');
    if (eq == std::string_view::npos || eq + 1 == entry.size())
      throw std::invalid_argument("'" + std::string(entry) + "' is not KEY=COLUMN");
    const std::string_view key = entry.substr(0, eq);
    int slot = -1;
    for (int i = 0; i < 7; ++i)
      if (key == kKeys[i]) slot = i;
    if (slot < 0) throw std::invalid_argument("unknown key '" + std::string(key) + "' (t, ax, ay, az, gx, gy, gz)");
    if (seen[slot]) throw std::invalid_argument("key '" + std::string(key) + "' given twice");
    seen[slot] = true;
    *slots[slot] = std::string(entry.substr(eq + 1));
  }
  for (int i = 1; i < 7; ++i)
    if (!seen[i]) throw std::invalid_argument("missing key '" + std::string(kKeys[i]) + "' (ax, ay, az, gx, gy, gz are required)");
  return map;
}

AccelUnit parseAccelUnit(std::string_view t) {
  if (t == "g") return AccelUnit::G;
  if (t == "m/s^2" || t == "m/s2") return AccelUnit::MetersPerSecond2;
  throw std::invalid_argument("accelerometer unit '" + std::string(t) + "' is not g or m/s^2");
}

GyroUnit parseGyroUnit(std::string_view t) {
  if (t == "deg/s" || t == "dps") return GyroUnit::DegPerSecond;
  if (t == "rad/s") return GyroUnit::RadPerSecond;
  throw std::invalid_argument("gyroscope unit '" + std::string(t) + "' is not deg/s or rad/s");
}

TimeUnit parseTimeUnit(std::string_view t) {
  if (t == "s") return TimeUnit::Seconds;
  if (t == "ms") return TimeUnit::Milliseconds;
  if (t == "us") return TimeUnit::Microseconds;
  if (t == "ns") return TimeUnit::Nanoseconds;
  throw std::invalid_argument("time unit '" + std::string(t) + "' is not s, ms, us or ns");
}

double accelScale(AccelUnit u) { return u == AccelUnit::MetersPerSecond2 ? kGPerMps2 : 1.0; }
double gyroScale(GyroUnit u) { return u == GyroUnit::RadPerSecond ? kDegPerRad : 1.0; }
double timeScale(TimeUnit u) {
  switch (u) {
    case TimeUnit::Seconds: return 1.0;
    case TimeUnit::Milliseconds: return 1e-3;
    case TimeUnit::Microseconds: return 1e-6;
    case TimeUnit::Nanoseconds: return 1e-9;
  }
  return 1.0;
}

}  // namespace stepfis::io
