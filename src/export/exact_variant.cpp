#include "export/exact_variant.h"

#include "export/export_error.h"

namespace stepfis::cexport {

namespace {

constexpr int kMaxTerms = 127;  // term indices are `signed char` in the header

std::array<float, 4> trapezoidOf(const fis::Term& t) {
  const auto& p = t.params;
  const auto f = [](double v) { return static_cast<float>(v); };
  if (t.shape == fis::TermShape::Triangle) return {f(p[0]), f(p[1]), f(p[1]), f(p[2])};
  return {f(p[0]), f(p[1]), f(p[2]), f(p[3])};
}

void takeTerms(const fis::Variable& v, const std::string& role, std::vector<std::array<float, 4>>& out,
               std::vector<std::string>& names) {
  if (v.termCount() > kMaxTerms)
    throw ExportError("the exact variant holds at most " + std::to_string(kMaxTerms) + " terms per variable; " + role +
                      " '" + v.name + "' has " + std::to_string(v.termCount()) + " (use --variant lut or q15)");
  for (const fis::Term& t : v.terms) {
    if (!t.isPiecewiseLinear())
      throw ExportError("the exact variant needs triangular or trapezoidal terms; " + role + " term '" + t.name +
                        "' is gaussian (use --variant lut or q15, which sample the engine)");
    out.push_back(trapezoidOf(t));
    names.push_back(t.name);
  }
}

// Trapezoid membership, as fis/term.cpp and the header's $PMembership().
float membership(const std::array<float, 4>& t, float x) noexcept {
  if (x < t[0] || x > t[3]) return 0.0f;
  if (x < t[1]) return (x - t[0]) / (t[1] - t[0]);
  if (x <= t[2]) return 1.0f;
  return (t[3] - x) / (t[3] - t[2]);
}

void integrate(float v, float s, float x0, float u, float w, float& area, float& moment) noexcept {
  const float fu = v + s * (u - x0);
  const float fw = v + s * (w - x0);
  const float h = w - u;
  area += 0.5f * (fu + fw) * h;
  moment += h / 6.0f * (u * (2.0f * fu + fw) + w * (fu + 2.0f * fw));
}

struct Clipped {
  float a, b, c, d, h, xr, xf;
};

std::string termRows(const std::vector<std::array<float, 4>>& terms, const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    s += "    {";
    for (std::size_t k = 0; k < 4; ++k) s += (k ? ", " : "") + floatLiteral(terms[i][k]);
    s += "}";
    s += i + 1 < terms.size() ? "," : " ";
    s += " /* " + commentText(names[i]) + " */\n";
  }
  return s;
}

}  // namespace

ExactVariant::ExactVariant(const fis::Engine& engine) : ranges_(CRanges::of(engine)) {
  takeTerms(engine.inputs.at(0), "input", frequency_, frequencyNames_);
  takeTerms(engine.inputs.at(1), "input", strength_, strengthNames_);
  takeTerms(engine.output, "output", output_, outputNames_);
  if (engine.defuzzifier.mode == fis::DefuzzMode::CentroidSampledTrapz)
    throw ExportError("the exact variant computes the closed-form or the plain-sum sampled centroid, not "
                      "centroid-sampled-trapz; use --variant lut or q15 (they sample the engine) or the "
                      "centroid-sampled mode");
  if (engine.defuzzifier.mode == fis::DefuzzMode::CentroidSampled) {
    samples_ = engine.defuzzifier.samples;
    sampleStep_ = static_cast<float>((engine.output.max - engine.output.min) / (samples_ - 1));
  }
  table_ = fis::ruleTableOf(engine);
  if (!table_) {
    for (const fis::Rule& r : engine.rules) {
      unsigned flags = 0;
      if (r.antecedents[0].negated) flags |= kNotFrequency;
      if (r.antecedents[1].negated) flags |= kNotStrength;
      if (r.connective == fis::Connective::Or) flags |= kOr;
      rules_.push_back({r.antecedents[0].term, r.antecedents[1].term, r.outputTerm, flags, static_cast<float>(r.weight)});
    }
  }
}

std::string ExactVariant::summary() const {
  return "exact: float term tables, " +
         (table_ ? std::to_string(table_->rows()) + "x" + std::to_string(table_->cols()) + " rule table"
                 : std::to_string(rules_.size()) + " rules with weights") +
         (samples_ > 0 ? ", sampled centroid over " + std::to_string(samples_) + " points in float"
                       : ", closed-form centroid in float");
}

float ExactVariant::sampledCentroid(const std::vector<float>& clip) const noexcept {
  float sum = 0.0f;
  float moment = 0.0f;
  float index = 0.0f;
  for (int k = 0; k < samples_; ++k, index += 1.0f) {
    const float y = k == samples_ - 1 ? ranges_.outputMax : ranges_.outputMin + index * sampleStep_;
    float mu = 0.0f;
    for (std::size_t i = 0; i < output_.size(); ++i) {
      if (!(clip[i] > 0.0f)) continue;
      const float m = membership(output_[i], y);
      const float c = m < clip[i] ? m : clip[i];
      if (c > mu) mu = c;
    }
    sum += mu;
    moment += y * mu;
  }
  return sum > 0.0f ? moment / sum : ranges_.fallback;
}

float ExactVariant::centroid(const std::vector<float>& clip) const noexcept {
  const std::size_t n = output_.size();
  std::vector<Clipped> act;
  std::vector<float> xs{ranges_.outputMin, ranges_.outputMax};
  for (std::size_t i = 0; i < n; ++i) {
    const float h = clip[i] > 1.0f ? 1.0f : clip[i];
    const auto& t = output_[i];
    if (!(h > 0.0f)) continue;
    Clipped k{t[0], t[1], t[2], t[3], h, t[0] + h * (t[1] - t[0]), t[3] - h * (t[3] - t[2])};
    act.push_back(k);
    for (float x : {k.a, k.xr, k.xf, k.d})
      if (x > ranges_.outputMin && x < ranges_.outputMax) xs.push_back(x);
  }
  // Insertion sort, as the header does it.
  for (std::size_t i = 1; i < xs.size(); ++i) {
    const float x = xs[i];
    std::size_t j = i;
    while (j > 0 && xs[j - 1] > x) {
      xs[j] = xs[j - 1];
      --j;
    }
    xs[j] = x;
  }
  float area = 0.0f;
  float moment = 0.0f;
  const std::size_t nAct = act.size();
  std::vector<float> v(nAct), s(nAct);
  for (std::size_t q = 0; q + 1 < xs.size(); ++q) {
    const float x0 = xs[q];
    const float x1 = xs[q + 1];
    if (!(x1 > x0)) continue;
    const float m = 0.5f * (x0 + x1);
    for (std::size_t i = 0; i < nAct; ++i) {
      const Clipped& k = act[i];
      if (m <= k.a || m >= k.d) {
        v[i] = 0.0f;
        s[i] = 0.0f;
      } else if (m < k.xr) {
        s[i] = 1.0f / (k.b - k.a);
        v[i] = (x0 - k.a) * s[i];
      } else if (m <= k.xf) {
        v[i] = k.h;
        s[i] = 0.0f;
      } else {
        s[i] = -1.0f / (k.d - k.c);
        v[i] = (k.d - x0) * -s[i];
      }
    }
    std::size_t cur = 0;
    for (std::size_t i = 1; i < nAct; ++i)
      if (v[i] > v[cur] || (v[i] == v[cur] && s[i] > s[cur])) cur = i;
    float pos = x0;
    for (std::size_t guard = 0; guard <= nAct; ++guard) {
      float next = x1;
      std::size_t nextLine = cur;
      for (std::size_t j = 0; j < nAct; ++j) {
        if (j == cur || s[j] <= s[cur]) continue;
        float t = x0 + (v[cur] - v[j]) / (s[j] - s[cur]);
        if (t < pos) t = pos;
        if (t < next || (t == next && nextLine != cur && s[j] > s[nextLine])) {
          next = t;
          nextLine = j;
        }
      }
      integrate(v[cur], s[cur], x0, pos, next, area, moment);
      if (nextLine == cur) break;
      pos = next;
      cur = nextLine;
    }
  }
  return area > 0.0f ? moment / area : ranges_.fallback;
}

float ExactVariant::stepLength(float frequencyHz, float strengthG) const noexcept {
  if (frequencyHz != frequencyHz || strengthG != strengthG) return frequencyHz + strengthG;  // NaN in, NaN out
  const float f = ranges_.clampFrequency(frequencyHz);
  const float g = ranges_.clampStrength(strengthG);
  std::vector<float> muF(frequency_.size()), muS(strength_.size()), clip(output_.size(), 0.0f);
  for (std::size_t i = 0; i < muF.size(); ++i) muF[i] = membership(frequency_[i], f);
  for (std::size_t j = 0; j < muS.size(); ++j) muS[j] = membership(strength_[j], g);
  bool fired = false;
  if (table_) {
    for (int i = 0; i < table_->rows(); ++i) {
      for (int j = 0; j < table_->cols(); ++j) {
        const int o = table_->at(i, j);
        const float a = muF[static_cast<std::size_t>(i)];
        const float b = muS[static_cast<std::size_t>(j)];
        const float w = a < b ? a : b;
        if (o < 0) continue;
        if (w > clip[static_cast<std::size_t>(o)]) clip[static_cast<std::size_t>(o)] = w;
        if (w > 0.0f) fired = true;
      }
    }
  } else {
    for (const FlatRule& r : rules_) {
      const bool isOr = (r.flags & kOr) != 0;
      float w = isOr ? 0.0f : 1.0f;
      if (r.frequencyTerm >= 0) {
        float mu = muF[static_cast<std::size_t>(r.frequencyTerm)];
        if (r.flags & kNotFrequency) mu = 1.0f - mu;
        w = isOr ? (mu > w ? mu : w) : (mu < w ? mu : w);
      }
      if (r.strengthTerm >= 0) {
        float mu = muS[static_cast<std::size_t>(r.strengthTerm)];
        if (r.flags & kNotStrength) mu = 1.0f - mu;
        w = isOr ? (mu > w ? mu : w) : (mu < w ? mu : w);
      }
      w *= r.weight;
      float& c = clip[static_cast<std::size_t>(r.outputTerm)];
      if (w > c) c = w;
      if (w > 0.0f) fired = true;
    }
  }
  if (!fired) return ranges_.fallback;
  return samples_ > 0 ? sampledCentroid(clip) : centroid(clip);
}

std::string ExactVariant::cCode(const CNames& names) const {
  std::string s;
  s += "#define $M_FREQUENCY_TERM_COUNT " + std::to_string(frequency_.size()) + "\n";
  s += "#define $M_STRENGTH_TERM_COUNT " + std::to_string(strength_.size()) + "\n";
  s += "#define $M_STEP_LENGTH_TERM_COUNT " + std::to_string(output_.size()) + "\n";
  if (table_) s += "#define $M_RULE_TABLE 1 /* the rules are $PRuleTable */\n\n";
  else s += "#define $M_RULE_COUNT " + std::to_string(rules_.size()) + "\n\n";
  s += "/* Membership functions as trapezoids {a, b, c, d}: 0 outside [a, d], 1 on [b, c];\n"
       " * a triangle has b == c, a shoulder a == b or c == d. */\n";
  s += "static const float $PFrequencyTerms[$M_FREQUENCY_TERM_COUNT][4] = { /* Hz */\n" +
       termRows(frequency_, frequencyNames_) + "};\n";
  s += "static const float $PStrengthTerms[$M_STRENGTH_TERM_COUNT][4] = { /* g */\n" +
       termRows(strength_, strengthNames_) + "};\n";
  s += "static const float $PStepLengthTerms[$M_STEP_LENGTH_TERM_COUNT][4] = { /* cm */\n" +
       termRows(output_, outputNames_) + "};\n\n";
  if (table_) {
    s += "/* Output term of the rule \"frequency is <row> AND strength is <column>\"; -1: no rule. */\n";
    s += "static const signed char $PRuleTable[$M_FREQUENCY_TERM_COUNT][$M_STRENGTH_TERM_COUNT] = {\n";
    for (int i = 0; i < table_->rows(); ++i) {
      s += "    {";
      for (int j = 0; j < table_->cols(); ++j) s += (j ? ", " : "") + std::to_string(table_->at(i, j));
      s += i + 1 < table_->rows() ? "}," : "} ";
      s += " /* frequency " + commentText(frequencyNames_[static_cast<std::size_t>(i)]) + " */\n";
    }
    s += "};\n\n";
  } else {
    s += "/* Rules {frequency term, strength term, output term}; -1: the input takes no part. */\n";
    s += "static const signed char $PRules[$M_RULE_COUNT][3] = {\n";
    for (std::size_t r = 0; r < rules_.size(); ++r)
      s += "    {" + std::to_string(rules_[r].frequencyTerm) + ", " + std::to_string(rules_[r].strengthTerm) + ", " +
           std::to_string(rules_[r].outputTerm) + "}" + (r + 1 < rules_.size() ? ",\n" : "\n");
    s += "};\n";
    s += "/* Per rule: bit 0 NOT frequency, bit 1 NOT strength, bit 2 OR (max) instead of AND (min). */\n";
    s += "static const unsigned char $PRuleFlags[$M_RULE_COUNT] = {";
    for (std::size_t r = 0; r < rules_.size(); ++r) s += (r ? ", " : "") + std::to_string(rules_[r].flags);
    s += "};\n";
    s += "/* Per rule: the weight that scales its firing strength. */\n";
    s += "static const float $PRuleWeights[$M_RULE_COUNT] = {";
    for (std::size_t r = 0; r < rules_.size(); ++r) s += (r ? ", " : "") + floatLiteral(rules_[r].weight);
    s += "};\n\n";
  }
  s += R"C(/* Degree of membership (0 .. 1) of x in the trapezoid t. */
static inline float $PMembership(const float t[4], const float x) {
    if (x < t[0] || x > t[3]) return 0.0f;
    if (x < t[1]) return (x - t[0]) / (t[1] - t[0]);
    if (x <= t[2]) return 1.0f;
    return (t[3] - x) / (t[3] - t[2]);
}

)C";
  if (samples_ > 0) {
    s += "#define $M_CENTROID_SAMPLES " + std::to_string(samples_) + " /* the model's sampled centroid */\n";
    s += "#define $M_CENTROID_STEP " + floatLiteral(sampleStep_) + " /* cm between samples */\n\n";
    s += R"C(/* Sampled centroid (cm) of the aggregate max_i min(clip[i], mu_i(y)) over
 * $M_CENTROID_SAMPLES evenly spaced y from MIN to MAX inclusive, as MATLAB and
 * Octave compute it. $M_FALLBACK if the aggregate is zero everywhere. */
static inline float $PCentroid(const float clip[$M_STEP_LENGTH_TERM_COUNT]) {
    float sum = 0.0f;
    float moment = 0.0f;
    float index = 0.0f;
    for (int k = 0; k < $M_CENTROID_SAMPLES; ++k, index += 1.0f) {
        const float y = k == $M_CENTROID_SAMPLES - 1 ? $M_STEP_LENGTH_MAX : $M_STEP_LENGTH_MIN + index * $M_CENTROID_STEP;
        float mu = 0.0f;
        for (int i = 0; i < $M_STEP_LENGTH_TERM_COUNT; ++i) {
            if (!(clip[i] > 0.0f)) continue;
            const float m = $PMembership($PStepLengthTerms[i], y);
            const float c = m < clip[i] ? m : clip[i];
            if (c > mu) mu = c;
        }
        sum += mu;
        moment += y * mu;
    }
    return sum > 0.0f ? moment / sum : $M_FALLBACK;
}

)C";
  } else {
  s += R"C(/* A clipped output term: rises from a to xr, is flat at h up to xf, falls to d. */
typedef struct {
    float a, b, c, d; /* cm, the term's trapezoid */
    float h;          /* clip level (firing strength), 0 .. 1 */
    float xr, xf;     /* cm, where the rise meets h and where the fall leaves it */
} $PClippedTerm;

/* Adds the integrals of f(y) = v + s (y - x0) and of y f(y) over [u, w]. */
static inline void $PIntegrate(const float v, const float s, const float x0, const float u, const float w,
                                float *const area, float *const moment) {
    const float fu = v + s * (u - x0);
    const float fw = v + s * (w - x0);
    const float width = w - u;
    *area += 0.5f * (fu + fw) * width;
    *moment += width / 6.0f * (u * (2.0f * fu + fw) + w * (fu + 2.0f * fw));
}

/* Exact centroid (cm) of the aggregate max_i min(clip[i], mu_i(y)) over the
 * output range. The aggregate is piecewise linear: between the term vertices
 * and clip crossings each clipped term is one line, and the upper envelope of
 * those lines is walked from crossing to crossing and integrated in closed
 * form. $M_FALLBACK if the area is zero. */
static inline float $PCentroid(const float clip[$M_STEP_LENGTH_TERM_COUNT]) {
    $PClippedTerm active[$M_STEP_LENGTH_TERM_COUNT];
    float xs[4 * $M_STEP_LENGTH_TERM_COUNT + 2]; /* cm, breakpoints */
    float v[$M_STEP_LENGTH_TERM_COUNT];          /* value at the piece start */
    float s[$M_STEP_LENGTH_TERM_COUNT];          /* slope, 1/cm */
    int nActive = 0;
    int nx = 2;
    float area = 0.0f;
    float moment = 0.0f;
    xs[0] = $M_STEP_LENGTH_MIN;
    xs[1] = $M_STEP_LENGTH_MAX;
    for (int i = 0; i < $M_STEP_LENGTH_TERM_COUNT; ++i) {
        const float h = clip[i] > 1.0f ? 1.0f : clip[i];
        const float *const t = $PStepLengthTerms[i];
        if (!(h > 0.0f)) continue;
        $PClippedTerm *const k = &active[nActive++];
        k->a = t[0];
        k->b = t[1];
        k->c = t[2];
        k->d = t[3];
        k->h = h;
        k->xr = t[0] + h * (t[1] - t[0]);
        k->xf = t[3] - h * (t[3] - t[2]);
        const float corners[4] = {k->a, k->xr, k->xf, k->d};
        for (int c = 0; c < 4; ++c) {
            if (corners[c] > $M_STEP_LENGTH_MIN && corners[c] < $M_STEP_LENGTH_MAX) xs[nx++] = corners[c];
        }
    }
    for (int i = 1; i < nx; ++i) { /* insertion sort: nx is small */
        const float x = xs[i];
        int j = i;
        while (j > 0 && xs[j - 1] > x) {
            xs[j] = xs[j - 1];
            --j;
        }
        xs[j] = x;
    }
    for (int q = 0; q + 1 < nx; ++q) {
        const float x0 = xs[q];
        const float x1 = xs[q + 1];
        if (!(x1 > x0)) continue;
        const float m = 0.5f * (x0 + x1);
        for (int i = 0; i < nActive; ++i) {
            const $PClippedTerm *const k = &active[i];
            if (m <= k->a || m >= k->d) {
                v[i] = 0.0f;
                s[i] = 0.0f;
            } else if (m < k->xr) {
                s[i] = 1.0f / (k->b - k->a);
                v[i] = (x0 - k->a) * s[i];
            } else if (m <= k->xf) {
                v[i] = k->h;
                s[i] = 0.0f;
            } else {
                s[i] = -1.0f / (k->d - k->c);
                v[i] = (k->d - x0) * -s[i];
            }
        }
        int cur = 0;
        for (int i = 1; i < nActive; ++i) {
            if (v[i] > v[cur] || (v[i] == v[cur] && s[i] > s[cur])) cur = i;
        }
        float pos = x0;
        for (int guard = 0; guard <= nActive; ++guard) {
            float next = x1;
            int nextLine = cur;
            for (int j = 0; j < nActive; ++j) {
                if (j == cur || s[j] <= s[cur]) continue;
                /* A steeper line overtakes cur at t (t <= pos: it is on top already). */
                float t = x0 + (v[cur] - v[j]) / (s[j] - s[cur]);
                if (t < pos) t = pos;
                if (t < next || (t == next && nextLine != cur && s[j] > s[nextLine])) {
                    next = t;
                    nextLine = j;
                }
            }
            $PIntegrate(v[cur], s[cur], x0, pos, next, &area, &moment);
            if (nextLine == cur) break;
            pos = next;
            cur = nextLine;
        }
    }
    return area > 0.0f ? moment / area : $M_FALLBACK;
}

)C";
  }
  s += R"C(/* Step length (cm) from step frequency (Hz) and step strength (g): Mamdani
 * max-min inference and $PCentroid(). Inputs outside their range are clamped
 * to it; NaN gives NaN. */
static inline float $PStepLength(float frequency_hz, float strength_g) {
    float muF[$M_FREQUENCY_TERM_COUNT];
    float muS[$M_STRENGTH_TERM_COUNT];
    float clip[$M_STEP_LENGTH_TERM_COUNT];
    int fired = 0;
    if (frequency_hz != frequency_hz || strength_g != strength_g) return frequency_hz + strength_g; /* NaN */
    if (frequency_hz < $M_FREQUENCY_MIN) frequency_hz = $M_FREQUENCY_MIN;
    else if (frequency_hz > $M_FREQUENCY_MAX) frequency_hz = $M_FREQUENCY_MAX;
    if (strength_g < $M_STRENGTH_MIN) strength_g = $M_STRENGTH_MIN;
    else if (strength_g > $M_STRENGTH_MAX) strength_g = $M_STRENGTH_MAX;
    for (int i = 0; i < $M_FREQUENCY_TERM_COUNT; ++i) muF[i] = $PMembership($PFrequencyTerms[i], frequency_hz);
    for (int j = 0; j < $M_STRENGTH_TERM_COUNT; ++j) muS[j] = $PMembership($PStrengthTerms[j], strength_g);
    for (int o = 0; o < $M_STEP_LENGTH_TERM_COUNT; ++o) clip[o] = 0.0f;
)C";
  if (table_) {
    s += R"C(    for (int i = 0; i < $M_FREQUENCY_TERM_COUNT; ++i) {
        for (int j = 0; j < $M_STRENGTH_TERM_COUNT; ++j) {
            const int o = $PRuleTable[i][j];
            const float w = muF[i] < muS[j] ? muF[i] : muS[j]; /* AND = min */
            if (o < 0) continue;
            if (w > clip[o]) clip[o] = w; /* aggregation = max */
            if (w > 0.0f) fired = 1;
        }
    }
)C";
  } else {
    s += R"C(    for (int r = 0; r < $M_RULE_COUNT; ++r) {
        const signed char *const rule = $PRules[r];
        const int isOr = ($PRuleFlags[r] & 4u) != 0u;
        float w = isOr ? 0.0f : 1.0f;
        if (rule[0] >= 0) {
            float mu = muF[rule[0]];
            if (($PRuleFlags[r] & 1u) != 0u) mu = 1.0f - mu;
            w = isOr ? (mu > w ? mu : w) : (mu < w ? mu : w);
        }
        if (rule[1] >= 0) {
            float mu = muS[rule[1]];
            if (($PRuleFlags[r] & 2u) != 0u) mu = 1.0f - mu;
            w = isOr ? (mu > w ? mu : w) : (mu < w ? mu : w);
        }
        w *= $PRuleWeights[r];
        if (w > clip[rule[2]]) clip[rule[2]] = w; /* aggregation = max */
        if (w > 0.0f) fired = 1;
    }
)C";
  }
  s += "    return fired ? $PCentroid(clip) : $M_FALLBACK;\n}\n";
  return expand(s, names);
}

}  // namespace stepfis::cexport
