#pragma once
// Per-step features straight from a recording's true_steps (no step
// detector): Eq. 7 strength (sum of |SVM - 1 g| at the 100 Hz reference rate)
// and Weinberg's (max - min vertical acceleration)^(1/4), raw or after the
// paper's 5 Hz low-pass. Body frame from the sidecar's sensor_to_body.

#include <cmath>
#include <vector>

#include "io/recording.h"
#include "signal/butterworth.h"
#include "signal/mounting.h"

namespace stepfis::test {

struct ProbedStep {
  double lengthCm = 0.0;
  double frequencyHz = 0.0;
  double strengthG = 0.0;        // raw
  double weinberg = 0.0;         // raw
  double strengthFilteredG = 0.0;  // 5 Hz low-pass
  double weinbergFiltered = 0.0;
};

inline std::vector<ProbedStep> probeSteps(const io::Recording& rec) {
  const auto mounting = rec.info.sensorToBody ? *rec.info.sensorToBody
                                              : signal::Rotation::identity();
  const double rate = rec.info.sampleRateHz.value_or(100.0);
  std::vector<signal::Vec3> raw, filtered;
  signal::LowPass3 lp(signal::butterworthLowPass(5.0, rate));
  for (const auto& s : rec.samples) {
    raw.push_back(mounting.apply(s.accel));
    filtered.push_back(lp.filter(raw.back()));
  }
  std::vector<ProbedStep> out;
  for (const auto& ts : rec.info.trueSteps) {
    ProbedStep p;
    p.lengthCm = ts.lengthCm;
    p.frequencyHz = 1.0 / (ts.tEnd - ts.tStart);
    double zMin = 1e9, zMax = -1e9, fMin = 1e9, fMax = -1e9;
    for (std::size_t i = 0; i < rec.samples.size(); ++i) {
      const double t = rec.samples[i].t;
      if (t < ts.tStart || t >= ts.tEnd) continue;
      const auto& a = raw[i];
      const auto& f = filtered[i];
      p.strengthG += std::abs(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) - 1.0) * 100.0 / rate;
      p.strengthFilteredG += std::abs(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) - 1.0) * 100.0 / rate;
      zMin = std::min(zMin, a[2]);
      zMax = std::max(zMax, a[2]);
      fMin = std::min(fMin, f[2]);
      fMax = std::max(fMax, f[2]);
    }
    p.weinberg = std::sqrt(std::sqrt(std::max(0.0, zMax - zMin)));
    p.weinbergFiltered = std::sqrt(std::sqrt(std::max(0.0, fMax - fMin)));
    out.push_back(p);
  }
  return out;
}

}  // namespace stepfis::test
