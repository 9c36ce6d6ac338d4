#include "signal/plausibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stepfis::signal {

namespace {

// Quiet |a| (in g) between these is gravity in the declared unit.
constexpr double kGravityLow = 0.7;
constexpr double kGravityHigh = 1.4;
// m/s^2 read as g gives 9.81; g read as m/s^2 gives 0.102: bands around each.
constexpr double kMs2AsGLow = 5.0, kMs2AsGHigh = 20.0;
constexpr double kGAsMs2Low = 0.05, kGAsMs2High = 0.2;
// The largest common full-scale range of body-worn gyroscopes; real waist
// recordings (mobgap, movingreality) reach at most ~300 deg/s at the 99th percentile.
constexpr double kGyroMaxDps = 2000.0;
// Below this 99th percentile, while the accelerometer shows motion, the data look like rad/s.
constexpr double kGyroQuietDps = 2.0;
constexpr double kMovingSdG = 0.05;
constexpr double kWindowS = 0.5;
constexpr double kMaxScaleOffset = 0.25;  // |scale - 1| beyond this is no sensor's error
constexpr double kMaxAngleDeg = 10.0;

std::string fmt(const char* format, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Median |a| of the quietest quarter of 0.5 s windows (the lowest spread of
// |a|): gravity alone, whatever the recording does in between.
double quietAccelMagnitude(std::span<const ImuSample> s, double rateHz) {
  const std::size_t w = std::max<std::size_t>(2, static_cast<std::size_t>(rateHz * kWindowS));
  std::vector<std::pair<double, double>> windows;  // (spread, mean)
  for (std::size_t start = 0; start + w <= s.size(); start += w) {
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t k = start; k < start + w; ++k) {
      const double a = norm(s[k].accel);
      sum += a;
      sum2 += a * a;
    }
    const double mean = sum / static_cast<double>(w);
    windows.emplace_back(std::sqrt(std::max(0.0, sum2 / static_cast<double>(w) - mean * mean)), mean);
  }
  if (windows.empty()) return std::nan("");
  std::sort(windows.begin(), windows.end());
  std::vector<double> means;
  for (std::size_t i = 0; i < std::max<std::size_t>(1, windows.size() / 4); ++i) means.push_back(windows[i].second);
  std::nth_element(means.begin(), means.begin() + static_cast<std::ptrdiff_t>(means.size() / 2), means.end());
  return means[means.size() / 2];
}

double percentile99GyroMagnitude(std::span<const ImuSample> s) {
  std::vector<double> m;
  m.reserve(s.size());
  for (const auto& x : s) m.push_back(norm(x.gyro));
  const auto at = m.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(m.size() - 1));
  std::nth_element(m.begin(), at, m.end());
  return *at;
}

double accelMagnitudeSpread(std::span<const ImuSample> s) {
  double sum = 0.0, sum2 = 0.0;
  for (const auto& x : s) {
    const double a = norm(x.accel);
    sum += a;
    sum2 += a * a;
  }
  const double n = static_cast<double>(s.size());
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

void checkGravity(double quiet, AccelUnit declared, std::vector<PlausibilityIssue>& out) {
  if (!std::isfinite(quiet) || (quiet >= kGravityLow && quiet <= kGravityHigh)) return;
  if (declared == AccelUnit::G && quiet >= kMs2AsGLow && quiet <= kMs2AsGHigh) {
    out.push_back({Severity::Error, "the quiet periods read " + fmt("%.3g", quiet) +
                                        " g, not about 1 g: are these m/s^2? (set \"accel_unit\": \"m/s^2\" in the sidecar)"});
  } else if (declared == AccelUnit::MetersPerSecond2 && quiet >= kGAsMs2Low && quiet <= kGAsMs2High) {
    out.push_back({Severity::Error, "the quiet periods read " + fmt("%.3g", quiet * kStandardGravity) +
                                        " m/s^2, not about 9.8 m/s^2: are these in g? (set \"accel_unit\": \"g\" in the sidecar)"});
  } else {
    out.push_back({Severity::Warning, "the quiet periods read " + fmt("%.3g", quiet) +
                                          " g, far from the 1 g of gravity: check the accelerometer's unit and scale"});
  }
}

void checkGyroRange(std::span<const ImuSample> s, GyroUnit declared, std::vector<PlausibilityIssue>& out) {
  const double p99 = percentile99GyroMagnitude(s);
  if (p99 > kGyroMaxDps) {
    out.push_back({Severity::Error,
                   "the gyroscope reads " + fmt("%.4g", p99) + " deg/s or more in 1 % of the samples, beyond any body-worn "
                   "gyroscope (+-" + fmt("%.0f", kGyroMaxDps) + " deg/s)" +
                       (declared == GyroUnit::RadiansPerSecond ? ": are these deg/s? (set \"gyro_unit\": \"deg/s\" in the sidecar)"
                                                               : ": check the gyroscope's unit and scale")});
  } else if (declared == GyroUnit::DegreesPerSecond && p99 < kGyroQuietDps && accelMagnitudeSpread(s) > kMovingSdG) {
    out.push_back({Severity::Warning, "the gyroscope stays below " + fmt("%.2g", p99) +
                                          " deg/s in 99 % of the samples while the accelerometer shows motion: are these "
                                          "rad/s? (set \"gyro_unit\": \"rad/s\" in the sidecar)"});
  }
}

}  // namespace

std::vector<PlausibilityIssue> checkUnitPlausibility(std::span<const ImuSample> samples, double sampleRateHz,
                                                     DeclaredUnits declared) {
  std::vector<PlausibilityIssue> out;
  if (samples.size() < 2 || !(sampleRateHz > 0.0)) return out;
  checkGravity(quietAccelMagnitude(samples, sampleRateHz), declared.accel, out);
  checkGyroRange(samples, declared.gyro, out);
  return out;
}

std::vector<PlausibilityIssue> checkCalibrationPlausibility(const TriadCalibration& c, SensorTriad triad) {
  std::vector<PlausibilityIssue> out;
  const bool accel = triad == SensorTriad::Accel;
  for (int i = 0; i < 3; ++i) {
    const double k = c.scale[static_cast<std::size_t>(i)];
    const std::string axis(1, "xyz"[i]);
    if (!std::isfinite(k) || std::abs(k - 1.0) > kMaxScaleOffset) {
      std::string why = "a real sensor's scale factor is within a few per cent of 1";
      if (accel && k > kMs2AsGLow && k < kMs2AsGHigh) why += "; " + fmt("%.3g", k) + " is g in m/s^2: the data are m/s^2 declared as g";
      if (accel && k > kGAsMs2Low && k < kGAsMs2High) why += "; the data look like g declared as m/s^2";
      if (!accel && k > 40.0 && k < 80.0) why += "; " + fmt("%.3g", k) + " is about 180/pi: the data are deg/s declared as rad/s";
      if (!accel && k > 0.01 && k < 0.025) why += "; about pi/180: the data are rad/s declared as deg/s";
      out.push_back({Severity::Error, "the fitted scale factor on " + axis + " is " + fmt("%.6g", k) + ": " + why});
    }
    if (!std::isfinite(c.bias[static_cast<std::size_t>(i)]))
      out.push_back({Severity::Error, "the fitted bias on " + axis + " is not finite"});
    if (!(std::abs(c.nonorthogonalDeg[static_cast<std::size_t>(i)]) <= kMaxAngleDeg))
      out.push_back({Severity::Error, "the fitted non-orthogonal angle alpha_" + axis + " is " +
                                          fmt("%.4g", c.nonorthogonalDeg[static_cast<std::size_t>(i)]) +
                                          " deg: a real sensor's axes are within a degree or so of orthogonal"});
  }
  return out;
}

}  // namespace stepfis::signal
