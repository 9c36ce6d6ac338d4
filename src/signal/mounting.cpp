#include "signal/mounting.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace stepfis::signal {

Rotation Rotation::fromRows(const Vec3& bodyX, const Vec3& bodyY, const Vec3& bodyZ) noexcept {
  Rotation r;
  for (int j = 0; j < 3; ++j) {
    const auto k = static_cast<std::size_t>(j);
    r.m[k] = bodyX[k];
    r.m[3 + k] = bodyY[k];
    r.m[6 + k] = bodyZ[k];
  }
  return r;
}

Rotation Rotation::transposed() const noexcept {
  Rotation t;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) t.m[3 * i + j] = m[3 * j + i];
  return t;
}

double Rotation::determinant() const noexcept {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

Rotation operator*(const Rotation& a, const Rotation& b) noexcept {
  Rotation r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < 3; ++k) s += a.m[3 * i + k] * b.m[3 * k + j];
      r.m[3 * i + j] = s;
    }
  return r;
}

double angleBetweenDeg(const Rotation& a, const Rotation& b) noexcept {
  const Rotation d = a.transposed() * b;
  const double c = std::clamp((d.m[0] + d.m[4] + d.m[8] - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

double angleBetweenDeg(const Vec3& a, const Vec3& b) noexcept {
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  if (na == 0.0 || nb == 0.0) return 180.0;
  const double c = std::clamp((a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

Vec3 eulerZyxDeg(const Rotation& r) noexcept {
  // r = Rz(yaw) Ry(pitch) Rx(roll): r20 = -sin(pitch), r21 = cos(pitch) sin(roll), r10 = sin(yaw) cos(pitch).
  constexpr double deg = 180.0 / std::numbers::pi;
  const double pitch = std::asin(std::clamp(-r.m[6], -1.0, 1.0));
  const double roll = std::atan2(r.m[7], r.m[8]);
  const double yaw = std::atan2(r.m[3], r.m[0]);
  return {roll * deg, pitch * deg, yaw * deg};
}

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

Rotation parseSensorToBody(std::string_view text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  const std::string shown = quoted(text);
  const std::string form = " (expected three signed sensor axes for body x,y,z, e.g. \"+z,-y,+x\")";
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    parts.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3)
    throw MountingError(shown + " has " + std::to_string(parts.size()) + " part" + (parts.size() == 1 ? "" : "s") + form);
  Rotation r;
  r.m.fill(0.0);
  bool used[3] = {false, false, false};
  static constexpr const char* kBody[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string& p = parts[i];
    if (p.size() != 2 || (p[0] != '+' && p[0] != '-') || p[1] < 'x' || p[1] > 'z')
      throw MountingError(shown + ": body " + kBody[i] + " is " + quoted(p) + ", not a signed axis like +x or -z" + form);
    const auto axis = static_cast<std::size_t>(p[1] - 'x');
    if (used[axis]) throw MountingError(shown + ": sensor axis " + p.substr(1) + " is used twice" + form);
    used[axis] = true;
    r.m[3 * i + axis] = p[0] == '+' ? 1.0 : -1.0;
  }
  if (r.determinant() < 0.0)
    throw MountingError(shown + " is a reflection (determinant -1), not a rotation: flip the sign of one axis");
  return r;
}

std::optional<std::string> formatSensorToBody(const Rotation& r) {
  std::string out;
  for (int i = 0; i < 3; ++i) {
    int found = -1;
    double sign = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double v = r.m[static_cast<std::size_t>(3 * i + j)];
      if (std::abs(std::abs(v) - 1.0) < 1e-9) {
        if (found >= 0) return std::nullopt;
        found = j;
        sign = v;
      } else if (std::abs(v) > 1e-9) {
        return std::nullopt;
      }
    }
    if (found < 0) return std::nullopt;
    if (i > 0) out += ',';
    out += sign > 0 ? '+' : '-';
    out += static_cast<char>('x' + found);
  }
  return out;
}

AxisAlignedMounting nearestAxisAligned(const Rotation& r) {
  AxisAlignedMounting best;
  best.angleDeg = 1e9;
  static constexpr const char* kAxes[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (const char* a : kAxes)
    for (const char* b : kAxes)
      for (const char* c : kAxes) {
        const std::string text = std::string(a) + "," + b + "," + c;
        Rotation candidate;
        try {
          candidate = parseSensorToBody(text);
        } catch (const MountingError&) {
          continue;  // repeated axis or a reflection
        }
        const double angle = angleBetweenDeg(candidate, r);
        if (angle < best.angleDeg) best = {candidate, text, angle, {}};
      }
  best.residualEulerDeg = eulerZyxDeg(r * best.rotation.transposed());
  return best;
}

void applyMounting(std::span<ImuSample> samples, const Rotation& sensorToBody) noexcept {
  for (auto& s : samples) {
    s.accel = sensorToBody.apply(s.accel);
    s.gyro = sensorToBody.apply(s.gyro);
  }
}

std::vector<ImuSample> applyMounting(std::span<const ImuSample> samples, const Rotation& sensorToBody) {
  std::vector<ImuSample> out(samples.begin(), samples.end());
  applyMounting(std::span<ImuSample>(out), sensorToBody);
  return out;
}

std::string_view mountingSourceName(MountingSource source) noexcept {
  switch (source) {
    case MountingSource::Option: return "option";
    case MountingSource::Sidecar: return "sidecar";
    case MountingSource::Profile: return "profile";
    case MountingSource::Estimated: return "estimated";
  }
  return "sidecar";
}

std::string Mounting::text() const {
  if (estimate) return estimate->nearest.text;
  return formatSensorToBody(sensorToBody).value_or(nearestAxisAligned(sensorToBody).text);
}

}  // namespace stepfis::signal
