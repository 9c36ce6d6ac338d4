#include "sim/simulate.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/calibration_motion.h"
#include "sim/course.h"
#include "sim/motion.h"
#include "sim/walker.h"

namespace stepfis::sim {

namespace {

// Independent random streams of one seed.
enum Stream : std::uint64_t { kGaitStream = 1, kWalkerStream = 2, kSensorStream = 3 };

// Rounds to `decimals` places so that the JSON shows the short decimal.
double round(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

nlohmann::json triadJson(const signal::TriadCalibration& c) {
  return {{"scale", c.scale}, {"bias", c.bias}, {"nonorthogonal_deg", c.nonorthogonalDeg}};
}

nlohmann::json sensorJson(const SensorErrorModel& m) {
  return {{"accel_errors", triadJson(m.errors.accel)},
          {"gyro_errors", triadJson(m.errors.gyro)},
          {"accel_noise_density_ug_per_rthz", m.accelNoiseDensityUgPerRtHz},
          {"gyro_noise_density_dps_per_rthz", m.gyroNoiseDensityDpsPerRtHz},
          {"gyro_bias_random_walk_dps_per_rts", m.gyroBiasRandomWalkDpsPerRtS},
          {"accel_lsb_g", m.accelLsbG},
          {"gyro_lsb_dps", m.gyroLsbDps},
          {"accel_range_g", m.accelRangeG},
          {"gyro_range_dps", m.gyroRangeDps},
          {"tilt_deg", m.tiltDeg}};
}

void checkOptions(const SimulationOptions& o) {
  if (!(o.rateHz >= 20.0 && o.rateHz <= 2000.0)) throw std::invalid_argument("--rate must be within 20..2000 Hz");
  if (!(o.body.heightCm >= 100.0 && o.body.heightCm <= 230.0)) throw std::invalid_argument("--height-cm must be within 100..230");
  if (!(o.body.massKg >= 20.0 && o.body.massKg <= 250.0)) throw std::invalid_argument("--mass-kg must be within 20..250");
  if (o.body.legLengthM != 0.0 && !(o.body.legLengthM >= 0.4 && o.body.legLengthM <= 1.3))
    throw std::invalid_argument("--leg-length-cm must be within 40..130");
  if (!(o.standingS >= 0.5 && o.standingS <= 600.0)) throw std::invalid_argument("--standing-s must be within 0.5..600");
  if (!(o.variability >= 0.0 && o.variability <= 5.0)) throw std::invalid_argument("--variability must be within 0..5");
  if (!(o.staticDurationS >= 1.0 && o.staticDurationS <= 7200.0))
    throw std::invalid_argument("--duration-s must be within 1..7200");
  if (!(o.gait.bounceCadenceExponent >= -1.0 && o.gait.bounceCadenceExponent <= 3.0))
    throw std::invalid_argument("--bounce-cadence-exponent must be within -1..3");
  if (!(o.gait.midStanceJitter >= 0.0 && o.gait.midStanceJitter <= 0.2))
    throw std::invalid_argument("--mid-stance-jitter must be within 0..0.2");
  if (!(o.gait.freeStepTimeCv >= 0.0 && o.gait.freeStepTimeCv <= 0.3))
    throw std::invalid_argument("--free-step-time-cv must be within 0..0.3");
  if (o.subject.empty()) throw std::invalid_argument("--subject must not be empty");
}

io::TrialInfo baseInfo(const SimulationOptions& o) {
  io::TrialInfo info;
  info.subject = o.subject;
  info.kind = o.kind;
  info.sampleRateHz = o.rateHz;
  info.subjectHeightCm = o.body.heightCm;
  info.subjectMassKg = o.body.massKg;
  info.source = "stepfis simulator v" + std::to_string(kSimulatorVersion) + ", seed " + std::to_string(o.seed);
  info.notes = o.notes;
  info.raw = nlohmann::json::object();
  return info;
}

std::size_t sampleCount(double durationS, double rateHz) {
  return static_cast<std::size_t>(std::floor(durationS * rateHz + 1e-9)) + 1;
}

// The sensor model with the mounting the options name.
SensorErrorModel mountedSensor(const SimulationOptions& o) {
  SensorErrorModel sensor = o.sensor;
  sensor.sensorToBody = o.mounting;
  return sensor;
}

SimulationResult finish(const std::vector<signal::ImuSample>& body, const SensorErrorModel& sensor, io::TrialInfo info,
                        const SimulationOptions& o) {
  Random noise(o.seed, kSensorStream);
  SensorOutput out = applySensorModel(body, sensor, o.rateHz, noise);
  SimulationResult r;
  r.saturatedSamples = out.saturatedSamples;
  info.raw["simulator"]["saturated_samples"] = out.saturatedSamples;
  r.recording.info = std::move(info);
  r.recording.samples = std::move(out.samples);
  return r;
}

SimulationResult simulateWalk(const SimulationOptions& o) {
  const bool marker = o.kind == io::RecordingKind::Marker;
  const Course course = Course::parse(o.course, o.laps, o.turnRadiusM);
  GaitSpec spec;
  const double lengthCm = o.stepLengthCm.value_or(marker ? 60.0 : 100.0 * naturalStepLengthM(o.body));
  spec.stepLengthM = lengthCm / 100.0;
  spec.cadenceHz = o.cadenceHz.value_or(naturalCadenceHz(o.body, spec.stepLengthM));
  spec.steps = o.steps;
  // Floor markers hold the length; free walking varies more.
  spec.lengthCv = (marker ? 0.02 : 0.03) * o.variability;
  spec.timeCv = (marker ? 0.015 : 0.025) * o.variability;
  if (!marker && o.gait.freeStepTimeCv > 0.0) spec.timeCv = o.gait.freeStepTimeCv;
  spec.amplitudeCv = 0.08 * o.variability;
  spec.startTimeS = o.standingS;
  spec.style = o.gait;  // a gait style, not scaled by the variability
  Random gaitRng(o.seed, kGaitStream);
  GaitPlan plan = planGait(spec, o.body, course, gaitRng);
  Random walkerRng(o.seed, kWalkerStream);
  const Walker walker(plan, course, o.body, WalkerOptions{}, walkerRng);

  const double duration = plan.walkEnd() + o.standingS;
  const auto body = sampleMotion([&](double t) { return walker.poseAt(t); }, o.rateHz, sampleCount(duration, o.rateHz));

  io::TrialInfo info = baseInfo(o);
  info.sensorToBody = o.mounting;
  if (marker) info.markerStepLengthCm = lengthCm;
  // cadence_hz means an imposed cadence (a metronome); the one the simulated
  // subject picks is in simulator.cadence_hz.
  if (o.cadenceHz) info.cadenceHz = round(spec.cadenceHz, 3);
  info.referenceStepCount = static_cast<int>(plan.steps.size());
  info.referenceDistanceM = round(plan.distanceM, 4);
  info.closedLoop = course.closed();
  info.walkWindowS = std::array<double, 2>{plan.walkStart(), plan.walkEnd()};
  for (const auto& st : plan.steps) info.trueSteps.push_back({st.tStart, st.tEnd, round(st.lengthM * 100.0, 2)});
  info.trueStepsComplete = true;
  const CoursePose end = course.at(plan.distanceM);
  auto& sim = info.raw["simulator"];
  sim["version"] = kSimulatorVersion;
  sim["seed"] = o.seed;
  sim["course"] = course.description();
  sim["step_length_cm"] = lengthCm;
  sim["cadence_hz"] = round(spec.cadenceHz, 3);
  sim["cadence_imposed"] = o.cadenceHz.has_value();
  sim["leg_length_cm"] = round(o.body.legM() * 100.0, 1);
  sim["variability"] = o.variability;
  if (!o.gait.isPendulum())  // absent for the pendulum: older recordings and the demo subject stay as they were
    sim["gait_style"] = {{"bounce_cadence_exponent", o.gait.bounceCadenceExponent},
                         {"mid_stance_jitter", o.gait.midStanceJitter},
                         {"free_step_time_cv", o.gait.freeStepTimeCv}};
  sim["end_position_m"] = {round(end.x, 4), round(end.y, 4)};
  const SensorErrorModel sensor = mountedSensor(o);
  sim["sensor"] = sensorJson(sensor);
  return finish(body, sensor, std::move(info), o);
}

SimulationResult simulateStatic(const SimulationOptions& o) {
  // Quiet standing: the walker with no steps would be degenerate, so the
  // postural sway is written out here (a few millimetres, a fraction of a degree).
  Random rng(o.seed, kWalkerStream);
  double phase[5], freq[5];
  for (int i = 0; i < 5; ++i) {
    phase[i] = rng.uniform(0.0, 2.0 * std::numbers::pi);
    freq[i] = rng.uniform(0.15, 0.6);
  }
  const double leg = o.body.legM();
  const Motion motion = [&](double t) {
    auto wave = [&](int i) { return std::sin(2.0 * std::numbers::pi * freq[i] * t + phase[i]); };
    constexpr double deg = std::numbers::pi / 180.0;
    Pose p;
    p.position = Eigen::Vector3d(0.002 * wave(0), 0.002 * wave(1), leg);
    p.attitude = attitudeZyx(0.1 * deg * wave(2), 0.15 * deg * wave(3), 0.15 * deg * wave(4));
    return p;
  };
  const auto body = sampleMotion(motion, o.rateHz, sampleCount(o.staticDurationS, o.rateHz));
  io::TrialInfo info = baseInfo(o);
  info.sensorToBody = o.mounting;
  info.referenceStepCount = 0;
  info.referenceDistanceM = 0.0;
  info.trueStepsComplete = true;
  auto& sim = info.raw["simulator"];
  sim["version"] = kSimulatorVersion;
  sim["seed"] = o.seed;
  const SensorErrorModel sensor = mountedSensor(o);
  sim["sensor"] = sensorJson(sensor);
  return finish(body, sensor, std::move(info), o);
}

SimulationResult simulateCalibration(const SimulationOptions& o) {
  const bool gyro = o.kind == io::RecordingKind::GyroCalibration;
  if (gyro && !(o.turntableRateDps > 0.0 && o.turntableRateDps <= 2000.0))
    throw std::invalid_argument("--turntable-rate-dps must be within 0..2000");
  const CalibrationTiming timing;
  const CalibrationMotion motion = gyro ? CalibrationMotion::gyroscopeRotations(timing, o.turntableRateDps)
                                        : CalibrationMotion::accelerometerPoses(timing);
  const auto body = sampleMotion([&](double t) { return motion.poseAt(t); }, o.rateHz,
                                 sampleCount(motion.durationS(), o.rateHz));
  // The module alone: its own axes are the frame, no mounting, no tilt.
  SensorErrorModel sensor = o.sensor;
  sensor.sensorToBody = signal::Rotation::identity();
  sensor.tiltDeg = 0.0;
  io::TrialInfo info = baseInfo(o);
  info.subjectHeightCm.reset();
  info.subjectMassKg.reset();
  if (gyro) info.turntableRateDps = o.turntableRateDps;
  auto& sim = info.raw["simulator"];
  sim["version"] = kSimulatorVersion;
  sim["seed"] = o.seed;
  sim["sensor"] = sensorJson(sensor);
  nlohmann::json windows = nlohmann::json::array();
  for (const auto& w : motion.windows()) {
    nlohmann::json jw = {{"t_start", w.tStart},
                         {"t_end", w.tEnd},
                         {gyro ? "axis_sensor" : "up_sensor",
                          {round(w.direction.x(), 6), round(w.direction.y(), 6), round(w.direction.z(), 6)}}};
    if (gyro) jw["rate_dps"] = w.rateDps;
    windows.push_back(jw);
  }
  sim[gyro ? "rotations" : "poses"] = windows;
  return finish(body, sensor, std::move(info), o);
}

}  // namespace

SimulationResult simulate(const SimulationOptions& o) {
  checkOptions(o);
  if (io::isWalk(o.kind)) return simulateWalk(o);
  if (o.kind == io::RecordingKind::Static) return simulateStatic(o);
  return simulateCalibration(o);
}

}  // namespace stepfis::sim
