#pragma once
// Movella (Xsens) DOT app CSV exports: a "sep=," line and "Key:,value"
// lines (DeviceTag, FirmwareVersion, OutputRate, Measurement Mode), a blank
// line, then PacketCounter,SampleTimeFine,... Units by the DOT user manual:
// Acc m/s^2, Gyr deg/s, SampleTimeFine in microseconds (1 MHz ticks, 32-bit).

#include <filesystem>
#include <string_view>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// True when the text starts like a DOT export (sep= line then DeviceTag / FirmwareVersion keys).
[[nodiscard]] bool looksLikeMovellaDot(std::string_view head);

// Needs Acc_X..Z and Gyr_X..Z (the "rate quantities" / custom modes). The
// sensor-fusion modes (quaternion / Euler + FreeAcc) are refused: FreeAcc has
// gravity removed and is in earth axes, and there is no rate of turn, so no
// part of the step chain can run on them. Throws IoError.
[[nodiscard]] Recording readMovellaDot(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
