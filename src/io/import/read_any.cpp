#include "io/import/read_any.h"

#include "io/import/apdm_csv.h"
#include "io/import/apdm_h5.h"
#include "io/import/axivity_cwa.h"
#include "io/import/generic_csv.h"
#include "io/import/movella_dot.h"
#include "io/import/phyphox.h"
#include "io/import/sensor_logger.h"
#include "io/import/shimmer_csv.h"
#include "io/import/text_table.h"
#include "io/import/xsens_mt_manager.h"
#include "io/io_error.h"
#include "io/recording_reader.h"

namespace stepfis::io {

namespace fs = std::filesystem;

namespace {

// A CSV with a sidecar beside it is a trial when the sidecar says so or the
// CSV has a trial's header: then a broken sidecar gets the trial reader's own
// error (which field is wrong), not "not a format stepfis recognises".
bool isStepfisTrial(const fs::path& file) {
  const RecordingPaths paths = recordingPaths(file);
  if (!fs::exists(paths.json) || !fs::exists(paths.csv)) return false;
  return readFileHead(paths.json).find("stepfis-trial/") != std::string::npos ||
         readFileHead(paths.csv).rfind("t,ax,ay,az", 0) == 0;
}

VendorFormat detectFolder(const fs::path& folder) {
  if (looksLikeSensorLoggerFolder(folder)) return VendorFormat::SensorLogger;
  if (looksLikePhyphoxFolder(folder)) return VendorFormat::Phyphox;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file() && lowerCase(e.path().extension().string()) == ".txt" && looksLikeXsensExport(e.path()))
      return VendorFormat::XsensMtManager;
  throw IoError(folder.string(), 0, "", "a folder with no Sensor Logger, phyphox or Xsens MT Manager export");
}

[[noreturn]] void unknownFormat(const fs::path& path, VendorFormat f) {
  throw IoError(path.string(), 0, "", "no reader for the format " + std::string(vendorFormatName(f)));
}

}  // namespace

VendorFormat detectFormat(const fs::path& path) {
  if (!fs::exists(path)) {
    // A trial's stem ("recordings/x/walk-1"), as every command takes it.
    const RecordingPaths paths = recordingPaths(path);
    if (fs::exists(paths.json) || fs::exists(paths.csv)) return VendorFormat::StepfisTrial;
    throw IoError(path.string(), 0, "", "does not exist");
  }
  if (fs::is_directory(path)) return detectFolder(path);
  const std::string ext = lowerCase(path.extension().string());
  if (ext == ".cwa") return VendorFormat::AxivityCwa;
  if (ext == ".h5" || ext == ".hdf5") return VendorFormat::ApdmH5;
  if (ext == ".json" || ((ext == ".csv") && isStepfisTrial(path))) return VendorFormat::StepfisTrial;
  const std::string h = readFileHead(path);
  if (h.rfind("//", 0) == 0) return VendorFormat::XsensMtManager;
  if (looksLikeMovellaDot(h)) return VendorFormat::MovellaDot;
  if (looksLikeApdmCsv(h)) return VendorFormat::ApdmCsv;
  if (looksLikeShimmerCsv(h)) return VendorFormat::Shimmer;
  if (h.rfind("time,seconds_elapsed", 0) == 0) return VendorFormat::SensorLogger;
  if (h.rfind("\"Time (s)\"", 0) == 0) return VendorFormat::Phyphox;
  return VendorFormat::GenericCsv;
}

Recording readAnyRecording(const fs::path& path, const ImportOptions& options) {
  const VendorFormat f = options.columns ? VendorFormat::GenericCsv : detectFormat(path);
  switch (f) {
    case VendorFormat::StepfisTrial: return readRecording(path);
    case VendorFormat::XsensMtManager: return readXsensMtManager(path, options);
    case VendorFormat::MovellaDot: return readMovellaDot(path, options);
    case VendorFormat::ApdmCsv: return readApdmCsv(path, options);
    case VendorFormat::Shimmer: return readShimmerCsv(path, options);
    case VendorFormat::SensorLogger: return readSensorLogger(path, options);
    case VendorFormat::Phyphox: return readPhyphox(path, options);
    case VendorFormat::GenericCsv: return readGenericCsv(path, options);
    case VendorFormat::AxivityCwa: return readAxivityCwa(path, options);
    case VendorFormat::ApdmH5: return readApdmH5(path, options);
  }
  unknownFormat(path, f);
}

}  // namespace stepfis::io
