#pragma once
// Validating the chain on recordings with references: steps detected against
// the sidecar's reference (count, walk window, per-step truth or foot
// mid-swing times), the mounting against a known one, the distance against a
// reference distance or true step lengths. What `stepfis evaluate` prints and
// what the real-data tests assert. No file I/O here: the caller reads.

#include <optional>
#include <string>
#include <vector>

#include "fis/evaluator.h"
#include "io/recording.h"
#include "signal/mounting.h"
#include "signal/sensor_calibration.h"
#include "signal/signal_config.h"
#include "signal/step_features.h"
#include "subject/subject.h"

namespace stepfis::evaluate {

using MountingSource = signal::MountingSource;  // option, sidecar, profile, estimated

struct EvaluateOptions {
  subject::Subject subject;  // calibration and mounting by the subject layer's rules (--sensor-to-body, profile)
  // Ignore the sidecar's sensor_to_body and estimate the mounting, so that
  // the estimate can be scored against it.
  bool estimateMounting = false;
  signal::SignalConfig config;
};

// The reference steps a detection can be matched to: true_steps, or one event
// per foot mid-swing (both feet, in time order) owning the time from halfway
// to the previous event to halfway to the next. A detection matches the
// reference step containing its closing valley, one-to-one, in time order
// (signal/step_matching.h); for mid-swing events the tolerance is thus half
// the local step time either side of the event.
enum class ReferenceKind { None, TrueSteps, FootMidswing };
[[nodiscard]] const char* toString(ReferenceKind k) noexcept;  // "none", "true_steps", "foot_midswing"

struct StepEvaluation {
  std::optional<int> reference;         // reference_step_count
  int detected = 0;                     // every detected step
  std::optional<int> detectedInWindow;  // closing valley inside walk_window_s
  ReferenceKind matchedAgainst = ReferenceKind::None;
  int referenceSteps = 0;               // true steps or mid-swing events
  int matched = 0;                      // reference steps matched by a detection
  int detectedInReferenced = 0;         // detections inside referenced bouts (over-counting shows here)
};

struct MountingEvaluation {
  MountingSource source = MountingSource::Sidecar;
  std::string sensorToBody;            // the nearest axis-aligned text of the mounting used
  std::optional<double> confidence;    // when estimated
  std::optional<double> errorDeg;      // angle to the known mounting
  std::optional<double> forwardErrorDeg;  // 3-D angle between the forward axes (a sensor's real tilt counts)
  // Heading error: the angle between the forward axes in the horizontal plane
  // (about the mounting's up): what decides where a step goes; a tilt of the
  // sensor on the body that the known mounting does not spell is not counted.
  std::optional<double> headingErrorDeg;
  std::string truth;                   // where the known mounting came from ("sensor_to_body", "true_sensor_to_body")
};

struct DistanceEvaluation {
  std::optional<double> referenceM;  // reference_distance_m, else the sum of complete true_steps
  std::string referenceSource;       // "reference_distance_m" or "true_steps"
  std::optional<double> estimatedM;  // fuzzy lengths of the steps inside the walk window (all without one)
  [[nodiscard]] std::optional<double> errorPercent() const;
};

struct RecordingEvaluation {
  std::string name;     // the stem
  std::string folder;   // the CSV's parent folder name
  std::string subject;
  bool treadmill = false;
  double sampleRateHz = 0.0;
  StepEvaluation steps;
  MountingEvaluation mounting;
  DistanceEvaluation distance;
  std::vector<std::string> warnings;
};

// The known mounting of a recording, when it has one: the sidecar's
// `true_sensor_to_body` (a re-mounted copy: 9 numbers, row-major, body =
// R sensor) else its `sensor_to_body`. Throws io::IoError or
// signal::MountingError naming the field when it is malformed.
struct KnownMounting {
  signal::Rotation rotation;
  std::string field;
};
[[nodiscard]] std::optional<KnownMounting> knownMounting(const io::Recording& recording);

// The recording's reference steps for matching (see ReferenceKind). Throws
// io::IoError naming the file and field when foot_midswing_s is malformed.
[[nodiscard]] std::vector<io::TrueStep> referenceSteps(const io::Recording& recording, ReferenceKind* kind = nullptr);

// Runs the chain over the recording and scores it. model: the step-length
// model for the distance (nullptr: no distance estimate). Throws what
// processRecording throws, and io::IoError for a malformed reference.
[[nodiscard]] RecordingEvaluation evaluateRecording(const io::Recording& recording, fis::Evaluator* model,
                                                    const EvaluateOptions& options);

// The same scoring on steps already detected (tests that vary the chain).
[[nodiscard]] StepEvaluation scoreSteps(const std::vector<signal::StepFeatures>& steps, const io::Recording& recording);

}  // namespace stepfis::evaluate
