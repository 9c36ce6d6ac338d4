#pragma once
// The simulator's front door: a trial description in, a stepfis-trial/1
// recording out (samples in sensor axes, sidecar with the whole truth).
// Deterministic: the same options and seed give the same recording.

#include <cstdint>
#include <optional>
#include <string>

#include "io/recording.h"
#include "sim/gait_plan.h"
#include "sim/sensor_model.h"

namespace stepfis::sim {

inline constexpr int kSimulatorVersion = 1;

struct SimulationOptions {
  io::RecordingKind kind = io::RecordingKind::Marker;
  std::string subject = "sim";
  SubjectBody body;
  std::optional<double> stepLengthCm;  // default: marker 60, free 0.41 x height
  std::optional<double> cadenceHz;     // default: the natural cadence for the step length
  int steps = 20;                      // straight courses
  std::string course = "straight";     // straight | loop:PERIMETER_M | path:SPEC
  int laps = 1;
  double turnRadiusM = 0.75;
  std::uint64_t seed = 1;
  double rateHz = 100.0;
  double standingS = 3.0;         // quiet standing before and after a walk
  double staticDurationS = 60.0;  // kind static
  double variability = 1.0;       // scales the step-to-step variability (0: none) but not gait.midStanceJitter
  GaitStyle gait;                 // default: the plain pendulum
  SensorErrorModel sensor;        // errors default to identity; see SensorErrorModel::paperModuleErrors()
  signal::Rotation mounting;  // sensor_to_body written to the sidecar (walks and static); identity: "+x,+y,+z"
  double turntableRateDps = 300.0;
  std::string notes;
};

struct SimulationResult {
  io::Recording recording;           // csvPath/jsonPath empty: the caller writes it
  std::size_t saturatedSamples = 0;
};

// Throws std::invalid_argument for options that make no sense (naming the option).
[[nodiscard]] SimulationResult simulate(const SimulationOptions& options);

}  // namespace stepfis::sim
