// stepfis convert IN OUT
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "fis/validation.h"
#include "io/model_file.h"
#include "io/output_paths.h"

namespace stepfis::cli {

namespace {

constexpr const char* kConvertHelp =
    "usage: stepfis convert IN OUT\n"
    "\n"
    "Converts a model between the stepfis JSON format (.json, \"stepfis-fis/1\")\n"
    "and MATLAB's .fis (loads in MATLAB and in Octave's fuzzy-logic-toolkit),\n"
    "by file extension. The input is checked first: a .fis that uses features\n"
    "stepfis cannot represent (e.g. Sugeno, prod, bisector, gbellmf, several\n"
    "outputs) is refused with the list, and an invalid model is refused with its\n"
    "errors. OUT is written atomically.\n"
    "\n"
    "A .fis file is evaluated by MATLAB with a plain sum over 101 points (stepfis's\n"
    "centroid-sampled, 101) and by Octave's fuzzy-logic-toolkit with trapz over 101\n"
    "points (centroid-sampled-trapz, 101). The stepfis defuzzifier (e.g.\n"
    "centroid-exact) travels in a '% stepfis:' comment so that .json -> .fis ->\n"
    ".json loses nothing.\n";

}  // namespace

int cmdConvert(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {});
  if (args.help()) {
    std::fputs(kConvertHelp, stdout);
    return 0;
  }
  args.expectPositionals({"IN", "OUT"});
  const std::string in = args.positionals()[0];
  const std::string out = args.positionals()[1];
  io::refuseOutputsOverInputs(std::vector<std::filesystem::path>{out}, std::vector<std::filesystem::path>{in});
  const fis::Engine engine = io::loadModel(in);
  for (const auto& issue : fis::validate(engine).issues)
    std::fprintf(stderr, "stepfis convert: %s\n", issue.toString().c_str());
  io::saveModel(engine, out);
  const bool toFis = out.size() >= 4 && (out.substr(out.size() - 4) == ".fis" || out.substr(out.size() - 4) == ".FIS");
  if (toFis) {
    const fis::Defuzzifier& d = engine.defuzzifier;
    const bool matlab = d.mode == fis::DefuzzMode::CentroidSampled && d.samples == 101;
    const bool octave = d.mode == fis::DefuzzMode::CentroidSampledTrapz && d.samples == 101;
    {  // at most one of the two tools computes what stepfis computes: say which
      const std::string mode = std::string(fis::toString(d.mode)) +
                               (fis::isSampled(d.mode) ? " with " + std::to_string(d.samples) + " points" : "");
      std::fprintf(stderr,
                   "stepfis convert: note: the model uses %s; MATLAB evaluates %s with a 101-point plain sum%s, "
                   "Octave's fuzzy-logic-toolkit with a 101-point trapz%s (stepfis reads its own setting back from the "
                   "file)\n",
                   mode.c_str(), out.c_str(), matlab ? " (the same)" : " (can differ slightly)",
                   octave ? " (the same)" : " (can differ slightly)");
    }
  }
  std::fprintf(stderr, "stepfis convert: wrote %s\n", out.c_str());
  return 0;
}

}  // namespace stepfis::cli
