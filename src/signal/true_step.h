#pragma once
// A reference step (motion capture, a simulator): when it began and ended and
// how long it was. The sidecar's true_steps are these.

namespace stepfis::signal {

struct TrueStep {
  double tStart = 0.0;  // s
  double tEnd = 0.0;    // s
  double lengthCm = 0.0;
};

}  // namespace stepfis::signal
