// Resampling to the chain's 100 Hz: the function itself, and the same walk
// at 50 / 100 / 200 Hz giving the same steps and features.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "io/recording_reader.h"
#include "signal/process_recording.h"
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

struct Deviation {
  double boundaryS = 0, frequencyPct = 0, strengthPct = 0, weinbergPct = 0;
};

Deviation compareSteps(const std::vector<signal::StepFeatures>& ref, const std::vector<signal::StepFeatures>& got) {
  Deviation d;
  auto pct = [](double a, double b) { return 100.0 * std::abs(a - b) / std::abs(b); };
  for (std::size_t k = 0; k < std::min(ref.size(), got.size()); ++k) {
    d.boundaryS = std::max({d.boundaryS, std::abs(got[k].tStart - ref[k].tStart), std::abs(got[k].tEnd - ref[k].tEnd)});
    d.frequencyPct = std::max(d.frequencyPct, pct(got[k].frequencyHz, ref[k].frequencyHz));
    d.strengthPct = std::max(d.strengthPct, pct(got[k].strengthG, ref[k].strengthG));
    d.weinbergPct = std::max(d.weinbergPct, pct(got[k].weinbergFeature(), ref[k].weinbergFeature()));
  }
  return d;
}

void expectSameSteps(const std::string& what, const signal::ProcessResult& ref, const signal::ProcessResult& got,
                     const StepTolerance& tol) {
  ASSERT_EQ(got.steps.size(), ref.steps.size()) << what;
  const Deviation d = compareSteps(ref.steps, got.steps);
  std::printf("%s: %zu steps; max |boundary| %.4f s, frequency %.2f %%, strength %.2f %%, Weinberg %.2f %%\n", what.c_str(),
              got.steps.size(), d.boundaryS, d.frequencyPct, d.strengthPct, d.weinbergPct);
  EXPECT_LE(d.boundaryS, tol.boundaryS) << what;
  EXPECT_LE(d.frequencyPct, tol.frequencyPct) << what;
  EXPECT_LE(d.strengthPct, tol.strengthPct) << what;
  EXPECT_LE(d.weinbergPct, tol.weinbergPct) << what;
}

bool mentionsResampling(const signal::ProcessResult& r) {
  for (const auto& w : r.warnings)
    if (w.find("resampled to 100 Hz") != std::string::npos) return true;
  return false;
}

// The simulator draws the walk (gait plan, body motion) independently of the
// sensor rate, so one seed at three rates is one walk sampled three ways.
TEST(Resample, SimulatedWalkAtFiftyHundredTwoHundredHzGivesTheSameSteps) {
  std::vector<signal::ProcessResult> results;
  std::vector<io::Recording> recs;
  for (double rate : {100.0, 50.0, 200.0}) {
    sim::SimulationOptions o;
    o.kind = "free";
    o.steps = 40;
    o.seed = 7;
    o.rateHz = rate;
    recs.push_back(sim::simulate(o).recording);
    results.push_back(signal::processRecording(recs.back(), {}));
  }
  ASSERT_EQ(recs[1].info.trueSteps.size(), recs[0].info.trueSteps.size());
  for (std::size_t k = 0; k < recs[0].info.trueSteps.size(); ++k)
    ASSERT_DOUBLE_EQ(recs[1].info.trueSteps[k].tEnd, recs[0].info.trueSteps[k].tEnd) << "not the same walk";
  EXPECT_FALSE(mentionsResampling(results[0]));
  EXPECT_TRUE(mentionsResampling(results[1]));
  EXPECT_TRUE(mentionsResampling(results[2]));
  EXPECT_GE(results[0].steps.size(), 38u);
  const StepTolerance tol{0.015, 2.0, 3.0, 2.0};
  expectSameSteps("simulated 50 Hz vs 100 Hz", results[0], results[1], tol);
  expectSameSteps("simulated 200 Hz vs 100 Hz", results[0], results[2], tol);
}

// A real 100 Hz walk and the same walk decimated to 50 Hz here (a [1 2 1]/4
// low-pass, then every other sample: independent of resampleUniform).
TEST(Resample, RealWalkDecimatedToFiftyHzGivesTheSameSteps) {
  const fs::path file = fs::path(STEPFIS_SHARED_DIR) / "datasets/mobgap-lab/ha001-test5-trial1.csv";
  if (!fs::exists(file)) GTEST_SKIP() << "mobgap-lab not found: " << file;
  const io::Recording rec = io::readRecording(file);
  io::Recording half = rec;
  half.samples.clear();
  for (std::size_t k = 1; k + 1 < rec.samples.size(); k += 2) {
    ImuSample s = rec.samples[k];
    for (int i = 0; i < 3; ++i) {
      s.accel[i] = 0.25 * rec.samples[k - 1].accel[i] + 0.5 * s.accel[i] + 0.25 * rec.samples[k + 1].accel[i];
      s.gyro[i] = 0.25 * rec.samples[k - 1].gyro[i] + 0.5 * s.gyro[i] + 0.25 * rec.samples[k + 1].gyro[i];
    }
    half.samples.push_back(s);
  }
  half.info.sampleRateHz = 50.0;
  const auto ref = signal::processRecording(rec, {});
  const auto got = signal::processRecording(half, {});
  EXPECT_FALSE(mentionsResampling(ref));
  EXPECT_TRUE(mentionsResampling(got));
  EXPECT_GE(ref.steps.size(), 10u);
  expectSameSteps("mobgap ha001-test5-trial1 50 Hz vs 100 Hz", ref, got, {0.015, 2.0, 3.0, 2.0});
}

// The demo subject is recorded at 100 Hz: nothing of it is resampled.
TEST(Resample, DemoSubjectIsNotResampled) {
  const fs::path dir = fs::path(STEPFIS_SOURCE_DIR) / "recordings/demo-subject";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    const io::Recording rec = io::readRecording(e.path());
    EXPECT_FALSE(signal::resampleForChain(rec.samples, signal::measuredSampleRate(rec))) << e.path();
    ++n;
  }
  EXPECT_GT(n, 10);
}

}  // namespace
}  // namespace stepfis
