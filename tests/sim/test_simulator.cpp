// The simulator: determinism, truth consistency, the sensor model, and its
// realism against real lower-back recordings with motion-capture step lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "io/atomic_file.h"
#include "io/recording_reader.h"
#include "io/recording_writer.h"
#include "signal/mounting.h"
#include "sim/course.h"
#include "sim/gait_plan.h"
#include "sim/sensor_model.h"
#include "sim/simulate.h"
#include "sim/step_feature_probe.h"

namespace stepfis {
namespace {

sim::SimulationOptions markerTrial(double lengthCm, double cadenceHz, std::uint64_t seed) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Marker;
  o.stepLengthCm = lengthCm;
  o.cadenceHz = cadenceHz;
  o.seed = seed;
  o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
  o.mounting = signal::parseSensorToBody("-z,+y,+x");
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(Simulator, SameSeedSameRecordingOtherSeedOther) {
  const auto a = sim::simulate(markerTrial(60, 1.5, 7)).recording;
  const auto b = sim::simulate(markerTrial(60, 1.5, 7)).recording;
  const auto c = sim::simulate(markerTrial(60, 1.5, 8)).recording;
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].accel, b.samples[i].accel) << "sample " << i;
    ASSERT_EQ(a.samples[i].gyro, b.samples[i].gyro) << "sample " << i;
  }
  EXPECT_EQ(io::samplesToCsv(a), io::samplesToCsv(b));
  EXPECT_EQ(io::trialInfoToJson(a.info).dump(), io::trialInfoToJson(b.info).dump());
  EXPECT_NE(io::samplesToCsv(a), io::samplesToCsv(c));
  EXPECT_NE(a.info.trueSteps[5].lengthCm, c.info.trueSteps[5].lengthCm);
}

TEST(Simulator, TrueStepsAddUpAndTile) {
  for (const auto& o : {markerTrial(30, 1.0, 1), markerTrial(91.5, 2.06, 2)}) {
    const auto rec = sim::simulate(o).recording;
    const auto& info = rec.info;
    ASSERT_EQ(info.trueSteps.size(), 20u);
    EXPECT_EQ(*info.referenceStepCount, 20);
    EXPECT_TRUE(*info.trueStepsComplete);
    double sum = 0.0;
    for (std::size_t i = 0; i < info.trueSteps.size(); ++i) {
      sum += info.trueSteps[i].lengthCm;
      EXPECT_GT(info.trueSteps[i].tEnd, info.trueSteps[i].tStart);
      if (i > 0) {
        EXPECT_DOUBLE_EQ(info.trueSteps[i].tStart, info.trueSteps[i - 1].tEnd);
      }
    }
    EXPECT_NEAR(sum / 100.0, *info.referenceDistanceM, 1e-6);
    EXPECT_DOUBLE_EQ((*info.walkWindowS)[0], info.trueSteps.front().tStart);
    EXPECT_DOUBLE_EQ((*info.walkWindowS)[1], info.trueSteps.back().tEnd);
    EXPECT_FALSE(info.closedLoop);
    // Gait initiation and stopping: the first and last steps are shorter than the steady ones.
    std::vector<double> lengths;
    for (const auto& s : info.trueSteps) lengths.push_back(s.lengthCm);
    const double steady = median(lengths);
    EXPECT_LT(lengths.front(), 0.75 * steady);
    EXPECT_LT(lengths[1], lengths[3]);
    EXPECT_LT(lengths.back(), 0.8 * steady);
    EXPECT_NEAR(steady, *info.markerStepLengthCm, 0.05 * *info.markerStepLengthCm);
  }
}

TEST(Simulator, LoopCourseCloses) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.course = "loop:58.255";
  o.laps = 2;
  o.seed = 3;
  const auto rec = sim::simulate(o).recording;
  EXPECT_TRUE(rec.info.closedLoop);
  EXPECT_NEAR(*rec.info.referenceDistanceM, 116.51, 1e-9);
  double sum = 0.0;
  for (const auto& s : rec.info.trueSteps) sum += s.lengthCm / 100.0;
  EXPECT_NEAR(sum, 116.51, 1e-6);
  const auto course = sim::Course::parse("loop:58.255", 2);
  const auto end = course.at(sum);
  EXPECT_LT(std::hypot(end.x, end.y), 1e-6);
  const auto& endPos = rec.info.raw["simulator"]["end_position_m"];
  EXPECT_LT(std::hypot(endPos[0].get<double>(), endPos[1].get<double>()), 1e-3);
  // The paper's free walks took 168-179 steps on this course.
  EXPECT_GT(rec.info.trueSteps.size(), 150u);
  EXPECT_LT(rec.info.trueSteps.size(), 200u);
  // Heading: the body turns 720 degrees, so the integrated yaw rate (body z = sensor z here) is about 720.
  double yaw = 0.0;
  for (std::size_t i = 1; i < rec.samples.size(); ++i) yaw += rec.samples[i].gyro[2] / 100.0;
  EXPECT_NEAR(yaw, 720.0, 10.0);
}

TEST(Simulator, PathWithLeftAndRightTurns) {
  const auto c = sim::Course::parse("path:10,L90,5,R90,10");
  ASSERT_TRUE(c.lengthM());
  EXPECT_NEAR(*c.lengthM(), 25.0 + 2.0 * 0.75 * M_PI / 2.0, 1e-9);
  const auto end = c.at(*c.lengthM());
  EXPECT_NEAR(end.headingRad, 0.0, 1e-9);
  EXPECT_NEAR(end.x, 10.0 + 0.75 + 0.75 + 10.0, 1e-9);
  EXPECT_NEAR(end.y, 0.75 + 5.0 + 0.75, 1e-9);
  EXPECT_FALSE(c.closed());
  EXPECT_TRUE(sim::Course::parse("path:5,L90,5,L90,5,L90,5,L90").closed());
  EXPECT_THROW((void)sim::Course::parse("path:5,X90"), std::invalid_argument);
  EXPECT_THROW((void)sim::Course::parse("loop:-3"), std::invalid_argument);
}

TEST(SensorModel, StaticUprightMeanIsKTuPlusB) {
  sim::SensorErrorModel m;
  m.errors = sim::SensorErrorModel::paperModuleErrors();
  std::vector<signal::ImuSample> body(6000);
  for (std::size_t i = 0; i < body.size(); ++i) {
    body[i].t = static_cast<double>(i) / 100.0;
    body[i].accel = {0.0, 0.0, 1.0};
  }
  sim::Random rng(5, 3);
  const auto out = sim::applySensorModel(body, m, 100.0, rng);
  signal::Vec3 meanA{}, meanG{};
  for (const auto& s : out.samples)
    for (std::size_t k = 0; k < 3; ++k) {
      meanA[k] += s.accel[k] / 6000.0;
      meanG[k] += s.gyro[k] / 6000.0;
    }
  const auto expectA = sim::applyTriadErrors(m.errors.accel, {0.0, 0.0, 1.0});
  // Quantisation (1 mg) with little dither can bias a mean by half a step.
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(meanA[k], expectA[k], 0.0006) << "axis " << k;
  // Gyro: the bias, plus a 60 s random walk of 0.001 deg/s/sqrt(s).
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(meanG[k], m.errors.gyro.bias[k], 0.03) << "axis " << k;
  // The noise is there: the sample spread of accel z is the quantised white noise.
  double var = 0.0;
  for (const auto& s : out.samples) var += std::pow(s.accel[2] - meanA[2], 2) / 6000.0;
  EXPECT_GT(std::sqrt(var), 0.0002);
  EXPECT_LT(std::sqrt(var), 0.0008);
  EXPECT_EQ(out.saturatedSamples, 0u);
  // T (Eq. 3) makes x leak into y by alpha_z and into z by -alpha_y.
  const auto ex = sim::applyTriadErrors(m.errors.accel, {1.0, 0.0, 0.0});
  EXPECT_NEAR(ex[1] - m.errors.accel.bias[1], m.errors.accel.scale[1] * (-0.0505 * M_PI / 180.0), 1e-12);
}

TEST(SimulatorStatic, MeanAccelIsModuleErrorsOfGravity) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Static;
  o.staticDurationS = 60.0;
  o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
  const auto rec = sim::simulate(o).recording;
  signal::Vec3 mean{};
  for (const auto& s : rec.samples)
    for (std::size_t k = 0; k < 3; ++k) mean[k] += s.accel[k] / static_cast<double>(rec.samples.size());
  const auto expect = sim::applyTriadErrors(o.sensor.errors.accel, {0.0, 0.0, 1.0});
  // Postural sway (0.15 deg) tilts gravity by a few mg at most, mostly averaging out.
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], expect[k], 0.003) << "axis " << k;
}

TEST(SensorModel, SaturatesAtFullScale) {
  sim::SensorErrorModel m;
  std::vector<signal::ImuSample> body(3);
  body[0].accel = {0.0, 0.0, 3.5};
  body[1].gyro = {-400.0, 10.0, 0.0};
  body[2].accel = {0.0, 0.0, 1.0};
  sim::Random rng(1, 3);
  const auto out = sim::applySensorModel(body, m, 100.0, rng);
  EXPECT_DOUBLE_EQ(out.samples[0].accel[2], 2.0);
  EXPECT_DOUBLE_EQ(out.samples[1].gyro[0], -245.0);
  EXPECT_NEAR(out.samples[2].accel[2], 1.0, 0.003);
  EXPECT_EQ(out.saturatedSamples, 2u);
}

TEST(SimulatorMounting, SamplesAreInSensorAxes) {
  auto o = markerTrial(60, 1.5, 4);
  o.sensor = sim::SensorErrorModel::ideal();
  o.mounting = signal::parseSensorToBody("+z,-y,+x");
  const auto rec = sim::simulate(o).recording;
  EXPECT_EQ(signal::formatSensorToBody(*rec.info.sensorToBody), "+z,-y,+x");
  // Standing at the start: gravity along sensor x (= body z).
  EXPECT_NEAR(rec.samples[50].accel[0], 1.0, 0.01);
  EXPECT_NEAR(rec.samples[50].accel[2], 0.0, 0.01);
  const auto body = rec.info.sensorToBody->apply(rec.samples[50].accel);
  EXPECT_NEAR(body[2], 1.0, 0.01);
}

TEST(SimulatorCalibration, AccelPosesAreOneGAfterUndoingTheErrors) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::AccelCalibration;
  o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
  const auto rec = sim::simulate(o).recording;
  const auto& poses = rec.info.raw["simulator"]["poses"];
  ASSERT_GE(poses.size(), 12u);
  const auto& e = o.sensor.errors.accel;
  for (const auto& p : poses) {
    const double t0 = p["t_start"].get<double>() + 0.2, t1 = p["t_end"].get<double>() - 0.2;
    EXPECT_GE(t1 - t0, 2.0);
    signal::Vec3 mean{};
    int n = 0;
    for (const auto& s : rec.samples)
      if (s.t >= t0 && s.t <= t1) {
        for (std::size_t k = 0; k < 3; ++k) mean[k] += s.accel[k];
        ++n;
      }
    for (auto& m : mean) m /= n;
    const auto up = p["up_sensor"];
    const auto expect = sim::applyTriadErrors(e, {up[0].get<double>(), up[1].get<double>(), up[2].get<double>()});
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], expect[k], 0.001);
  }
  EXPECT_EQ(rec.info.kind, io::RecordingKind::AccelCalibration);
}

TEST(SimulatorCalibration, GyroRotationsAtTheTurntableRateWithoutSaturation) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::GyroCalibration;
  o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
  const auto result = sim::simulate(o);
  const auto& rec = result.recording;
  EXPECT_EQ(*rec.info.turntableRateDps, 300.0);
  EXPECT_EQ(result.saturatedSamples, 0u);
  const auto& rotations = rec.info.raw["simulator"]["rotations"];
  ASSERT_GE(rotations.size(), 7u);  // the static start + at least 6 rotations
  int spins = 0;
  for (const auto& r : rotations) {
    if (r["rate_dps"].get<double>() == 0.0) continue;
    ++spins;
    const double t0 = r["t_start"].get<double>(), t1 = r["t_end"].get<double>();
    signal::Vec3 mean{};
    int n = 0;
    for (const auto& s : rec.samples)
      if (s.t >= t0 && s.t <= t1) {
        for (std::size_t k = 0; k < 3; ++k) mean[k] += s.gyro[k];
        ++n;
      }
    for (auto& m : mean) m /= n;
    const auto axis = r["axis_sensor"];
    const double rate = r["rate_dps"].get<double>();
    const auto expect = sim::applyTriadErrors(
        o.sensor.errors.gyro, {rate * axis[0].get<double>(), rate * axis[1].get<double>(), rate * axis[2].get<double>()});
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], expect[k], 0.05);
  }
  EXPECT_GE(spins, 6);
}

TEST(Simulator, RejectsNonsense) {
  auto o = markerTrial(60, 1.5, 1);
  EXPECT_FALSE(io::parseRecordingKind("jog"));  // `stepfis simulate --kind jog` is refused there
  o = markerTrial(0.0, 1.5, 1);
  EXPECT_THROW((void)sim::simulate(o), std::invalid_argument);
  EXPECT_THROW((void)signal::parseSensorToBody("+x,+y,-z"), signal::MountingError);  // a reflection
}

TEST(GaitPlan, NaturalCadenceGrowsWithStepLength) {
  sim::SubjectBody b;
  EXPECT_NEAR(sim::naturalStepLengthM(b), 0.697, 1e-9);
  EXPECT_NEAR(sim::naturalCadenceHz(b, 0.697), 1.8, 1e-9);
  EXPECT_LT(sim::naturalCadenceHz(b, 0.305), sim::naturalCadenceHz(b, 0.61));
  EXPECT_LT(sim::naturalCadenceHz(b, 0.61), sim::naturalCadenceHz(b, 0.915));
}

// Realism: per-step strength (Eq. 7) and Weinberg feature of simulated steps
// against the real lower-back recordings of mobgap-lab at the same step length
// and cadence (medians per length band).
TEST(SimulatorRealism, StepFeaturesMatchRealRecordings) {
  const std::filesystem::path dir = std::filesystem::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no real recordings at " << dir;
  std::vector<test::ProbedStep> real;
  std::vector<double> heights;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const auto rec = io::readRecording(entry.path());
    for (const auto& p : test::probeSteps(rec)) {
      real.push_back(p);
      heights.push_back(rec.info.subjectHeightCm.value_or(170.0));
    }
  }
  ASSERT_GT(real.size(), 100u);
  struct Band { double lo, hi; };
  const Band bands[] = {{35, 50}, {50, 60}, {60, 70}, {70, 90}};
  std::printf("\n| step length band | real steps | length cm | cadence Hz | strength g real / sim | ratio |"
              " Weinberg real / sim | ratio | 5 Hz: strength real / sim | Weinberg real / sim |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  int compared = 0;
  for (const auto& band : bands) {
    std::vector<double> len, freq, str, wei, strF, weiF, h;
    for (std::size_t i = 0; i < real.size(); ++i) {
      const auto& p = real[i];
      if (p.lengthCm < band.lo || p.lengthCm >= band.hi) continue;
      len.push_back(p.lengthCm);
      freq.push_back(p.frequencyHz);
      str.push_back(p.strengthG);
      wei.push_back(p.weinberg);
      strF.push_back(p.strengthFilteredG);
      weiF.push_back(p.weinbergFiltered);
      h.push_back(heights[i]);
    }
    if (len.size() < 5) continue;
    sim::SimulationOptions o;
    o.kind = io::RecordingKind::Free;
    o.stepLengthCm = median(len);
    o.cadenceHz = median(freq);
    o.steps = 30;
    o.body.heightCm = median(h);
    o.seed = 11;
    o.mounting = signal::parseSensorToBody("+z,-y,+x");  // like the real sensor; the probe rotates back
    const auto rec = sim::simulate(o).recording;  // noise, no module errors: the real data are factory calibrated
    auto steps = test::probeSteps(rec);
    steps.erase(steps.begin(), steps.begin() + 3);  // initiation
    steps.erase(steps.end() - 2, steps.end());      // stopping
    std::vector<double> sStr, sWei, sStrF, sWeiF;
    for (const auto& p : steps) {
      sStr.push_back(p.strengthG);
      sWei.push_back(p.weinberg);
      sStrF.push_back(p.strengthFilteredG);
      sWeiF.push_back(p.weinbergFiltered);
    }
    const double rs = median(sStr) / median(str), rw = median(sWei) / median(wei);
    std::printf("| %.0f-%.0f cm | %zu | %.1f | %.2f | %.1f / %.1f | %.2f | %.3f / %.3f | %.2f | %.1f / %.1f | %.3f / %.3f |\n",
                band.lo, band.hi, len.size(), median(len), median(freq), median(str), median(sStr), rs, median(wei),
                median(sWei), rw, median(strF), median(sStrF), median(weiF), median(sWeiF));
    EXPECT_GT(rs, 1.0 / 1.5) << "strength, band " << band.lo;
    EXPECT_LT(rs, 1.5) << "strength, band " << band.lo;
    EXPECT_GT(rw, 1.0 / 1.5) << "Weinberg, band " << band.lo;
    EXPECT_LT(rw, 1.5) << "Weinberg, band " << band.lo;
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

}  // namespace
}  // namespace stepfis

namespace stepfis {
namespace {

// The shipped demo subject is what scripts/make-demo-subject makes with this
// simulator: if the model changes, the files must be regenerated.
TEST(DemoSubject, ShippedTrialIsReproducible) {
  const std::filesystem::path stem = std::filesystem::path(STEPFIS_SOURCE_DIR) / "recordings" / "demo-subject" /
                                     "design-60cm-1.5hz";
  if (!std::filesystem::exists(stem.string() + ".csv")) GTEST_SKIP() << "no demo subject at " << stem;
  sim::SimulationOptions o;  // as in scripts/make-demo-subject
  o.kind = io::RecordingKind::Marker;
  o.subject = "demo-subject";
  o.body.heightCm = 170;
  o.body.massKg = 65;
  o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
  o.mounting = signal::parseSensorToBody("-z,+y,+x");
  o.stepLengthCm = 60;
  o.cadenceHz = 1.5;
  o.steps = 20;
  o.seed = 106;
  o.notes = "design trial: 60 cm markers, metronome 1.5 Hz";
  const auto rec = sim::simulate(o).recording;
  EXPECT_EQ(io::readTextFile(stem.string() + ".csv"), io::samplesToCsv(rec))
      << "recordings/demo-subject is out of date: run scripts/make-demo-subject";
  EXPECT_EQ(nlohmann::json::parse(io::readTextFile(stem.string() + ".json")), io::trialInfoToJson(rec.info));
  // And the reader takes every shipped recording without complaint beyond saturation.
  for (const auto& entry : std::filesystem::directory_iterator(stem.parent_path())) {
    if (entry.path().extension() != ".json") continue;
    const auto r = io::readRecording(entry.path());
    for (const auto& w : r.warnings) EXPECT_NE(w.message.find("saturated"), std::string::npos) << w.where << ": " << w.message;
    if (r.info.kind == io::RecordingKind::Marker || r.info.kind == io::RecordingKind::Free) {
      EXPECT_TRUE(r.info.trueStepsComplete.value_or(false)) << entry.path();
      EXPECT_FALSE(r.info.trueSteps.empty()) << entry.path();
    }
  }
}

}  // namespace
}  // namespace stepfis
