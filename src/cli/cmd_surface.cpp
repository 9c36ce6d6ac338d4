// stepfis surface MODEL --grid 41x41 --out surface.csv
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "fis/evaluator.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "io/output_paths.h"

namespace stepfis::cli {

namespace {

constexpr const char* kSurfaceHelp =
    "usage: stepfis surface MODEL [--grid NxM] --out FILE.csv\n"
    "\n"
    "Writes the output surface of a two-input step-length model (.json or .fis):\n"
    "step length over an N (frequency) x M (strength) grid spanning both input\n"
    "ranges, ends included. CSV columns: frequency_hz,strength_g,step_length_cm\n"
    "(frequency-major). The file is written atomically; --out - prints to stdout.\n"
    "\n"
    "  --grid NxM   grid size, default 41x41 (each side 2..10000)\n"
    "  --out FILE   the CSV file to write\n"
    "\n"
    "Grid points where no rule fires hold the model's fallback value (the middle\n"
    "of the output range); their number is reported on stderr.\n";

}  // namespace

int cmdSurface(const std::vector<std::string>& argv) {
  const Args args(argv, {"grid", "out"}, {});
  if (args.help()) {
    std::fputs(kSurfaceHelp, stdout);
    return 0;
  }
  args.expectPositionals({"MODEL"});
  const std::string path = args.positionals()[0];
  const auto [nf, ns] = parseGrid("--grid", args.get("grid").value_or("41x41"));
  const std::string out = args.require("out");
  if (out != "-") io::refuseOutputsOverInputs(std::vector<std::filesystem::path>{out}, std::vector<std::filesystem::path>{path});
  fis::Engine engine = io::loadModel(path);
  if (engine.inputCount() != 2)
    throw UsageError(path + ": surface needs a two-input (frequency, strength) model; this one has " +
                     std::to_string(engine.inputCount()) + " inputs");
  fis::Evaluator ev(std::move(engine));
  const fis::Variable& f = ev.engine().inputs[0];
  const fis::Variable& s = ev.engine().inputs[1];

  std::string csv = "frequency_hz,strength_g,step_length_cm\n";
  csv.reserve(csv.size() + static_cast<std::size_t>(nf) * static_cast<std::size_t>(ns) * 40);
  int noRule = 0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  char line[128];
  for (int i = 0; i < nf; ++i) {
    const double x = i == nf - 1 ? f.max : f.min + (f.max - f.min) * i / (nf - 1);
    for (int j = 0; j < ns; ++j) {
      const double y = j == ns - 1 ? s.max : s.min + (s.max - s.min) * j / (ns - 1);
      const double in[2] = {x, y};
      const fis::Evaluation r = ev.evaluateDetailed(in);
      noRule += r.noRuleFired ? 1 : 0;
      lo = std::min(lo, r.value);
      hi = std::max(hi, r.value);
      std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g\n", x, y, r.value);
      csv += line;
    }
  }
  if (out == "-") {
    std::fputs(csv.c_str(), stdout);
  } else {
    io::writeFileAtomically(out, csv);
    std::fprintf(stderr, "stepfis surface: wrote %d x %d points to %s (step length %.4g .. %.4g %s)\n", nf, ns, out.c_str(), lo,
                 hi, ev.engine().output.unit.c_str());
  }
  if (noRule > 0)
    std::fprintf(stderr, "stepfis surface: warning: %d of %d grid points fire no rule; they hold the fallback value %.10g\n", noRule,
                 nf * ns, fis::fallbackValue(ev.engine()));
  return 0;
}

}  // namespace stepfis::cli
