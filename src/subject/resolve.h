#pragma once
// What the chain needs for one recording of a subject, each value with where
// it came from: the sensor calibration, the mounting, the sample rate. The
// rules (docs/subject.md):
//   calibration  option > profile > identity
//   mounting     option (--sensor-to-body) > sidecar > profile > estimated on
//                the calibrated samples (with its confidence)
//   rate         measured from t (signal::rateFromTimestamps) > the sidecar's
//                nominal sample_rate_hz; a disagreement over 1 % is a warning;
//                a recording more than 1 % off the chain's 100 Hz is resampled
//                to it (signal::resampleForChain) and says so

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/recording.h"
#include "signal/mounting.h"
#include "signal/sensor_calibration.h"
#include "subject/subject.h"
#include "subject/value_source.h"

namespace stepfis::subject {

// A recording the chain cannot run on. Derives from std::invalid_argument: a
// bad input, not a failure of the program.
struct SubjectError : std::invalid_argument {
  enum class Kind {
    NoSampleRate,       // fewer than 3 samples and no sample_rate_hz
    TooFewSamples,      // too short to detect steps
    NoMountingEstimate, // no mounting given and none can be estimated (too short, no gravity)
    CalibrationRecording,  // poses or rotations, no gait: nothing to detect
    NoGyroscope,        // an accelerometer-only recording: the attitude filter needs a gyroscope
    ImplausibleUnits,   // the numbers cannot be in the units the sidecar declares (9.8 g at rest, ...)
  };
  SubjectError(Kind k, const std::string& message) : std::invalid_argument(message), kind(k) {}
  Kind kind;
};

struct RecordingSetup {
  Sourced<signal::SensorCalibration> calibration;
  signal::Mounting mounting;
  Sourced<double> sampleRateHz;  // the rate the chain runs at
  double measuredRateHz = 0.0;   // the recording's own rate (= sampleRateHz unless resampled)
  std::optional<std::vector<signal::ImuSample>> resampled;  // set when the chain runs on resampled samples
  std::vector<std::string> warnings;  // the reader's, then the rate's and the mounting's

  // The samples the chain runs on: the resampled ones, else the recording's.
  [[nodiscard]] std::span<const signal::ImuSample> samples(const io::Recording& recording) const {
    return resampled ? std::span<const signal::ImuSample>(*resampled) : std::span<const signal::ImuSample>(recording.samples);
  }
};

// The rate the chain runs at. Throws SubjectError (NoSampleRate).
[[nodiscard]] Sourced<double> resolveSampleRate(const io::Recording& recording);

// The mounting, by the rule above; an estimate runs on `samples` (the
// chain's, at rateHz) corrected with `calibration`. Throws SubjectError
// (TooFewSamples) when an estimate is needed and impossible.
[[nodiscard]] signal::Mounting resolveMounting(const io::Recording& recording, const Subject& subject,
                                               std::span<const signal::ImuSample> samples,
                                               const signal::SensorCalibration& calibration, double rateHz);

// The unit plausibility checks (signal/plausibility.h) on a recording's raw
// samples at rateHz: an error throws SubjectError (ImplausibleUnits) naming the
// recording; warnings come back as text. Run by resolveRecording and by
// calibrateRecording.
[[nodiscard]] std::vector<std::string> checkRecordingUnits(const io::Recording& recording, double rateHz);

// All three, and the warnings so far. Throws SubjectError.
[[nodiscard]] RecordingSetup resolveRecording(const io::Recording& recording, const Subject& subject);

}  // namespace stepfis::subject
