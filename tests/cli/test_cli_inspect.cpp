// stepfis inspect, run as a user would run it: a sidecar's mounting is
// reported as given; without one, the estimate with its two forward cues.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/recording_writer.h"
#include "sim/simulate.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

using stepfis::testing::CliRun;
using stepfis::testing::runStepfis;
using stepfis::testing::stepfisBinary;
fs::path scratch() { return stepfis::testing::testScratchDir("stepfis-cli-inspect-"); }

// A 40-step walk in the mounting "+z,-y,+x" (the mobgap-lab sensor's).
sim::SimulationResult walk() {
  sim::SimulationOptions o;
  o.kind = io::RecordingKind::Free;
  o.steps = 40;
  o.seed = 5;
  o.mounting = signal::parseSensorToBody("+z,-y,+x");
  return sim::simulate(o);
}

}  // namespace

TEST(CliInspect, SidecarMountingIsReportedAsGiven) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path dir = scratch();
  io::writeRecording(walk().recording, dir / "walk");
  const CliRun r = runStepfis("inspect " + (dir / "walk.csv").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("mounting").at("source"), "sidecar");
  EXPECT_EQ(j.at("mounting").at("sensor_to_body"), "+z,-y,+x");
}

TEST(CliInspect, EstimatedMountingShowsBothForwardCues) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path dir = scratch();
  sim::SimulationResult s = walk();
  s.recording.info.sensorToBody.reset();
  io::writeRecording(s.recording, dir / "walk");
  const CliRun r = runStepfis("inspect " + (dir / "walk.csv").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto m = nlohmann::json::parse(r.out).at("mounting");
  EXPECT_EQ(m.at("source"), "estimated");
  EXPECT_EQ(m.at("nearest_axis_aligned"), "+z,-y,+x");
  // Body x (forward) is sensor +z in this mounting: the estimate and each cue point there.
  const auto forwardZ = [](const nlohmann::json& v) { return v.at(2).get<double>(); };
  EXPECT_GT(forwardZ(m.at("forward_in_sensor")), std::cos(5.0 * M_PI / 180.0));
  const auto& cues = m.at("forward_cues");
  for (const char* cue : {"accelerometer", "gyroscope"}) {
    const auto& v = cues.at(cue);
    const double norm = std::hypot(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>());
    EXPECT_NEAR(norm, 1.0, 1e-9) << cue;
    EXPECT_GT(forwardZ(v), std::cos(15.0 * M_PI / 180.0)) << cue;
  }
  const double apart = cues.at("apart_deg").get<double>();
  EXPECT_GE(apart, 0.0);
  EXPECT_LT(apart, 20.0);
  // The text form names the cues too.
  const CliRun text = runStepfis("inspect " + (dir / "walk.csv").string());
  ASSERT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("cues: accelerometer ["), std::string::npos) << text.out;
}

// The measured rate is 1 / the median time step, the one definition the chain
// uses: a 5 s gap in a 100 Hz walk does not pull it down (a mean over the
// whole recording would read 85.7 Hz), and the gap is a warning of its own.
TEST(CliInspect, MeasuredRateIgnoresAGapAndMatchesTheChain) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path dir = scratch();
  sim::SimulationResult s = walk();
  auto& samples = s.recording.samples;
  const std::size_t half = samples.size() / 2;
  for (std::size_t k = half; k < samples.size(); ++k) samples[k].t += 5.0;
  io::writeRecording(s.recording, dir / "gap");
  const CliRun r = runStepfis("inspect " + (dir / "gap.csv").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("measured_rate_hz").get<double>(), 100.0, 1e-6);
  bool gapWarned = false;
  for (const auto& w : j.at("warnings")) gapWarned = gapWarned || w.at("message").get<std::string>().find("gap of") != std::string::npos;
  EXPECT_TRUE(gapWarned) << r.out;
  const CliRun steps = runStepfis("steps " + (dir / "gap.csv").string() + " --json");
  ASSERT_EQ(steps.code, 0) << steps.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(steps.out).at("sample_rate_hz").get<double>(),
                   j.at("measured_rate_hz").get<double>());
}

// Given the .csv of a trial whose sidecar is broken, the error is the
// sidecar's own (what is wrong in which file), not "not a format stepfis
// recognises" from the vendor-format detection.
TEST(CliInspect, ABrokenSidecarIsNamedWhenTheCsvIsGiven) {
  if (!fs::exists(stepfisBinary())) GTEST_SKIP() << stepfisBinary() << " not built";
  const fs::path dir = scratch();
  io::writeRecording(walk().recording, dir / "walk");
  for (const char* broken : {"[1, 2]", "", "{\"format\": \"something-else/1\"}"}) {
    {
      std::ofstream(dir / "walk.json") << broken;
    }
    const CliRun r = runStepfis("inspect " + (dir / "walk.csv").string());
    EXPECT_NE(r.code, 0) << broken;
    EXPECT_NE(r.err.find("walk.json"), std::string::npos) << broken << ": " << r.err;
    EXPECT_EQ(r.err.find("not a format stepfis recognises"), std::string::npos) << broken << ": " << r.err;
  }
}
