#pragma once
// The path a simulated recording really walked, for drawing beside the PDR
// track. The simulator writes its course ("loop:58.255 x2", "path:10,L90,5",
// "straight") into the sidecar's `simulator` object and every true step's
// length into `true_steps`; the course laid out again (sim::Course) and
// walked for the sum of the true step lengths is the true path. Course frame:
// origin at the start, x along the initial direction of travel, y to its
// left; the PDR track's frame is the same up to the error of its initial
// heading (the mean of the first steps).
// Qt-free.

#include <optional>
#include <string>
#include <vector>

#include "io/recording.h"

namespace stepfis::ui {

struct TruePathPoint {
  double x = 0.0, y = 0.0;  // m
};

struct TruePath {
  std::vector<TruePathPoint> points;    // along the course every `spacingM`, end included
  std::vector<TruePathPoint> stepEnds;  // where each true step ends
  double lengthM = 0.0;                 // sum of the true step lengths
  std::string course;                   // the simulator's description
  double turnRadiusM = 0.75;
  bool turnRadiusAssumed = true;  // the sidecar did not say (the simulator's default)
};

// nullopt when the recording is not simulated (no `simulator.course`) or has
// no true_steps. Throws std::invalid_argument when the course cannot be parsed.
[[nodiscard]] std::optional<TruePath> simulatedTruePath(const io::TrialInfo& info, double spacingM = 0.2);

}  // namespace stepfis::ui
