// Reading and writing stepfis-trial/1 recordings: the format's rules, every
// error naming file + line/field, the data checks, and a round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/recording_checks.h"
#include "io/recording_reader.h"
#include "io/recording_writer.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using stepfis::io::IoError;
using stepfis::io::Recording;

namespace {

const fs::path kData = fs::path(STEPFIS_SOURCE_DIR) / "tests" / "data";
const std::string kSidecar = R"({"format": "stepfis-trial/1", "subject": "s1", "kind": "free", "sample_rate_hz": 100})";

// A temporary folder per test, removed afterwards.
struct TempDir : stepfis::testing::TempDir {
  TempDir() : stepfis::testing::TempDir("stepfis-rec-") {}
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// CSV text of n samples at 100 Hz, standing still (az = 1 g) with a little motion.
std::string csvRows(int n, double dt = 0.01) {
  std::string s = "t,ax,ay,az,gx,gy,gz\n";
  for (int k = 0; k < n; ++k) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.4f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f\n", k * dt, 0.01 * std::sin(k * 0.3),
                  0.02 * std::cos(k * 0.2), 1.0 + 0.01 * std::sin(k * 0.7), 2.0 * std::sin(k * 0.1), 1.0 * std::cos(k * 0.13),
                  0.5 * std::sin(k * 0.05));
    s += buf;
  }
  return s;
}

Recording parse(const std::string& csv, const std::string& json = kSidecar) {
  return stepfis::io::parseRecording(csv, json, "trial.csv", "trial.json");
}

// The IoError a parse throws (fails the test if none).
IoError parseError(const std::string& csv, const std::string& json = kSidecar) {
  try {
    (void)parse(csv, json);
  } catch (const IoError& e) {
    return e;
  }
  ADD_FAILURE() << "no IoError for:\n" << csv.substr(0, 200) << "\n" << json;
  return IoError("", 0, "", "none");
}

bool anyWarningContains(const Recording& r, const std::string& text) {
  for (const auto& w : r.warnings)
    if ((w.where + ": " + w.message).find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(RecordingPaths, AcceptsCsvJsonOrStem) {
  for (const char* given : {"dir/trial", "dir/trial.csv", "dir/trial.json"}) {
    const auto p = stepfis::io::recordingPaths(given);
    EXPECT_EQ(p.csv, fs::path("dir/trial.csv")) << given;
    EXPECT_EQ(p.json, fs::path("dir/trial.json")) << given;
  }
}

TEST(RecordingReader, BomCrlfCommentsColumnOrderUnknownColumnsAndSiUnits) {
  const Recording r = stepfis::io::readRecording(kData / "rec-si-units");
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_NEAR(r.samples[0].accel[0], 1.0, 1e-12);   // 9.80665 m/s^2 -> 1 g
  EXPECT_NEAR(r.samples[1].accel[1], 1.0, 1e-12);
  EXPECT_NEAR(r.samples[2].accel[2], -2.0, 1e-12);
  EXPECT_NEAR(r.samples[1].gyro[0], 180.0, 1e-9);   // pi rad/s -> 180 deg/s
  EXPECT_NEAR(r.samples[0].gyro[1], -0.2 * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(r.samples[2].t, 0.02, 1e-12);
  EXPECT_EQ(r.info.accelUnit, "m/s^2");
  EXPECT_EQ(r.info.kind, stepfis::io::RecordingKind::Static);
  EXPECT_EQ(r.info.raw.at("lab_temperature_c"), 21.5);
  // gz is 0.1 rad/s in every row: reported, not hidden.
  EXPECT_TRUE(anyWarningContains(r, "column gz is constant")) << r.warnings.size();
}

TEST(RecordingReader, TimeFromSampleRateWhenTIsMissing) {
  const Recording r = stepfis::io::readRecording(kData / "rec-no-time.csv");
  ASSERT_EQ(r.samples.size(), 4u);
  EXPECT_DOUBLE_EQ(r.samples[3].t, 3.0 / 50.0);
  EXPECT_EQ(*r.info.markerStepLengthCm, 60.0);
}

TEST(RecordingReader, MissingColumnsNameTheFileLineAndColumns) {
  const IoError e = parseError("# comment\nt,ax,ay,gx,gy\n0,0,0,0,0\n");
  EXPECT_EQ(e.file(), "trial.csv");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.problem().find("missing columns az, gz"), std::string::npos) << e.what();
  // Without t and without sample_rate_hz, t is required.
  const IoError e2 = parseError("ax,ay,az,gx,gy,gz\n0,0,1,0,0,0\n", R"({"format":"stepfis-trial/1","subject":"s","kind":"free"})");
  EXPECT_NE(e2.problem().find("missing column t"), std::string::npos) << e2.what();
}

TEST(RecordingReader, TextInANumberNamesLineAndColumn) {
  std::string csv = csvRows(5);
  csv.replace(csv.find("\n0.0200,") + 8, 7, "abc");  // row of sample 2 = line 4
  const IoError e = parseError(csv);
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.problem().find("'abc' in column 'ax' is not a number"), std::string::npos) << e.what();
}

TEST(RecordingReader, EmptyAndNanCellsAreErrors) {
  const IoError empty = parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n0.01,0,,1,0,0,0\n");
  EXPECT_EQ(empty.line(), 3);
  EXPECT_NE(empty.problem().find("empty cell in column 'ay'"), std::string::npos) << empty.what();
  const IoError nan = parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,NaN\n");
  EXPECT_EQ(nan.line(), 2);
  EXPECT_NE(nan.problem().find("NaN in column 'gz'"), std::string::npos) << nan.what();
}

TEST(RecordingReader, TruncatedLastRowAndShortRows) {
  std::string csv = csvRows(10);
  csv.resize(csv.size() - 20);  // cut the last row in the middle
  const IoError e = parseError(csv);
  EXPECT_EQ(e.line(), 11);
  EXPECT_NE(e.problem().find("truncated file"), std::string::npos) << e.what();
  const IoError mid = parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0\n0.01,0,0,1,0,0,0\n");
  EXPECT_EQ(mid.line(), 2);
  EXPECT_NE(mid.problem().find("row has 6 cells, the header has 7"), std::string::npos) << mid.what();
}

TEST(RecordingReader, EmptyFilesAndHeaderOnly) {
  EXPECT_NE(parseError("").problem().find("empty file"), std::string::npos);
  EXPECT_NE(parseError("# only a comment\n").problem().find("no header row"), std::string::npos);
  EXPECT_NE(parseError("t,ax,ay,az,gx,gy,gz\n").problem().find("no samples"), std::string::npos);
  const IoError j = parseError(csvRows(3), "");
  EXPECT_EQ(j.file(), "trial.json");
  EXPECT_NE(j.problem().find("empty file"), std::string::npos);
}

TEST(RecordingReader, NonMonotonicOrDuplicatedTimeIsAnErrorNamingTheLine) {
  const IoError dup = parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n0.01,0,0,1,0,0,0\n0.01,0,0,1,0,0,0\n");
  EXPECT_EQ(dup.line(), 4);
  EXPECT_NE(dup.problem().find("repeats the previous sample (line 3)"), std::string::npos) << dup.what();
  const IoError back = parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n0.02,0,0,1,0,0,0\n0.01,0,0,1,0,0,0\n");
  EXPECT_EQ(back.line(), 4);
  EXPECT_NE(back.problem().find("time goes backwards"), std::string::npos) << back.what();
}

TEST(RecordingReader, SidecarErrorsNameTheField) {
  struct Case {
    std::string json, field, text;
  };
  const std::vector<Case> cases = {
      {R"({"format": "stepfis-profile/1", "id": "x"})", "format", "subject profile, not a recording sidecar"},
      {R"({"subject": "s", "kind": "free"})", "format", "missing required field"},
      {R"({"format": "stepfis-trial/1", "kind": "free"})", "subject", "missing required field"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "walk"})", "kind", "expected marker, free"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "marker", "sample_rate_hz": 100})", "marker_step_length_cm", "required for kind \"marker\""},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "gyro-calibration"})", "turntable_rate_dps", "required for kind \"gyro-calibration\""},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "sample_rate_hz": "100"})", "sample_rate_hz", "must be a number, not a string"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "accel_unit": "mg"})", "accel_unit", "expected \"g\" or \"m/s^2\""},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "sensor_to_body": "+x,+y,-z"})", "sensor_to_body", "reflection"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "sensor_to_body": "+x,+x,+z"})", "sensor_to_body", "used twice"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "closed_loop": "yes"})", "closed_loop", "must be true or false"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "true_steps": [{"t_start": 1, "t_end": 2}]})", "true_steps[0].length_cm", "missing"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "walk_window_s": [5, 2]})", "walk_window_s", "end must be after start"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "reference_step_count": 12.5})", "reference_step_count", "whole number"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "reference_step_count": -3})", "reference_step_count", "must be >= 0"},
      {R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "reference_step_count": 1e12})", "reference_step_count", "must be at most 1000000000"},
  };
  for (const auto& c : cases) {
    const IoError e = parseError(csvRows(3), c.json);
    EXPECT_EQ(e.file(), "trial.json") << c.json;
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(e.problem().find(c.text), std::string::npos) << e.what();
  }
  const IoError syntax = parseError(csvRows(3), "{\n \"format\": \"stepfis-trial/1\",\n \"subject\": \n}");
  EXPECT_EQ(syntax.line(), 4) << syntax.what();
  EXPECT_NE(syntax.problem().find("not valid JSON"), std::string::npos);
}

TEST(RecordingReader, FailedReadOfAMissingFileNamesIt) {
  TempDir dir;
  write(dir.path() / "only.json", kSidecar);
  try {
    (void)stepfis::io::readRecording(dir.path() / "only");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(e.file(), (dir.path() / "only.csv").string());
    EXPECT_EQ(e.problem(), "no such file");
  }
}

TEST(RecordingChecks, GapIsReportedWithWhereAndHowLong) {
  std::string csv = "t,ax,ay,az,gx,gy,gz\n";
  for (int k = 0; k < 100; ++k) {
    if (k >= 40 && k < 65) continue;  // 25 samples missing
    char buf[80];
    std::snprintf(buf, sizeof buf, "%.2f,%.3f,%.3f,%.4f,%.2f,%.2f,%.3f\n", k * 0.01, 0.01 * (k % 3), 0.01 * (k % 4),
                  1.0 + 0.001 * (k % 7), 0.1 * (k % 6), 0.1 * (k % 9), 0.01 * (k % 5));
    csv += buf;
  }
  const Recording r = parse(csv);
  ASSERT_EQ(r.warnings.size(), 1u) << r.warnings.back().message;
  EXPECT_EQ(r.warnings[0].where, "trial.csv:42");  // the first sample after the gap
  EXPECT_NE(r.warnings[0].message.find("gap of 0.26 s (about 25 missing samples) between t = 0.3900 s and t = 0.6500 s"),
            std::string::npos)
      << r.warnings[0].message;
}

TEST(RecordingChecks, SaturationRunsAtTheAxisMaximum) {
  std::vector<stepfis::signal::ImuSample> s(200);
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k].t = 0.01 * static_cast<double>(k);
    s[k].accel = {0.5 * std::sin(0.1 * static_cast<double>(k)), 0.01 * std::cos(0.3 * static_cast<double>(k)), 1.0};
    s[k].accel[2] += 0.001 * static_cast<double>(k % 3);
    s[k].gyro = {std::sin(0.2 * static_cast<double>(k)), std::cos(0.2 * static_cast<double>(k)), 0.1 * static_cast<double>(k % 4)};
  }
  for (std::size_t k = 50; k < 55; ++k) s[k].accel[0] = -2.0;   // clipped at -2 g for 5 samples
  for (std::size_t k = 120; k < 122; ++k) s[k].accel[0] = 2.0;  // only 2 samples: not a run
  const auto w = stepfis::io::checkSamples(s, 100.0, "x.csv");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].where, "x.csv: sample 50");
  EXPECT_NE(w[0].message.find("ax saturated at -2 g (its max |value|): 5 samples from t = 0.5000 s"), std::string::npos)
      << w[0].message;
}

// A static pose read by a quantized sensor repeats its top value: not a rail, not reported.
TEST(RecordingChecks, FlatQuantizedTopIsNotSaturation) {
  std::vector<stepfis::signal::ImuSample> s(300);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto x = static_cast<double>(k);
    s[k].t = 0.01 * x;
    const double lsb = 0.001;
    s[k].accel = {std::round((1.0 + 0.002 * std::sin(1.7 * x)) / lsb) * lsb, 0.01 * std::sin(x), 0.02 * std::cos(x)};
    s[k].gyro = {std::sin(x), std::cos(x), std::sin(2.0 * x)};
  }
  const auto w = stepfis::io::checkSamples(s, 100.0, "x.csv");
  EXPECT_TRUE(w.empty()) << w.front().message;
}

TEST(RecordingChecks, RateOffNominal) {
  std::vector<stepfis::signal::ImuSample> s(300);
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k].t = static_cast<double>(k) / 98.0;  // the clock runs at 98 Hz, the sidecar says 100
    s[k].accel = {0.01 * std::sin(static_cast<double>(k)), 0.01 * std::sin(0.5 * static_cast<double>(k)),
                  1.0 + 0.01 * std::cos(static_cast<double>(k))};
    s[k].gyro = {std::sin(static_cast<double>(k)), std::cos(static_cast<double>(k)), std::sin(2.0 * static_cast<double>(k))};
  }
  const auto w = stepfis::io::checkSamples(s, 100.0, "x.csv");
  ASSERT_EQ(w.size(), 1u) << w.back().message;
  EXPECT_NE(w[0].message.find("sample rate measured from t is 98 Hz, -2.00% off the nominal sample_rate_hz 100 Hz"),
            std::string::npos)
      << w[0].message;
  EXPECT_TRUE(stepfis::io::checkSamples(s, 98.5, "x.csv").empty());  // 0.5% off: within tolerance
}

TEST(RecordingWriter, RoundTripKeepsSamplesAndEverySidecarField) {
  TempDir dir;
  Recording r = stepfis::io::readRecording(kData / "rec-si-units");
  const fs::path stem = dir.path() / "copy";
  stepfis::io::writeRecording(r, stem);
  const Recording back = stepfis::io::readRecording(stem.string() + ".json");
  ASSERT_EQ(back.samples.size(), r.samples.size());
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    EXPECT_NEAR(back.samples[k].t, r.samples[k].t, 1e-9);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(back.samples[k].accel[i], r.samples[k].accel[i], 1e-5 * (1.0 + std::abs(r.samples[k].accel[i])));
      EXPECT_NEAR(back.samples[k].gyro[i], r.samples[k].gyro[i], 1e-5 * (1.0 + std::abs(r.samples[k].gyro[i])));
    }
  }
  // Units are written as held (g, deg/s); unknown fields survive.
  EXPECT_EQ(back.info.accelUnit, "g");
  EXPECT_EQ(back.info.gyroUnit, "deg/s");
  EXPECT_EQ(back.info.raw.at("lab_temperature_c"), 21.5);
  EXPECT_EQ(back.info.raw.at("operator").at("shift"), 2);
  EXPECT_EQ(back.info.sensorToBody, r.info.sensorToBody);
}

TEST(RecordingWriter, CompactNumbersAndRefusesBadSamplesWithoutWriting) {
  Recording r;
  r.info.subject = "s";
  r.info.kind = stepfis::io::RecordingKind::Free;
  r.info.sampleRateHz = 100.0;
  for (int k = 0; k < 3; ++k) {
    stepfis::signal::ImuSample s;
    s.t = k / 100.0;
    s.accel = {0.123456789, -1.0 / 3.0, 1.0};
    s.gyro = {100.0 / 7.0, 0.0, -2.5e-7};
    r.samples.push_back(s);
  }
  const std::string csv = stepfis::io::samplesToCsv(r);
  EXPECT_NE(csv.find("\n0.02,0.123457,-0.333333,1,14.2857,0,-2.5e-07\n"), std::string::npos) << csv;
  TempDir dir;
  r.samples[1].t = r.samples[0].t;
  EXPECT_THROW(stepfis::io::writeRecording(r, dir.path() / "bad"), IoError);
  EXPECT_FALSE(fs::exists(dir.path() / "bad.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "bad.json"));
}

// The 8 real recordings load; their warnings are printed and none is spurious
// (the files are clean 100 Hz recordings: no gaps, no clipping, rate on nominal).
TEST(RecordingReaderRealData, MobgapLabRecordingsLoadCleanly) {
  const fs::path dir = fs::path(STEPFIS_SHARED_DIR) / "datasets" / "mobgap-lab";
  if (!fs::exists(dir)) GTEST_SKIP() << "datasets absent: " << dir;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const Recording r = stepfis::io::readRecording(entry.path());
    ++count;
    std::printf("  %-22s %6zu samples, %7.2f s, %zu warnings\n", r.stem().c_str(), r.samples.size(),
                r.samples.back().t - r.samples.front().t, r.warnings.size());
    for (const auto& w : r.warnings) std::printf("    %s: %s\n", w.where.c_str(), w.message.c_str());
    EXPECT_TRUE(r.warnings.empty()) << r.stem();
    ASSERT_TRUE(r.info.sensorToBody);
    EXPECT_EQ(stepfis::signal::formatSensorToBody(*r.info.sensorToBody), "+z,-y,+x");
    EXPECT_GT(r.samples.size(), 700u);
    EXPECT_FALSE(r.info.trueSteps.empty());
  }
  EXPECT_EQ(count, 8);
}

TEST(RecordingReader, AccelerometerOnlyTrialNeedsTheSidecarToSaySo) {
  const std::string accelOnly = "t,ax,ay,az\n0,0,0,1\n0.01,0,0,1\n0.02,0,0,1.01\n";
  const IoError e = parseError(accelOnly);
  EXPECT_NE(e.problem().find("missing columns gx, gy, gz"), std::string::npos) << e.what();
  const std::string sidecar = R"({"format": "stepfis-trial/1", "subject": "s1", "kind": "free", "gyroscope": false})";
  const Recording r = parse(accelOnly, sidecar);
  EXPECT_FALSE(r.hasGyroscope);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.samples[2].accel[2], 1.01);
  EXPECT_FALSE(anyWarningContains(r, "column gx"));
  const IoError bad = parseError(accelOnly, R"({"format": "stepfis-trial/1", "subject": "s1", "kind": "free", "gyroscope": "no"})");
  EXPECT_EQ(bad.field(), "gyroscope");
  EXPECT_TRUE(parse(csvRows(5)).hasGyroscope);
}
