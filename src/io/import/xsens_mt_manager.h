#pragma once
// Xsens MT Manager text exports ("//" header lines, tab/comma/semicolon/space
// separated): the old 4.x header ("// Update Rate: 100.0Hz") and the 2019 /
// 2022 one ("// Device information:" block, often without a rate).

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// True when the file's first line is an MT Manager "//" header line.
[[nodiscard]] bool looksLikeXsensExport(const std::filesystem::path& file);

// One sensor's export, or a folder holding one set's exports (the sensor is
// chosen by --device, else by the waist entry of the placement map --
// --placement or the folder's sensorspec.json -- else the only one).
// Acc (m/s^2) and Gyr (rad/s) by Xsens convention unless --accel-unit /
// --gyro-unit say otherwise. Time from PacketCounter (16-bit, unwrapped;
// dropped packets become gaps with a warning naming the lines), else from
// SampleTimeFine, else k / rate. Throws IoError.
[[nodiscard]] Recording readXsensMtManager(const std::filesystem::path& fileOrFolder, const ImportOptions& options);

}  // namespace stepfis::io
