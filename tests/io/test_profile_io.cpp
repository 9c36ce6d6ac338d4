#include <cmath>
// Subject profiles (stepfis-profile/1): load/save, errors naming fields,
// unknown fields kept, paths relative to the profile's folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/subject_profile.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using stepfis::io::IoError;

namespace {

// A temporary folder per test, removed afterwards.
struct TempDir : stepfis::testing::TempDir {
  TempDir() : stepfis::testing::TempDir("stepfis-prof-") {}
};

IoError loadError(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "p.json";
  {
    std::ofstream(p) << text;
  }
  try {
    (void)stepfis::io::loadProfile(p);
  } catch (const IoError& e) {
    return e;
  }
  ADD_FAILURE() << "no IoError for " << text;
  return IoError("", 0, "", "none");
}

}  // namespace

TEST(ProfileIo, SaveLoadRoundTripKeepsUnknownFields) {
  TempDir dir;
  const fs::path file = dir.path() / "sub1.json";
  {
    std::ofstream(file) << R"({
      "format": "stepfis-profile/1", "id": "sub1", "height_cm": 172.5, "mass_kg": 68,
      "calibration": {"accel": {"scale": [1.01, 0.99, 1.0], "bias": [0.01, -0.02, 0.003], "nonorthogonal_deg": [0.1, -0.2, 0.3],
                                "fitted_on": "2026-12-01"},
                      "gyro": {"bias": [0.5, -0.4, 0.1]}},
      "sensor_to_body": "+z,-y,+x", "sample_rate_hz": 100, "model": "models/sub1.json", "weinberg_k": 0.48,
      "trials": ["../recordings/sub1-marker-60"], "lab": {"room": "B12"}})";
  }
  stepfis::io::SubjectProfile p = stepfis::io::loadProfile(file);
  EXPECT_EQ(p.id, "sub1");
  EXPECT_EQ(*p.heightCm, 172.5);
  EXPECT_EQ(p.calibration.accel.scale[0], 1.01);
  EXPECT_EQ(p.calibration.accel.nonorthogonalDeg[2], 0.3);
  EXPECT_EQ(p.calibration.gyro.bias[1], -0.4);
  EXPECT_EQ(p.calibration.gyro.scale[2], 1.0);  // absent: identity
  EXPECT_EQ(*p.weinbergK, 0.48);
  ASSERT_EQ(p.trials.size(), 1u);

  p.massKg = 70.0;
  const fs::path copy = dir.path() / "copy.json";
  stepfis::io::saveProfile(p, copy);
  const auto back = stepfis::io::loadProfile(copy);
  EXPECT_EQ(*back.massKg, 70.0);
  EXPECT_EQ(back.calibration, p.calibration);
  EXPECT_EQ(back.raw.at("lab").at("room"), "B12");
  EXPECT_EQ(back.raw.at("calibration").at("accel").at("fitted_on"), "2026-12-01");
  EXPECT_EQ(back.model, "models/sub1.json");
}

TEST(ProfileIo, PathsResolveAgainstTheProfileFolder) {
  EXPECT_EQ(stepfis::io::resolveProfilePath("/data/profiles/sub1.json", "../recordings/a"), fs::path("/data/recordings/a"));
  EXPECT_EQ(stepfis::io::resolveProfilePath("/data/profiles/sub1.json", "models/m.json"), fs::path("/data/profiles/models/m.json"));
  EXPECT_EQ(stepfis::io::resolveProfilePath("/data/profiles/sub1.json", "/abs/m.json"), fs::path("/abs/m.json"));
  EXPECT_EQ(stepfis::io::resolveProfilePath("sub1.json", "m.json"), fs::path("m.json"));
}

TEST(ProfileIo, ErrorsNameTheField) {
  TempDir dir;
  struct Case {
    std::string json, field, text;
  };
  const std::vector<Case> cases = {
      {R"({"id": "a"})", "format", "missing required field"},
      {R"({"format": "stepfis-trial/1", "subject": "a"})", "format", "recording sidecar, not a subject profile"},
      {R"({"format": "stepfis-profile/1"})", "id", "missing required field"},
      {R"({"format": "stepfis-profile/1", "id": "a", "height_cm": "tall"})", "height_cm", "must be a number, not a string"},
      {R"({"format": "stepfis-profile/1", "id": "a", "mass_kg": -3})", "mass_kg", "must be > 0"},
      {R"({"format": "stepfis-profile/1", "id": "a", "calibration": {"accel": {"scale": [1, 0, 1]}}})", "calibration.accel.scale[1]", "must be > 0"},
      {R"({"format": "stepfis-profile/1", "id": "a", "calibration": {"gyro": {"bias": [1, 2]}}})", "calibration.gyro.bias", "3 numbers"},
      {R"({"format": "stepfis-profile/1", "id": "a", "sensor_to_body": "+x,+y"})", "sensor_to_body", "has 2 parts"},
      {R"({"format": "stepfis-profile/1", "id": "a", "trials": ["a", 3]})", "trials[1]", "non-empty string"},
  };
  for (const auto& c : cases) {
    const IoError e = loadError(dir.path(), c.json);
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(e.problem().find(c.text), std::string::npos) << e.what();
  }
  const IoError syntax = loadError(dir.path(), "{\n\"format\": \"stepfis-profile/1\",\n\"id\": \"a\",,\n}");
  EXPECT_EQ(syntax.line(), 3) << syntax.what();
}

TEST(ProfileIo, FailedSaveLeavesTheOldFile) {
  TempDir dir;
  const fs::path file = dir.path() / "p.json";
  stepfis::io::SubjectProfile p;
  p.id = "a";
  stepfis::io::saveProfile(p, file);
  const std::string before = stepfis::io::readTextFile(file);
  // A 10 deg tilt: the format spells only axis-aligned mountings, so it is refused before anything is written.
  const double c = std::cos(10.0 * 3.14159265358979 / 180.0), s = std::sin(10.0 * 3.14159265358979 / 180.0);
  p.sensorToBody = stepfis::signal::Rotation{{c, 0, s, 0, 1, 0, -s, 0, c}};
  EXPECT_THROW(stepfis::io::saveProfile(p, file), IoError);
  EXPECT_EQ(stepfis::io::readTextFile(file), before);
}
