#pragma once
// A subject profile ("format": "stepfis-profile/1"): who the subject is, the
// sensor module's calibration, mounting, the subject's model and trials.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signal/mounting.h"
#include "signal/sensor_calibration.h"

namespace stepfis::io {

inline constexpr std::string_view kProfileFormat = "stepfis-profile/1";

struct SubjectProfile {
  std::string id;
  std::optional<double> heightCm;
  std::optional<double> massKg;
  std::optional<double> legLengthCm;
  signal::SensorCalibration calibration;  // identity until calibrated
  std::optional<signal::Rotation> sensorToBody;  // mounting, parsed from e.g. "+z,-y,+x"; nullopt: per recording or estimated
  std::optional<double> sampleRateHz;
  std::string model;             // model file, relative to the profile's folder
  std::optional<double> weinbergK;
  std::vector<std::string> trials;  // recording stems or paths, relative to the profile's folder
  nlohmann::json raw = nlohmann::json::object();  // unknown fields kept on rewrite
};

// Validates and types a profile object; errors (IoError) name the file and field.
[[nodiscard]] SubjectProfile parseProfile(const nlohmann::json& j, const std::string& fileName);
// The object saveProfile writes: raw (unknown fields kept) merged with the typed fields.
[[nodiscard]] nlohmann::json profileToJson(const SubjectProfile& profile);

// Reads a profile file. Throws IoError naming the file and field.
[[nodiscard]] SubjectProfile loadProfile(const std::filesystem::path& path);
// Writes atomically (an existing file is left untouched on failure). Throws IoError.
void saveProfile(const SubjectProfile& profile, const std::filesystem::path& path);

// A path written in a profile (model, trials) resolved against the profile
// file's folder; absolute paths are returned unchanged.
[[nodiscard]] std::filesystem::path resolveProfilePath(const std::filesystem::path& profileFile,
                                                       const std::filesystem::path& relative);

}  // namespace stepfis::io
