#include "export/lut_variant.h"

#include "export/export_error.h"
#include "fis/evaluator.h"

namespace stepfis::cexport {

void checkGrid(int rows, int cols) {
  if (rows < 2 || cols < 2 || rows > 1025 || cols > 1025)
    throw ExportError("--lut " + std::to_string(rows) + "x" + std::to_string(cols) +
                      ": each side must be 2 .. 1025 samples");
}

std::vector<double> sampleSurface(const fis::Engine& engine, int rows, int cols) {
  fis::Evaluator evaluator(engine);
  const fis::Variable& f = engine.inputs.at(0);
  const fis::Variable& s = engine.inputs.at(1);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(rows * cols));
  for (int i = 0; i < rows; ++i) {
    const double x = f.min + (f.max - f.min) * i / (rows - 1);
    for (int j = 0; j < cols; ++j) out.push_back(evaluator.stepLength(x, s.min + (s.max - s.min) * j / (cols - 1)));
  }
  return out;
}

std::vector<double> sampleSurface(const fis::Engine& engine, const std::vector<double>& frequencies,
                                  const std::vector<double>& strengths) {
  fis::Evaluator evaluator(engine);
  std::vector<double> out;
  out.reserve(frequencies.size() * strengths.size());
  for (double x : frequencies)
    for (double y : strengths) out.push_back(evaluator.stepLength(x, y));
  return out;
}

namespace {

// Nodes as floats, strictly ascending, with the ends exactly the range's floats.
std::vector<float> floatNodes(const fis::Variable& v, const std::vector<double>& nodes) {
  const auto samples = nodes.size();
  std::vector<float> out;
  for (double x : nodes) {
    const auto xf = static_cast<float>(x);
    if (!out.empty() && !(xf > out.back()))
      throw ExportError("--lut: input '" + v.name + "' is too narrow for " + std::to_string(samples) +
                        " distinct float nodes; use fewer samples");
    out.push_back(xf);
  }
  return out;
}

std::vector<double> widened(const std::vector<float>& v) { return {v.begin(), v.end()}; }

std::string floatArray(const std::vector<float>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) s += k % 6 == 0 ? ",\n    " : ", ";
    s += floatLiteral(v[k]);
  }
  return s;
}

}  // namespace

int findCell(const float* nodes, int count, float x) noexcept {
  int lo = 0;
  int hi = count - 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (x < nodes[mid]) hi = mid;
    else lo = mid;
  }
  return lo;
}

LutVariant::LutVariant(const fis::Engine& engine, int rows, int cols, LutSpacing spacing)
    : ranges_(CRanges::of(engine)), rows_(rows), cols_(cols), spacing_(spacing) {
  checkGrid(rows, cols);
  std::vector<double> surface;
  if (spacing == LutSpacing::Uniform) {
    frequencyScale_ = static_cast<float>((rows - 1) / (engine.inputs[0].max - engine.inputs[0].min));
    strengthScale_ = static_cast<float>((cols - 1) / (engine.inputs[1].max - engine.inputs[1].min));
    surface = sampleSurface(engine, rows, cols);
  } else {
    const GridNodes nodes = gridNodes(engine, rows, cols, spacing);
    frequencyNodes_ = floatNodes(engine.inputs.at(0), nodes.frequency);
    strengthNodes_ = floatNodes(engine.inputs.at(1), nodes.strength);
    fitted_ = holdsFittedValues(spacing, rows, cols);
    // Fitted (or sampled) at the nodes as the header holds them, in float.
    surface = fitted_ ? fittedValues(engine, widened(frequencyNodes_), widened(strengthNodes_))
                      : sampleSurface(engine, widened(frequencyNodes_), widened(strengthNodes_));
  }
  for (double v : surface) table_.push_back(static_cast<float>(v));
}

std::vector<double> LutVariant::frequencyNodes() const {
  if (spacing_ != LutSpacing::Uniform) return widened(frequencyNodes_);
  std::vector<double> x;
  for (int i = 0; i < rows_; ++i) x.push_back(static_cast<double>(ranges_.frequencyMin) + i / static_cast<double>(frequencyScale_));
  return x;
}

std::vector<double> LutVariant::strengthNodes() const {
  if (spacing_ != LutSpacing::Uniform) return widened(strengthNodes_);
  std::vector<double> x;
  for (int j = 0; j < cols_; ++j) x.push_back(static_cast<double>(ranges_.strengthMin) + j / static_cast<double>(strengthScale_));
  return x;
}

std::string LutVariant::summary() const {
  return "lut: " + std::to_string(rows_) + "x" + std::to_string(cols_) + " float table of the engine's output" +
         (fitted_ ? " (minimax-fitted values)" : "") + ", " +
         (spacing_ == LutSpacing::Uniform ? "evenly spaced nodes" : "nodes on the input terms' vertices and spread by the error") +
         ", bilinear interpolation";
}

float LutVariant::stepLength(float frequencyHz, float strengthG) const noexcept {
  if (frequencyHz != frequencyHz || strengthG != strengthG) return frequencyHz + strengthG;  // NaN in, NaN out
  const float x = ranges_.clampFrequency(frequencyHz);
  const float y = ranges_.clampStrength(strengthG);
  int i = 0;
  int j = 0;
  float fu = 0.0f;
  float fv = 0.0f;
  if (spacing_ == LutSpacing::Uniform) {
    const float u = (x - ranges_.frequencyMin) * frequencyScale_;
    const float v = (y - ranges_.strengthMin) * strengthScale_;
    i = static_cast<int>(u);
    j = static_cast<int>(v);
    if (i > rows_ - 2) i = rows_ - 2;
    if (j > cols_ - 2) j = cols_ - 2;
    fu = u - static_cast<float>(i);
    fv = v - static_cast<float>(j);
  } else {
    const float* fn = frequencyNodes_.data();
    const float* sn = strengthNodes_.data();
    i = findCell(fn, rows_, x);
    j = findCell(sn, cols_, y);
    fu = (x - fn[i]) / (fn[i + 1] - fn[i]);
    fv = (y - sn[j]) / (sn[j + 1] - sn[j]);
  }
  const float* r0 = table_.data() + i * cols_;
  const float* r1 = r0 + cols_;
  const float top = r0[j] + (r0[j + 1] - r0[j]) * fv;
  const float bottom = r1[j] + (r1[j + 1] - r1[j]) * fv;
  return top + (bottom - top) * fu;
}

std::string LutVariant::cCode(const CNames& names) const {
  const bool uniform = spacing_ == LutSpacing::Uniform;
  std::string s;
  if (uniform) {
    s += "#define $M_LUT_ROWS " + std::to_string(rows_) + " /* frequency samples, MIN .. MAX */\n";
    s += "#define $M_LUT_COLS " + std::to_string(cols_) + " /* strength samples, MIN .. MAX */\n";
    s += "#define $M_LUT_FREQUENCY_SCALE " + floatLiteral(frequencyScale_) + " /* rows per Hz */\n";
    s += "#define $M_LUT_STRENGTH_SCALE " + floatLiteral(strengthScale_) + " /* columns per g */\n\n";
    s += "/* Step length (cm) at frequency MIN + row / FREQUENCY_SCALE (Hz) and strength\n"
         " * MIN + column / STRENGTH_SCALE (g), as the stepfis engine computes it. */\n";
  } else {
    s += "#define $M_LUT_ROWS " + std::to_string(rows_) + " /* frequency nodes, $PFrequencyNodes */\n";
    s += "#define $M_LUT_COLS " + std::to_string(cols_) + " /* strength nodes, $PStrengthNodes */\n\n";
    s += "/* Grid nodes, ascending, from MIN to MAX: every vertex of the input terms is a\n"
         " * node (the output surface has kinks there); the others are spread so that\n"
         " * every cell has about the same bilinear error (equidistribution). */\n";
    s += "static const float $PFrequencyNodes[$M_LUT_ROWS] = { /* Hz */\n    " + floatArray(frequencyNodes_) + "};\n";
    s += "static const float $PStrengthNodes[$M_LUT_COLS] = { /* g */\n    " + floatArray(strengthNodes_) + "};\n\n";
    if (fitted_)
      s += "/* Step length (cm) at $PFrequencyNodes[row] (Hz) and $PStrengthNodes[column] (g):\n"
           " * values fitted so that the bilinear interpolation below has the smallest worst\n"
           " * error against the stepfis engine (minimax), not the engine's output at the\n"
           " * nodes; they differ from it by up to about the error stated above. */\n";
    else
      s += "/* Step length (cm) at $PFrequencyNodes[row] (Hz) and $PStrengthNodes[column] (g),\n"
           " * as the stepfis engine computes it. */\n";
  }
  s += "static const float $PStepLengthTable[$M_LUT_ROWS][$M_LUT_COLS] = {\n";
  for (int i = 0; i < rows_; ++i) {
    s += "    {";
    for (int j = 0; j < cols_; ++j) {
      if (j > 0) s += j % 8 == 0 ? ",\n     " : ", ";
      s += floatLiteral(table_[static_cast<std::size_t>(i * cols_ + j)]);
    }
    s += i + 1 < rows_ ? "},\n" : "}\n";
  }
  s += "};\n\n";
  if (!uniform)
    s += R"C(/* The cell of x in nodes[0 .. count - 1] (ascending, x within them): the largest
 * i <= count - 2 with nodes[i] <= x, by binary search. */
static inline int $PFindCell(const float x, const float *const nodes, const int count) {
    int lo = 0;
    int hi = count - 1;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (x < nodes[mid]) hi = mid;
        else lo = mid;
    }
    return lo;
}

)C";
  s += R"C(/* Step length (cm) from step frequency (Hz) and step strength (g): bilinear
 * interpolation in $PStepLengthTable. Inputs outside their range are clamped
 * to it; NaN gives NaN. */
static inline float $PStepLength(float frequency_hz, float strength_g) {
    if (frequency_hz != frequency_hz || strength_g != strength_g) return frequency_hz + strength_g; /* NaN */
    if (frequency_hz < $M_FREQUENCY_MIN) frequency_hz = $M_FREQUENCY_MIN;
    else if (frequency_hz > $M_FREQUENCY_MAX) frequency_hz = $M_FREQUENCY_MAX;
    if (strength_g < $M_STRENGTH_MIN) strength_g = $M_STRENGTH_MIN;
    else if (strength_g > $M_STRENGTH_MAX) strength_g = $M_STRENGTH_MAX;
)C";
  if (uniform)
    s += R"C(    const float u = (frequency_hz - $M_FREQUENCY_MIN) * $M_LUT_FREQUENCY_SCALE; /* row position */
    const float v = (strength_g - $M_STRENGTH_MIN) * $M_LUT_STRENGTH_SCALE;     /* column position */
    int i = $M_CAST(int, u);
    int j = $M_CAST(int, v);
    if (i > $M_LUT_ROWS - 2) i = $M_LUT_ROWS - 2;
    if (j > $M_LUT_COLS - 2) j = $M_LUT_COLS - 2;
    const float fu = u - $M_CAST(float, i);
    const float fv = v - $M_CAST(float, j);
)C";
  else
    s += R"C(    const int i = $PFindCell(frequency_hz, $PFrequencyNodes, $M_LUT_ROWS);
    const int j = $PFindCell(strength_g, $PStrengthNodes, $M_LUT_COLS);
    const float fu = (frequency_hz - $PFrequencyNodes[i]) / ($PFrequencyNodes[i + 1] - $PFrequencyNodes[i]);
    const float fv = (strength_g - $PStrengthNodes[j]) / ($PStrengthNodes[j + 1] - $PStrengthNodes[j]);
)C";
  s += R"C(    const float *const r0 = $PStepLengthTable[i];
    const float *const r1 = $PStepLengthTable[i + 1];
    const float top = r0[j] + (r0[j + 1] - r0[j]) * fv;
    const float bottom = r1[j] + (r1[j + 1] - r1[j]) * fv;
    return top + (bottom - top) * fu;
}
)C";
  return expand(s, names);
}

}  // namespace stepfis::cexport
