// Resampling to the chain's 100 Hz: the function itself, and the same walk
// at 50 / 100 / 200 Hz giving the same steps and features.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "io/recording_reader.h"
#include "subject/process.h"
#include "signal/resample.h"
#include "sim/simulate.h"

namespace stepfis {
namespace {

namespace fs = std::filesystem;
using signal::ImuSample;

std::vector<ImuSample> sine(double rateHz, double freqHz, double seconds, double t0 = 0.0) {
  std::vector<ImuSample> v;
  for (int k = 0; k < static_cast<int>(seconds * rateHz); ++k) {
    const double t = t0 + k / rateHz;
    const double x = std::sin(2 * std::numbers::pi * freqHz * t);
    v.push_back({t, {x, 1.0 + x, -x}, {10 * x, 0, 0}});
  }
  return v;
}

double amplitude(const std::vector<ImuSample>& v, std::size_t skip) {
  double a = 0;
  for (std::size_t k = skip; k + skip < v.size(); ++k) a = std::max(a, std::abs(v[k].accel[0]));
  return a;
}

TEST(Resample, GaitBandPassesAndAliasesAreSuppressed) {
  const auto slow = signal::resampleUniform(sine(200, 2.0, 10), 100);
  EXPECT_TRUE(slow.lowPassed);
  EXPECT_NEAR(slow.sourceRateHz, 200.0, 1e-6);
  ASSERT_NEAR(static_cast<double>(slow.samples.size()), 1000.0, 1.0);
  EXPECT_NEAR(amplitude(slow.samples, 100), 1.0, 0.005);  // 2 Hz: the gait band, kept
  for (std::size_t k = 1; k < slow.samples.size(); ++k) ASSERT_NEAR(slow.samples[k].t - slow.samples[k - 1].t, 0.01, 1e-9);
  // 70 Hz at 200 Hz would fold to 30 Hz at 100 Hz: the low-pass removes it.
  const auto fast = signal::resampleUniform(sine(200, 70.0, 10), 100);
  EXPECT_LT(amplitude(fast.samples, 100), 0.01);
  // Upsampling 50 -> 100 Hz: no filter, the 2 Hz wave within linear interpolation's error.
  const auto up = signal::resampleUniform(sine(50, 2.0, 10), 100);
  EXPECT_FALSE(up.lowPassed);
  EXPECT_NEAR(static_cast<double>(up.samples.size()), 999.0, 1.0);
  for (const auto& s : up.samples) ASSERT_NEAR(s.accel[0], std::sin(2 * std::numbers::pi * 2.0 * s.t), 0.01);
}

TEST(Resample, GapsAreReportedNotBridged) {
  std::vector<ImuSample> v = sine(50, 1.0, 4);
  std::vector<ImuSample> after = sine(50, 1.0, 4, 4.5);  // 0.52 s without samples
  v.insert(v.end(), after.begin(), after.end());
  const auto r = signal::resampleUniform(v, 100);
  ASSERT_EQ(r.gaps.size(), 1u);
  EXPECT_NEAR(r.gaps[0].tStartS, 3.98, 1e-9);
  EXPECT_NEAR(r.gaps[0].tEndS, 4.5, 1e-9);
  for (const auto& s : r.samples) EXPECT_FALSE(s.t > 3.98 + 1e-9 && s.t < 4.5 - 1e-9) << "a sample inside the gap at " << s.t;
  EXPECT_THROW((void)signal::resampleUniform(std::vector<ImuSample>{{0, {}, {}}, {0, {}, {}}}, 100), std::invalid_argument);
}

TEST(Resample, JitteredTimesComeOutUniform) {
  std::vector<ImuSample> v = sine(60, 1.5, 20);
  for (std::size_t k = 0; k < v.size(); ++k) v[k].t += 0.004 * std::sin(0.7 * static_cast<double>(k));  // +-4 ms
  for (std::size_t k = 0; k < v.size(); ++k) v[k].accel[0] = std::sin(2 * std::numbers::pi * 1.5 * v[k].t);
  const auto r = signal::resampleUniform(v, 100);
  EXPECT_TRUE(r.gaps.empty());
  for (std::size_t k = 1; k < r.samples.size(); ++k) ASSERT_NEAR(r.samples[k].t - r.samples[k - 1].t, 0.01, 1e-9);
  for (const auto& s : r.samples) ASSERT_NEAR(s.accel[0], std::sin(2 * std::numbers::pi * 1.5 * s.t), 0.01);
}

TEST(Resample, TheChainResamplesOnlyOutsideTheTolerance) {
  EXPECT_FALSE(signal::resampleForChain(sine(100, 1, 2), 100.0));
  EXPECT_FALSE(signal::resampleForChain(sine(100, 1, 2), 100.9));
  EXPECT_TRUE(signal::resampleForChain(sine(100, 1, 2), 98.4));
  EXPECT_TRUE(signal::resampleForChain(sine(50, 1, 2), 50.0));
}

// --- the same walk at three rates --------------------------------------------

struct StepTolerance {
  double boundaryS, frequencyPct, strengthPct, weinbergPct;
};

// A walk's first two steps: its initiation step and the one after it.
bool startsWalk(const subject::ProcessedRecording& r, std::size_t k) {
  const auto& init = r.initiationSteps;
  return std::find(init.begin(), init.end(), k) != init.end() || (k > 0 && std::find(init.begin(), init.end(), k - 1) != init.end());
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size() - 1)))];
}

// Steps of got matched to those of ref: the same step when both boundaries lie
// within 0.025 s (2.5 samples at 100 Hz). Deviations per matched step.
struct Comparison {
  std::size_t refSteps = 0, gotSteps = 0, matched = 0;
  std::vector<double> boundaryS, frequencyPct, strengthPct, weinbergPct;  // steady steps
  std::vector<double> startStrengthPct, startWeinbergPct;                 // a walk's first two steps
};

Comparison compareSteps(const subject::ProcessedRecording& ref, const subject::ProcessedRecording& got) {
  Comparison c;
  c.refSteps = ref.steps.size();
  c.gotSteps = got.steps.size();
  auto pct = [](double x, double r) { return 100.0 * std::abs(x - r) / std::abs(r); };
  std::size_t j = 0;
  for (std::size_t k = 0; k < ref.steps.size(); ++k) {
    const auto& a = ref.steps[k];
    while (j < got.steps.size() && got.steps[j].tEnd < a.tEnd - 0.025) ++j;
    if (j == got.steps.size()) break;
    const auto& b = got.steps[j];
    if (std::abs(b.tEnd - a.tEnd) > 0.025 || std::abs(b.tStart - a.tStart) > 0.025) continue;
    ++c.matched;
    if (startsWalk(ref, k)) {
      c.startStrengthPct.push_back(pct(b.strengthG, a.strengthG));
      c.startWeinbergPct.push_back(pct(b.weinbergFeature(), a.weinbergFeature()));
      continue;
    }
    c.boundaryS.push_back(std::max(std::abs(b.tStart - a.tStart), std::abs(b.tEnd - a.tEnd)));
    c.frequencyPct.push_back(pct(b.frequencyHz, a.frequencyHz));
    c.strengthPct.push_back(pct(b.strengthG, a.strengthG));
    c.weinbergPct.push_back(pct(b.weinbergFeature(), a.weinbergFeature()));
  }
  return c;
}

// q = 1: every step within the tolerance; q = 0.95: 95 % of the steps.
void expectWithin(const std::string& what, const Comparison& c, double q, const StepTolerance& tol) {
  const double b = percentile(c.boundaryS, q), f = percentile(c.frequencyPct, q), st = percentile(c.strengthPct, q),
               w = percentile(c.weinbergPct, q);
  std::printf("%s: %zu vs %zu steps, %zu matched; steady steps (%zu) at q=%.2f: boundary %.4f s, frequency %.2f %%, "
              "strength %.2f %%, Weinberg %.2f %% (medians %.2f %%, %.2f %%); first two steps of walks (%zu): strength max %.2f %%, Weinberg max %.2f %%\n",
              what.c_str(), c.gotSteps, c.refSteps, c.matched, c.strengthPct.size(), q, b, f, st, w, percentile(c.strengthPct, 0.5),
              percentile(c.weinbergPct, 0.5), c.startStrengthPct.size(), percentile(c.startStrengthPct, 1.0),
              percentile(c.startWeinbergPct, 1.0));
  EXPECT_LE(b, tol.boundaryS) << what;
  EXPECT_LE(f, tol.frequencyPct) << what;
  EXPECT_LE(st, tol.strengthPct) << what;
  EXPECT_LE(w, tol.weinbergPct) << what;
}

// The tolerances: a step boundary may move by one 100 Hz sample (0.01 s,
// plus rounding), which moves the frequency of a ~0.55 s step by ~1.8 % and
// its strength (a sum over ~55 samples) by a few %. A walk's first two steps
// (the initiation step and the next) get a looser bound on the features: the
// chain's start of motion is the first sample whose unfiltered |SVM - 1|
// exceeds 0.1 g, an instant that depends on the sampling and on the band of
// the signal (resampled signals carry less above 25 or 40 Hz), and the
// velocity and step search start there.
constexpr StepTolerance kSteadyTolerance{0.011, 2.0, 5.0, 2.0};
constexpr double kWalkStartStrengthPct = 25.0, kWalkStartWeinbergPct = 8.0;

// Real recordings carry more above 25 Hz than the simulator (impacts, soft
// tissue), which a 50 Hz version loses: a looser bound on the features there.
constexpr StepTolerance kRealTolerance{0.011, 2.0, 10.0, 4.0};

void expectSameSteps(const std::string& what, const subject::ProcessedRecording& ref, const subject::ProcessedRecording& got,
                     const StepTolerance& tol = kSteadyTolerance) {
  const Comparison c = compareSteps(ref, got);
  EXPECT_EQ(c.gotSteps, c.refSteps) << what;
  EXPECT_EQ(c.matched, c.refSteps) << what;
  expectWithin(what, c, 1.0, tol);
  EXPECT_LE(percentile(c.startStrengthPct, 1.0), kWalkStartStrengthPct) << what;
  EXPECT_LE(percentile(c.startWeinbergPct, 1.0), kWalkStartWeinbergPct) << what;
}

bool mentionsResampling(const subject::ProcessedRecording& r) {
  for (const auto& w : r.warnings)
    if (w.find("resampled to 100 Hz") != std::string::npos) return true;
  return false;
}

// The simulator draws the walk (gait plan, body motion) independently of the
// sensor rate, so one seed at three rates is one walk sampled three ways.
TEST(Resample, SimulatedWalkAtFiftyHundredTwoHundredHzGivesTheSameSteps) {
  std::vector<subject::ProcessedRecording> results;
  std::vector<io::Recording> recs;
  for (double rate : {100.0, 50.0, 200.0}) {
    sim::SimulationOptions o;
    o.kind = io::RecordingKind::Free;
    o.steps = 40;
    o.seed = 7;
    o.rateHz = rate;
    recs.push_back(sim::simulate(o).recording);
    results.push_back(subject::processRecording(recs.back(), subject::Subject{}));
  }
  ASSERT_EQ(recs[1].info.trueSteps.size(), recs[0].info.trueSteps.size());
  for (std::size_t k = 0; k < recs[0].info.trueSteps.size(); ++k)
    ASSERT_DOUBLE_EQ(recs[1].info.trueSteps[k].tEnd, recs[0].info.trueSteps[k].tEnd) << "not the same walk";
  EXPECT_FALSE(mentionsResampling(results[0]));
  EXPECT_TRUE(mentionsResampling(results[1]));
  EXPECT_TRUE(mentionsResampling(results[2]));
  EXPECT_GE(results[0].steps.size(), 38u);
  expectSameSteps("simulated 50 Hz vs 100 Hz", results[0], results[1]);
  expectSameSteps("simulated 200 Hz vs 100 Hz", results[0], results[2]);
}

// Real 100 Hz walks (mobgap-lab, every trial) and the same walks decimated
// to 50 Hz here, independently of resampleUniform: a 41-tap Hamming-windowed
// sinc low-pass at 20 Hz (flat to 0.1 % below 10 Hz), then every other sample.
std::vector<double> decimationTaps() {
  constexpr int kHalf = 20;
  constexpr double kCutoff = 20.0 / 100.0;  // of the 100 Hz rate
  std::vector<double> h;
  double sum = 0;
  for (int n = -kHalf; n <= kHalf; ++n) {
    const double x = 2 * std::numbers::pi * kCutoff * n;
    const double sinc = n == 0 ? 1.0 : std::sin(x) / x;
    h.push_back(sinc * (0.54 + 0.46 * std::cos(std::numbers::pi * n / kHalf)));
    sum += h.back();
  }
  for (double& v : h) v /= sum;
  return h;
}

io::Recording decimateByTwo(const io::Recording& rec) {
  const std::vector<double> h = decimationTaps();
  const std::size_t half = h.size() / 2;
  io::Recording out = rec;
  out.samples.clear();
  for (std::size_t k = half; k + half < rec.samples.size(); k += 2) {
    ImuSample s{rec.samples[k].t, {}, {}};
    for (std::size_t j = 0; j < h.size(); ++j)
      for (int i = 0; i < 3; ++i) {
        s.accel[i] += h[j] * rec.samples[k + j - half].accel[i];
        s.gyro[i] += h[j] * rec.samples[k + j - half].gyro[i];
      }
    out.samples.push_back(s);
  }
  out.info.sampleRateHz = 50.0;
  return out;
}

TEST(Resample, RealWalksDecimatedToFiftyHzGiveTheSameSteps) {
  const fs::path dir = fs::path(STEPFIS_SHARED_DIR) / "datasets/mobgap-lab";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "mobgap-lab not found: " << dir;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    const io::Recording rec = io::readRecording(file);
    const io::Recording half = decimateByTwo(rec);
    const auto ref = subject::processRecording(rec, subject::Subject{});
    const auto got = subject::processRecording(half, subject::Subject{});
    EXPECT_FALSE(mentionsResampling(ref)) << file;
    EXPECT_TRUE(mentionsResampling(got)) << file;
    const std::string what = "mobgap " + file.stem().string() + " 50 Hz vs 100 Hz";
    if (file.stem().string().find("test5") != std::string::npos) {
      expectSameSteps(what, ref, got, kRealTolerance);  // short straight walks: the same steps
      continue;
    }
    // Long walks with turns and stops (test 11, 1.5-2.5 min): a step whose
    // valley is borderline for the chain (a weak valley, a split interval)
    // can come and go with any small change of the signal; the count within
    // 3 %, 95 % of the steps the same, and 95 % of those within the tolerances.
    const Comparison c = compareSteps(ref, got);
    EXPECT_LE(std::abs(static_cast<double>(c.gotSteps) - static_cast<double>(c.refSteps)), 0.03 * static_cast<double>(c.refSteps)) << what;
    EXPECT_GE(static_cast<double>(c.matched), 0.95 * static_cast<double>(c.refSteps)) << what;
    expectWithin(what, c, 0.95, kRealTolerance);
  }
}

// The demo subject is recorded at 100 Hz: nothing of it is resampled.
TEST(Resample, DemoSubjectIsNotResampled) {
  const fs::path dir = fs::path(STEPFIS_SOURCE_DIR) / "recordings/demo-subject";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    const io::Recording rec = io::readRecording(e.path());
    EXPECT_FALSE(signal::resampleForChain(rec.samples, subject::resolveSampleRate(rec).value)) << e.path();
    ++n;
  }
  EXPECT_GT(n, 10);
}

}  // namespace
}  // namespace stepfis
