#pragma once
// Writing stepfis-trial/1 recordings: both files atomically, every sidecar
// field of TrialInfo::raw kept, numbers with ~6 significant digits.

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/recording.h"

namespace stepfis::io {

// Writes <stem>.csv and <stem>.json (a ".csv"/".json" extension on `stem` is
// dropped). Samples are written in g and deg/s, so the sidecar says
// accel_unit "g" and gyro_unit "deg/s" whatever the source had. Typed fields of
// rec.info override raw; other raw fields are kept. Each file is written
// atomically; throws IoError (an existing file is then left as it was).
// Sample numbers: ~6 significant digits (9 for t), or the shortest text that
// reads back as the same double (imports: converting m/s^2 to g makes more
// digits than the source had, and a trial must hold exactly what was read).
enum class SampleDigits { Six, RoundTrip };

void writeRecording(const Recording& rec, const std::filesystem::path& stem, SampleDigits digits = SampleDigits::Six);
// The same two files added to a batch, for a command whose outputs are all
// written or none (the same checks, thrown before anything is added).
void addRecording(OutputBatch& batch, const Recording& rec, const std::filesystem::path& stem,
                  SampleDigits digits = SampleDigits::Six);

// The sidecar object writeRecording writes (raw merged with the typed fields).
[[nodiscard]] nlohmann::json trialInfoToJson(const TrialInfo& info);
// "option", "header", "SampleTimeFine", "timestamps".
[[nodiscard]] std::string_view rateSourceName(RateSource s);
// The sidecar's "imported_from" object.
[[nodiscard]] nlohmann::json importSourceToJson(const ImportSource& s);
// The CSV text writeRecording writes: t,ax,ay,az,gx,gy,gz[,mx,my,mz] (no gx,gy,gz
// without a gyroscope; the sidecar then says "gyroscope": false).
[[nodiscard]] std::string samplesToCsv(const Recording& rec, SampleDigits digits = SampleDigits::Six);

}  // namespace stepfis::io
