#pragma once
// APDM Opal recordings in HDF5 (.h5), as APDM describes the two layouts:
//
//   v5 (FileFormatVersion 5, Motion Studio / Mobility Lab since ~2016):
//     /Sensors/<id>/Accelerometer  N x 3, m/s^2
//     /Sensors/<id>/Gyroscope      N x 3, rad/s
//     /Sensors/<id>/Magnetometer   N x 3, uT (optional)
//     /Sensors/<id>/Time           N, microseconds since the Unix epoch
//     /Sensors/<id>/Configuration  attributes "Label 0" (placement) and "Sample Rate" (Hz)
//   older (FileFormatVersion 3/4):
//     root attributes CaseIdList and MonitorLabelList (one entry per sensor)
//     /<id>/Calibrated/Accelerometers, Gyroscopes, Magnetometers (N x 3, same units)
//     /<id>/Time (microseconds), attribute SampleRate on /<id>
//
// No real .h5 file could be obtained: the reader follows the description and
// is tested on files generated to it (tests/io/test_apdm_h5.cpp).
//
// The sensor: ImportOptions::deviceId matched against the ids and the labels
// (case-insensitive); without it the one labelled lumbar / lower back, or the
// only sensor of a single-sensor file; otherwise refused, listing the sensors.

#include <filesystem>
#include <string>
#include <vector>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// Throws IoError naming the file, the dataset or attribute, and what is wrong.
[[nodiscard]] Recording readApdmH5(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace stepfis::io
