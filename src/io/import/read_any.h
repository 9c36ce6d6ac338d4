#pragma once
// One entry point for every recording stepfis can read: a stepfis trial, a
// vendor file, or a vendor folder (Sensor Logger, phyphox, an Xsens set).
// CLI commands and the workbench call these; nothing else decides formats.

#include <filesystem>

#include "io/import/import_options.h"
#include "io/recording.h"

namespace stepfis::io {

// From the path alone (extension, folder contents, the first bytes). A file
// no reader recognises is GenericCsv (which then needs --columns). Throws
// IoError when the path does not exist or is a folder of nothing known.
[[nodiscard]] VendorFormat detectFormat(const std::filesystem::path& path);

// Samples in g and deg/s in sensor axes. A stepfis trial is read as by
// readRecording (options ignored); a vendor file gets info.importedFrom (vendor,
// device, firmware, files, columns, rate and where it came from), kind
// "free", subject "unknown" and sample_rate_hz. Nothing is resampled. Throws
// IoError naming file, line or field.
[[nodiscard]] Recording readAnyRecording(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace stepfis::io
