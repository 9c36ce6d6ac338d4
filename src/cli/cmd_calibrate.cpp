// stepfis calibrate accel|gyro RECORDING --profile PROFILE: the paper's
// scalar calibration (section 3) written into a subject profile.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "io/output_paths.h"
#include "io/recording_reader.h"
#include "io/subject_profile.h"
#include "subject/calibrate_recording.h"
#include "signal/calibration_fit.h"

namespace stepfis::cli {

namespace {

constexpr const char* kCalibrateHelp =
    "usage: stepfis calibrate accel|gyro RECORDING --profile PROFILE [--dry-run] [--json]\n"
    "\n"
    "Estimates a triad's 9-parameter error model y = K T u + b (paper Eq. 1-3:\n"
    "scale factors, biases, non-orthogonal angles) by scalar calibration and\n"
    "writes it into the subject profile (atomically; the other triad and every\n"
    "other field are kept). A missing PROFILE is created with the recording's\n"
    "subject as id.\n"
    "\n"
    "  accel  RECORDING must be kind 'accel-calibration': a sequence of static\n"
    "         poses (>= 9 distinct orientations held >= 1 s, found automatically\n"
    "         where accel and gyro are steady); fit |u| = 1 g.\n"
    "  gyro   RECORDING must be kind 'gyro-calibration' with turntable_rate_dps:\n"
    "         a static period first (the biases), then >= 6 constant-rate\n"
    "         rotations about distinct axes (segmented automatically); fit\n"
    "         |u| = rate for the 3 scale factors and 3 angles.\n"
    "\n"
    "Prints the parameters and the residuals (|u| - reference, in % of the\n"
    "reference, per segment: RMS and max; the paper reaches 0.3 % for the\n"
    "accelerometer, 0.2 % for the gyro).\n"
    "  --dry-run  print only, do not write the profile\n"
    "  --json     print the result as JSON\n";

nlohmann::json triadJson(const signal::TriadCalibration& t) {
  return {{"scale", t.scale}, {"bias", t.bias}, {"nonorthogonal_deg", t.nonorthogonalDeg}};
}

}  // namespace

namespace {

// What one run calibrated, for the report.
struct CalibrationRun {
  std::string triad;  // "accel" or "gyro"
  const io::Recording& rec;
  std::filesystem::path profilePath;
  bool dryRun = false;
  bool profileExisted = false;
  const subject::RecordingCalibration& result;
};

// The profile to write into: the existing one, or a new one for the recording's subject.
io::SubjectProfile profileFor(const std::filesystem::path& profilePath, bool exists, const io::Recording& rec) {
  io::SubjectProfile profile;
  if (exists) {
    profile = io::loadProfile(profilePath);
  } else {
    profile.id = rec.info.subject;
  }
  if (exists && profile.id != rec.info.subject)
    std::fprintf(stderr, "stepfis calibrate: warning: the recording's subject '%s' is not the profile's '%s'\n",
                 rec.info.subject.c_str(), profile.id.c_str());
  return profile;
}

void printCalibrationJson(const CalibrationRun& run) {
  const signal::CalibrationFit& fit = run.result.fit;
  const bool accel = run.triad == "accel";
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t i = 0; i < fit.segments.size(); ++i)
    segs.push_back({{"t_start", fit.segments[i].tStart},
                    {"t_end", fit.segments[i].tEnd},
                    {"mean", accel ? fit.segments[i].meanAccel : fit.segments[i].meanGyro},
                    {"residual_percent", fit.residualPercent[i]}});
  nlohmann::json j = {{"triad", run.triad},
                      {"recording", run.rec.csvPath.string()},
                      {"profile", run.profilePath.string()},
                      {"written", !run.dryRun},
                      {"created", !run.profileExisted && !run.dryRun},
                      {"calibration", triadJson(fit.calibration)},
                      {"reference", run.result.reference},
                      {"segments", segs},
                      {"distinct", fit.distinct},
                      {"residual_rms_percent", fit.rmsPercent},
                      {"residual_max_percent", fit.maxAbsPercent},
                      {"raw_rms_percent", fit.rmsPercentBefore},
                      {"iterations", fit.iterations}};
  if (run.triad == "gyro") j["static_periods"] = fit.staticSegments.size();
  std::printf("%s\n", j.dump(2).c_str());
}

void printCalibrationText(const CalibrationRun& run) {
  const signal::CalibrationFit& fit = run.result.fit;
  const bool accel = run.triad == "accel";
  const auto& c = fit.calibration;
  std::printf("%s calibration of %s (%.1f Hz)\n", accel ? "accelerometer" : "gyroscope", run.rec.stem().c_str(),
              run.result.sampleRateHz);
  if (accel)
    std::printf("  %zu static poses found (%d distinct orientations), reference 1 g\n", fit.segments.size(), fit.distinct);
  else
    std::printf("  %zu static period(s) for the biases, %zu rotations found (%d distinct axes), reference %.3f deg/s\n",
                fit.staticSegments.size(), fit.segments.size(), fit.distinct, run.result.reference);
  std::printf("  axis  scale factor   bias (%s)     non-orthogonal angle (deg)\n", accel ? "g" : "deg/s");
  const char* alpha[] = {"alpha_x", "alpha_y", "alpha_z"};
  for (int i = 0; i < 3; ++i)
    std::printf("  %c     %.6f     %+.6f     %s %+.4f\n", "xyz"[i], c.scale[i], c.bias[i], alpha[i], c.nonorthogonalDeg[i]);
  std::printf("  residual |u| - reference: rms %.4f %%, max %.4f %% of the reference (raw data: rms %.3f %%), %d iterations\n",
              fit.rmsPercent, fit.maxAbsPercent, fit.rmsPercentBefore, fit.iterations);
  if (run.dryRun)
    std::printf("  (dry run: %s not written)\n", run.profilePath.string().c_str());
  else
    std::printf("  written to %s%s\n", run.profilePath.string().c_str(), run.profileExisted ? "" : " (new profile)");
}

}  // namespace

int cmdCalibrate(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile"}, {"dry-run", "json"});
  if (args.help()) {
    std::fputs(kCalibrateHelp, stdout);
    return 0;
  }
  args.expectPositionals({"accel|gyro", "RECORDING"});
  const std::string triad = args.positionals()[0];
  if (triad != "accel" && triad != "gyro") throw UsageError("the first argument must be 'accel' or 'gyro', not '" + triad + "'");
  const std::filesystem::path profilePath = args.require("profile");
  const bool dryRun = args.flag("dry-run");

  const io::Recording rec = io::readRecording(args.positionals()[1]);
  io::refuseOutputsOverInputs(std::vector<std::filesystem::path>{profilePath},
                              std::vector<std::filesystem::path>{rec.csvPath, rec.jsonPath});
  const subject::CalibrationTriad which = triad == "accel" ? subject::CalibrationTriad::Accel : subject::CalibrationTriad::Gyro;
  subject::checkCalibrationKind(rec, which);

  // Read the profile before the (slower) fit so a broken profile fails first.
  const bool exists = std::filesystem::exists(profilePath);
  io::SubjectProfile profile = profileFor(profilePath, exists, rec);
  for (const auto& w : rec.warnings) std::fprintf(stderr, "stepfis calibrate: warning: %s: %s\n", w.where.c_str(), w.message.c_str());

  const subject::RecordingCalibration result = subject::calibrateRecording(rec, which);
  for (const auto& w : result.warnings) std::fprintf(stderr, "stepfis calibrate: warning: %s\n", w.c_str());
  (triad == "accel" ? profile.calibration.accel : profile.calibration.gyro) = result.fit.calibration;
  if (!dryRun) io::saveProfile(profile, profilePath);

  const CalibrationRun run{triad, rec, profilePath, dryRun, exists, result};
  if (args.flag("json"))
    printCalibrationJson(run);
  else
    printCalibrationText(run);
  return 0;
}

}  // namespace stepfis::cli
