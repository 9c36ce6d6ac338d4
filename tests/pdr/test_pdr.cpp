// Heading and dead reckoning (section 4.3, 5.2): the Euler kinematics, the
// gyro bias from quiet standing, simulated turns and closed courses (the
// paper's Tables 6 and 7), bad input that must be reported, and the heading
// over the referenced walking bouts of the mobgap-lab Test11 recordings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "fis/paper_model.h"
#include "io/model_file.h"
#include "io/recording_reader.h"
#include "io/recording_writer.h"
#include "io/subject_profile.h"
#include "pdr/heading.h"
#include "pdr/pdr_tracker.h"
#include "pdr/run_pdr.h"
#include "signal/calibration_fit.h"
#include "subject/process.h"
#include "sim/simulate.h"
#include "support/temp_dir.h"
#include "tuning/trial_loader.h"
#include "tuning/tuner.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

// A subject whose sensor module has this calibration (no profile file).
subject::Subject calibratedWith(const signal::SensorCalibration& calibration) {
  subject::Subject s;
  s.overrides.calibration = calibration;
  return s;
}

constexpr double kDeg = std::numbers::pi / 180.0;

bool anyContains(const std::vector<std::string>& v, const std::string& needle) {
  for (const auto& s : v)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "  " + x + "\n";
  return s;
}

fis::Engine defaultModel() {
  const fs::path shipped = fs::path(STEPFIS_SOURCE_DIR) / "fis_models" / "paper-target-subject.json";
  return fs::exists(shipped) ? io::loadModel(shipped) : fis::paperTargetSubjectModel();
}

pdr::StepLengthModel fuzzyDefault() { return pdr::StepLengthModel::fuzzy(defaultModel(), "paper-target-subject"); }

// The paper's target subject (170 cm, 65 kg) walking freely on a course.
sim::SimulationOptions walk(const std::string& course, int laps, std::uint64_t seed) {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.course = course;
  o.laps = laps;
  o.seed = seed;
  o.standingS = 5.0;
  return o;
}

// Heading rate of a body turning about world z while tilted: body rates are
// R^T (0, 0, psi') for R = Rz(psi) Ry(pitch) Rx(roll).
signal::Vec3 bodyRatesOfYaw(double yawRateDps, double rollDeg, double pitchDeg) {
  const double r = rollDeg * kDeg, p = pitchDeg * kDeg;
  // Third row of (Ry Rx)^T applied to z: (Ry(p) Rx(r))^T e_z.
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p);
  return {-sp * yawRateDps, sr * cp * yawRateDps, cr * cp * yawRateDps};
}

}  // namespace

TEST(Heading, EulerKinematicsRecoverTheYawRateOfATiltedBody) {
  EXPECT_NEAR(pdr::headingRateDps({0.0, 0.0, 30.0}, 0.0, 0.0), 30.0, 1e-12);
  for (double roll : {-20.0, -5.0, 0.0, 7.0, 25.0})
    for (double pitch : {-15.0, 0.0, 10.0, 30.0})
      EXPECT_NEAR(pdr::headingRateDps(bodyRatesOfYaw(45.0, roll, pitch), roll, pitch), 45.0, 1e-9) << roll << " " << pitch;
  // A pure roll rate (about body x) is no heading change.
  EXPECT_NEAR(pdr::headingRateDps({50.0, 0.0, 0.0}, 10.0, 10.0), 0.0, 1e-12);
}

TEST(Heading, IntegratorSkipsGaps) {
  pdr::HeadingIntegrator h(0.05);
  for (int k = 0; k <= 100; ++k) h.update(k * 0.01, 10.0);
  EXPECT_NEAR(h.headingDeg(), 10.0, 1e-9);
  h.update(2.0, 10.0);  // a 1 s gap: not integrated
  EXPECT_NEAR(h.headingDeg(), 10.0, 1e-9);
  EXPECT_EQ(h.gapCount(), 1);
  EXPECT_NEAR(h.gapSeconds(), 1.0, 1e-9);
}

TEST(GyroBias, StaticRunAveragedWithoutItsLastPart) {
  pdr::StaticBiasEstimator e(100.0, 1.0, 0.2);
  for (int k = 0; k < 300; ++k) e.update(k * 0.01, true, {0.3, -0.2, k >= 280 ? 50.0 : 0.1});
  EXPECT_TRUE(e.update(3.0, false, {0.0, 0.0, 0.0}));
  EXPECT_NEAR(e.bias().biasDps[0], 0.3, 1e-12);
  EXPECT_NEAR(e.bias().biasDps[2], 0.1, 1e-12);  // the 20 trimmed samples at 50 deg/s are left out
  EXPECT_NEAR(e.bias().staticSeconds, 2.8, 1e-9);
  pdr::StaticBiasEstimator shortRun(100.0, 1.0, 0.2);
  for (int k = 0; k < 90; ++k) shortRun.update(k * 0.01, true, {0.3, 0.0, 0.0});
  EXPECT_FALSE(shortRun.update(0.9, false, {}));
  EXPECT_FALSE(shortRun.hasBias());
}

// The sign of a simulated turn: left is positive, right negative.
TEST(Heading, SimulatedTurnsHaveTheRightSignAndSize) {
  for (const auto& [course, expect] : std::vector<std::pair<std::string, double>>{{"path:6,L90,6", 90.0}, {"path:6,R90,6", -90.0},
                                                                                     {"path:6,L180,6", 180.0}}) {
    const auto sim = sim::simulate(walk(course, 1, 3)).recording;
    const pdr::PdrResult r = pdr::runPdr(sim, subject::Subject{}, fuzzyDefault());
    ASSERT_GT(r.steps.size(), 10U) << course;
    EXPECT_EQ(r.biasSource, pdr::BiasSource::StaticStart);
    EXPECT_NEAR(r.headingChangeDeg, expect, 3.0) << course;
    // The walk starts along +x.
    EXPECT_NEAR(r.steps.front().headingDeg, 0.0, 3.0);
  }
}

TEST(GyroBias, EstimatedFromQuietStandingBeforeTheWalk) {
  auto o = walk("path:10,L90,10", 1, 5);
  o.standingS = 15.0;  // the standing sway (0.1-0.15 deg) limits a 5 s average to about +-0.03 deg/s
  o.sensor.errors.gyro.bias = {0.40, -0.25, 0.60};  // deg/s, a turn-on bias the (identity) calibration does not know
  const auto sim = sim::simulate(o).recording;
  const pdr::PdrResult r = pdr::runPdr(sim, subject::Subject{}, fuzzyDefault());
  ASSERT_EQ(r.biasSource, pdr::BiasSource::StaticStart);
  EXPECT_GE(r.bias.staticSeconds, 14.0);
  EXPECT_NEAR(r.bias.biasDps[0], 0.40, 0.02);
  EXPECT_NEAR(r.bias.biasDps[1], -0.25, 0.02);
  EXPECT_NEAR(r.bias.biasDps[2], 0.60, 0.02);
  EXPECT_NEAR(r.headingChangeDeg, 90.0, 3.0);
  EXPECT_FALSE(anyContains(r.warnings, "could not be estimated")) << joined(r.warnings);
}

// Bad input: no quiet standing before the walk. Reported, with what was assumed.
TEST(BadInput, NoStaticStartIsReportedWithTheAssumption) {
  auto o = walk("path:10,L90,10", 1, 6);
  o.sensor.errors.gyro.bias = {0.0, 0.0, 0.5};
  auto rec = sim::simulate(o).recording;
  // Cut the quiet standing: the recording starts 0.3 s before the first step.
  const double cut = rec.info.trueSteps.front().tStart - 0.3;
  std::erase_if(rec.samples, [cut](const signal::ImuSample& s) { return s.t < cut; });
  const pdr::PdrResult r = pdr::runPdr(rec, subject::Subject{}, fuzzyDefault());
  EXPECT_EQ(r.biasSource, pdr::BiasSource::Assumed);
  EXPECT_TRUE(anyContains(r.warnings, "the gyro bias could not be estimated")) << joined(r.warnings);
  EXPECT_TRUE(anyContains(r.warnings, "assumed to have no bias")) << joined(r.warnings);
  // With the profile's calibration the warning names the bias assumed.
  signal::SensorCalibration withBias;
  withBias.gyro.bias = {0.0, 0.0, 0.5};
  const pdr::PdrResult r2 = pdr::runPdr(rec, calibratedWith(withBias), fuzzyDefault());
  EXPECT_TRUE(anyContains(r2.warnings, "calibration's gyro bias, assumed right: [0.0000 0.0000 0.5000]")) << joined(r2.warnings);
  EXPECT_NEAR(r2.headingChangeDeg, 90.0, 3.0);
}

// Bad input: the gyro clips during a turn (a +-60 deg/s range, turns of ~80 deg/s).
TEST(BadInput, GyroSaturationDuringATurnIsFlagged) {
  auto o = walk("path:8,L90,8,R90,8", 1, 7);
  o.sensor.gyroRangeDps = 60.0;
  const auto simulated = sim::simulate(o);
  ASSERT_GT(simulated.saturatedSamples, 0U) << "the turn should clip the gyro";
  const stepfis::testing::TempDir tmp("stepfis-test-pdr-");
  const fs::path& dir = tmp.path();
  io::writeRecording(simulated.recording, dir / "saturated");
  const io::Recording rec = io::readRecording(dir / "saturated");
  const pdr::PdrResult r = pdr::runPdr(rec, subject::Subject{}, fuzzyDefault());
  EXPECT_GT(r.saturatedSamples, 0U);
  EXPECT_GT(r.saturatedSteps, 0);
  EXPECT_TRUE(r.readerReportedGyroSaturation);
  EXPECT_TRUE(anyContains(r.warnings, "gyro saturated in")) << joined(r.warnings);
  int flagged = 0;
  for (const auto& s : r.steps) flagged += s.gyroSaturated ? 1 : 0;
  EXPECT_EQ(flagged, r.saturatedSteps);
  // The clipped turn comes out short: the flag is not decoration.
  EXPECT_LT(r.steps[r.steps.size() / 2].headingDeg, 85.0);
  // With the range known, the tracker flags the same samples without the reader.
  pdr::PdrOptions known;
  known.pdr.gyroRangeDps = 60.0;
  known.pdr.flatRunSamples = 1000;
  const pdr::PdrResult r2 = pdr::runPdr(simulated.recording, subject::Subject{}, fuzzyDefault(), known);
  EXPECT_GT(r2.saturatedSteps, 0);
}

// Streaming: the tracker's track is in the final frame once the first steps
// fixed the initial heading, and it agrees with the batch run.
TEST(PdrTracker, StreamingMatchesBatchAndRealignsOnce) {
  const auto rec = sim::simulate(walk("path:10,L90,5", 1, 8)).recording;
  pdr::PdrTracker t(100.0, fuzzyDefault(), {}, *rec.info.sensorToBody);
  int realigned = 0, steps = 0;
  for (const auto& s : rec.samples) {
    const auto o = t.push(s);
    realigned += o.realigned ? 1 : 0;
    steps += o.step ? 1 : 0;
  }
  t.finish();
  EXPECT_EQ(realigned, 1);
  const pdr::PdrResult b = pdr::runPdr(rec, subject::Subject{}, fuzzyDefault());
  ASSERT_EQ(t.track().size(), b.steps.size());
  EXPECT_EQ(steps, static_cast<int>(b.steps.size()));
  EXPECT_NEAR(t.x(), b.endX, 1e-9);  // the batch runs at the rate measured from t
  EXPECT_NEAR(t.y(), b.endY, 1e-9);
  double first = 0.0;
  for (int k = 0; k < 4; ++k) first += t.track()[static_cast<std::size_t>(k)].headingDeg;
  EXPECT_NEAR(first / 4.0, 0.0, 1e-9);  // x is along the mean heading of the first steps
}

// A recording that ends mid-walk: the steps the chain still holds at the end
// (a first step waiting for its second) reach the track, as in the batch chain.
TEST(PdrTracker, RecordingCutMidWalkKeepsTheStepsTheChainHeld) {
  auto rec = sim::simulate(walk("path:10,L90,5", 1, 8)).recording;
  const signal::Rotation mount = *rec.info.sensorToBody;
  for (double cutS : {1.2, 2.0, 6.0}) {  // inside the first steps, and later
    const double walkStart = rec.info.trueSteps.empty() ? 5.0 : rec.info.trueSteps.front().tStart;
    io::Recording cut = rec;
    std::erase_if(cut.samples, [&](const signal::ImuSample& s) { return s.t > walkStart + cutS; });
    subject::Subject given;
    given.overrides.sensorToBody = mount;
    const auto batch = subject::processRecording(cut, given);
    pdr::PdrTracker t(100.0, fuzzyDefault(), {}, mount);
    for (const auto& s : cut.samples) (void)t.push(s);
    t.finish();
    EXPECT_EQ(t.track().size(), batch.steps.size()) << "cut " << cutS << " s into the walk";
    EXPECT_GT(t.track().size(), 0u) << "cut " << cutS << " s into the walk";
  }
}

// ---- closed courses: the paper's Tables 6 and 7 ----------------------------

namespace {

struct CourseRow {
  std::string name;
  int refSteps = 0, estSteps = 0;
  double meanCm = 0.0, sdCm = 0.0, refM = 0.0, estM = 0.0, errPct = 0.0, seM = 0.0, sePct = 0.0, headingErrDeg = 0.0;
  double seTruthLenM = 0.0;  // loop closure with the true step lengths: heading alone
};

CourseRow courseRow(const std::string& name, const io::Recording& rec, pdr::StepLengthModel model, const subject::Subject& who = {}) {
  const pdr::PdrResult r = pdr::runPdr(rec, who, std::move(model));
  CourseRow row;
  row.name = name;
  row.refSteps = rec.info.referenceStepCount.value_or(0);
  row.estSteps = static_cast<int>(r.steps.size());
  double s = 0.0, s2 = 0.0;
  for (const auto& st : r.steps) {
    s += st.lengthCm;
    s2 += st.lengthCm * st.lengthCm;
  }
  const double n = static_cast<double>(r.steps.size());
  row.meanCm = s / n;
  row.sdCm = std::sqrt(std::max(0.0, (s2 - s * s / n) / (n - 1.0)));
  row.refM = r.referenceDistanceM.value_or(0.0);
  row.estM = r.distanceM;
  row.errPct = r.distanceErrorPercent.value_or(NAN);
  row.seM = r.loopClosureM.value_or(NAN);
  row.sePct = r.loopClosurePercent.value_or(NAN);
  // Heading error at the end: laps of 360 deg are the truth on a closed course.
  row.headingErrDeg = r.headingChangeDeg - 360.0 * std::round(r.headingChangeDeg / 360.0);
  const pdr::PdrResult t = pdr::runPdr(rec, who, pdr::trueStepLengths(rec.info));
  row.seTruthLenM = t.loopClosureM.value_or(NAN);
  return row;
}

void printTable(const std::string& title, const std::vector<CourseRow>& rows) {
  std::printf("\n%s\n", title.c_str());
  std::printf("| test | steps ref | steps est | mean cm | SD cm | ref m | est m | error %% | S-E m | S-E %% | heading err deg | S-E m (true lengths) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows)
    std::printf("| %s | %d | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %+.2f | %.2f |\n", r.name.c_str(), r.refSteps, r.estSteps,
                r.meanCm, r.sdCm, r.refM, r.estM, r.errPct, r.seM, r.sePct, r.headingErrDeg, r.seTruthLenM);
}


// The paper's procedure for its target subject, on the demo subject's shipped
// recordings: the sensor calibration from the two calibration recordings
// (sections 3.2-3.3), then the fuzzy model tuned on the design trials only
// (section 4.2; never on the free walks it is judged on). Cached: both take
// about a second.
struct DemoSubject {
  bool available = false;
  signal::SensorCalibration calibration;
  fis::Engine tunedModel;
  double tuneSeconds = 0.0;
};

const DemoSubject& demoSubject() {
  static const DemoSubject demo = [] {
    DemoSubject d;
    const fs::path dir = fs::path(STEPFIS_SOURCE_DIR) / "recordings" / "demo-subject";
    if (!fs::exists(dir / "gyro-calibration.json") || !fs::exists(dir / "accel-calibration.json") ||
        !fs::exists(dir / "design-60cm-1.5hz.json"))
      return d;
    const io::Recording acc = io::readRecording(dir / "accel-calibration");
    const io::Recording gyr = io::readRecording(dir / "gyro-calibration");
    d.calibration.accel = signal::calibrateAccelerometer(acc.samples, subject::resolveSampleRate(acc).value).calibration;
    d.calibration.gyro =
        signal::calibrateGyroscope(gyr.samples, subject::resolveSampleRate(gyr).value, gyr.info.turntableRateDps.value_or(300.0)).calibration;
    tuning::LoadOptions load;
    load.subject = calibratedWith(d.calibration);
    std::vector<tuning::TrialData> trials;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("design-", 0) == 0 && e.path().extension() == ".json") trials.push_back(tuning::loadTrial(e.path(), load));
    }
    tuning::TuneOptions opt;
    opt.maxEvaluations = 1500;
    tuning::NullProgress progress;
    const tuning::TuneResult t = tuning::tune(defaultModel(), trials, opt, progress);
    d.tunedModel = t.model;
    d.tuneSeconds = t.seconds;
    d.available = true;
    return d;
  }();
  return demo;
}

// An L-shaped closed course with five left turns and one right turn per lap
// (158.1 m with the 0.75 m arcs), walked twice; the mirror image walks it clockwise.
constexpr const char* kLCourse = "path:19.25,L90,18.5,L90,18.5,R90,18.5,L90,18.5,L90,38.5,L90,19.25";
constexpr const char* kLCourseMirror = "path:19.25,R90,18.5,R90,18.5,L90,18.5,R90,18.5,R90,38.5,R90,19.25";

}  // namespace

TEST(ClosedCourse, GeneratedCoursesWithBiasDriftAndTurnsBothWays) {
  const DemoSubject& demo = demoSubject();
  std::vector<CourseRow> untuned, tuned;
  struct Case {
    const char* name;
    const char* course;
    std::uint64_t seed;
  };
  for (const Case& c : {Case{"L-course CCW x2", kLCourse, 11}, Case{"L-course CW x2", kLCourseMirror, 12}}) {
    auto o = walk(c.course, 2, c.seed);
    o.standingS = 15.0;  // the paper acquires the biases carefully before every test
    // The paper's module (Tables 2-3), calibrated (the profile knows K, T, b),
    // plus a turn-on bias the calibration does not know and the bias random walk.
    o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
    const signal::SensorCalibration profileCal = o.sensor.errors;
    o.sensor.errors.gyro.bias[0] += 0.10;
    o.sensor.errors.gyro.bias[1] -= 0.15;
    o.sensor.errors.gyro.bias[2] += 0.20;
    o.sensor.gyroBiasRandomWalkDpsPerRtS = 0.002;
    const auto rec = sim::simulate(o).recording;
    ASSERT_TRUE(rec.info.closedLoop);
    ASSERT_GE(*rec.info.referenceDistanceM, 300.0);
    const subject::Subject opt = calibratedWith(profileCal);
    const CourseRow row = courseRow(c.name, rec, fuzzyDefault(), opt);
    untuned.push_back(row);
    // Heading apart from length: the loop closes with the true step lengths.
    EXPECT_LE(row.seTruthLenM / row.refM * 100.0, 2.0) << c.name;
    EXPECT_LE(std::abs(row.headingErrDeg), 10.0) << c.name;
    if (demo.available) {
      const CourseRow t = courseRow(c.name, rec, pdr::StepLengthModel::fuzzy(demo.tunedModel, "tuned"), opt);
      tuned.push_back(t);
      // The target: distance error at most 2 % (measured 0.84 / 0.99 %
      // with the model tuned on the design trials, docs/pdr.md).
      EXPECT_LE(t.errPct, 2.0) << c.name;
      EXPECT_LT(t.errPct, row.errPct) << c.name;
      EXPECT_LE(t.sePct, 2.0) << c.name;
    }
  }
  printTable("Generated closed courses, untuned default model fis_models/paper-target-subject.json", untuned);
  if (demo.available)
    printTable("Generated closed courses, model tuned on the demo subject's design trials", tuned);
  else
    std::printf("(recordings/demo-subject absent: no tuned model, distance not checked)\n");
}

TEST(ClosedCourse, ShippedDemoSubjectFreeWalks) {
  const fs::path dir = fs::path(STEPFIS_SOURCE_DIR) / "recordings" / "demo-subject";
  const DemoSubject& demo = demoSubject();
  if (!demo.available) GTEST_SKIP() << dir << " is not there (or lacks its calibration and design trials)";
  std::vector<CourseRow> untuned, tuned, uncalibrated;
  std::vector<fs::path> courses;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json" && e.path().filename().string().rfind("free-", 0) == 0) courses.push_back(e.path());
  std::sort(courses.begin(), courses.end());
  const subject::Subject opt = calibratedWith(demo.calibration);
  for (const auto& path : courses) {
    const io::Recording rec = io::readRecording(path);
    if (!rec.info.closedLoop) continue;
    uncalibrated.push_back(courseRow(rec.stem(), rec, pdr::StepLengthModel::fuzzy(demo.tunedModel, "tuned")));
    untuned.push_back(courseRow(rec.stem(), rec, fuzzyDefault(), opt));
    tuned.push_back(courseRow(rec.stem(), rec, pdr::StepLengthModel::fuzzy(demo.tunedModel, "tuned"), opt));
  }
  if (tuned.empty()) GTEST_SKIP() << "no closed-loop free walks in " << dir;
  printTable("Shipped demo-subject courses, calibrated, untuned default model", untuned);
  printTable("Shipped demo-subject courses, calibrated, model tuned on the design trials", tuned);
  printTable("Shipped demo-subject courses, NOT calibrated (identity), tuned model", uncalibrated);
  for (std::size_t k = 0; k < tuned.size(); ++k) {
    const CourseRow& r = tuned[k];
    // Target 2 %; measured 1.87 / 1.05 % (docs/pdr.md).
    EXPECT_LE(r.errPct, 2.0) << r.name;
    EXPECT_LT(r.errPct, untuned[k].errPct) << r.name;
    EXPECT_LE(r.sePct, 2.0) << r.name;
    EXPECT_LE(r.seTruthLenM / r.refM * 100.0, 2.0) << r.name;
  }
}

// ---- mobgap-lab Test11: real walks with turns --------------------------------

TEST(MobgapTest11, HeadingOverReferencedBouts) {
  const fs::path dir = fs::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  int recordings = 0;
  for (const char* stem : {"ha001-test11-trial1", "ha002-test11-trial1", "ms001-test11-trial1"}) {
    if (!fs::exists(dir / (std::string(stem) + ".json"))) continue;
    const io::Recording rec = io::readRecording(dir / stem);
    const pdr::PdrResult r = pdr::runPdr(rec, subject::Subject{}, fuzzyDefault());
    const auto bouts = pdr::referencedBouts(rec.info, r);
    ++recordings;
    std::printf("\n%s: %zu steps detected, bias %s (%.1f s static), heading change %.1f deg over the recording\n", stem, r.steps.size(),
                r.biasSource == pdr::BiasSource::StaticStart ? "from quiet standing" : "not estimated", r.bias.staticSeconds,
                r.headingChangeDeg);
    std::printf("| bout | t start s | t end s | true steps | mocap distance m | PDR steps | PDR distance m | heading change deg | end-point change deg |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    int total = 0;
    for (std::size_t k = 0; k < bouts.size(); ++k) {
      const auto& b = bouts[k];
      std::printf("| %zu | %.2f | %.2f | %d | %.2f | %d | %.2f | %+.1f | %+.1f |\n", k + 1, b.tStart, b.tEnd, b.trueSteps, b.trueDistanceM,
                  b.detectedSteps, b.pdrDistanceM, b.headingChangeDeg, b.endpointChangeDeg);
      EXPECT_TRUE(std::isfinite(b.headingChangeDeg));
      EXPECT_TRUE(std::isfinite(b.endpointChangeDeg));
      total += b.trueSteps;
    }
    EXPECT_EQ(total, static_cast<int>(rec.info.trueSteps.size()));
    for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  }
  if (recordings == 0) GTEST_SKIP() << "no Test11 recordings in " << dir;
}
