#include "export/q15_variant.h"

#include <algorithm>
#include <cmath>

#include "export/export_error.h"
#include "export/lut_variant.h"

namespace stepfis::cexport {

namespace {
constexpr double kQ16 = 65536.0;
constexpr double kMaxInput = 16384.0;  // keeps (max - min) * 65536 below 2^31
}  // namespace

Q15Variant::Axis Q15Variant::axisOf(const fis::Variable& v, int samples, const std::vector<double>* nodes) {
  if (std::fabs(v.min) >= kMaxInput || std::fabs(v.max) >= kMaxInput)
    throw ExportError("the q15 variant takes inputs in Q16.16 and needs |range| < 16384; input '" + v.name +
                      "' spans " + shortNumber(v.min) + " .. " + shortNumber(v.max) + " (use --variant lut)");
  Axis a{};
  a.minQ16 = static_cast<std::int32_t>(std::lround(v.min * kQ16));
  a.maxQ16 = static_cast<std::int32_t>(std::lround(v.max * kQ16));
  const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(a.maxQ16) - a.minQ16);
  if (span == 0)
    throw ExportError("input '" + v.name + "' is narrower than one Q16.16 step (1/65536); use --variant lut");
  const std::uint64_t num = static_cast<std::uint64_t>(samples - 1) << 47;
  a.scale = (num + span / 2) / span;
  if (nodes == nullptr) return a;
  for (double x : *nodes) {
    const auto q = static_cast<std::int32_t>(std::lround(x * kQ16));
    if (!a.nodesQ16.empty() && q <= a.nodesQ16.back())
      throw ExportError("--lut: input '" + v.name + "' is too narrow for " + std::to_string(samples) +
                        " distinct Q16.16 nodes; use fewer samples");
    a.nodesQ16.push_back(q);
  }
  for (std::size_t i = 0; i + 1 < a.nodesQ16.size(); ++i) {
    const auto width = static_cast<std::uint64_t>(static_cast<std::int64_t>(a.nodesQ16[i + 1]) - a.nodesQ16[i]);
    a.cellScale.push_back(((std::uint64_t{1} << 47) + width / 2) / width);
  }
  return a;
}

std::vector<double> Q15Variant::nodesOf(const Axis& a, int samples) {
  std::vector<double> x;
  if (!a.nodesQ16.empty()) {
    for (std::int32_t q : a.nodesQ16) x.push_back(q / kQ16);
  } else {
    for (int i = 0; i < samples; ++i)
      x.push_back((a.minQ16 + (static_cast<double>(a.maxQ16) - a.minQ16) * i / (samples - 1)) / kQ16);
  }
  return x;
}

std::vector<double> Q15Variant::frequencyNodes() const { return nodesOf(frequency_, rows_); }
std::vector<double> Q15Variant::strengthNodes() const { return nodesOf(strength_, cols_); }

std::uint32_t Q15Variant::positionQ15(const Axis& a, std::int32_t xQ16) noexcept {
  const std::int32_t x = xQ16 < a.minQ16 ? a.minQ16 : (xQ16 > a.maxQ16 ? a.maxQ16 : xQ16);
  if (!a.nodesQ16.empty()) {
    // Binary search, then the Q15 fraction within the cell (as $PNodePositionQ15).
    const std::int32_t* nodes = a.nodesQ16.data();
    std::uint32_t lo = 0;
    auto hi = static_cast<std::uint32_t>(a.nodesQ16.size() - 1);
    while (hi - lo > 1U) {
      const std::uint32_t mid = (lo + hi) >> 1;
      if (x < nodes[mid]) hi = mid;
      else lo = mid;
    }
    const std::uint32_t within = static_cast<std::uint32_t>(x) - static_cast<std::uint32_t>(nodes[lo]);
    auto fraction = static_cast<std::uint32_t>((static_cast<std::uint64_t>(within) * a.cellScale[lo]) >> 32);
    if (fraction > 0x8000U) fraction = 0x8000U;
    return (lo << 15) + fraction;
  }
  const std::uint32_t offset = static_cast<std::uint32_t>(x) - static_cast<std::uint32_t>(a.minQ16);
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(offset) * a.scale) >> 32);
}

Q15Variant::Q15Variant(const fis::Engine& engine, int rows, int cols, LutSpacing spacing)
    : ranges_(CRanges::of(engine)), rows_(rows), cols_(cols), spacing_(spacing) {
  checkGrid(rows, cols);
  if (spacing == LutSpacing::Uniform) {
    frequency_ = axisOf(engine.inputs.at(0), rows, nullptr);
    strength_ = axisOf(engine.inputs.at(1), cols, nullptr);
  } else {
    // Range checks first: they name the cause better than the node placement could.
    (void)axisOf(engine.inputs.at(0), rows, nullptr);
    (void)axisOf(engine.inputs.at(1), cols, nullptr);
    const GridNodes nodes = gridNodes(engine, rows, cols, spacing);
    frequency_ = axisOf(engine.inputs.at(0), rows, &nodes.frequency);
    strength_ = axisOf(engine.inputs.at(1), cols, &nodes.strength);
  }
  fitted_ = holdsFittedValues(spacing, rows, cols);
  // Fitted (or sampled) at the nodes as the header holds them, in Q16.16.
  const std::vector<double> surface = spacing == LutSpacing::Uniform ? sampleSurface(engine, rows, cols)
                                      : fitted_ ? fittedValues(engine, frequencyNodes(), strengthNodes())
                                                : sampleSurface(engine, frequencyNodes(), strengthNodes());
  const auto [lo, hi] = std::minmax_element(surface.begin(), surface.end());
  // The finest LSB whose codes span fits 16 bits.
  fractionBits_ = -1;
  for (int k = 16; k >= 0; --k) {
    const double scale = std::ldexp(1.0, k);
    if (std::fabs(*lo) * scale >= 0x1p30 || std::fabs(*hi) * scale >= 0x1p30) continue;
    if (std::llround(*hi * scale) - std::llround(*lo * scale) <= 65535) {
      fractionBits_ = k;
      break;
    }
  }
  if (fractionBits_ < 0)
    throw ExportError("the q15 variant cannot hold the output range " + shortNumber(*lo) + " .. " + shortNumber(*hi) +
                      " in 16-bit codes of 1 unit or finer; use --variant lut");
  const double scale = std::ldexp(1.0, fractionBits_);
  base_ = static_cast<std::int32_t>(std::llround(*lo * scale));
  for (double v : surface) codes_.push_back(static_cast<std::uint16_t>(std::llround(v * scale) - base_));
}

std::string Q15Variant::summary() const {
  return "q15: " + std::to_string(rows_) + "x" + std::to_string(cols_) + " table of 16-bit codes (LSB 2^-" +
         std::to_string(fractionBits_) + " cm" + (fitted_ ? ", minimax-fitted values" : "") + "), " +
         (spacing_ == LutSpacing::Uniform ? "evenly spaced nodes" : "nodes on the input terms' vertices and spread by the error") +
         ", Q16.16 inputs, Q15 integer bilinear interpolation";
}

std::int32_t Q15Variant::stepLengthFixed(std::int32_t frequencyQ16, std::int32_t strengthQ16) const noexcept {
  const std::uint32_t pu = positionQ15(frequency_, frequencyQ16);
  const std::uint32_t pv = positionQ15(strength_, strengthQ16);
  std::uint32_t i = pu >> 15;
  std::uint32_t j = pv >> 15;
  std::uint32_t fu = pu & 0x7FFFU;
  std::uint32_t fv = pv & 0x7FFFU;
  if (i >= static_cast<std::uint32_t>(rows_ - 1)) {
    i = static_cast<std::uint32_t>(rows_ - 2);
    fu = 0x8000U;
  }
  if (j >= static_cast<std::uint32_t>(cols_ - 1)) {
    j = static_cast<std::uint32_t>(cols_ - 2);
    fv = 0x8000U;
  }
  const std::uint16_t* r0 = codes_.data() + i * static_cast<std::uint32_t>(cols_);
  const std::uint16_t* r1 = r0 + cols_;
  const std::uint32_t top = (std::uint32_t{r0[j]} * (0x8000U - fv) + std::uint32_t{r0[j + 1]} * fv + 0x4000U) >> 15;
  const std::uint32_t bottom = (std::uint32_t{r1[j]} * (0x8000U - fv) + std::uint32_t{r1[j + 1]} * fv + 0x4000U) >> 15;
  const std::uint32_t code = (top * (0x8000U - fu) + bottom * fu + 0x4000U) >> 15;
  return base_ + static_cast<std::int32_t>(code);
}

float Q15Variant::stepLength(float frequencyHz, float strengthG) const noexcept {
  if (frequencyHz != frequencyHz || strengthG != strengthG) return frequencyHz + strengthG;  // NaN in, NaN out
  const float f = ranges_.clampFrequency(frequencyHz);
  const float g = ranges_.clampStrength(strengthG);
  const std::int32_t q = stepLengthFixed(static_cast<std::int32_t>(f * 65536.0f), static_cast<std::int32_t>(g * 65536.0f));
  return static_cast<float>(q) * std::ldexp(1.0f, -fractionBits_);
}

std::string Q15Variant::cCode(const CNames& names) const {
  const auto i32 = [](std::int32_t v) { return "INT32_C(" + std::to_string(v) + ")"; };
  const auto u64 = [](std::uint64_t v) { return "UINT64_C(" + std::to_string(v) + ")"; };
  std::string s;
  const bool uniform = spacing_ == LutSpacing::Uniform;
  s += "#define $M_LUT_ROWS " + std::to_string(rows_) +
       (uniform ? " /* frequency samples, MIN .. MAX */\n" : " /* frequency nodes, $PFrequencyNodesQ16 */\n");
  s += "#define $M_LUT_COLS " + std::to_string(cols_) +
       (uniform ? " /* strength samples, MIN .. MAX */\n" : " /* strength nodes, $PStrengthNodesQ16 */\n");
  s += "#define $M_FREQUENCY_MIN_Q16 " + i32(frequency_.minQ16) + " /* Hz * 65536 */\n";
  s += "#define $M_FREQUENCY_MAX_Q16 " + i32(frequency_.maxQ16) + " /* Hz * 65536 */\n";
  s += "#define $M_STRENGTH_MIN_Q16 " + i32(strength_.minQ16) + " /* g * 65536 */\n";
  s += "#define $M_STRENGTH_MAX_Q16 " + i32(strength_.maxQ16) + " /* g * 65536 */\n";
  if (uniform) {
    s += "#define $M_FREQUENCY_SCALE_Q " + u64(frequency_.scale) +
         " /* 2^47 (ROWS - 1) / (MAX_Q16 - MIN_Q16): (offset * it) >> 32 is the row, Q15 */\n";
    s += "#define $M_STRENGTH_SCALE_Q " + u64(strength_.scale) + " /* the same for columns */\n";
  }
  s += "#define $M_OUTPUT_FRACTION_BITS " + std::to_string(fractionBits_) +
       " /* $PStepLengthFixed() returns cm * 2^this */\n";
  s += "#define $M_OUTPUT_BASE " + i32(base_) + " /* cm * 2^FRACTION_BITS, added to every code */\n";
  s += "#define $M_OUTPUT_LSB " + floatLiteral(std::ldexp(1.0f, -fractionBits_)) + " /* cm per code */\n\n";
  if (!uniform) {
    const auto list = [](const auto& values, const auto& literal) {
      std::string t;
      for (std::size_t k = 0; k < values.size(); ++k) {
        if (k > 0) t += k % 4 == 0 ? ",\n    " : ", ";
        t += literal(values[k]);
      }
      return t;
    };
    s += "/* Grid nodes, ascending, from MIN_Q16 to MAX_Q16: every vertex of the input terms\n"
         " * is a node (the output surface has kinks there); the others are spread so that\n"
         " * every cell has about the same bilinear error (equidistribution). Per cell,\n"
         " * 2^47 / (node[i + 1] - node[i]): (offset in the cell * it) >> 32 is the Q15 fraction. */\n";
    s += "static const int32_t $PFrequencyNodesQ16[$M_LUT_ROWS] = { /* Hz * 65536 */\n    " +
         list(frequency_.nodesQ16, i32) + "};\n";
    s += "static const uint64_t $PFrequencyCellScales[$M_LUT_ROWS - 1] = {\n    " +
         list(frequency_.cellScale, u64) + "};\n";
    s += "static const int32_t $PStrengthNodesQ16[$M_LUT_COLS] = { /* g * 65536 */\n    " +
         list(strength_.nodesQ16, i32) + "};\n";
    s += "static const uint64_t $PStrengthCellScales[$M_LUT_COLS - 1] = {\n    " +
         list(strength_.cellScale, u64) + "};\n\n";
  }
  if (fitted_)
    s += "/* Step length codes: cm = (BASE + code) * LSB at frequency row and strength column:\n"
         " * values fitted so that the bilinear interpolation below has the smallest worst\n"
         " * error against the stepfis engine (minimax), not the engine's output at the\n"
         " * nodes; they differ from it by up to about the error stated above. */\n";
  else
    s += "/* Step length codes: cm = (BASE + code) * LSB at frequency row and strength column,\n"
         " * as the stepfis engine computes it. */\n";
  s += "static const uint16_t $PStepLengthCodes[$M_LUT_ROWS][$M_LUT_COLS] = {\n";
  for (int i = 0; i < rows_; ++i) {
    s += "    {";
    for (int j = 0; j < cols_; ++j) {
      if (j > 0) s += j % 12 == 0 ? ",\n     " : ", ";
      s += std::to_string(codes_[static_cast<std::size_t>(i * cols_ + j)]) + "u";
    }
    s += i + 1 < rows_ ? "},\n" : "}\n";
  }
  s += "};\n\n";
  if (uniform)
    s += R"C(/* Cell position (Q15: cell index << 15 | fraction) of a Q16.16 input on one axis. */
static inline uint32_t $PPositionQ15(int32_t x_q16, const int32_t min_q16, const int32_t max_q16, const uint64_t scale) {
    if (x_q16 < min_q16) x_q16 = min_q16;
    else if (x_q16 > max_q16) x_q16 = max_q16;
    return $M_CAST(uint32_t, ($M_CAST(uint64_t, $M_CAST(uint32_t, x_q16) - $M_CAST(uint32_t, min_q16)) * scale) >> 32);
}
)C";
  else
    s += R"C(/* Cell position (Q15: cell index << 15 | fraction) of a Q16.16 input on one axis
 * with `count` ascending nodes: clamp, binary search for the cell, then the
 * fraction from the cell's scale. */
static inline uint32_t $PNodePositionQ15(int32_t x_q16, const int32_t *const nodes, const uint64_t *const scales,
                                         const uint32_t count) {
    uint32_t lo = 0u;
    uint32_t hi = count - 1u;
    uint32_t fraction;
    if (x_q16 < nodes[0]) x_q16 = nodes[0];
    else if (x_q16 > nodes[hi]) x_q16 = nodes[hi];
    while (hi - lo > 1u) {
        const uint32_t mid = (lo + hi) >> 1;
        if (x_q16 < nodes[mid]) hi = mid;
        else lo = mid;
    }
    fraction = $M_CAST(uint32_t, ($M_CAST(uint64_t, $M_CAST(uint32_t, x_q16) - $M_CAST(uint32_t, nodes[lo])) * scales[lo]) >> 32);
    if (fraction > 0x8000u) fraction = 0x8000u;
    return (lo << 15) + fraction;
}
)C";
  s += R"C(
/* Step length (cm * 2^$M_OUTPUT_FRACTION_BITS) from step frequency (Hz * 65536)
 * and step strength (g * 65536), integers only: for cores without an FPU.
 * Inputs outside their range are clamped to it. */
static inline int32_t $PStepLengthFixed(const int32_t frequency_q16, const int32_t strength_q16) {
@POSITIONS@    uint32_t i = pu >> 15;
    uint32_t j = pv >> 15;
    uint32_t fu = pu & 0x7FFFu; /* Q15 weights */
    uint32_t fv = pv & 0x7FFFu;
    if (i >= $M_CAST(uint32_t, $M_LUT_ROWS - 1)) {
        i = $M_CAST(uint32_t, $M_LUT_ROWS - 2);
        fu = 0x8000u;
    }
    if (j >= $M_CAST(uint32_t, $M_LUT_COLS - 1)) {
        j = $M_CAST(uint32_t, $M_LUT_COLS - 2);
        fv = 0x8000u;
    }
    const uint16_t *const r0 = $PStepLengthCodes[i];
    const uint16_t *const r1 = $PStepLengthCodes[i + 1];
    const uint32_t top = ($M_CAST(uint32_t, r0[j]) * (0x8000u - fv) + $M_CAST(uint32_t, r0[j + 1]) * fv + 0x4000u) >> 15;
    const uint32_t bottom = ($M_CAST(uint32_t, r1[j]) * (0x8000u - fv) + $M_CAST(uint32_t, r1[j + 1]) * fv + 0x4000u) >> 15;
    const uint32_t code = (top * (0x8000u - fu) + bottom * fu + 0x4000u) >> 15;
    return $M_OUTPUT_BASE + $M_CAST(int32_t, code);
}

/* Step length (cm) from step frequency (Hz) and step strength (g): converts to
 * Q16.16 once and calls $PStepLengthFixed(). Inputs outside their range are
 * clamped to it; NaN gives NaN. */
static inline float $PStepLength(float frequency_hz, float strength_g) {
    if (frequency_hz != frequency_hz || strength_g != strength_g) return frequency_hz + strength_g; /* NaN */
    if (frequency_hz < $M_FREQUENCY_MIN) frequency_hz = $M_FREQUENCY_MIN;
    else if (frequency_hz > $M_FREQUENCY_MAX) frequency_hz = $M_FREQUENCY_MAX;
    if (strength_g < $M_STRENGTH_MIN) strength_g = $M_STRENGTH_MIN;
    else if (strength_g > $M_STRENGTH_MAX) strength_g = $M_STRENGTH_MAX;
    return $M_CAST(float, $PStepLengthFixed($M_CAST(int32_t, frequency_hz * 65536.0f), $M_CAST(int32_t, strength_g * 65536.0f))) *
           $M_OUTPUT_LSB;
}
)C";
  const std::string positions =
      uniform ? "    const uint32_t pu = $PPositionQ15(frequency_q16, $M_FREQUENCY_MIN_Q16, $M_FREQUENCY_MAX_Q16, "
                "$M_FREQUENCY_SCALE_Q);\n"
                "    const uint32_t pv = $PPositionQ15(strength_q16, $M_STRENGTH_MIN_Q16, $M_STRENGTH_MAX_Q16, "
                "$M_STRENGTH_SCALE_Q);\n"
              : "    const uint32_t pu = $PNodePositionQ15(frequency_q16, $PFrequencyNodesQ16, $PFrequencyCellScales, "
                "$M_CAST(uint32_t, $M_LUT_ROWS));\n"
                "    const uint32_t pv = $PNodePositionQ15(strength_q16, $PStrengthNodesQ16, $PStrengthCellScales, "
                "$M_CAST(uint32_t, $M_LUT_COLS));\n";
  s.replace(s.find("@POSITIONS@"), 11, positions);
  return expand(s, names);
}

}  // namespace stepfis::cexport
