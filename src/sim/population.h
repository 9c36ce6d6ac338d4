#pragma once
// Simulated people for population studies: each person is drawn from
// realistic ranges (height, leg length, mass, self-selected step length and
// cadence, gait variability, a small sensor tilt the mounting does not
// describe) and gets a protocol of walks: marker walks at the design lengths
// and cadences (as the demo subject's design walks) and self-paced free walks
// with turns. Deterministic: the same population seed and index give the same
// person and the same walks.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/simulate.h"

namespace stepfis::sim {

// Two populations kept apart: one to develop and fit on, one held out to
// report on. Their seeds never overlap (PopulationKind::seedBase).
enum class PopulationKind : unsigned char { Development, HeldOut };

// How the people walk (sim::GaitStyle per person). Pendulum: every person the
// plain inverted pendulum, the populations of sessions 6-9 (their figures).
// Fitted: each person's bounce cadence exponent and mid-stance jitter drawn
// from ranges fitted to mobgap-lab's real steps (docs/simulator.md, "Gait
// styles fitted to real steps"); bodies and walks are the same as Pendulum's.
enum class GaitModel : unsigned char { Pendulum, Fitted };

[[nodiscard]] const char* gaitModelName(GaitModel model) noexcept;
[[nodiscard]] std::optional<GaitModel> parseGaitModel(std::string_view name) noexcept;
inline constexpr const char* kGaitModelList = "pendulum, fitted";

struct Person {
  std::string id;
  SubjectBody body;
  double freeStepLengthM = 0.0;  // self-selected steady step length of free walking
  double freeCadenceHz = 0.0;
  double variability = 1.0;      // scales the simulator's step-to-step variability
  double tiltDeg = 0.0;          // sensor misalignment about body y not in sensor_to_body
  GaitStyle gait;                // the population's GaitModel decides it
  std::uint64_t seed = 0;        // first seed of this person's walks
};

struct PlannedWalk {
  std::string name;              // e.g. "marker-60cm-1.5hz", "free-loop"
  bool marker = false;
  double markerStepLengthCm = 0.0;  // marker walks
  double cadenceHz = 0.0;           // marker walks: the metronome
  SimulationOptions options;     // what to simulate
};

// The mounting every population walk is written with (the demo subject's:
// board flat on the back of the waist); the programs are given it.
inline constexpr const char* kPopulationMounting = "-z,+y,+x";

[[nodiscard]] std::uint64_t populationSeedBase(PopulationKind kind) noexcept;
[[nodiscard]] const char* populationName(PopulationKind kind) noexcept;

// Person `index` (0-based) of a population; the gait model changes only Person::gait.
[[nodiscard]] Person drawPerson(PopulationKind kind, int index, GaitModel gait = GaitModel::Pendulum);

// The person's marker walks: 20 steps at 30 / 60 / 90 cm and 1.0 / 1.5 / 2.0 /
// 2.5 Hz (90 cm at 2.5 Hz left out: past the walk-to-run transition).
[[nodiscard]] std::vector<PlannedWalk> markerWalks(const Person& person);
// Marker walks at a length between the design lengths: 20 steps at 1.5 and
// 2.0 Hz, seeded apart from every other walk of the person (the `index`-th
// such length: person.seed + 201 + 2 * index and the next).
[[nodiscard]] std::vector<PlannedWalk> intermediateMarkerWalks(const Person& person, double lengthCm, int index = 0);
// Self-paced free walks: twice round a loop of 40-80 m, and a path with left
// and right turns, at the person's free step length and cadence.
[[nodiscard]] std::vector<PlannedWalk> freeWalks(const Person& person);

}  // namespace stepfis::sim
