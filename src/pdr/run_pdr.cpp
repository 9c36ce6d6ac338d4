#include "pdr/run_pdr.h"

#include "subject/process.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "signal/calibration_model.h"

namespace stepfis::pdr {

namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[320];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

bool isGyroSaturationWarning(const io::RecordingWarning& w) {
  const auto& m = w.message;
  return m.size() > 2 && m[0] == 'g' && (m[1] == 'x' || m[1] == 'y' || m[1] == 'z') && m.find("saturated") != std::string::npos;
}

// Mean heading over [t0, t1] of the trace (which is sorted by t).
double meanHeading(const std::vector<HeadingSample>& trace, double t0, double t1) {
  auto it = std::lower_bound(trace.begin(), trace.end(), t0, [](const HeadingSample& s, double t) { return s.t < t; });
  double sum = 0.0;
  int n = 0;
  for (; it != trace.end() && it->t <= t1; ++it) {
    sum += it->headingDeg;
    ++n;
  }
  return n > 0 ? sum / n : std::nan("");
}

double headingAt(const std::vector<HeadingSample>& trace, double t) {
  auto it = std::lower_bound(trace.begin(), trace.end(), t, [](const HeadingSample& s, double x) { return s.t < x; });
  if (it == trace.end()) return trace.empty() ? std::nan("") : trace.back().headingDeg;
  return it->headingDeg;
}

}  // namespace

PdrResult runPdr(const io::Recording& recording, const subject::Subject& subject, StepLengthModel model,
                 const PdrOptions& options) {
  return runPdr(recording, subject::resolveRecording(recording, subject), std::move(model), options);
}

PdrResult runPdr(const io::Recording& recording, subject::RecordingSetup setup, StepLengthModel model,
                 const PdrOptions& options) {
  PdrResult r;
  for (const auto& w : recording.warnings)
    if (isGyroSaturationWarning(w)) r.readerReportedGyroSaturation = true;
  r.sampleRateHz = setup.sampleRateHz.value;
  r.mounting = std::move(setup.mounting);
  r.warnings = std::move(setup.warnings);

  r.lengthModel = model.description();
  PdrTracker tracker(r.sampleRateHz, std::move(model), setup.calibration.value, r.mounting.sensorToBody, options.signal,
                     options.pdr);
  const std::span<const signal::ImuSample> samples = setup.samples(recording);
  if (options.keepHeadingTrace) r.headingTrace.reserve(samples.size());
  for (const auto& s : samples) {
    const double h0 = tracker.initialHeadingDeg();
    const PdrOutput o = tracker.push(s);
    if (options.keepHeadingTrace) r.headingTrace.push_back({o.chain.sample.t, o.headingDeg + h0, o.chain.sample.isStatic});
  }
  tracker.finish();
  const double h0 = tracker.initialHeadingDeg();
  for (auto& h : r.headingTrace) h.headingDeg -= h0;

  r.steps = tracker.track();
  r.biasSource = tracker.biasSource();
  r.bias = tracker.bias();
  r.initialHeadingDeg = h0;
  r.distanceM = tracker.distanceM();
  r.endX = tracker.x();
  r.endY = tracker.y();
  r.headingChangeDeg = r.steps.empty() ? 0.0 : r.steps.back().headingDeg;
  r.saturatedSamples = tracker.saturatedSamples();
  r.saturatedSteps = tracker.saturatedSteps();

  const auto& pipe = tracker.pipeline();
  for (std::string& w : subject::chainWarnings(recording.stem(), pipe, options.signal)) r.warnings.push_back(std::move(w));
  for (auto& w : tracker.warnings()) {
    if (r.biasSource == BiasSource::Assumed && w.rfind("no quiet standing", 0) == 0) {
      const auto& b = setup.calibration.value.gyro.bias;
      w += setup.calibration.value.gyro.isIdentity()
               ? " (the calibration is the identity: the gyro is assumed to have no bias at all)"
               : format(" (the calibration's gyro bias, assumed right: [%.4f %.4f", b[0], b[1]) + format(" %.4f] deg/s)", b[2]);
    }
    r.warnings.push_back(recording.stem() + ": " + w);
  }
  if (r.readerReportedGyroSaturation && r.saturatedSamples == 0)
    r.warnings.push_back(recording.stem() + ": the reader found gyro saturation (above): the heading during it is unreliable");

  const auto& info = recording.info;
  r.referenceStepCount = info.referenceStepCount;
  r.referenceDistanceM = info.referenceDistanceM;
  if (info.referenceDistanceM && *info.referenceDistanceM > 0.0) {
    r.distanceErrorM = r.distanceM - *info.referenceDistanceM;
    r.distanceErrorPercent = std::abs(*r.distanceErrorM) / *info.referenceDistanceM * 100.0;
  }
  r.closedLoop = info.closedLoop;
  if (info.closedLoop) {
    r.loopClosureM = std::hypot(r.endX, r.endY);
    const double base = r.referenceDistanceM.value_or(r.distanceM);
    if (base > 0.0) r.loopClosurePercent = *r.loopClosureM / base * 100.0;
  }
  return r;
}

StepLengthModel trueStepLengths(const io::TrialInfo& info) {
  if (info.trueSteps.empty()) throw std::invalid_argument("the recording has no true_steps: true step lengths are not known");
  std::vector<io::TrueStep> truth = info.trueSteps;
  std::sort(truth.begin(), truth.end(), [](const io::TrueStep& a, const io::TrueStep& b) { return a.tStart < b.tStart; });
  return StepLengthModel::custom(
      [truth = std::move(truth)](const signal::StepFeatures& f) {
        double cm = 0.0;
        for (const auto& ts : truth) {
          if (ts.tEnd <= f.tStart) continue;
          if (ts.tStart >= f.tEnd) break;
          const double overlap = std::min(ts.tEnd, f.tEnd) - std::max(ts.tStart, f.tStart);
          if (overlap > 0.0 && ts.tEnd > ts.tStart) cm += ts.lengthCm * overlap / (ts.tEnd - ts.tStart);
        }
        return cm;
      },
      "true step lengths (sidecar true_steps, shared by overlap)");
}

std::vector<BoutHeading> referencedBouts(const io::TrialInfo& info, const PdrResult& result, double toleranceS) {
  std::vector<io::TrueStep> truth = info.trueSteps;
  std::sort(truth.begin(), truth.end(), [](const io::TrueStep& a, const io::TrueStep& b) { return a.tStart < b.tStart; });
  std::vector<BoutHeading> bouts;
  std::size_t k = 0;
  while (k < truth.size()) {
    std::size_t end = k + 1;
    while (end < truth.size() && std::abs(truth[end].tStart - truth[end - 1].tEnd) <= toleranceS) ++end;
    BoutHeading b;
    b.tStart = truth[k].tStart;
    b.tEnd = truth[end - 1].tEnd;
    b.trueSteps = static_cast<int>(end - k);
    for (std::size_t i = k; i < end; ++i) b.trueDistanceM += truth[i].lengthCm / 100.0;
    const auto& tr = result.headingTrace;
    b.headingChangeDeg = meanHeading(tr, truth[end - 1].tStart, truth[end - 1].tEnd) - meanHeading(tr, truth[k].tStart, truth[k].tEnd);
    b.endpointChangeDeg = headingAt(tr, b.tEnd) - headingAt(tr, b.tStart);
    for (const auto& st : result.steps) {
      const double mid = 0.5 * (st.features.tStart + st.features.tEnd);
      if (mid >= b.tStart && mid <= b.tEnd) {
        ++b.detectedSteps;
        b.pdrDistanceM += st.lengthCm / 100.0;
        b.gyroSaturated = b.gyroSaturated || st.gyroSaturated;
      }
    }
    bouts.push_back(b);
    k = end;
  }
  return bouts;
}

std::string trackCsv(const PdrResult& result) {
  std::string out = "t,x_m,y_m,heading_deg,step_length_cm,frequency_hz,strength_g,gyro_saturated\n";
  char buf[256];
  if (!result.steps.empty()) {
    std::snprintf(buf, sizeof buf, "%.3f,0.0000,0.0000,%.3f,,,,\n", result.steps.front().features.tStart,
                  result.steps.front().headingDeg);
    out += buf;
  }
  for (const auto& s : result.steps) {
    std::snprintf(buf, sizeof buf, "%.3f,%.4f,%.4f,%.3f,%.2f,%.4f,%.4f,%d\n", s.features.tEnd, s.x, s.y, s.headingDeg, s.lengthCm,
                  s.features.frequencyHz, s.features.strengthG, s.gyroSaturated ? 1 : 0);
    out += buf;
  }
  return out;
}

}  // namespace stepfis::pdr
