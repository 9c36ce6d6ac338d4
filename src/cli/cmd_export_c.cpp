// stepfis export-c MODEL --out FILE.h [--variant exact|lut|q15] [--lut RxC] [--lut-spacing S] [--prefix NAME]
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "export/c_export.h"
#include "export/fnv1a.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "io/output_paths.h"

namespace stepfis::cli {

namespace {

constexpr const char* kExportCHelp =
    "usage: stepfis export-c MODEL --out FILE.h [--variant exact|lut|q15] [--lut 33x33]\n"
    "                         [--lut-spacing vertices|uniform] [--prefix NAME]\n"
    "\n"
    "Writes a two-input step-length model (.json or .fis) as one self-contained C99\n"
    "header for firmware: no heap, no mutable state (reentrant), extern \"C\", and\n"
    "  static inline float <NAME>StepLength(float frequency_hz, float strength_g)\n"
    "returning cm, clamping inputs as the engine does. The comment at its top names\n"
    "the model, the source file's FNV-1a hash, the export time, and the error of the\n"
    "chosen variant against the engine, measured now on a grid plus 10,000 random\n"
    "points.\n"
    "\n"
    "  --out FILE.h     the header to write (atomically: a refused export leaves an\n"
    "                   existing file as it was)\n"
    "  --variant V      exact (default): term and rule tables and the model's centroid\n"
    "                     (exact or sampled) in float; needs triangle/trapezoid terms\n"
    "                   lut: the output surface on a grid, bilinear interpolation\n"
    "                   q15: the same in 16-bit codes with integer interpolation, for\n"
    "                     cores without an FPU (also <NAME>StepLengthFixed(), Q16.16 in)\n"
    "  --lut RxC        grid of lut and q15: R frequency by C strength samples\n"
    "                   (default 33x33; each side 2..1025)\n"
    "  --lut-spacing S  where lut and q15 place their grid nodes:\n"
    "                   vertices (default): a node on every vertex of the input terms\n"
    "                     (the surface has kinks there), the others spread so every\n"
    "                     cell has about the same error; up to 65x65 nodes the table\n"
    "                     holds minimax-fitted values, not the surface's samples;\n"
    "                     the header holds the nodes and finds the cell by binary search\n"
    "                   uniform: evenly spaced nodes holding the surface's samples,\n"
    "                     the cell found by one multiply\n"
    "  --prefix NAME    name prefix of functions and tables (default StepFis); macros\n"
    "                   and the include guard use its upper snake case (STEP_FIS_...)\n";

}  // namespace

int cmdExportC(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "variant", "lut", "lut-spacing", "prefix"}, {});
  if (args.help()) {
    std::fputs(kExportCHelp, stdout);
    return 0;
  }
  args.expectPositionals({"MODEL"});
  const std::filesystem::path modelPath = args.positionals()[0];
  const std::filesystem::path out = args.require("out");
  io::refuseOutputsOverInputs(std::vector<std::filesystem::path>{out}, std::vector<std::filesystem::path>{modelPath});

  cexport::CExportOptions options;
  if (const auto v = args.get("variant")) {
    const auto parsed = cexport::parseVariant(*v);
    if (!parsed) throw UsageError("--variant: '" + *v + "' is not one of exact, lut, q15");
    options.variant = *parsed;
  }
  if (const auto grid = args.get("lut")) {
    if (options.variant == cexport::CVariant::Exact) throw UsageError("--lut applies to --variant lut or q15 only");
    std::tie(options.lutRows, options.lutCols) = parseGrid("--lut", *grid);
  }
  if (const auto spacing = args.get("lut-spacing")) {
    if (options.variant == cexport::CVariant::Exact)
      throw UsageError("--lut-spacing applies to --variant lut or q15 only");
    const auto parsed = cexport::parseLutSpacing(*spacing);
    if (!parsed) throw UsageError("--lut-spacing: '" + *spacing + "' is not one of vertices, uniform");
    options.lutSpacing = *parsed;
  }
  if (const auto p = args.get("prefix")) options.prefix = *p;

  const fis::Engine engine = io::loadModel(modelPath);
  options.sourceName = modelPath.filename().string();
  options.sourceHash = "FNV-1a 64 " + cexport::fnv1a64Hex(io::readTextFile(modelPath));
  options.exportTime = cexport::utcTimestamp();

  const cexport::CExport e = cexport::exportCToFile(engine, options, out);
  const auto& a = e.accuracy;
  std::printf("wrote %s: %s\n", out.string().c_str(), e.summary.c_str());
  std::printf("error against the engine on a %dx%d grid + %d random points: max %.4g cm (at %.4g Hz, %.4g g), rms %.4g cm\n",
              a.gridRows, a.gridCols, a.randomPoints, a.maxAbsError, a.worstFrequency, a.worstStrength, a.rmsError);
  return 0;
}

}  // namespace stepfis::cli
