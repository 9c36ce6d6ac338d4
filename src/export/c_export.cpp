#include "export/c_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "export/c_text.h"
#include "export/exact_variant.h"
#include "export/export_error.h"
#include "export/lut_variant.h"
#include "export/q15_variant.h"
#include "fis/evaluator.h"
#include "fis/validation.h"
#include "io/atomic_file.h"

namespace stepfis::cexport {

std::string_view toString(CVariant variant) noexcept {
  switch (variant) {
    case CVariant::Exact: return "exact";
    case CVariant::Lut: return "lut";
    case CVariant::Q15: return "q15";
  }
  return "unknown";
}

std::optional<CVariant> parseVariant(std::string_view text) noexcept {
  for (CVariant v : {CVariant::Exact, CVariant::Lut, CVariant::Q15})
    if (text == toString(v)) return v;
  return std::nullopt;
}

namespace {

// A figure for the comment, rounded up to 3 significant digits: the header
// never claims less error than was measured.
std::string roundedUp(double x) {
  if (!(x > 0.0)) return "0";
  if (!std::isfinite(x)) return "inf";
  const double step = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3g", std::ceil(x / step) * step);
  return buf;
}

std::string defuzzifierText(const fis::Defuzzifier& d) {
  if (d.mode == fis::DefuzzMode::CentroidExact) return "exact centroid";
  if (d.mode == fis::DefuzzMode::CentroidSampledTrapz)
    return "sampled centroid (trapezoidal rule) over " + std::to_string(d.samples) + " points";
  return "sampled centroid over " + std::to_string(d.samples) + " points";
}

std::string usageExample(CVariant variant) {
  std::string s = R"C( * Usage (dead reckoning, one call per detected step; only $PStepLength()
 * comes from this header):
 *
 *     #include <math.h>
 *     #include "stepfis_model.h"
 *
 *     typedef struct {
 *         float east_m;     // m
 *         float north_m;    // m
 *         float distance_m; // m, walked so far
 *     } Track;
 *
 *     // A step is a peak-valley pair of the forward velocity.
 *     void TrackStep(Track *const track,
 *                    const float period_s,    // s, since the previous step
 *                    const float strength_g,  // g, the step's strength
 *                    const float heading_rad) // rad, clockwise from north
 *     {
 *         const float frequency_hz = 1.0f / period_s;                      // Hz
 *         const float length_cm = $PStepLength(frequency_hz, strength_g); // cm
 *         const float length_m = 0.01f * length_cm;                        // m
 *         track->east_m += length_m * sinf(heading_rad);
 *         track->north_m += length_m * cosf(heading_rad);
 *         track->distance_m += length_m;
 *     }
 *
 * Inputs outside the ranges below are clamped, as the engine does; NaN gives
 * NaN. All tables are const and nothing is static mutable state, so the
 * function is reentrant and may be called from any task or interrupt.
)C";
  if (variant == CVariant::Q15)
    s += R"C( * Without an FPU, use the integer entry point (Q16.16 in, cm * 2^FRACTION_BITS out):
 *
 *     const int32_t length_q = $PStepLengthFixed(frequency_q16, strength_q16);
)C";
  return s;
}

}  // namespace

double errorBoundFraction(CVariant variant) noexcept {
  switch (variant) {
    case CVariant::Exact: return 1e-4;  // float rounding only: the default model measures 3e-7
    case CVariant::Lut:
    case CVariant::Q15: break;
  }
  return 0.1;  // a tenth of the output range: a 2x2 table of the default model (19 %) is refused, 3x3 (9 %) passes
}

namespace {
void checkAccuracy(const Accuracy& a, CVariant variant, const fis::Variable& output) {
  if (!std::isfinite(a.maxAbsError) || !std::isfinite(a.rmsError))
    throw ExportError("the header's error against the engine is not finite (max " + shortNumber(a.maxAbsError) + ", rms " +
                      shortNumber(a.rmsError) + " at " + shortNumber(a.worstFrequency) + " Hz, " +
                      shortNumber(a.worstStrength) + " g): the model's arithmetic does not carry into float; nothing exported");
  const double bound = errorBoundFraction(variant) * (output.max - output.min);
  if (a.maxAbsError > bound)
    throw ExportError("the " + std::string(toString(variant)) + " header's max error against the engine is " +
                      shortNumber(a.maxAbsError) + " " + commentText(output.unit) + " (at " + shortNumber(a.worstFrequency) +
                      " Hz, " + shortNumber(a.worstStrength) + " g), beyond the variant's bound of " + shortNumber(bound) +
                      " (" + shortNumber(errorBoundFraction(variant) * 100.0) + " % of the output range); " +
                      (variant == CVariant::Exact ? "use --variant lut or q15" : "use a finer --lut grid") +
                      "; nothing exported");
}
}  // namespace

namespace {

// Refuses what no variant can express: an invalid model, or one that is not
// the two-input step-length estimator the header's signature promises.
void checkExportable(const fis::Engine& engine) {
  const fis::ValidationReport report = fis::validate(engine);
  if (!report.ok()) {
    std::string msg = "the model";
    if (!engine.metadata.name.empty()) msg += " '" + engine.metadata.name + "'";
    msg += " fails validation, nothing exported:\n";
    for (const auto& e : report.errors()) msg += "  " + e.toString() + "\n";
    throw ExportError(msg);
  }
  if (engine.inputCount() != 2)
    throw ExportError("the C export needs exactly 2 inputs (step frequency in Hz, step strength in g); this model has " +
                      std::to_string(engine.inputCount()));
}

// The variant's C code and its arithmetic in C++, with the grid it is
// measured on against the engine.
struct BuiltVariant {
  std::string code;
  std::string summary;
  std::function<float(float, float)> stepLength;
  int gridRows = 101;
  int gridCols = 101;
  // Non-uniform tables: every cell cut into up to 16 parts each way (refinedAxis).
  std::vector<double> measureFrequencies;
  std::vector<double> measureStrengths;
};

BuiltVariant buildVariant(const fis::Engine& engine, const CExportOptions& options, const CNames& names) {
  BuiltVariant out;
  const auto denseGrid = [](int samples) { return std::min((samples - 1) * 16 + 1, 1025); };
  // lut and q15 are measured the same way: on a grid 16 times finer than their nodes.
  const auto useTable = [&](const auto& v) {
    out.code = v->cCode(names);
    out.summary = v->summary();
    out.stepLength = [v](float f, float s) { return v->stepLength(f, s); };
    out.gridRows = denseGrid(options.lutRows);
    out.gridCols = denseGrid(options.lutCols);
    if (options.lutSpacing != LutSpacing::Uniform) {
      out.measureFrequencies = refinedAxis(v->frequencyNodes());
      out.measureStrengths = refinedAxis(v->strengthNodes());
    }
  };
  switch (options.variant) {
    case CVariant::Exact: {
      auto v = std::make_shared<const ExactVariant>(engine);
      out.code = v->cCode(names);
      out.summary = v->summary();
      out.stepLength = [v](float f, float s) { return v->stepLength(f, s); };
      break;
    }
    case CVariant::Lut:
      useTable(std::make_shared<const LutVariant>(engine, options.lutRows, options.lutCols, options.lutSpacing));
      break;
    case CVariant::Q15:
      useTable(std::make_shared<const Q15Variant>(engine, options.lutRows, options.lutCols, options.lutSpacing));
      break;
  }
  return out;
}

Accuracy measureVariant(const fis::Engine& engine, const BuiltVariant& v, const CExportOptions& options) {
  return v.measureFrequencies.empty()
             ? measureAgainstEngine(engine, v.stepLength, v.gridRows, v.gridCols, options.randomPoints, options.seed)
             : measureAgainstEngine(engine, v.stepLength, v.measureFrequencies, v.measureStrengths,
                                    options.randomPoints, options.seed);
}

// The comment at the top of the header: what was exported, from what, and
// how far it is from the engine.
std::string headerComment(const fis::Engine& engine, const CExportOptions& options, const CNames& names,
                          const std::string& summary, const Accuracy& a, bool cellsSubdivided, const CRanges& ranges) {
  const fis::Variable& f = engine.inputs[0];
  const fis::Variable& s = engine.inputs[1];
  const fis::Variable& y = engine.output;
  const auto orNone = [](const std::string& t) { return t.empty() ? std::string("(none)") : commentText(t); };

  std::string h;
  h += "/*\n";
  h += " * Step length estimator generated by stepfis export-c. Do not edit; export\n"
       " * the model again instead.\n *\n";
  h += " * Model:       " + orNone(engine.metadata.name) + "\n";
  h += " * Subject:     " + orNone(engine.metadata.subject) + "\n";
  h += " * Source:      " + orNone(options.sourceName) + ", " +
       (options.sourceHash.empty() ? std::string("no file hash") : commentText(options.sourceHash)) + "\n";
  h += " * Generator:   stepfis " STEPFIS_VERSION "\n";
  h += " * Exported:    " + orNone(options.exportTime) + "\n";
  h += " * Variant:     " + summary + "\n";
  h += " * Inference:   Mamdani max-min, " + defuzzifierText(engine.defuzzifier) + " (the model's defuzzifier)\n";
  h += " * Inputs:      " + commentText(f.name) + " " + shortNumber(f.min) + " .. " + shortNumber(f.max) + " " +
       commentText(f.unit) + ", " + commentText(s.name) + " " + shortNumber(s.min) + " .. " + shortNumber(s.max) + " " +
       commentText(s.unit) + "\n";
  h += " * Output:      " + commentText(y.name) + " " + shortNumber(y.min) + " .. " + shortNumber(y.max) + " " +
       commentText(y.unit) + "; " + shortNumber(static_cast<double>(ranges.fallback)) + " " + commentText(y.unit) +
       " where no rule fires\n";
  h += " * Error:       against the stepfis engine, measured at export on a " + std::to_string(a.gridRows) + "x" +
       std::to_string(a.gridCols) + " grid" + (cellsSubdivided ? " (cells subdivided)" : std::string()) + "\n";
  h += " *              plus " + std::to_string(a.randomPoints) + " random points: max " + roundedUp(a.maxAbsError) +
       " cm (at " + shortNumber(a.worstFrequency) + " Hz, " + shortNumber(a.worstStrength) + " g),\n";
  h += " *              rms " + roundedUp(a.rmsError) + " cm\n";
  h += " *\n";
  h += expand(usageExample(options.variant), names);
  h += " */\n";
  return h;
}

// The include guard, extern "C" and the cast macro around the range macros and the variant's code.
std::string headerBody(CVariant variant, const CNames& names, const CRanges& ranges, const std::string& code) {
  const std::string guard = names.mac("MODEL_H");
  std::string h;
  h += "#ifndef " + guard + "\n#define " + guard + "\n\n";
  if (variant == CVariant::Q15) h += "#include <stdint.h>\n\n";
  h += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  if (variant != CVariant::Exact) {
    h += "/* Conversions: C casts in C, static_cast in C++ (clean under -Wold-style-cast). */\n";
    h += "#ifdef __cplusplus\n#define " + names.mac("CAST") + "(type, value) static_cast<type>(value)\n#else\n#define " +
         names.mac("CAST") + "(type, value) ((type) (value))\n#endif\n\n";
  }
  h += ranges.cMacros(names) + "\n";
  h += code;
  h += "\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* " + guard + " */\n";
  return h;
}

}  // namespace

CExport exportC(const fis::Engine& engine, const CExportOptions& options) {
  const CNames names = namesFor(options.prefix);
  checkExportable(engine);
  BuiltVariant variant = buildVariant(engine, options, names);

  CExport out;
  out.summary = variant.summary;
  out.stepLength = variant.stepLength;
  out.accuracy = measureVariant(engine, variant, options);
  const Accuracy& a = out.accuracy;
  checkAccuracy(a, options.variant, engine.output);

  const CRanges ranges = CRanges::of(engine);
  const bool subdivided = !variant.measureFrequencies.empty();
  out.header = headerComment(engine, options, names, out.summary, a, subdivided, ranges) +
               headerBody(options.variant, names, ranges, variant.code);
  out.reportedMaxError = std::stod(roundedUp(a.maxAbsError));
  return out;
}

CExport exportCToFile(const fis::Engine& engine, const CExportOptions& options, const std::filesystem::path& out) {
  CExport e = exportC(engine, options);
  io::writeFileAtomically(out, e.header);
  return e;
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace stepfis::cexport
