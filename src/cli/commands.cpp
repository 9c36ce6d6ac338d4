#include "cli/commands.h"

#include <cstdio>

namespace stepfis::cli {

// Declarations of the commands' entry points (defined in cmd_<name>.cpp).
int cmdVersion(const std::vector<std::string>& args);

// One row per command, in the order `stepfis --help` lists them.
static const Command kCommands[] = {
    {"version", "print the version of stepfis", cmdVersion},
    {"eval", "evaluate a model at one step: step length (cm) from --freq and --strength", cmdEval},
    {"surface", "write a model's output surface over a grid to CSV", cmdSurface},
    {"convert", "convert a model between stepfis .json and MATLAB .fis", cmdConvert},
    {"simulate", "write a simulated waist-IMU recording (walks, static, calibration) with its truth", cmdSimulate},
    {"import", "import vendor recordings (Xsens, Movella DOT, APDM, Axivity, Shimmer, phone loggers, any CSV) as trials", cmdImport},
    {"inspect", "summarize a recording: sidecar, samples, rate, mounting (given or estimated), warnings", cmdInspect},
    {"profile", "create (new) or print (show) a subject profile", cmdProfile},
    {"tune", "tune a subject's fuzzy model on its trials (NLopt), fit Weinberg's K, write the Table-4 report", cmdTune},
    {"report", "the paper's Table 4 for a model on trials: fuzzy vs Weinberg step lengths and distances", cmdReport},
    {"export-c", "write a model as a self-contained C99 header for firmware (exact, lut or q15)", cmdExportC},
    {"steps", "detect the steps of a recording: features, fuzzy and Weinberg lengths, totals", cmdSteps},
    {"calibrate", "estimate the accel or gyro calibration (Eq. 1-3) from a calibration recording into a profile", cmdCalibrate},
    {"evaluate", "score the step chain on recordings with references: steps, mounting, distance; per folder", cmdEvaluate},
    {"pdr", "pedestrian dead reckoning: heading, track, distance and loop-closure error (Tables 6, 7)", cmdPdr},
};

std::span<const Command> commands() { return kCommands; }

int cmdVersion(const std::vector<std::string>&) {
  std::printf("stepfis %s\n", STEPFIS_VERSION);
  return 0;
}

}  // namespace stepfis::cli
