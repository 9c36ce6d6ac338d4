#pragma once
// Writing stepfis-trial/1 recordings: both files atomically, every sidecar
// field of TrialInfo::raw kept, numbers with ~6 significant digits.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/recording.h"

namespace stepfis::io {

// Writes <stem>.csv and <stem>.json (a ".csv"/".json" extension on `stem` is
// dropped). Samples are written in g and deg/s, so the sidecar says
// accel_unit "g" and gyro_unit "deg/s" whatever the source had. Typed fields of
// rec.info override raw; other raw fields are kept. Each file is written
// atomically; throws IoError (an existing file is then left as it was).
void writeRecording(const Recording& rec, const std::filesystem::path& stem);

// The sidecar object writeRecording writes (raw merged with the typed fields).
[[nodiscard]] nlohmann::json trialInfoToJson(const TrialInfo& info);
// The CSV text writeRecording writes: t,ax,ay,az,gx,gy,gz[,mx,my,mz] (no gx,gy,gz
// without a gyroscope; the sidecar then says "gyroscope": false).
[[nodiscard]] std::string samplesToCsv(const Recording& rec);

}  // namespace stepfis::io
