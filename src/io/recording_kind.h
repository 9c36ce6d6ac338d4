#pragma once
// What a recording is (the sidecar's "kind", ../shared/FORMATS.md): parsed
// once by the reader, an enum everywhere after.

#include <optional>
#include <string_view>

namespace stepfis::io {

enum class RecordingKind {
  Marker,            // steps controlled by floor markers
  Free,              // self-selected gait
  Static,            // standing still
  AccelCalibration,  // a sequence of static poses
  GyroCalibration,   // rotations at a known rate
};

// The sidecar's spelling: "marker", "free", "static", "accel-calibration", "gyro-calibration".
[[nodiscard]] std::string_view recordingKindName(RecordingKind kind) noexcept;
// The inverse; nullopt for any other text (exact, case-sensitive, as the format fixes it).
[[nodiscard]] std::optional<RecordingKind> parseRecordingKind(std::string_view text) noexcept;
// "marker, free, static, accel-calibration or gyro-calibration": for messages.
[[nodiscard]] std::string_view recordingKindList() noexcept;

// A walk (marker or free): what steps are detected in and a model is tuned on.
[[nodiscard]] constexpr bool isWalk(RecordingKind kind) noexcept {
  return kind == RecordingKind::Marker || kind == RecordingKind::Free;
}
// A calibration recording (poses or turntable rotations): no gait, no mounting to estimate.
[[nodiscard]] constexpr bool isCalibration(RecordingKind kind) noexcept {
  return kind == RecordingKind::AccelCalibration || kind == RecordingKind::GyroCalibration;
}

}  // namespace stepfis::io
