// Unit plausibility: gravity at rest and the gyroscope's range tell m/s^2
// from g and deg/s from rad/s; calibrations no sensor has are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "io/recording_reader.h"
#include "signal/plausibility.h"
#include "subject/resolve.h"
#include "support/text.h"

using namespace stepfis;
using namespace stepfis::signal;

namespace {

using stepfis::testing::contains;

// 20 s at 100 Hz: 5 s standing, then walking-like motion (1.8 Hz, +-0.3 g, +-60 deg/s), both in g and deg/s.
std::vector<ImuSample> walk(double accelFactor = 1.0, double gyroFactor = 1.0) {
  std::vector<ImuSample> s;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 0.01;
    const double m = t < 5.0 ? 0.0 : 1.0;
    ImuSample x;
    x.t = t;
    x.accel = {0.02 * m * std::sin(11.3 * t), 0.1 * m * std::cos(5.65 * t), 1.0 + 0.3 * m * std::sin(11.3 * t)};
    x.gyro = {60.0 * m * std::sin(5.65 * t), 10.0 * m * std::cos(11.3 * t), 20.0 * m * std::sin(5.65 * t) + 0.5};
    for (auto& a : x.accel) a *= accelFactor;
    for (auto& g : x.gyro) g *= gyroFactor;
    s.push_back(x);
  }
  return s;
}

bool anyError(const std::vector<PlausibilityIssue>& v, const std::string& text) {
  for (const auto& i : v)
    if (i.severity == Severity::Error && contains(i.message, text)) return true;
  return false;
}

}  // namespace

TEST(Plausibility, RightUnitsPass) { EXPECT_TRUE(checkUnitPlausibility(walk(), 100.0, {}).empty()); }

TEST(Plausibility, MetersPerSecondSquaredDeclaredAsGIsAnError) {
  const auto issues = checkUnitPlausibility(walk(9.80665), 100.0, {AccelUnit::G, GyroUnit::DegreesPerSecond});
  ASSERT_TRUE(anyError(issues, "are these m/s^2?")) << (issues.empty() ? "" : issues[0].message);
  EXPECT_TRUE(contains(issues[0].message, "9.8")) << issues[0].message;
  // g declared as m/s^2: the reader divided by 9.81.
  EXPECT_TRUE(anyError(checkUnitPlausibility(walk(1.0 / 9.80665), 100.0, {AccelUnit::MetersPerSecond2, GyroUnit::DegreesPerSecond}),
                       "are these in g?"));
}

TEST(Plausibility, DegreesDeclaredAsRadiansIsAnErrorAndTheReverseAWarning) {
  const auto issues = checkUnitPlausibility(walk(1.0, 180.0 / M_PI), 100.0, {AccelUnit::G, GyroUnit::RadiansPerSecond});
  EXPECT_TRUE(anyError(issues, "are these deg/s?"));
  const auto quiet = checkUnitPlausibility(walk(1.0, M_PI / 180.0), 100.0, {});
  ASSERT_EQ(quiet.size(), 1u);
  EXPECT_EQ(quiet[0].severity, Severity::Warning);
  EXPECT_TRUE(contains(quiet[0].message, "rad/s")) << quiet[0].message;
}

TEST(Plausibility, CalibrationScaleFactorsNoSensorHasAreRefusedSayingWhy) {
  TriadCalibration c;
  EXPECT_TRUE(checkCalibrationPlausibility(c, SensorTriad::Accel).empty());
  c.scale = {9.78, 9.79, 9.81};
  const auto issues = checkCalibrationPlausibility(c, SensorTriad::Accel);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_TRUE(contains(issues[0].message, "m/s^2 declared as g")) << issues[0].message;
  c.scale = {1.02, 0.98, 1.01};
  EXPECT_TRUE(checkCalibrationPlausibility(c, SensorTriad::Accel).empty());
  c.scale = {57.3, 57.3, 57.3};
  EXPECT_TRUE(contains(checkCalibrationPlausibility(c, SensorTriad::Gyro)[0].message, "deg/s declared as rad/s"));
}

// The thresholds against every real recording: no false alarm.
TEST(PlausibilityRealData, NoRealRecordingRaisesAnIssue) {
  const std::filesystem::path shared = std::filesystem::path(STEPFIS_SHARED_DIR) / "datasets";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << "datasets absent: " << shared;
  int count = 0;
  for (const char* set : {"mobgap-lab", "movingreality-lumbar"}) {
    for (const auto& entry : std::filesystem::directory_iterator(shared / set)) {
      if (entry.path().extension() != ".json") continue;
      const io::Recording r = io::readRecording(entry.path());
      const auto issues = subject::checkRecordingUnits(r, subject::resolveSampleRate(r).value);
      EXPECT_TRUE(issues.empty()) << r.stem() << ": " << (issues.empty() ? "" : issues[0]);
      for (const auto& w : r.warnings) EXPECT_FALSE(contains(w.message, "spike")) << r.stem() << ": " << w.message;
      ++count;
    }
  }
  EXPECT_GE(count, 30);
}
