// stepfis simulate: writes a simulated recording (docs/simulator.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "signal/mounting.h"
#include "io/recording_writer.h"
#include "io/atomic_file.h"
#include "io/subject_profile.h"
#include "sim/simulate.h"

namespace stepfis::cli {

namespace {

constexpr const char* kHelp = R"(usage: stepfis simulate --out STEM [options]

Simulates a waist-worn IMU (back of the waist) and writes STEM.csv + STEM.json
(stepfis-trial/1) with the whole truth in the sidecar: true_steps,
reference_step_count, reference_distance_m, walk_window_s, closed_loop...
Deterministic: the same options and --seed give the same files.

trial:
  --out STEM                 where to write (STEM.csv, STEM.json); required
  --kind KIND                marker | free | static | accel-calibration |
                             gyro-calibration                 (default marker)
  --subject ID               subject id in the sidecar        (default sim)
  --step-length-cm L         steady step length    (default: marker 60,
                             free 0.41 x height)
  --cadence-hz F             steady steps per second (default: the natural
                             cadence for L: 1.8 Hz sqrt(170/H) (L/0.41H)^0.3)
  --steps N                  steps on a straight course        (default 20)
  --course C                 straight | loop:PERIMETER_M | path:SPEC, SPEC =
                             metres and turns, e.g. path:10,L90,5,R90,10
                                                            (default straight)
  --laps N                   times round a loop: or path: course (default 1)
  --turn-radius-m R          radius of the turns              (default 0.75)
  --standing-s S             quiet standing before and after    (default 3)
  --duration-s S             length of a static trial          (default 60)
  --variability X            scales step-to-step variability (0: none)
                                                                (default 1)
  --turntable-rate-dps R     gyro-calibration rotation rate    (default 300)
  --seed S                   random seed (unsigned integer)      (default 1)
  --notes TEXT               free text for the sidecar

subject:
  --height-cm H              (default 170)
  --mass-kg M                (default 65)
  --leg-length-cm L          pendulum length: sensor height (default 0.6 x height)
  --bounce-cadence-exponent E  at a fixed step length the pelvis drop scales
                             as (f / natural cadence)^-E; 0: the pendulum's
                             drop at every cadence                (default 0)
  --mid-stance-jitter S      sd of mid-stance's place in a step, fraction of
                             the step from halfway, 0..0.2        (default 0)
  --free-step-time-cv C      step-time cv of a free walk, 0..0.3; 0: 0.025 x
                             variability (marker walks keep theirs) (default 0)

sensor:
  --rate HZ                  sample rate                       (default 100)
  --mounting AXES            sensor_to_body: the sensor axes giving body x, y,
                             z, e.g. +z,-y,+x; the samples are written in
                             sensor axes                   (default +x,+y,+z)
  --tilt-deg D               extra misalignment about body y, not described
                             by --mounting                       (default 0)
  --module-errors E          paper | none: the module's K, T, b (Eq. 1-3);
                             paper = Tables 2 and 3          (default paper)
  --accel-noise UG           accel noise density, ug/sqrt(Hz)  (default 45)
  --gyro-noise DPS           gyro noise density, deg/s/sqrt(Hz) (default 0.03)
  --gyro-drift DPS           gyro bias random walk, deg/s/sqrt(s)
                                                            (default 0.001)
  --accel-lsb G              accel quantisation step, g, 0: none
                                                            (default 0.001)
  --gyro-lsb DPS             gyro quantisation step, deg/s (default 0.00875)
  --ideal                    no errors, noise, drift, quantisation or
                             saturation (overrides the sensor options)

profile:
  --profile PATH             also add the trial to this subject profile
                             (created with --subject, height, mass when
                             missing; the trial is stored relative to it)
  --profile-model PATH       model file for a newly created profile,
                             relative to the profile's folder

examples:
  stepfis simulate --out /tmp/m60 --step-length-cm 60 --cadence-hz 1.5
  stepfis simulate --out /tmp/free --kind free --course loop:58.255 --laps 2
  stepfis simulate --out /tmp/acal --kind accel-calibration --seed 7
)";

double positiveNumber(const Args& a, const std::string& name, double fallback) {
  const auto v = a.optionalNumber(name);
  if (!v) return fallback;
  if (!std::isfinite(*v) || *v < 0.0) throw UsageError("--" + name + " must be a non-negative number");
  return *v;
}

int integerOption(const Args& a, const std::string& name, int fallback, int lo, int hi) {
  const auto v = a.optionalInteger(name);
  if (!v) return fallback;
  if (*v < lo || *v > hi) throw UsageError("--" + name + " must be within " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(*v);
}

std::uint64_t seedOption(const Args& a) {
  const auto text = a.get("seed");
  if (!text) return 1;
  if (text->empty() || text->find_first_not_of("0123456789") != std::string::npos)
    throw UsageError("--seed: '" + *text + "' is not an unsigned integer");
  try {
    return std::stoull(*text);
  } catch (const std::exception&) {
    throw UsageError("--seed: '" + *text + "' is too large");
  }
}

// The profile with the trial added (read, and checked to be the trial's
// subject, before anything is written).
io::SubjectProfile profileWithTrial(const std::filesystem::path& profilePath, const std::filesystem::path& stem,
                                    const sim::SimulationOptions& o, const std::optional<std::string>& model) {
  io::SubjectProfile profile;
  if (std::filesystem::exists(profilePath)) {
    profile = io::loadProfile(profilePath);
    if (profile.id != o.subject)
      throw std::runtime_error(profilePath.string() + ": profile is for subject '" + profile.id + "', the trial for '" +
                               o.subject + "'; nothing was written");
  } else {
    profile.id = o.subject;
    profile.heightCm = o.body.heightCm;
    profile.massKg = o.body.massKg;
    if (o.body.legLengthM > 0.0) profile.legLengthCm = o.body.legLengthM * 100.0;
    profile.sampleRateHz = o.rateHz;
    if (model) profile.model = *model;
  }
  const auto folder = std::filesystem::absolute(profilePath).parent_path();
  const std::string rel = std::filesystem::absolute(stem).lexically_normal().lexically_relative(folder).generic_string();
  bool present = false;
  for (const auto& t : profile.trials) present = present || t == rel;
  if (!present) profile.trials.push_back(rel);
  return profile;
}

}  // namespace

namespace {

// The options are read in this order: the first bad one is the one reported.
void readTrialOptions(const Args& a, sim::SimulationOptions& o) {
  const std::string kindText = a.get("kind").value_or("marker");
  const std::optional<io::RecordingKind> kind = io::parseRecordingKind(kindText);
  if (!kind) throw UsageError("--kind '" + kindText + "' is not one of " + std::string(io::recordingKindList()));
  o.kind = *kind;
  o.subject = a.get("subject").value_or("sim");
  o.stepLengthCm = a.optionalNumber("step-length-cm");
  o.cadenceHz = a.optionalNumber("cadence-hz");
  o.steps = integerOption(a, "steps", 20, 4, 100000);
  o.course = a.get("course").value_or("straight");
  o.laps = integerOption(a, "laps", 1, 1, 1000);
  o.turnRadiusM = positiveNumber(a, "turn-radius-m", 0.75);
  o.standingS = positiveNumber(a, "standing-s", 3.0);
  o.staticDurationS = positiveNumber(a, "duration-s", 60.0);
  o.variability = positiveNumber(a, "variability", 1.0);
  o.turntableRateDps = positiveNumber(a, "turntable-rate-dps", 300.0);
  o.seed = seedOption(a);
  o.notes = a.get("notes").value_or("");
}

void readBodyAndMounting(const Args& a, sim::SimulationOptions& o) {
  o.body.heightCm = positiveNumber(a, "height-cm", 170.0);
  o.body.massKg = positiveNumber(a, "mass-kg", 65.0);
  o.body.legLengthM = positiveNumber(a, "leg-length-cm", 0.0) / 100.0;
  if (const auto e = a.optionalNumber("bounce-cadence-exponent")) {
    if (!std::isfinite(*e)) throw UsageError("--bounce-cadence-exponent must be finite");
    o.gait.bounceCadenceExponent = *e;
  }
  o.gait.midStanceJitter = positiveNumber(a, "mid-stance-jitter", 0.0);
  o.gait.freeStepTimeCv = positiveNumber(a, "free-step-time-cv", 0.0);
  o.rateHz = positiveNumber(a, "rate", 100.0);
  if (auto m = a.get("mounting")) {
    try {
      o.mounting = signal::parseSensorToBody(*m);
    } catch (const signal::MountingError& e) {
      throw UsageError(std::string("--mounting: ") + e.what());
    }
  }
  if (o.stepLengthCm && !std::isfinite(*o.stepLengthCm)) throw UsageError("--step-length-cm must be finite");
  if (o.cadenceHz && !std::isfinite(*o.cadenceHz)) throw UsageError("--cadence-hz must be finite");
}

void readSensorOptions(const Args& a, sim::SimulationOptions& o) {
  const std::string errors = a.get("module-errors").value_or("paper");
  if (errors != "paper" && errors != "none") throw UsageError("--module-errors must be paper or none");
  if (a.flag("ideal")) {
    o.sensor = sim::SensorErrorModel::ideal();
  } else {
    if (errors == "paper") o.sensor.errors = sim::SensorErrorModel::paperModuleErrors();
    o.sensor.accelNoiseDensityUgPerRtHz = positiveNumber(a, "accel-noise", 45.0);
    o.sensor.gyroNoiseDensityDpsPerRtHz = positiveNumber(a, "gyro-noise", 0.03);
    o.sensor.gyroBiasRandomWalkDpsPerRtS = positiveNumber(a, "gyro-drift", 0.001);
    o.sensor.accelLsbG = positiveNumber(a, "accel-lsb", 0.001);
    o.sensor.gyroLsbDps = positiveNumber(a, "gyro-lsb", 0.00875);
  }
  const auto tilt = a.optionalNumber("tilt-deg");
  if (tilt && (!std::isfinite(*tilt) || std::abs(*tilt) > 45.0)) throw UsageError("--tilt-deg must be within -45..45");
  o.sensor.tiltDeg = tilt.value_or(0.0);
}

void printWritten(const std::filesystem::path& stem, const sim::SimulationResult& result, const sim::SimulationOptions& o) {
  const auto& info = result.recording.info;
  std::printf("wrote %s.csv, %s.json: %s, %zu samples at %g Hz", stem.string().c_str(), stem.string().c_str(),
              std::string(io::recordingKindName(info.kind)).c_str(), result.recording.samples.size(), o.rateHz);
  if (info.referenceStepCount && *info.referenceStepCount > 0)
    std::printf(", %d steps, %.2f m", *info.referenceStepCount, info.referenceDistanceM.value_or(0.0));
  std::printf("\n");
  if (result.saturatedSamples > 0)
    std::printf("note: %zu samples saturated (+-%g g, +-%g deg/s)\n", result.saturatedSamples, o.sensor.accelRangeG,
                o.sensor.gyroRangeDps);
}

}  // namespace

int cmdSimulate(const std::vector<std::string>& argv) {
  const Args a(argv,
               {"out", "kind", "subject", "step-length-cm", "cadence-hz", "steps", "course", "laps", "turn-radius-m",
                "standing-s", "duration-s", "variability", "turntable-rate-dps", "seed", "notes", "height-cm", "mass-kg",
                "leg-length-cm", "bounce-cadence-exponent", "mid-stance-jitter", "free-step-time-cv", "rate", "mounting", "tilt-deg", "module-errors", "accel-noise", "gyro-noise",
                "gyro-drift", "accel-lsb", "gyro-lsb", "profile", "profile-model"},
               {"ideal"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  a.expectPositionals({});
  const std::filesystem::path stem = a.require("out");

  sim::SimulationOptions o;
  readTrialOptions(a, o);
  readBodyAndMounting(a, o);
  readSensorOptions(a, o);

  sim::SimulationResult result;
  try {
    result = sim::simulate(o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // The recording and the profile it joins: both written or neither.
  io::OutputBatch outputs;
  io::addRecording(outputs, result.recording, stem);
  const auto profilePath = a.get("profile");
  if (profilePath) {
    const io::SubjectProfile profile = profileWithTrial(*profilePath, stem, o, a.get("profile-model"));
    outputs.add(*profilePath, io::profileText(profile, *profilePath));
  }
  outputs.commit();
  printWritten(stem, result, o);
  if (profilePath) std::printf("added the trial to %s\n", profilePath->c_str());
  return 0;
}

}  // namespace stepfis::cli
