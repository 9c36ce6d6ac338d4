// stepfis import FILE... --out DIR: vendor recordings into stepfis trials.
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "io/import/import_target.h"
#include "io/import/read_any.h"
#include "io/recording_writer.h"

namespace stepfis::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kImportHelp =
    "usage: stepfis import FILE... --out DIR [--rate HZ] [--device ID] [--placement FILE]\n"
    "                      [--columns MAP] [--accel-unit U] [--gyro-unit U] [--time-unit U]\n"
    "                      [--delimiter C] [--subject ID] [--kind KIND]\n"
    "\n"
    "Reads each FILE (a vendor export, or a folder: Sensor Logger, phyphox, an\n"
    "Xsens MT Manager set) and writes DIR/<stem>.csv + DIR/<stem>.json in the\n"
    "stepfis-trial/1 format, samples in g and deg/s at the file's own times (not\n"
    "resampled). The sidecar's imported_from names the vendor, device, firmware,\n"
    "original files, columns, and the rate with where it came from. Formats: Xsens\n"
    "MT Manager .txt, Movella DOT, APDM CSV, Shimmer Consensys CSV, Sensor Logger,\n"
    "phyphox, Axivity .cwa, APDM .h5, any CSV with --columns\n"
    "(docs/import/). Nothing is overwritten: an existing target is refused. Every\n"
    "input is read before anything is written, so a failed import writes nothing.\n"
    "\n"
    "  --out DIR          folder for the trials (created if missing)\n"
    "  --rate HZ          sample rate; overrides the file's (needed when a file has\n"
    "                     none, e.g. MT Manager 2019+ exports without SampleTimeFine)\n"
    "  --device ID        the sensor of a set or multi-sensor file (device id or label)\n"
    "  --placement FILE   placement map naming the waist sensor, e.g. sensorspec.json\n"
    "                     {\"lumbar\": \"00B4778F.txt\", ...} (default: sensorspec.json\n"
    "                     beside an Xsens export)\n"
    "  --columns MAP      generic CSV: t=NAME,ax=NAME,ay=..,az=..,gx=..,gy=..,gz=..\n"
    "                     (names or #N column numbers; t may be left out with --rate)\n"
    "  --accel-unit U     g or m/s^2, when the file does not say\n"
    "  --gyro-unit U      deg/s or rad/s, when the file does not say\n"
    "  --time-unit U      s, ms, us or ns (generic CSV), when the header does not say\n"
    "  --delimiter C      generic CSV delimiter (default: guessed from the header;\n"
    "                     'tab' for a tab)\n"
    "  --subject ID       the sidecar's subject (default: unknown)\n"
    "  --kind KIND        free (default), static or accel-calibration\n";

io::ImportOptions importOptions(const Args& args) {
  io::ImportOptions o;
  o.rateHz = args.optionalNumber("rate");
  if (o.rateHz && !(*o.rateHz > 0.0)) throw UsageError("--rate: must be > 0");
  o.deviceId = args.get("device");
  if (auto p = args.get("placement")) o.placementFile = fs::path(*p);
  try {
    if (auto c = args.get("columns")) o.columns = io::parseColumnMap(*c);
    if (auto u = args.get("accel-unit")) o.accelUnit = io::parseAccelUnit(*u);
    if (auto u = args.get("gyro-unit")) o.gyroUnit = io::parseGyroUnit(*u);
    if (auto u = args.get("time-unit")) o.timeUnit = io::parseTimeUnit(*u);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (auto d = args.get("delimiter")) {
    if (*d == "tab" || *d == "\\t") o.delimiter = '\t';
    else if (d->size() == 1) o.delimiter = (*d)[0];
    else throw UsageError("--delimiter: one character or 'tab', not '" + *d + "'");
  }
  return o;
}

// <stem> of the trial written for one input: the file's stem, or the folder's name.
struct Planned {
  fs::path input;
  fs::path stem;  // DIR/<stem>
  io::Recording rec;
};

void refuseExisting(const fs::path& stem, std::set<fs::path>& seen) {
  io::refuseExistingTrial(stem);
  if (!seen.insert(stem).second) throw std::runtime_error(stem.string() + ": two inputs would write the same trial; nothing was written");
}

void printPlanned(const Planned& p) {
  const double duration = p.rec.samples.size() > 1 ? p.rec.samples.back().t : 0.0;
  std::printf("%s -> %s.csv/.json: %zu samples, %.1f s", p.input.string().c_str(), p.stem.string().c_str(), p.rec.samples.size(), duration);
  if (const auto& src = p.rec.info.importedFrom) {
    std::printf(", %s%s, %.6g Hz (from %s)\n", src->vendor.c_str(), src->deviceId.empty() ? "" : (" " + src->deviceId).c_str(),
                src->rateHz, std::string(io::rateSourceName(src->rateFrom)).c_str());
    for (const auto& n : src->notes) std::printf("  note: %s\n", n.c_str());
  } else {
    std::printf("\n");
  }
  for (const auto& w : p.rec.warnings) std::printf("  warning: %s: %s\n", w.where.c_str(), w.message.c_str());
}

}  // namespace

int cmdImport(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "rate", "device", "placement", "columns", "accel-unit", "gyro-unit", "time-unit", "delimiter", "subject", "kind"}, {});
  if (args.help()) {
    std::fputs(kImportHelp, stdout);
    return 0;
  }
  if (args.positionals().empty()) throw UsageError("give at least one FILE to import");
  const fs::path out = args.require("out");
  const std::optional<io::RecordingKind> kind = io::parseRecordingKind(args.get("kind").value_or("free"));
  if (kind != io::RecordingKind::Free && kind != io::RecordingKind::Static && kind != io::RecordingKind::AccelCalibration)
    throw UsageError("--kind: free, static or accel-calibration (marker and gyro-calibration trials need fields an import cannot know; edit the sidecar)");
  const io::ImportOptions options = importOptions(args);

  std::vector<Planned> planned;
  std::set<fs::path> seen;
  for (const auto& in : args.positionals()) {
    if (!options.columns && io::detectFormat(in) == io::VendorFormat::StepfisTrial)
      throw std::runtime_error(in + ": already a stepfis trial; copy it instead of importing it");
    Planned p{in, {}, io::readAnyRecording(in, options)};
    p.stem = io::importTarget(out, p.rec);
    refuseExisting(p.stem, seen);
    p.rec.info.subject = args.get("subject").value_or("unknown");
    p.rec.info.kind = *kind;
    planned.push_back(std::move(p));
  }
  fs::create_directories(out);
  for (const auto& p : planned) {
    io::writeRecording(p.rec, p.stem, io::SampleDigits::RoundTrip);
    printPlanned(p);
  }
  return 0;
}

}  // namespace stepfis::cli
