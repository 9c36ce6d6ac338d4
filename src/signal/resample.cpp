#include "signal/resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "signal/butterworth.h"

namespace stepfis::signal {

namespace {

struct Run {
  std::size_t begin = 0, end = 0;  // [begin, end)
};

std::vector<Run> gapFreeRuns(std::span<const ImuSample> in, double maxGapS, std::vector<ResampleGap>& gaps) {
  std::vector<Run> runs;
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= in.size(); ++k) {
    if (k < in.size()) {
      const double dt = in[k].t - in[k - 1].t;
      if (!std::isfinite(in[k].t) || !(dt > 0.0))
        throw std::invalid_argument("resample: time does not increase at sample " + std::to_string(k));
      if (dt <= maxGapS) continue;
      gaps.push_back({in[k - 1].t, in[k].t});
    }
    runs.push_back({begin, k});
    begin = k;
  }
  return runs;
}

// Zero-phase low-pass of one run in place: the cascade forwards, then backwards.
void lowPassZeroPhase(std::vector<ImuSample>& x, double cutoffHz, double rateHz) {
  const BiquadCoefficients c = butterworthLowPass(cutoffHz, rateHz);
  auto pass = [&](auto first, auto last) {
    for (int stage = 0; stage < 2; ++stage) {  // two biquads: 4th order
      LowPass3 fa(c), fg(c);
      for (auto it = first; it != last; ++it) {
        it->accel = fa.filter(it->accel);
        it->gyro = fg.filter(it->gyro);
      }
    }
  };
  pass(x.begin(), x.end());
  pass(x.rbegin(), x.rend());
}

Vec3 lerp(const Vec3& a, const Vec3& b, double w) {
  return {a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])};
}

// The grid points t0 + k / rate inside [run.front().t, run.back().t], interpolated.
void interpolateRun(const std::vector<ImuSample>& run, double t0, double rate, std::vector<ImuSample>& out) {
  const double first = run.front().t, last = run.back().t;
  auto k = static_cast<long long>(std::ceil((first - t0) * rate - 1e-9));
  std::size_t j = 0;
  for (;; ++k) {
    const double t = t0 + static_cast<double>(k) / rate;
    if (t > last + 1e-9) break;
    while (j + 2 < run.size() && run[j + 1].t <= t) ++j;
    const ImuSample& a = run[j];
    const ImuSample& b = run.size() > 1 ? run[j + 1] : run[j];
    const double w = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;
    out.push_back({t, lerp(a.accel, b.accel, w), lerp(a.gyro, b.gyro, w)});
  }
}

}  // namespace

Resampled resampleUniform(std::span<const ImuSample> in, double targetRateHz, double maxGapS) {
  if (!(targetRateHz > 0.0) || !std::isfinite(targetRateHz)) throw std::invalid_argument("resample: the target rate must be positive");
  if (!(maxGapS > 0.0)) throw std::invalid_argument("resample: the gap limit must be positive");
  Resampled r;
  if (in.empty()) return r;
  const std::vector<Run> runs = gapFreeRuns(in, maxGapS, r.gaps);
  std::size_t intervals = 0;
  double span = 0.0;
  for (const Run& run : runs) {
    intervals += run.end - run.begin - 1;
    span += in[run.end - 1].t - in[run.begin].t;
  }
  r.sourceRateHz = span > 0.0 ? static_cast<double>(intervals) / span : 0.0;
  r.samples.reserve(static_cast<std::size_t>(span * targetRateHz) + runs.size() + 1);
  const double t0 = in.front().t;
  for (const Run& run : runs) {
    std::vector<ImuSample> x(in.begin() + static_cast<std::ptrdiff_t>(run.begin), in.begin() + static_cast<std::ptrdiff_t>(run.end));
    const double runSpan = x.back().t - x.front().t;
    const double runRate = runSpan > 0.0 ? static_cast<double>(x.size() - 1) / runSpan : 0.0;
    const double cutoff = kAntiAliasCutoffRatio * targetRateHz;
    if (runRate > targetRateHz * 1.0001 && cutoff < 0.5 * runRate && x.size() > 1) {
      lowPassZeroPhase(x, cutoff, runRate);
      r.lowPassed = true;
    }
    interpolateRun(x, t0, targetRateHz, r.samples);
  }
  return r;
}

std::optional<Resampled> resampleForChain(std::span<const ImuSample> samples, double measuredRateHz, double gapS) {
  if (std::abs(measuredRateHz / kChainRateHz - 1.0) <= kChainRateTolerance) return std::nullopt;
  return resampleUniform(samples, kChainRateHz, gapS);
}

}  // namespace stepfis::signal
