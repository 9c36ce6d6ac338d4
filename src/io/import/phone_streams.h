#pragma once
// Phone loggers (Sensor Logger, phyphox) write the accelerometer and the
// gyroscope as separate CSVs, each with its own clock. This reads one such
// file and aligns two of them: no resampling here (signal::resample does that
// in the chain), only the gyroscope read at the accelerometer's sample times.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "io/import/imported_stream.h"
#include "signal/imu_sample.h"

namespace stepfis::io {

// One sensor's samples on its own clock.
struct TimedTriads {
  std::filesystem::path file;
  std::vector<double> t;  // s
  std::vector<signal::Vec3> v;
  std::vector<int> lines;
  std::vector<std::string> columns;  // source names of x, y, z
};

// Reads the time column and the x, y, z columns named in `names` (t, x, y, z;
// case-insensitive), scaling values by `valueScale` and time by `timeScale`.
[[nodiscard]] TimedTriads readTimedTriads(const std::filesystem::path& file, const std::array<std::string, 4>& names,
                                          double timeScale, double valueScale);

// The common time span of both streams, on the accelerometer's clock: each
// accelerometer sample inside the span keeps its time and value; the gyroscope
// is linearly interpolated between its two neighbouring samples at that time.
// Samples outside the span are dropped (a warning says how many seconds). A
// gyroscope gap longer than `maxGapS` inside the span is reported, not hidden.
// Throws IoError when the streams do not overlap.
[[nodiscard]] ImportedStream alignOnAccelClock(const TimedTriads& accel, const TimedTriads& gyro, double maxGapS = 0.1);

}  // namespace stepfis::io
