// Mounting: parsing sensor_to_body, applying it, and estimating an unknown
// mounting (on synthetic rotations and on the 8 mobgap lab recordings).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

#include "io/recording_reader.h"
#include "signal/mounting.h"

namespace fs = std::filesystem;
using stepfis::signal::ImuSample;
using stepfis::signal::Rotation;
using stepfis::signal::Vec3;

namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// Signed angle about `up` from `reference` (projected on the horizontal plane) to `direction`, degrees.
double headingErrorDeg(const Vec3& direction, const Vec3& reference, const Vec3& up) {
  const double d = dot(reference, up);
  const Vec3 h{reference[0] - d * up[0], reference[1] - d * up[1], reference[2] - d * up[2]};
  return std::atan2(dot(cross(h, direction), up), dot(h, direction)) * 180.0 / std::numbers::pi;
}

// A synthetic waist signal in the body frame: vertical acceleration at the step
// frequency, forward acceleration leading it by 90 deg, lateral at half of it,
// and pitch rate about +y lagging vertical by 90 deg (the patterns of real gait).
std::vector<ImuSample> syntheticWalk(double seconds, double rate, double stepHz) {
  std::vector<ImuSample> out;
  const double w = 2.0 * std::numbers::pi * stepHz;
  for (int k = 0; k < static_cast<int>(seconds * rate); ++k) {
    const double t = k / rate;
    ImuSample s;
    s.t = t;
    const double walking = t > 3.0 ? 1.0 : 0.0;  // 3 s quiet standing first
    s.accel = {walking * 0.15 * std::cos(w * t + std::numbers::pi / 2), walking * 0.08 * std::sin(0.5 * w * t),
               1.0 + walking * 0.2 * std::cos(w * t)};
    s.gyro = {walking * 8.0 * std::sin(0.5 * w * t), walking * 10.0 * std::cos(w * t - std::numbers::pi / 2),
              walking * 6.0 * std::sin(0.5 * w * t + 1.0)};
    out.push_back(s);
  }
  return out;
}

// A physically consistent synthetic walk, for the accelerometer cue's two
// corrections: the trunk's centre accelerates as in syntheticWalk, the trunk
// rotates (pitch at f lagging the vertical; roll and yaw at f/2 plus an
// asymmetric part at f in phase with the vertical, which biases the raw cue by
// a few degrees through gravity leakage and the yaw lever arm), and the sensor
// sits 0.10 m behind the yaw axis. Its specific force is computed exactly:
// R^T (a_centre + alpha x r + omega x (omega x r) + g), R = Rz(yaw) Ry(pitch) Rx(roll).
std::vector<ImuSample> rotatingTrunkWalk(double seconds, double rate, double stepHz) {
  constexpr double kDeg = std::numbers::pi / 180.0, kG = 9.80665;
  const double w = 2.0 * std::numbers::pi * stepHz;
  // Euler angles (rad) and their rates (rad/s).
  const auto angles = [w](double t) {
    const double roll = (-8.0 / (0.5 * w) * std::cos(0.5 * w * t) + 4.0 / w * std::sin(w * t)) * kDeg;
    const double pitch = -10.0 / w * std::cos(w * t) * kDeg;
    const double yaw = (-6.0 / (0.5 * w) * std::cos(0.5 * w * t + 1.0) + 5.0 / w * std::sin(w * t)) * kDeg;
    return Vec3{roll, pitch, yaw};
  };
  const auto rates = [w](double t) {
    return Vec3{(8.0 * std::sin(0.5 * w * t) + 4.0 * std::cos(w * t)) * kDeg, 10.0 * std::sin(w * t) * kDeg,
                (6.0 * std::sin(0.5 * w * t + 1.0) + 5.0 * std::cos(w * t)) * kDeg};
  };
  const auto bodyToWorld = [](const Vec3& e) {
    const double cr = std::cos(e[0]), sr = std::sin(e[0]), cp = std::cos(e[1]), sp = std::sin(e[1]),
                 cy = std::cos(e[2]), sy = std::sin(e[2]);
    return std::array<double, 9>{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                                 sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                                 -sp,     cp * sr,                cp * cr};
  };
  // Body angular velocity from the Z-Y-X Euler rates (rad/s).
  const auto omegaBody = [&](double t) {
    const Vec3 e = angles(t), d = rates(t);
    return Vec3{d[0] - d[2] * std::sin(e[1]), d[1] * std::cos(e[0]) + d[2] * std::cos(e[1]) * std::sin(e[0]),
                -d[1] * std::sin(e[0]) + d[2] * std::cos(e[1]) * std::cos(e[0])};
  };
  const auto mul = [](const std::array<double, 9>& m, const Vec3& v) {
    return Vec3{m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
                m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
  };
  const auto mulT = [](const std::array<double, 9>& m, const Vec3& v) {
    return Vec3{m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
                m[2] * v[0] + m[5] * v[1] + m[8] * v[2]};
  };
  const Vec3 leverBody{-0.10, 0.0, 0.0};  // m, the sensor behind the yaw axis
  std::vector<ImuSample> out;
  for (int k = 0; k < static_cast<int>(seconds * rate); ++k) {
    const double t = k / rate, h = 1e-4;
    const auto R = bodyToWorld(angles(t));
    const Vec3 omega = omegaBody(t);
    const Vec3 op = omegaBody(t + h), om = omegaBody(t - h);
    const Vec3 alpha{(op[0] - om[0]) / (2 * h), (op[1] - om[1]) / (2 * h), (op[2] - om[2]) / (2 * h)};
    const Vec3 wr = cross(omega, leverBody);
    const Vec3 ar = cross(alpha, leverBody);
    const Vec3 cw = cross(omega, wr);
    const Vec3 leverWorld = mul(R, Vec3{ar[0] + cw[0], ar[1] + cw[1], ar[2] + cw[2]});  // m/s^2
    const Vec3 centre{0.15 * std::cos(w * t + std::numbers::pi / 2), 0.08 * std::sin(0.5 * w * t), 0.2 * std::cos(w * t)};
    const Vec3 world{centre[0] + leverWorld[0] / kG, centre[1] + leverWorld[1] / kG, 1.0 + centre[2] + leverWorld[2] / kG};
    ImuSample s;
    s.t = t;
    s.accel = mulT(R, world);
    s.gyro = {omega[0] / kDeg, omega[1] / kDeg, omega[2] / kDeg};
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST(Mounting, ParsesSignedAxes) {
  const Rotation r = stepfis::signal::parseSensorToBody("+z,-y,+x");
  EXPECT_EQ(r.row(0), (Vec3{0, 0, 1}));
  EXPECT_EQ(r.row(1), (Vec3{0, -1, 0}));
  EXPECT_EQ(r.row(2), (Vec3{1, 0, 0}));
  EXPECT_DOUBLE_EQ(r.determinant(), 1.0);
  // body = R * sensor: sensor x (up on that sensor) becomes body z.
  EXPECT_EQ(r.apply({1, 0, 0}), (Vec3{0, 0, 1}));
  EXPECT_EQ(stepfis::signal::parseSensorToBody(" +Z , -Y , +X "), r);
  EXPECT_EQ(stepfis::signal::formatSensorToBody(r).value_or(""), "+z,-y,+x");
  EXPECT_EQ(stepfis::signal::parseSensorToBody("+x,+y,+z"), Rotation::identity());
}

TEST(Mounting, RefusesWhatIsNotAProperRotation) {
  const auto message = [](const char* text) {
    try {
      (void)stepfis::signal::parseSensorToBody(text);
    } catch (const stepfis::signal::MountingError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("+x,+y,-z").find("reflection (determinant -1)"), std::string::npos);
  EXPECT_NE(message("+z,+y,+x").find("reflection"), std::string::npos);
  EXPECT_NE(message("+x,+x,+z").find("sensor axis x is used twice"), std::string::npos);
  EXPECT_NE(message("x,+y,+z").find("not a signed axis"), std::string::npos);
  EXPECT_NE(message("+x,+y").find("has 2 parts"), std::string::npos);
  EXPECT_NE(message("+w,+y,+z").find("not a signed axis"), std::string::npos);
}

TEST(Mounting, AppliesToBothTriads) {
  std::vector<ImuSample> s(1);
  s[0].accel = {1.0, 0.2, 0.3};
  s[0].gyro = {10.0, 20.0, 30.0};
  const auto out = stepfis::signal::applyMounting(std::span<const ImuSample>(s), stepfis::signal::parseSensorToBody("+z,-y,+x"));
  EXPECT_EQ(out[0].accel, (Vec3{0.3, -0.2, 1.0}));
  EXPECT_EQ(out[0].gyro, (Vec3{30.0, -20.0, 10.0}));
}

TEST(Mounting, TwentyFourAxisAlignedMountings) {
  int proper = 0;
  for (const char* a : {"+x", "-x", "+y", "-y", "+z", "-z"})
    for (const char* b : {"+x", "-x", "+y", "-y", "+z", "-z"})
      for (const char* c : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
        try {
          const Rotation r = stepfis::signal::parseSensorToBody(std::string(a) + "," + b + "," + c);
          ++proper;
          EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
          EXPECT_EQ(stepfis::signal::nearestAxisAligned(r).angleDeg, 0.0);
        } catch (const stepfis::signal::MountingError&) {
        }
      }
  EXPECT_EQ(proper, 24);
}

// Every one of the 24 axis-aligned mountings of a synthetic gait signal is found, with its sign.
TEST(MountingEstimate, FindsAxisAlignedMountingsOfASyntheticWalk) {
  const auto body = syntheticWalk(20.0, 100.0, 1.8);
  for (const char* a : {"+x", "-x", "+y", "-y", "+z", "-z"})
    for (const char* b : {"+x", "-x", "+y", "-y", "+z", "-z"})
      for (const char* c : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
        const std::string text = std::string(a) + "," + b + "," + c;
        Rotation truth;
        try {
          truth = stepfis::signal::parseSensorToBody(text);
        } catch (const stepfis::signal::MountingError&) {
          continue;
        }
        // sensor = truth^T * body
        const auto sensor = stepfis::signal::applyMounting(std::span<const ImuSample>(body), truth.transposed());
        const auto est = stepfis::signal::estimateMounting(sensor, 100.0);
        EXPECT_LT(stepfis::signal::angleBetweenDeg(est.sensorToBody, truth), 1.0) << text;
        EXPECT_EQ(est.nearest.text, text);
        EXPECT_GT(est.confidence, 0.5) << text;  // 17 s of walking: forward quality 17/30
      }
}

// The trunk's rotation corrupts the raw accelerometer cue (gravity leaking in
// as it rolls, the sideways swing of a sensor behind the yaw axis); with both
// taken out, the accelerometer cue and the estimate are within 1 deg. Either
// correction left out or with the wrong sign fails it (measured by mutating the
// estimator, accelerometer cue: leakage left out -2.3 deg, wrong sign -4.6 deg;
// lever arm left out -3.8 deg, wrong sign -7.6 deg). The lever arm here is the
// estimator's own 0.10 m: this checks the physics and signs, not the value.
TEST(MountingEstimate, AccelerometerCueCorrectedForTheTrunksRotation) {
  const auto body = rotatingTrunkWalk(20.0, 100.0, 1.8);
  const Rotation truth = stepfis::signal::parseSensorToBody("+z,-y,+x");
  const auto sensor = stepfis::signal::applyMounting(std::span<const ImuSample>(body), truth.transposed());
  const auto est = stepfis::signal::estimateMounting(sensor, 100.0);
  const double accel = headingErrorDeg(est.accelForwardInSensor, truth.row(0), est.upInSensor);
  const double gyro = headingErrorDeg(est.gyroForwardInSensor, truth.row(0), est.upInSensor);
  const double heading = headingErrorDeg(est.forwardInSensor, truth.row(0), est.upInSensor);
  std::printf("  heading error %+.2f deg (accelerometer cue %+.2f, gyroscope cue %+.2f)\n", heading, accel, gyro);
  EXPECT_LT(std::abs(accel), 1.0);
  EXPECT_LT(std::abs(gyro), 1.0);
  EXPECT_LT(std::abs(heading), 1.0);
  EXPECT_EQ(est.nearest.text, "+z,-y,+x");
}

TEST(MountingEstimate, TooShortIsAnError) {
  const auto s = syntheticWalk(1.0, 100.0, 1.8);
  EXPECT_THROW((void)stepfis::signal::estimateMounting(s, 100.0), std::invalid_argument);
}

// The 8 mobgap lab recordings (true mounting "+z,-y,+x"), their sensor_to_body
// ignored: the forward axis is found within 5 deg of the true one about the
// vertical (the target). The sensor is also pitched on the belt by up
// to ~28 deg (its z axis is not horizontal), which the estimate rightly keeps
// out of body x; the 3D angle is printed too, and each cue alone.
TEST(MountingEstimateRealData, MobgapForwardAxis) {
  const fs::path dir = fs::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab";
  if (!fs::exists(dir)) GTEST_SKIP() << "datasets absent: " << dir;
  const Rotation truth = stepfis::signal::parseSensorToBody("+z,-y,+x");
  int count = 0, within5 = 0;
  double worst = 0.0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const auto rec = stepfis::io::readRecording(entry.path());
    const auto est = stepfis::signal::estimateMounting(rec.samples, *rec.info.sampleRateHz);
    const double heading = headingErrorDeg(est.forwardInSensor, truth.row(0), est.upInSensor);
    const double angle3d = stepfis::signal::angleBetweenDeg(est.forwardInSensor, truth.row(0));
    std::printf("  %-22s forward heading error %+6.2f deg (accelerometer cue %+6.2f, gyroscope cue %+6.2f; 3D %5.2f deg), "
                "nearest %s, confidence %.2f, %.0f s walking\n",
                rec.stem().c_str(), heading, headingErrorDeg(est.accelForwardInSensor, truth.row(0), est.upInSensor),
                headingErrorDeg(est.gyroForwardInSensor, truth.row(0), est.upInSensor), angle3d, est.nearest.text.c_str(),
                est.confidence, est.walkingSeconds);
    ++count;
    within5 += std::abs(heading) <= 5.0 ? 1 : 0;
    worst = std::max(worst, std::abs(heading));
    EXPECT_EQ(est.nearest.text, "+z,-y,+x") << rec.stem();
    EXPECT_LE(std::abs(heading), 5.0) << rec.stem();
    EXPECT_GT(dot(est.forwardInSensor, truth.row(0)), 0.0) << rec.stem() << ": the sign of forward is wrong";
  }
  std::printf("  %d of %d within 5 deg; worst %.2f deg\n", within5, count, worst);
  EXPECT_EQ(count, 8);
}

// The shipped demo subject (simulated walks, sensor_to_body "-z,+y,+x"): on every
// recording with 10 s of walking or more the nearest axis-aligned mounting is the
// sidecar's. The simulated gait is not the real one: its gyroscope cue is up to
// ~15 deg off (its pitch rate is not exactly in quadrature with the vertical),
// so the heading is held to 10 deg here (measured worst 7.9 deg).
TEST(MountingEstimate, DemoSubjectRecordings) {
  const fs::path dir = fs::path(STEPFIS_SOURCE_DIR) / "recordings" / "demo-subject";
  if (!fs::exists(dir)) GTEST_SKIP() << "demo recordings absent: " << dir;
  int checked = 0;
  double worst = 0.0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const auto rec = stepfis::io::readRecording(entry.path());
    if (!rec.info.sensorToBody) continue;
    const auto est = stepfis::signal::estimateMounting(rec.samples, rec.info.sampleRateHz.value_or(100.0));
    if (est.walkingSeconds < 10.0) continue;  // calibration poses, the 1 Hz design walks at 30 cm
    const Rotation truth = *rec.info.sensorToBody;
    const double heading = headingErrorDeg(est.forwardInSensor, truth.row(0), est.upInSensor);
    ++checked;
    worst = std::max(worst, std::abs(heading));
    EXPECT_EQ(est.nearest.text, stepfis::signal::formatSensorToBody(truth)) << rec.stem();
    EXPECT_LT(std::abs(heading), 10.0) << rec.stem();
  }
  std::printf("  %d demo recordings with walking; worst forward heading error %.2f deg\n", checked, worst);
  EXPECT_GE(checked, 15);
}
