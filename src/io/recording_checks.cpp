#include "io/recording_checks.h"

#include "signal/sample_rate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stepfis::io {

namespace {

std::string fmt(const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

constexpr double kRailBand = 0.02;  // "just below the rail": within 2% of the max |value|

struct Locator {
  const std::string& csvName;
  std::span<const int> lines;
  [[nodiscard]] std::string at(std::size_t k) const {
    if (k < lines.size()) return csvName + ":" + std::to_string(lines[k]);
    return csvName + ": sample " + std::to_string(k);
  }
};

void checkGapsAndRate(std::span<const signal::ImuSample> s, std::optional<double> nominalRateHz, const Locator& loc,
                      const CheckLimits& limits, std::vector<RecordingWarning>& out) {
  if (s.size() < 2) return;
  const std::optional<double> measured = signal::rateFromTimestamps(s);
  const double period = nominalRateHz ? 1.0 / *nominalRateHz : measured ? 1.0 / *measured : 0.0;
  if (!(period > 0.0)) return;
  const double gapLimit = limits.gapPeriods * period;
  int gaps = 0;
  double gapTotal = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dt = s[k].t - s[k - 1].t;
    if (dt > gapLimit) {
      ++gaps;
      gapTotal += dt;
      if (gaps <= limits.maxReportsPerKind) {
        const double missing = std::round(dt / period) - 1.0;
        out.push_back({loc.at(k), "gap of " + fmt("%.4g", dt) + " s (about " + fmt("%.0f", missing) +
                                      " missing samples) between t = " + fmt("%.4f", s[k - 1].t) + " s and t = " +
                                      fmt("%.4f", s[k].t) + " s"});
      }
    }
  }
  if (gaps > limits.maxReportsPerKind)
    out.push_back({loc.csvName, std::to_string(gaps) + " gaps in all (" + std::to_string(gaps - limits.maxReportsPerKind) +
                                    " more than listed), " + fmt("%.4g", gapTotal) + " s of the recording"});
  // The one measured rate (signal::rateFromTimestamps: the median step, so gaps do not count).
  if (nominalRateHz && measured) {
    const double off = *measured / *nominalRateHz - 1.0;
    if (std::abs(off) > limits.rateTolerance)
      out.push_back({loc.csvName, "sample rate measured from t is " + fmt("%.5g", *measured) + " Hz, " +
                                      fmt("%+.2f", off * 100.0) + "% off the nominal sample_rate_hz " +
                                      fmt("%.6g", *nominalRateHz) + " Hz"});
  }
}

void checkAxis(std::span<const signal::ImuSample> s, int axis, const Locator& loc, const CheckLimits& limits,
               std::vector<RecordingWarning>& out) {
  static constexpr const char* kNames[6] = {"ax", "ay", "az", "gx", "gy", "gz"};
  const char* name = kNames[axis];
  const char* unit = axis < 3 ? "g" : "deg/s";
  const auto value = [axis](const signal::ImuSample& x) {
    return axis < 3 ? x.accel[static_cast<std::size_t>(axis)] : x.gyro[static_cast<std::size_t>(axis - 3)];
  };
  double maxAbs = 0.0;
  for (const auto& x : s) maxAbs = std::max(maxAbs, std::abs(value(x)));
  bool constant = true;
  for (const auto& x : s)
    if (value(x) != value(s.front())) {
      constant = false;
      break;
    }
  if (constant) {
    if (s.size() >= static_cast<std::size_t>(limits.saturationRunSamples))
      out.push_back({loc.csvName, std::string("column ") + name + " is constant (" + fmt("%.6g", value(s.front())) + " " +
                                      unit + ") over all " + std::to_string(s.size()) + " samples: a dead or disconnected axis?"});
    return;
  }
  // A sensor's rail collects samples: more sit exactly at the max |value| than in the band just
  // below it. A flat, quantized signal (a static calibration pose) repeats its top value too, but
  // there the band below is as full: that is not clipping and is not reported.
  std::size_t atRail = 0, belowRail = 0;
  for (const auto& x : s) {
    const double a = std::abs(value(x));
    if (a == maxAbs)
      ++atRail;
    else if (a > maxAbs * (1.0 - kRailBand))
      ++belowRail;
  }
  if (atRail <= belowRail) return;
  int runs = 0;
  std::size_t runSamples = 0;
  for (std::size_t k = 0; k < s.size();) {
    const double v = value(s[k]);
    if (std::abs(v) != maxAbs) {
      ++k;
      continue;
    }
    std::size_t end = k + 1;
    while (end < s.size() && value(s[end]) == v) ++end;
    const std::size_t length = end - k;
    if (length >= static_cast<std::size_t>(limits.saturationRunSamples)) {
      ++runs;
      runSamples += length;
      if (runs <= limits.maxReportsPerKind)
        out.push_back({loc.at(k), std::string(name) + " saturated at " + fmt("%.6g", v) + " " + unit + " (its max |value|): " +
                                      std::to_string(length) + " samples from t = " + fmt("%.4f", s[k].t) + " s to t = " +
                                      fmt("%.4f", s[end - 1].t) + " s"});
    }
    k = end;
  }
  if (runs > limits.maxReportsPerKind)
    out.push_back({loc.csvName, std::string(name) + " saturated in " + std::to_string(runs) + " runs (" +
                                    std::to_string(runs - limits.maxReportsPerKind) + " more than listed), " +
                                    std::to_string(runSamples) + " samples in all"});
}

}  // namespace

std::vector<RecordingWarning> checkSamples(std::span<const signal::ImuSample> samples, std::optional<double> nominalRateHz,
                                           const std::string& csvName, std::span<const int> csvLines,
                                           const CheckLimits& limits, bool hasGyroscope) {
  std::vector<RecordingWarning> out;
  const Locator loc{csvName, csvLines};
  checkGapsAndRate(samples, nominalRateHz, loc, limits, out);
  if (!samples.empty())
    for (int axis = 0; axis < (hasGyroscope ? 6 : 3); ++axis) checkAxis(samples, axis, loc, limits, out);
  return out;
}

}  // namespace stepfis::io
