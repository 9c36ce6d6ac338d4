#pragma once
// Sensor Logger (the Kelvin Choi app, Android and iOS) CSV exports: a folder
// of one CSV per sensor, each "time,seconds_elapsed,z,y,x" with time in
// nanoseconds since the Unix epoch, plus Metadata.csv (platform, app version,
// device name, sampleRateMs).

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// A Sensor Logger folder (or any file in one).
[[nodiscard]] bool looksLikeSensorLoggerFolder(const std::filesystem::path& folder);

// The accelerometer with gravity: TotalAcceleration.csv (m/s^2), else
// AccelerometerUncalibrated.csv (iOS: g, with Core Motion's sign, so negated
// to specific force; Android: m/s^2). Accelerometer.csv alone has gravity
// removed and is refused. Gyroscope.csv, else GyroscopeUncalibrated.csv
// (rad/s). The two are aligned on the accelerometer's clock
// (phone_streams.h). Throws IoError.
[[nodiscard]] Recording readSensorLogger(const std::filesystem::path& folder, const ImportOptions& options);

}  // namespace stepfis::io
