// Evaluator's rule-table fast path (cells of candidate terms, the merged
// centroid sweep) against the algorithm it replaces, bit for bit. The
// per-subject tuner follows a chaotic path, so a last-bit difference would
// send it elsewhere: these tests compare bit patterns, not tolerances.
//
// The reference is main's algorithm kept in two forms: referenceEvaluate()
// below (Term::membership for every term, every rule of the list, the clip
// levels as maxima, the sorting sweep exactCentroid()), and the Evaluator's
// own general path, evaluateDetailed(), which the fast path does not touch.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "fis/centroid.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "io/model_file.h"

using namespace stepfis::fis;

namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

struct Reference {
  double value;
  bool noRule;
};

// Main's evaluation, step by step (no fast path, no prepared input terms).
Reference referenceEvaluate(const Engine& e, std::array<double, 2> in) {
  std::vector<double> mu[2];
  for (std::size_t k = 0; k < 2; ++k) {
    if (std::isnan(in[k])) return {std::numeric_limits<double>::quiet_NaN(), false};
    const double x = e.inputs[k].clamp(in[k]);
    for (const Term& t : e.inputs[k].terms) mu[k].push_back(t.membership(x));
  }
  std::vector<double> clip(e.output.terms.size(), 0.0);
  bool any = false;
  for (const Rule& r : e.rules) {
    double w = r.connective == Connective::And ? 1.0 : 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      const Antecedent& a = r.antecedents[k];
      if (a.term < 0) continue;
      double m = mu[k][static_cast<std::size_t>(a.term)];
      if (a.negated) m = 1.0 - m;
      w = r.connective == Connective::And ? std::min(w, m) : std::max(w, m);
    }
    w *= r.weight;
    double& c = clip[static_cast<std::size_t>(r.outputTerm)];
    if (w > c) c = w;
    any = any || w > 0.0;
  }
  CentroidResult cr;
  const Variable& out = e.output;
  if (any) {
    const int n = e.defuzzifier.samples;
    switch (e.defuzzifier.mode) {
      case DefuzzMode::CentroidExact: cr = exactCentroid(out.terms, clip, out.min, out.max); break;
      case DefuzzMode::CentroidSampled: cr = sampledCentroid(out.terms, clip, out.min, out.max, n); break;
      case DefuzzMode::CentroidSampledTrapz: cr = sampledTrapzCentroid(out.terms, clip, out.min, out.max, n); break;
    }
  }
  if (!(cr.area > 0.0)) return {fallbackValue(e), true};
  return {cr.centroid, false};
}

// Random terms over a variable: sorted peaks, neighbours overlapping by a
// random amount (sometimes reaching over the next term: three at once),
// triangles and trapezoids, vertical edges inside the range, end terms as
// shoulders or reaching past the range.
std::vector<Term> randomTerms(std::mt19937& rng, double lo, double hi, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double w = hi - lo;
  std::vector<double> peaks(static_cast<std::size_t>(n));
  for (auto& p : peaks) p = lo + u(rng) * w;
  std::sort(peaks.begin(), peaks.end());
  peaks.front() = lo;
  peaks.back() = hi;
  const double spread = u(rng) < 0.3 ? 0.4 : 0.1;  // wide: three-term overlaps
  std::vector<Term> terms;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double p = peaks[k];
    double a = i == 0 ? (u(rng) < 0.5 ? lo : lo - 0.1 * w * u(rng)) : peaks[k - 1] - u(rng) * spread * w;
    double d = i == n - 1 ? (u(rng) < 0.5 ? hi : hi + 0.1 * w * u(rng)) : peaks[k + 1] + u(rng) * spread * w;
    a = std::min(a, p);
    d = std::max(d, p);
    const std::string name = "T" + std::to_string(i);
    const double kind = u(rng);
    if (kind < 0.2) {
      const double half = 0.3 * std::min(p - a, d - p) * u(rng);
      terms.push_back(Term::trapezoid(name, a, p - half, p + half, d));
    } else if (kind < 0.3 && i > 0 && i < n - 1) {
      // A vertical edge inside the range: rises at a straight to 1, or falls at d.
      terms.push_back(u(rng) < 0.5 ? Term::trapezoid(name, p, p, d - 0.5 * (d - p), d)
                                   : Term::trapezoid(name, a, a + 0.5 * (p - a), p, p));
    } else {
      terms.push_back(Term::triangle(name, a, p, d));
    }
  }
  return terms;
}

// A valid two-input rule-table model: random term counts, terms, ranges and
// table (with empty cells in some), output terms listed in random order in some.
Engine randomModel(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> count(2, 8);
  for (;;) {
    Engine e = paperTargetSubjectModel();
    e.metadata.name = "random";
    const bool shifted = u(rng) < 0.2;  // ranges elsewhere, also negative
    for (Variable* v : {&e.inputs[0], &e.inputs[1], &e.output}) {
      if (shifted) {
        v->min = -50.0 + 100.0 * u(rng);
        v->max = v->min + 0.01 + 200.0 * u(rng);
      }
      v->terms = randomTerms(rng, v->min, v->max, count(rng));
    }
    const int outs = e.output.termCount();
    std::vector<int> order(static_cast<std::size_t>(outs));
    std::iota(order.begin(), order.end(), 0);
    if (u(rng) < 0.3) {
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<Term> listed(e.output.terms.size());
      for (std::size_t i = 0; i < listed.size(); ++i) listed[static_cast<std::size_t>(order[i])] = e.output.terms[i];
      e.output.terms = listed;
    }
    const double holes = u(rng) < 0.4 ? 0.4 * u(rng) : 0.0;
    RuleTable t(e.inputs[0].termCount(), e.inputs[1].termCount());
    std::uniform_int_distribution<int> pick(0, outs - 1);
    bool anyRule = false;
    for (int r = 0; r < t.rows(); ++r)
      for (int c = 0; c < t.cols(); ++c) {
        if (u(rng) < holes) continue;
        t.set(r, c, order[static_cast<std::size_t>(pick(rng))]);
        anyRule = true;
      }
    if (!anyRule) continue;
    setRuleTable(e, t);
    if (validate(e).ok()) return e;
  }
}

// The default model, the shipped model file, edge cases, 30 random models.
std::vector<Engine> testModels() {
  std::vector<Engine> models{paperTargetSubjectModel()};
  models.push_back(stepfis::io::loadModel(std::filesystem::path(STEPFIS_SOURCE_DIR) / "fis_models" /
                                          "paper-target-subject.json"));
  Engine sparse = paperTargetSubjectModel();  // no rule fires over most of the input plane
  RuleTable few(5, 7);
  few.set(0, 0, 1);
  few.set(2, 3, 3);
  few.set(4, 6, 5);
  setRuleTable(sparse, few);
  models.push_back(sparse);
  Engine vertical = paperTargetSubjectModel();
  vertical.inputs[1].terms[3] = Term::trapezoid("M", 9.0, 9.0, 14.0, 17.0);
  vertical.inputs[0].terms[2] = Term::trapezoid("M", 1.2, 1.6, 2.0, 2.0);
  vertical.output.terms[3] = Term::trapezoid("M", 48.0, 48.0, 70.0, 70.0);
  vertical.output.terms[0] = Term::trapezoid("VS", 10.0, 15.0, 25.0, 34.0);
  models.push_back(vertical);
  std::mt19937 rng(20261214);
  for (int i = 0; i < 30; ++i) models.push_back(randomModel(rng));
  return models;
}

// Every term vertex of both inputs (and one ulp either side), the range ends,
// values outside the range (clamped), combined; then uniform inputs over a
// range 10 % wider than the model's (some clamped), up to n in all.
std::vector<std::array<double, 2>> testInputs(const Engine& e, std::size_t n, unsigned seed) {
  std::vector<std::array<double, 2>> in;
  std::vector<double> xs[2];
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 2; ++k) {
    const Variable& v = e.inputs[k];
    xs[k] = {v.min, v.max, v.min - 1.0, v.max + 1.0, std::nextafter(v.min, -inf), std::nextafter(v.max, inf)};
    for (const Term& t : v.terms)
      for (int i = 0; i < t.parameterCount(); ++i) {
        const double p = t.params[static_cast<std::size_t>(i)];
        xs[k].insert(xs[k].end(), {p, std::nextafter(p, -inf), std::nextafter(p, inf)});
      }
  }
  for (double x : xs[0])
    for (double y : xs[1]) in.push_back({x, y});
  std::mt19937 rng(seed);
  const Variable& f = e.inputs[0];
  const Variable& s = e.inputs[1];
  std::uniform_real_distribution<double> uf(f.min - 0.05 * (f.max - f.min), f.max + 0.05 * (f.max - f.min));
  std::uniform_real_distribution<double> us(s.min - 0.05 * (s.max - s.min), s.max + 0.05 * (s.max - s.min));
  while (in.size() < n) in.push_back({uf(rng), us(rng)});
  return in;
}

struct Tally {
  long evaluations = 0;
  long fallbacks = 0;
  long clamped = 0;
};

// Evaluates every input with the fast path (evaluate), the general path
// (evaluateDetailed) and the reference; all three must agree bit for bit.
void expectSameBits(Evaluator& ev, const Engine& e, const std::vector<std::array<double, 2>>& inputs,
                    const std::string& what, Tally& tally) {
  for (const auto& x : inputs) {
    const Reference ref = referenceEvaluate(e, x);
    const double got = ev.evaluate(x);
    const Evaluation detailed = ev.evaluateDetailed(x);
    EXPECT_EQ(bits(got), bits(ref.value)) << what << " at (" << x[0] << ", " << x[1] << "): fast " << got
                                          << ", reference " << ref.value;
    EXPECT_EQ(got, ref.value) << what;
    EXPECT_EQ(bits(detailed.value), bits(ref.value)) << what << " (general path)";
    EXPECT_EQ(detailed.noRuleFired, ref.noRule) << what;
    if (::testing::Test::HasFailure()) return;  // the first difference says enough
    ++tally.evaluations;
    tally.fallbacks += ref.noRule ? 1 : 0;
    tally.clamped += detailed.clampedInputs != 0 ? 1 : 0;
  }
}

}  // namespace

TEST(FastEvaluation, ExactCentroidBitIdenticalOnManyModels) {
  const auto models = testModels();
  Tally tally;
  int fastModels = 0;
  for (std::size_t m = 0; m < models.size(); ++m) {
    const Engine& e = models[m];
    ASSERT_TRUE(validate(e).ok()) << "model " << m << ": " << validate(e).summary();
    ASSERT_EQ(e.defuzzifier.mode, DefuzzMode::CentroidExact);
    Evaluator ev(e);
    if (m < 4) {
      EXPECT_TRUE(ev.usesMergedCentroid()) << "model " << m;
    }
    fastModels += ev.usesMergedCentroid() ? 1 : 0;
    expectSameBits(ev, e, testInputs(e, m < 2 ? 100000 : 40000, static_cast<unsigned>(100 + m)),
                   "model " + std::to_string(m), tally);
    if (HasFailure()) return;
  }
  std::printf("[ fast     ] %zu models (%d on the fast path), %ld evaluations (%ld no-rule fallbacks, %ld clamped): "
              "all bit-identical\n",
              models.size(), fastModels, tally.evaluations, tally.fallbacks, tally.clamped);
  EXPECT_GE(fastModels, 29);  // the fixed four and at least 25 of the random ones
  EXPECT_GE(tally.evaluations, 30L * 40000);
  EXPECT_GT(tally.fallbacks, 10000);  // the sparse table's, at least
  EXPECT_GT(tally.clamped, 30L * 4000);
}

TEST(FastEvaluation, PaperModelAlwaysFiresARule) {
  // A Ruspini partition with a full table: some rule fires at every input,
  // clamped or not, so its values are all estimates (and all bit-identical).
  const Engine e = paperTargetSubjectModel();
  Evaluator ev(e);
  Tally tally;
  expectSameBits(ev, e, testInputs(e, 20000, 5), "paper model", tally);
  EXPECT_EQ(tally.fallbacks, 0);
  EXPECT_EQ(tally.evaluations, 20000);
}

TEST(FastEvaluation, SampledModesBitIdentical) {
  // The fast path's clip levels also feed the sampled centroids.
  const auto models = testModels();
  for (std::size_t m : {std::size_t{0}, std::size_t{2}, std::size_t{3}, std::size_t{7}, std::size_t{20}}) {
    for (DefuzzMode mode : {DefuzzMode::CentroidSampled, DefuzzMode::CentroidSampledTrapz}) {
      Engine e = models[m];
      e.defuzzifier = {mode, 101};
      Evaluator ev(e);
      Tally tally;
      expectSameBits(ev, e, testInputs(e, 6000, static_cast<unsigned>(7 + m)),
                     "model " + std::to_string(m) + " " + std::string(toString(mode)), tally);
      if (HasFailure()) return;
    }
  }
}

TEST(FastEvaluation, NaNInputIsNaN) {
  Evaluator ev(paperTargetSubjectModel());
  EXPECT_TRUE(std::isnan(ev.stepLength(std::nan(""), 10.0)));
  EXPECT_TRUE(std::isnan(ev.stepLength(1.5, std::nan(""))));
}

TEST(FastEvaluation, ReloadAsTheTunerDoesStaysBitIdentical) {
  // The tuner reloads one evaluator with candidate after candidate of the
  // same shape; the fast path's cells must follow each one.
  std::mt19937 rng(77);
  std::normal_distribution<double> step(0.0, 1.0);
  Engine model = paperTargetSubjectModel();
  Evaluator ev(model);
  int reloads = 0;
  for (int i = 0; i < 300 && reloads < 60; ++i) {
    Engine candidate = model;
    for (Variable* v : {&candidate.inputs[0], &candidate.inputs[1], &candidate.output}) {
      const double w = 0.02 * (v->max - v->min);
      for (Term& t : v->terms) {
        for (int p = 0; p < t.parameterCount(); ++p) t.params[static_cast<std::size_t>(p)] += w * step(rng);
        std::sort(t.params.begin(), t.params.begin() + t.parameterCount());
      }
    }
    if (!validate(candidate).ok()) continue;
    model = candidate;  // a random walk, as an optimizer's
    ev.reload(model, AssumeValid{});
    Tally tally;
    expectSameBits(ev, model, testInputs(model, 3000, static_cast<unsigned>(i)), "candidate " + std::to_string(i),
                   tally);
    if (HasFailure()) return;
    ++reloads;
  }
  EXPECT_GE(reloads, 60);
  // And to another shape (compile()) and back.
  const Engine other = testModels()[10];
  ev.reload(other, AssumeValid{});
  Tally tally;
  expectSameBits(ev, other, testInputs(other, 3000, 1), "reloaded other shape", tally);
}

TEST(FastEvaluation, WeightedTablesStayOnTheFastPathBitIdentical) {
  // A table whose cells carry weights (free rule weights in tuning): the
  // fast path multiplies each cell's firing by its weight, as the general
  // path does; the tuner's reloads change only the weights (and terms).
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> weight(0.05, 1.0);
  const auto models = testModels();
  for (std::size_t m : {std::size_t{0}, std::size_t{2}, std::size_t{3}, std::size_t{11}, std::size_t{25}}) {
    Engine e = models[m];
    for (Rule& r : e.rules) r.weight = weight(rng);
    e.rules.front().weight = 0.0;  // a cell switched off fires nothing
    ASSERT_FALSE(ruleTableOf(e).has_value());
    ASSERT_TRUE(consequentTableOf(e).has_value());
    Evaluator ev(e, AssumeValid{});
    Tally tally;
    expectSameBits(ev, e, testInputs(e, 8000, static_cast<unsigned>(300 + m)), "weighted model " + std::to_string(m), tally);
    if (HasFailure()) return;
    for (int i = 0; i < 5; ++i) {
      for (Rule& r : e.rules) r.weight = weight(rng);
      ev.reload(e, AssumeValid{});
      expectSameBits(ev, e, testInputs(e, 2000, static_cast<unsigned>(400 + i)), "reweighted model " + std::to_string(m),
                     tally);
      if (HasFailure()) return;
    }
  }
}

TEST(FastEvaluation, MergedCentroidMatchesTheSweepBitForBit) {
  // exactCentroidMerged against exactCentroid directly: random term sets
  // (up to 32, many overlapping at once, out of order, vertical edges, beyond
  // the range) and clip levels (0, above 1, exactly 1, tiny).
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 32);
  long compared = 0, envelopes = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = trial < 10000 ? std::min(count(rng), 8) : count(rng);
    const double lo = 100.0 * u(rng) - 50.0, hi = lo + 0.5 + 100.0 * u(rng);
    std::vector<Term> terms;
    std::vector<double> clip;
    for (int i = 0; i < n; ++i) {
      double p[4];
      for (double& x : p) x = lo - 0.2 * (hi - lo) + 1.4 * (hi - lo) * u(rng);
      std::sort(p, p + 4);
      if (u(rng) < 0.15) p[1] = p[0];
      if (u(rng) < 0.15) p[3] = p[2];
      if (u(rng) < 0.5) terms.push_back(Term::triangle("t", p[0], p[1], p[3]));
      else terms.push_back(Term::trapezoid("t", p[0], p[1], p[2], p[3]));
      const double r = u(rng);
      clip.push_back(r < 0.2 ? 0.0 : r < 0.3 ? 1.0 : r < 0.35 ? 1.0 + u(rng) : r < 0.4 ? 1e-12 * u(rng) : u(rng));
    }
    std::vector<CentroidTerm> prepared;
    for (const Term& t : terms) prepared.push_back(centroidTerm(t));
    ASSERT_TRUE(orderedForMergedCentroid(prepared));
    std::uint32_t fired = 0;
    for (std::size_t i = 0; i < clip.size(); ++i) fired |= clip[i] > 0.0 ? std::uint32_t{1} << i : 0U;
    const CentroidResult want = exactCentroid(prepared, clip, lo, hi);
    const CentroidResult got = exactCentroidMerged(prepared, clip, fired, lo, hi);
    ASSERT_EQ(bits(got.area), bits(want.area)) << "trial " << trial << ": " << got.area << " vs " << want.area;
    ASSERT_EQ(bits(got.centroid), bits(want.centroid)) << "trial " << trial << ": " << got.centroid << " vs "
                                                       << want.centroid;
    ++compared;
    envelopes += std::popcount(fired) >= 3 ? 1 : 0;
  }
  EXPECT_EQ(compared, 20000);
  EXPECT_GT(envelopes, 5000);
}

TEST(FastEvaluation, MergedCentroidNeedsOrderedTerms) {
  std::vector<CentroidTerm> k{centroidTerm(Term::triangle("a", 0.0, 1.0, 2.0))};
  EXPECT_TRUE(orderedForMergedCentroid(k));
  k[0].b = -1.0;  // unordered (validate() refuses such terms)
  EXPECT_FALSE(orderedForMergedCentroid(k));
  k[0].b = std::nan("");
  EXPECT_FALSE(orderedForMergedCentroid(k));
  EXPECT_FALSE(orderedForMergedCentroid(std::vector<CentroidTerm>(33, centroidTerm(Term::triangle("a", 0.0, 1.0, 2.0)))));
}
