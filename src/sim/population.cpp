#include "sim/population.h"

#include <cmath>
#include <cstdio>

#include "sim/random.h"

namespace stepfis::sim {

namespace {

// Random streams of a person's draw (separate from the walks' own seeds); the
// gait style has its own, so that the gait model leaves the rest of the person alone.
constexpr std::uint64_t kPersonStream = 11;
constexpr std::uint64_t kGaitStyleStream = 12;

// Ranges of the fitted gait model (docs/simulator.md, "Gait styles fitted to
// real steps"): each held-out fold of mobgap-lab's three people (steps of
// 30 cm and more) chose on the other two an exponent of 1.0-1.125, a jitter
// of 0.08-0.12 and a free step-time cv of 0.075-0.10; the ranges are those
// choices widened by one grid step each way. One range for everyone: three
// people cannot tell one person's gait from another's.
constexpr double kBounceExponentRange[] = {0.875, 1.25};
constexpr double kMidStanceJitterRange[] = {0.06, 0.14};
constexpr double kFreeStepTimeCvRange[] = {0.05, 0.125};

GaitStyle drawGaitStyle(GaitModel model, std::uint64_t seed) {
  GaitStyle style;
  if (model == GaitModel::Pendulum) return style;
  Random rng(seed, kGaitStyleStream);
  style.bounceCadenceExponent = rng.uniform(kBounceExponentRange[0], kBounceExponentRange[1]);
  style.midStanceJitter = rng.uniform(kMidStanceJitterRange[0], kMidStanceJitterRange[1]);
  style.freeStepTimeCv = rng.uniform(kFreeStepTimeCvRange[0], kFreeStepTimeCvRange[1]);
  return style;
}

std::string format(const char* fmt, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

SimulationOptions walkOptions(const Person& p, std::uint64_t seed) {
  SimulationOptions o;
  o.subject = p.id;
  o.body = p.body;
  o.seed = seed;
  o.variability = p.variability;
  o.gait = p.gait;
  o.mounting = signal::parseSensorToBody(kPopulationMounting);
  o.sensor.tiltDeg = p.tiltDeg;
  return o;
}

}  // namespace

std::uint64_t populationSeedBase(PopulationKind kind) noexcept {
  return kind == PopulationKind::Development ? 1'000'000u : 9'000'000u;
}

const char* populationName(PopulationKind kind) noexcept {
  return kind == PopulationKind::Development ? "development" : "held-out";
}

const char* gaitModelName(GaitModel model) noexcept { return model == GaitModel::Pendulum ? "pendulum" : "fitted"; }

std::optional<GaitModel> parseGaitModel(std::string_view name) noexcept {
  for (GaitModel m : {GaitModel::Pendulum, GaitModel::Fitted})
    if (name == gaitModelName(m)) return m;
  return std::nullopt;
}

Person drawPerson(PopulationKind kind, int index, GaitModel gait) {
  const std::uint64_t seed = populationSeedBase(kind) + 1000u * static_cast<std::uint64_t>(index);
  Random rng(seed, kPersonStream);
  Person p;
  p.id = std::string(kind == PopulationKind::Development ? "dev-" : "held-") + std::to_string(index + 1);
  p.seed = seed;
  // Adults: height 150-195 cm; the waist sensor at 0.56-0.64 of it (mobgap-lab:
  // 0.58-0.62); BMI 19-30.
  p.body.heightCm = rng.uniform(150.0, 195.0);
  p.body.legLengthM = 0.01 * p.body.heightCm * rng.uniform(0.56, 0.64);
  const double heightM = 0.01 * p.body.heightCm;
  p.body.massKg = rng.uniform(19.0, 30.0) * heightM * heightM;
  // Self-selected free walking: 0.80-1.10 of the natural step length for the
  // height, at the natural cadence for that length +-6 %.
  p.freeStepLengthM = naturalStepLengthM(p.body) * rng.uniform(0.80, 1.10);
  p.freeCadenceHz = naturalCadenceHz(p.body, p.freeStepLengthM) * rng.uniform(0.94, 1.06);
  p.variability = rng.uniform(0.7, 1.4);
  p.tiltDeg = rng.uniform(-5.0, 5.0);
  p.gait = drawGaitStyle(gait, seed);
  return p;
}

namespace {

// One 20-step walk on markers `lengthCm` apart to a metronome at `cadenceHz`.
PlannedWalk markerWalk(const Person& person, double lengthCm, double cadenceHz, std::uint64_t seed) {
  PlannedWalk w;
  w.name = format("marker-%gcm-%.1fhz", lengthCm, cadenceHz);
  w.marker = true;
  w.markerStepLengthCm = lengthCm;
  w.cadenceHz = cadenceHz;
  w.options = walkOptions(person, seed);
  w.options.kind = io::RecordingKind::Marker;
  w.options.stepLengthCm = lengthCm;
  w.options.cadenceHz = cadenceHz;
  w.options.steps = 20;
  return w;
}

}  // namespace

std::vector<PlannedWalk> markerWalks(const Person& person) {
  std::vector<PlannedWalk> out;
  std::uint64_t seed = person.seed + 1;
  for (double len : {30.0, 60.0, 90.0})
    for (double f : {1.0, 1.5, 2.0, 2.5}) {
      if (len == 90.0 && f == 2.5) continue;
      out.push_back(markerWalk(person, len, f, seed++));
    }
  return out;
}

std::vector<PlannedWalk> intermediateMarkerWalks(const Person& person, double lengthCm, int index) {
  std::vector<PlannedWalk> out;
  std::uint64_t seed = person.seed + 201 + 2 * static_cast<std::uint64_t>(index);
  for (double f : {1.5, 2.0}) out.push_back(markerWalk(person, lengthCm, f, seed++));
  return out;
}

std::vector<PlannedWalk> freeWalks(const Person& person) {
  std::vector<PlannedWalk> out;
  Random rng(person.seed + 500, kPersonStream);
  const auto free = [&](std::string name, std::string course, int laps, std::uint64_t seed) {
    PlannedWalk w;
    w.name = std::move(name);
    w.options = walkOptions(person, seed);
    w.options.kind = io::RecordingKind::Free;
    w.options.course = std::move(course);
    w.options.laps = laps;
    w.options.stepLengthCm = 100.0 * person.freeStepLengthM;
    w.options.cadenceHz = person.freeCadenceHz;
    out.push_back(std::move(w));
  };
  free("free-loop", format("loop:%.3f", rng.uniform(40.0, 80.0), 0.0), 2, person.seed + 101);
  const double a = rng.uniform(8.0, 20.0), b = rng.uniform(4.0, 12.0);
  free("free-turns", "path:" + format("%.1f,L90,%.1f", a, b) + format(",R90,%.1f,L180,%.1f", a, a + b), 1,
       person.seed + 102);
  return out;
}

}  // namespace stepfis::sim
