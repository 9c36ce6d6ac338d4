#include "io/recording_kind.h"

#include <array>
#include <utility>

namespace stepfis::io {

namespace {
constexpr std::array<std::pair<RecordingKind, std::string_view>, 5> kNames{{
    {RecordingKind::Marker, "marker"},
    {RecordingKind::Free, "free"},
    {RecordingKind::Static, "static"},
    {RecordingKind::AccelCalibration, "accel-calibration"},
    {RecordingKind::GyroCalibration, "gyro-calibration"},
}};
}  // namespace

std::string_view recordingKindName(RecordingKind kind) noexcept {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "marker";
}

std::optional<RecordingKind> parseRecordingKind(std::string_view text) noexcept {
  for (const auto& [k, name] : kNames)
    if (name == text) return k;
  return std::nullopt;
}

std::string_view recordingKindList() noexcept { return "marker, free, static, accel-calibration or gyro-calibration"; }

}  // namespace stepfis::io
