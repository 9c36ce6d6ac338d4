// stepfis profile new|show: create and print subject profiles (stepfis-profile/1).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "signal/mounting.h"
#include "io/io_error.h"
#include "io/subject_profile.h"

namespace stepfis::cli {

namespace {

constexpr const char* kProfileHelp =
    "usage: stepfis profile new --id ID [--height-cm H] [--mass-kg M] [--leg-length-cm L]\n"
    "                           [--model PATH] [--sensor-to-body AXES] [--force] --out FILE\n"
    "       stepfis profile show FILE [--json]\n"
    "\n"
    "A subject profile (\"format\": \"stepfis-profile/1\") says who the subject is, the\n"
    "sensor module's calibration (identity until calibrated), the mounting, the\n"
    "subject's model and trials. Paths in it are relative to the profile's folder.\n"
    "\n"
    "  new   writes a new profile atomically; refuses to overwrite FILE unless --force.\n"
    "        --model is stored as given (a path relative to FILE's folder).\n"
    "  show  prints the profile, with the model and trial paths resolved and whether\n"
    "        they exist; --json prints the normalized JSON instead.\n";

void printTriad(const char* name, const signal::TriadCalibration& t) {
  std::printf("  %-5s scale [%.6g %.6g %.6g]  bias [%.6g %.6g %.6g]  non-orthogonality [%.4g %.4g %.4g] deg%s\n", name,
              t.scale[0], t.scale[1], t.scale[2], t.bias[0], t.bias[1], t.bias[2], t.nonorthogonalDeg[0],
              t.nonorthogonalDeg[1], t.nonorthogonalDeg[2], t.isIdentity() ? "  (identity: not calibrated)" : "");
}

std::string missingMark(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? "" : "  (missing)";
}

int profileNew(const std::vector<std::string>& argv) {
  const Args args(argv, {"id", "height-cm", "mass-kg", "leg-length-cm", "model", "sensor-to-body", "out"}, {"force"});
  if (args.help()) {
    std::fputs(kProfileHelp, stdout);
    return 0;
  }
  args.expectPositionals({});
  io::SubjectProfile p;
  p.id = args.require("id");
  if (p.id.empty()) throw UsageError("--id must not be empty");
  const std::filesystem::path out = args.require("out");
  const auto positive = [&args](const char* name) -> std::optional<double> {
    auto v = args.optionalNumber(name);
    if (v && !(std::isfinite(*v) && *v > 0.0)) throw UsageError(std::string("--") + name + " must be a number > 0");
    return v;
  };
  p.heightCm = positive("height-cm");
  p.massKg = positive("mass-kg");
  p.legLengthCm = positive("leg-length-cm");
  if (auto m = args.get("model")) p.model = *m;
  if (auto s = args.get("sensor-to-body")) {
    try {
      p.sensorToBody = signal::parseSensorToBody(*s);
    } catch (const signal::MountingError& e) {
      throw UsageError(std::string("--sensor-to-body: ") + e.what());
    }
  }
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !args.flag("force"))
    throw UsageError(out.string() + " exists; use --force to overwrite it");
  io::saveProfile(p, out);
  std::printf("wrote %s (subject %s)\n", out.string().c_str(), p.id.c_str());
  if (!p.model.empty()) {
    const auto model = io::resolveProfilePath(out, p.model);
    std::printf("model: %s -> %s%s\n", p.model.c_str(), model.string().c_str(), missingMark(model).c_str());
  }
  return 0;
}

int profileShow(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {"json"});
  if (args.help()) {
    std::fputs(kProfileHelp, stdout);
    return 0;
  }
  args.expectPositionals({"FILE"});
  const std::filesystem::path file = args.positionals()[0];
  const io::SubjectProfile p = io::loadProfile(file);
  if (args.flag("json")) {
    std::printf("%s\n", io::profileToJson(p).dump(2).c_str());
    return 0;
  }
  const auto opt = [](const std::optional<double>& v, const char* unit) {
    if (!v) return std::string("-");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g %s", *v, unit);
    return std::string(buf);
  };
  std::printf("profile %s\n", file.string().c_str());
  std::printf("id:             %s\n", p.id.c_str());
  std::printf("height:         %s\n", opt(p.heightCm, "cm").c_str());
  std::printf("mass:           %s\n", opt(p.massKg, "kg").c_str());
  std::printf("leg length:     %s\n", opt(p.legLengthCm, "cm").c_str());
  std::printf("sample rate:    %s\n", opt(p.sampleRateHz, "Hz").c_str());
  std::printf("sensor_to_body: %s\n", p.sensorToBody ? signal::formatSensorToBody(*p.sensorToBody).value_or("?").c_str() : "- (per recording, or estimated)");
  std::printf("weinberg K:     %s\n", opt(p.weinbergK, "").c_str());
  if (p.model.empty()) {
    std::printf("model:          -\n");
  } else {
    const auto m = io::resolveProfilePath(file, p.model);
    std::printf("model:          %s -> %s%s\n", p.model.c_str(), m.string().c_str(), missingMark(m).c_str());
  }
  std::printf("calibration:\n");
  printTriad("accel", p.calibration.accel);
  printTriad("gyro", p.calibration.gyro);
  std::printf("trials:         %zu\n", p.trials.size());
  for (const auto& t : p.trials) {
    const auto r = io::resolveProfilePath(file, t);
    std::filesystem::path csv = r;
    if (csv.extension() != ".csv") csv += ".csv";
    std::printf("  %s -> %s%s\n", t.c_str(), r.string().c_str(), missingMark(r.extension() == ".json" ? r : csv).c_str());
  }
  std::size_t unknown = 0;
  for (const auto& [key, value] : p.raw.items()) {
    static const char* kKnown[] = {"format", "id", "height_cm", "mass_kg", "leg_length_cm", "calibration", "sensor_to_body",
                                   "sample_rate_hz", "model", "weinberg_k", "trials"};
    bool known = false;
    for (const char* k : kKnown) known = known || key == k;
    if (!known) ++unknown;
  }
  if (unknown > 0) std::printf("other fields:   %zu (kept on rewrite)\n", unknown);
  return 0;
}

}  // namespace

int cmdProfile(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    std::fputs(kProfileHelp, stdout);
    return argv.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "new") return profileNew(rest);
  if (argv[0] == "show") return profileShow(rest);
  throw UsageError("unknown subcommand '" + argv[0] + "' (new or show; see --help)");
}

}  // namespace stepfis::cli
