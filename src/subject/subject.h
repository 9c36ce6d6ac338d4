#pragma once
// A subject as the chain sees it: an optional profile, the file it came from,
// and what the user typed. The rules for the per-subject values (model,
// Weinberg's K) are decided here, once, for the CLI, the workbench and the
// tuner; docs/subject.md lists them.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "fis/engine.h"
#include "io/subject_profile.h"
#include "signal/mounting.h"
#include "signal/sensor_calibration.h"
#include "subject/value_source.h"

namespace stepfis::subject {

// What the user typed; each overrides the profile and the sidecar.
struct Overrides {
  std::optional<signal::Rotation> sensorToBody;         // --sensor-to-body
  std::optional<signal::SensorCalibration> calibration;  // a calibration not yet in the profile
  std::optional<std::filesystem::path> model;           // --model
  std::optional<double> weinbergK;                      // --weinberg-k, cm per g^(1/4)
};

struct Subject {
  std::optional<io::SubjectProfile> profile;
  std::filesystem::path profileFile;  // empty without a profile; profile paths resolve against it
  Overrides overrides;
};

// Reads the profile when a file is given (io::IoError names file and field).
[[nodiscard]] Subject loadSubject(const std::optional<std::filesystem::path>& profileFile, Overrides overrides = {});
// A subject from a profile already in memory (the workbench's open subject).
[[nodiscard]] Subject subjectFromProfile(io::SubjectProfile profile, std::filesystem::path profileFile);

// The sensor calibration: the override, else the profile's, else identity (Default).
[[nodiscard]] Sourced<signal::SensorCalibration> resolveCalibration(const Subject& subject);

// The step-length model: --model, else the profile's "model" (resolved
// against the profile's folder), else the built-in paper-target-subject model
// (fis::paperTargetSubjectModel, the same as fis_models/paper-target-subject.json).
struct ModelChoice {
  fis::Engine engine;
  std::filesystem::path file;  // empty for the built-in model
  ValueSource source = ValueSource::Default;
  // "tuned.json" or "built-in paper-target-subject".
  [[nodiscard]] std::string label() const;
};
// Throws io::IoError for a model file that cannot be read.
[[nodiscard]] ModelChoice resolveModel(const Subject& subject);
// The same rule without reading the file: the path (empty for the built-in model) and its source.
[[nodiscard]] Sourced<std::filesystem::path> resolveModelFile(const Subject& subject);

// Weinberg's K (Eq. 5) when neither the user nor the profile gives one: the
// least-squares K over the mobgap-lab test5 walks (3 adults, lower-back
// sensor, motion-capture step lengths) through this chain, 69.2 cm/g^(1/4).
inline constexpr double kDefaultWeinbergKCm = 69.0;

// Weinberg's K: --weinberg-k, else the profile's weinberg_k, else fitted by
// `fitOnReferencedWalks` when the caller has referenced walks (report, the
// workbench) and it returns a value, else kDefaultWeinbergKCm.
[[nodiscard]] Sourced<double> resolveWeinbergK(const Subject& subject,
                                               const std::function<std::optional<double>()>& fitOnReferencedWalks = {});

}  // namespace stepfis::subject
