#pragma once
// Sensor mounting: the rotation from the sensor's axes to the body frame
// (x forward, y left, z up; ../shared/FORMATS.md), parsing the sidecar's
// `sensor_to_body` ("+z,-y,+x"), applying it, and estimating it from the
// signal when a recording does not say (gravity from quiet standing or the
// long-run mean; forward from the gait pattern). No file I/O here.

#include <array>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "signal/imu_sample.h"

namespace stepfis::signal {

// A proper rotation, row-major: body = m * sensor. Row i is body axis i
// expressed in sensor coordinates.
struct Rotation {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};

  [[nodiscard]] static Rotation identity() noexcept { return {}; }
  // From the three body axes given in sensor coordinates (rows).
  [[nodiscard]] static Rotation fromRows(const Vec3& bodyX, const Vec3& bodyY, const Vec3& bodyZ) noexcept;
  // Inline: the streaming chain applies it twice per sample.
  [[nodiscard]] Vec3 apply(const Vec3& v) const noexcept {
    return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
            m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
  }
  [[nodiscard]] Vec3 row(int i) const noexcept { return {m[3 * i], m[3 * i + 1], m[3 * i + 2]}; }
  [[nodiscard]] Rotation transposed() const noexcept;
  [[nodiscard]] double determinant() const noexcept;
  friend Rotation operator*(const Rotation& a, const Rotation& b) noexcept;
  friend bool operator==(const Rotation&, const Rotation&) = default;
};

// Angle of the rotation a^T b (how far apart two mountings are), degrees.
[[nodiscard]] double angleBetweenDeg(const Rotation& a, const Rotation& b) noexcept;
// Angle between two directions, degrees (0..180).
[[nodiscard]] double angleBetweenDeg(const Vec3& a, const Vec3& b) noexcept;

// Z-Y-X Euler angles of r (r = Rz(yaw) Ry(pitch) Rx(roll)), degrees: {roll, pitch, yaw}.
[[nodiscard]] Vec3 eulerZyxDeg(const Rotation& r) noexcept;

// Thrown by parseSensorToBody for text that is not three signed, distinct axes
// forming a proper rotation. what() says what is wrong, e.g.
// "'+x,+y,-z' is a reflection (determinant -1), not a rotation".
struct MountingError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// "+z,-y,+x": body x = sensor z, body y = -sensor y, body z = sensor x.
// Case-insensitive, spaces allowed, the sign is required. Throws MountingError.
[[nodiscard]] Rotation parseSensorToBody(std::string_view text);
// The inverse of parseSensorToBody for axis-aligned rotations ("+z,-y,+x");
// nullopt when r is not a signed permutation (within 1e-9).
[[nodiscard]] std::optional<std::string> formatSensorToBody(const Rotation& r);
// The axis-aligned mounting nearest to r (one of the 24), and its angle to r.
struct AxisAlignedMounting {
  Rotation rotation;
  std::string text;  // "+z,-y,+x"
  double angleDeg = 0.0;
  // How r is turned from it, as seen in the body frame: eulerZyxDeg(r * rotation^T),
  // {roll, pitch, yaw}; e.g. pitch = a sensor tilted on the belt, yaw = turned on it.
  Vec3 residualEulerDeg{};
};
[[nodiscard]] AxisAlignedMounting nearestAxisAligned(const Rotation& r);

// Rotates accel and gyro of every sample into the body frame, in place.
void applyMounting(std::span<ImuSample> samples, const Rotation& sensorToBody) noexcept;
[[nodiscard]] std::vector<ImuSample> applyMounting(std::span<const ImuSample> samples, const Rotation& sensorToBody);

// The estimate of an unknown mounting and how much to trust it.
struct MountingEstimate {
  Rotation sensorToBody;
  Vec3 upInSensor{};        // body z in sensor coordinates (unit)
  Vec3 forwardInSensor{};   // body x in sensor coordinates (unit)
  // The two cues forward is the mean of (unit, horizontal, sensor coordinates;
  // zero when no walking was found): the accelerometer's (forward acceleration
  // leads the vertical) and the gyroscope's (pitch rate lags it).
  Vec3 accelForwardInSensor{};
  Vec3 gyroForwardInSensor{};
  Vec3 eulerDeg{};          // eulerZyxDeg(sensorToBody): roll, pitch, yaw
  std::string gravitySource;  // "quiet standing (N s)" or "long-run mean"
  double quietSeconds = 0.0;  // length of the quiet-standing data used for gravity
  double walkingSeconds = 0.0;  // length of the walking data used for forward
  double stepFrequencyHz = 0.0; // dominant step frequency found
  // Quality figures in [0, 1]:
  double gravityQuality = 0.0;  // |mean accel| consistency (1: a clean 1 g with no spread)
  double forwardQuality = 0.0;  // how dominant the forward axis is over the lateral one at the step frequency
  double signQuality = 0.0;     // how clear the forward/backward decision was
  double confidence = 0.0;      // the product of the three
  AxisAlignedMounting nearest;  // nearest axis-aligned mounting ("+z,-y,+x") and its distance
  std::vector<std::string> notes;  // human-readable remarks (e.g. "little walking found")
};

// Below this confidence an estimated mounting is flagged to the user (the
// workbench marks the recording). 0.5 falls in the gap between the
// movingreality-lumbar walks whose forward axis is unclear (confidence 0 to
// 0.17) and the clear ones (0.72 to 0.94).
inline constexpr double kLowMountingConfidence = 0.5;
[[nodiscard]] inline bool isLowMountingConfidence(const MountingEstimate& estimate) {
  return estimate.confidence < kLowMountingConfidence;
}

// Estimates the sensor-to-body rotation from raw samples (accel in g, gyro in
// deg/s) at sampleRateHz. Throws std::invalid_argument when there are too few
// samples (< 2 s) or no usable gravity.
[[nodiscard]] MountingEstimate estimateMounting(std::span<const ImuSample> samples, double sampleRateHz);

// Where a recording's mounting came from. The order of precedence is
// subject::resolveMounting's: option, sidecar, profile, estimated.
enum class MountingSource {
  Option,     // typed by the user (--sensor-to-body)
  Sidecar,    // the recording's sensor_to_body
  Profile,    // the subject profile's sensor_to_body
  Estimated,  // estimateMounting() on the recording's own samples
};
// "option", "sidecar", "profile", "estimated".
[[nodiscard]] std::string_view mountingSourceName(MountingSource source) noexcept;

// The mounting a recording is processed with: the rotation, where it came
// from, and for an estimate how far to trust it.
struct Mounting {
  Rotation sensorToBody;
  MountingSource source = MountingSource::Sidecar;
  std::optional<MountingEstimate> estimate;  // set when source is Estimated

  // 1 for a mounting someone gave; the estimate's confidence otherwise.
  [[nodiscard]] double confidence() const noexcept { return estimate ? estimate->confidence : 1.0; }
  // "+z,-y,+x": the rotation's axes, or for an estimate its nearest axis-aligned mounting.
  [[nodiscard]] std::string text() const;
};

}  // namespace stepfis::signal
