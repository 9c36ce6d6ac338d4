#pragma once
// Axivity AX3 and AX6 .cwa recordings (the block format Open Movement
// publishes: a 1024-byte "MD" header, then 512-byte "AX" data blocks, each
// with its own timestamp, rate code, scale bits and checksum).
//
// Sample times come from the block timestamps (whole second + 1/32768 s
// fraction, at the block's timestampOffset sample), interpolated between
// consecutive blocks, so the rate is the device clock's real rate (about
// 98.4 Hz on the AX6 sample nominally at 100 Hz), not the nominal one. t is
// in seconds from the first sample; the sidecar fields start_time_unix_s and
// start_time_utc give the wall-clock start.
//
// An AX3 (and an AX6 set to accelerometer only) has no gyroscope: the
// recording then has hasGyroscope = false and zero gyro values.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// Throws IoError naming the file, the block (number and byte offset) and
// what is wrong: a short or truncated file, a block that is not "AX", a
// failed checksum, an unknown packing, a configuration that changes.
[[nodiscard]] Recording readAxivityCwa(const std::filesystem::path& file, const ImportOptions& options);

// The same on bytes already in memory; fileName is used in messages and
// as the recording's source file.
[[nodiscard]] Recording parseAxivityCwa(std::span<const std::uint8_t> bytes, const std::string& fileName,
                                        const ImportOptions& options);

}  // namespace stepfis::io
