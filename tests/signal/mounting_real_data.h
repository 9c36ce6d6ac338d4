#pragma once
// Shared by the mounting tests on real recordings: the data sets, the truth
// each gives for the forward axis, heading errors and seeded re-mountings.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "io/recording_reader.h"
#include "signal/mounting.h"

namespace stepfis::signal::testing {

inline std::filesystem::path datasetDir(const char* name) {
  return std::filesystem::path(STEPFIS_SHARED_DIR) / "datasets" / name;
}

// The walk recordings of a data set folder, sorted by name; empty when absent.
inline std::vector<io::Recording> readDataset(const char* name) {
  std::vector<std::filesystem::path> files;
  const auto dir = datasetDir(name);
  if (!std::filesystem::is_directory(dir)) return {};
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<io::Recording> out;
  for (const auto& f : files) out.push_back(io::readRecording(f));
  return out;
}

inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec3 horizontalUnit(const Vec3& v, const Vec3& up) {
  const double d = dot3(v, up);
  Vec3 h{v[0] - d * up[0], v[1] - d * up[1], v[2] - d * up[2]};
  const double n = std::sqrt(dot3(h, h));
  return n > 0.0 ? Vec3{h[0] / n, h[1] / n, h[2] / n} : Vec3{};
}

// Signed angle about `up` from `reference` (made horizontal) to `direction`, degrees.
inline double headingErrorDeg(const Vec3& direction, const Vec3& reference, const Vec3& up) {
  const Vec3 h = horizontalUnit(reference, up);
  return std::atan2(dot3(cross3(h, direction), up), dot3(h, direction)) * 180.0 / std::numbers::pi;
}

// The 24 axis-aligned rotations.
inline std::vector<Rotation> axisAlignedRotations() {
  std::vector<Rotation> out;
  const char* axes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (const char* a : axes)
    for (const char* b : axes)
      for (const char* c : axes) try {
          out.push_back(parseSensorToBody(std::string(a) + "," + b + "," + c));
        } catch (const MountingError&) {
        }
  return out;
}

// A rotation by angleDeg about a unit axis (Rodrigues).
inline Rotation axisAngle(const Vec3& k, double angleDeg) {
  const double t = angleDeg * std::numbers::pi / 180.0, c = std::cos(t), s = std::sin(t), v = 1.0 - c;
  Rotation r;
  r.m = {c + k[0] * k[0] * v,        k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s,
         k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v,        k[1] * k[2] * v - k[0] * s,
         k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v};
  return r;
}

// Seeded re-mountings: each of the 24 axis-aligned orientations composed with
// a tilt of 0-45 deg about a random axis. Uniform draws are made from the
// generator's raw output (std::mt19937 is specified bit for bit; the standard
// distributions are not), so every platform gets the same rotations.
inline std::vector<Rotation> randomReMountings(std::uint32_t seed, int tiltsPerOrientation = 1) {
  std::mt19937 gen(seed);
  const auto uniform = [&gen] { return (static_cast<double>(gen()) + 0.5) / 4294967296.0; };
  std::vector<Rotation> out;
  for (const Rotation& base : axisAlignedRotations())
    for (int k = 0; k < tiltsPerOrientation; ++k) {
      const double z = 2.0 * uniform() - 1.0, phi = 2.0 * std::numbers::pi * uniform(), r = std::sqrt(1.0 - z * z);
      out.push_back(axisAngle({r * std::cos(phi), r * std::sin(phi), z}, 45.0 * uniform()) * base);
    }
  return out;
}

// The samples as a sensor turned by m would have read them (body = T m^T new).
inline std::vector<ImuSample> reMounted(const std::vector<ImuSample>& samples, const Rotation& m) {
  return applyMounting(std::span<const ImuSample>(samples), m);
}

inline std::string personOf(const io::Recording& rec) { return rec.info.subject; }

}  // namespace stepfis::signal::testing
