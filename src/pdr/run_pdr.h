#pragma once
// The PDR over a recording: PdrTracker run over its samples, with the
// calibration, mounting and rate the subject layer resolves (the same as
// subject::processRecording uses), and the figures of the paper's Tables 6 and
// 7: step count, distance and its error, and the loop-closure (start-end)
// error of a closed course.

#include <optional>
#include <string>
#include <vector>

#include "io/recording.h"
#include "pdr/pdr_config.h"
#include "pdr/pdr_tracker.h"
#include "pdr/step_length.h"
#include "signal/signal_config.h"
#include "subject/resolve.h"
#include "subject/subject.h"

namespace stepfis::pdr {

struct PdrOptions {
  signal::SignalConfig signal;
  PdrConfig pdr;
  bool keepHeadingTrace = true;  // per-sample heading (bouts, plots): 24 bytes a sample
};

struct HeadingSample {
  double t = 0.0;
  double headingDeg = 0.0;
  bool isStatic = true;
};

struct PdrResult {
  std::vector<PdrStep> steps;
  std::vector<HeadingSample> headingTrace;  // when keepHeadingTrace; in the final frame
  std::string lengthModel;                  // StepLengthModel::description()
  double sampleRateHz = 0.0;
  signal::Mounting mounting;                // the mounting used and its source
  BiasSource biasSource = BiasSource::None;
  GyroBias bias;
  double initialHeadingDeg = 0.0;           // in the frame of the start of the walk
  double distanceM = 0.0;
  double endX = 0.0, endY = 0.0;            // m
  double headingChangeDeg = 0.0;            // last step's heading minus the initial heading (unwrapped: laps count)
  std::uint64_t saturatedSamples = 0;
  int saturatedSteps = 0;
  bool readerReportedGyroSaturation = false;
  // From the sidecar, when it says:
  std::optional<int> referenceStepCount;
  std::optional<double> referenceDistanceM;
  std::optional<double> distanceErrorM;      // estimated - reference
  std::optional<double> distanceErrorPercent;  // |error| / reference * 100
  bool closedLoop = false;
  std::optional<double> loopClosureM;        // |end - start| when closed_loop
  std::optional<double> loopClosurePercent;  // of the reference distance (else of the estimated)
  std::vector<std::string> warnings;         // the reader's, the mounting's, the chain's and the tracker's
};

// With a setup already resolved (subject::resolveRecording).
[[nodiscard]] PdrResult runPdr(const io::Recording& recording, subject::RecordingSetup setup, StepLengthModel model,
                               const PdrOptions& options = {});
// Resolves, then runs. Throws subject::SubjectError (too few samples, no rate).
[[nodiscard]] PdrResult runPdr(const io::Recording& recording, const subject::Subject& subject, StepLengthModel model,
                               const PdrOptions& options = {});

// Step lengths from the sidecar's true_steps, for checking heading apart from
// length: a detected step gets the true length of the ground each true step
// covers during it (true length times the overlap fraction of its interval).
// Throws std::invalid_argument when the recording has no true_steps.
[[nodiscard]] StepLengthModel trueStepLengths(const io::TrialInfo& info);

// A referenced walking bout: consecutive true_steps, each starting where the
// previous one ended.
struct BoutHeading {
  double tStart = 0.0, tEnd = 0.0;
  int trueSteps = 0;
  double trueDistanceM = 0.0;     // sum of the true step lengths (motion capture)
  int detectedSteps = 0;          // PDR steps whose middle lies in the bout
  double pdrDistanceM = 0.0;      // their summed lengths
  double headingChangeDeg = 0.0;  // mean heading over the last true step minus over the first (pelvic swing averaged)
  double endpointChangeDeg = 0.0; // heading at tEnd minus at tStart
  bool gyroSaturated = false;
};
// Needs result.headingTrace. Bouts split where one step's t_end differs from
// the next t_start by more than toleranceS.
[[nodiscard]] std::vector<BoutHeading> referencedBouts(const io::TrialInfo& info, const PdrResult& result,
                                                       double toleranceS = 1e-6);

// The track as CSV: t,x_m,y_m,heading_deg,step_length_cm,frequency_hz,strength_g,gyro_saturated
// (t = end of the step; the first row is the start at the origin).
[[nodiscard]] std::string trackCsv(const PdrResult& result);

}  // namespace stepfis::pdr
