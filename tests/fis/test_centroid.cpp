// The centroid defuzzifiers against independent reference computations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fis/centroid.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/validation.h"

using namespace stepfis::fis;

namespace {

// Brute force, sharing no code with exactCentroid: breakpoints at every
// vertex, clip crossing and crossing of any two edge or clip lines, so that
// the aggregate is linear between neighbours; each piece is read off the
// aggregate at 1/3 and 2/3 of its width and integrated in long double.
CentroidResult referenceCentroid(const std::vector<Term>& terms, const std::vector<double>& clip, double lo, double hi) {
  struct Line {
    double c0, c1;
  };
  std::vector<double> xs{lo, hi};
  std::vector<Line> lines{{0.0, 0.0}};
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const double h = std::min(clip[i], 1.0);
    if (!(h > 0.0)) continue;
    const auto& p = terms[i].params;
    const bool tri = terms[i].shape == TermShape::Triangle;
    const double a = p[0], b = p[1], c = tri ? p[1] : p[2], d = tri ? p[2] : p[3];
    xs.insert(xs.end(), {a, b, c, d, a + h * (b - a), d - h * (d - c)});
    lines.push_back({h, 0.0});
    if (b > a) lines.push_back({-a / (b - a), 1.0 / (b - a)});
    if (d > c) lines.push_back({d / (d - c), -1.0 / (d - c)});
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j)
      if (lines[i].c1 != lines[j].c1) xs.push_back((lines[j].c0 - lines[i].c0) / (lines[i].c1 - lines[j].c1));
  std::sort(xs.begin(), xs.end());
  long double area = 0.0L, moment = 0.0L;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const long double u = std::max(xs[k], lo), w = std::min(xs[k + 1], hi);
    if (!(w > u)) continue;
    const auto y1 = static_cast<double>(u + (w - u) / 3), y2 = static_cast<double>(u + 2 * (w - u) / 3);
    const long double m1 = aggregateMembership(terms, clip, y1), m2 = aggregateMembership(terms, clip, y2);
    const long double s = (m2 - m1) / (static_cast<long double>(y2) - y1);
    const long double fu = m1 + s * (u - y1), fw = m1 + s * (w - y1);
    area += (w - u) * (fu + fw) / 2;
    moment += (w - u) / 6 * (u * (2 * fu + fw) + w * (fu + 2 * fw));
  }
  CentroidResult r;
  r.area = static_cast<double>(area);
  r.centroid = area > 0 ? static_cast<double>(moment / area) : 0.0;
  return r;
}

}  // namespace

TEST(Centroid, ExactMatchesBruteForceOnRandomTermSets) {
  // Overlapping triangles and trapezoids, shoulders and vertical edges inside
  // the range, terms reaching past it, clip levels of 0, 1 and above 1.
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  int checked = 0, fullClip = 0;
  for (int m = 0; m < 20000; ++m) {
    const int n = 1 + static_cast<int>(rng() % 9);
    const double lo = -5.0 + 10.0 * u(rng), hi = lo + 1.0 + 100.0 * u(rng);
    std::vector<Term> terms;
    std::vector<double> clip;
    for (int i = 0; i < n; ++i) {
      double v[4];
      for (double& x : v) x = lo - 0.2 * (hi - lo) + 1.4 * (hi - lo) * u(rng);
      std::sort(v, v + 4);
      const auto kind = rng() % 6;
      if (kind == 0 || kind == 2) v[1] = v[0];
      if (kind == 1 || kind == 2) v[3] = v[2];
      if (rng() % 3 == 0) terms.push_back(Term::triangle("t", v[0], v[1], v[3]));
      else terms.push_back(Term::trapezoid("t", v[0], v[1], v[2], v[3]));
      const double c = u(rng);
      clip.push_back(c < 0.15 ? 0.0 : (c > 0.9 ? (c > 0.95 ? 1.2 : 1.0) : c));
      fullClip += clip.back() >= 1.0;
    }
    const CentroidResult ref = referenceCentroid(terms, clip, lo, hi);
    const CentroidResult got = exactCentroid(terms, clip, lo, hi);
    if (!(ref.area > 1e-9)) continue;
    ASSERT_NEAR(got.area, ref.area, 1e-9 * std::max(1.0, ref.area)) << "case " << m;
    ASSERT_NEAR(got.centroid, ref.centroid, 1e-9) << "case " << m;
    worst = std::max(worst, std::fabs(got.centroid - ref.centroid));
    ++checked;
  }
  std::printf("[ centroid ] %d random term sets (%d terms at clip >= 1): max |exact - brute force| = %.3g\n", checked,
              fullClip, worst);
  EXPECT_GT(checked, 12000);
}

TEST(Centroid, FullyFiredTriangleKeepsItsShapeDespiteRounding) {
  // At clip 1, d - (d - b) rounds to just below b for this triangle; the flat
  // piece must still end at the peak (it once ran on to d: area 12.0, not 6.7).
  const std::vector<Term> t{Term::triangle("t", 1.76403, 4.6779, 15.2583)};
  for (double h : {1.0, 1.2}) {
    const std::vector<double> clip{h};
    const CentroidResult r = exactCentroid(t, clip, 2.11525, 15.5423);
    const CentroidResult ref = referenceCentroid(t, clip, 2.11525, 15.5423);
    EXPECT_NEAR(r.area, ref.area, 1e-12);
    EXPECT_NEAR(r.centroid, ref.centroid, 1e-12);
    EXPECT_LT(r.area, 6.75);
  }
}

TEST(Centroid, SampledModesDifferOnlyInTheEndWeights) {
  // mu(y) = y / 10 on [0, 10], 11 points: sum(y^2) / sum(y) = 385 / 55 = 7;
  // the trapezoidal rule halves the end samples: (385 - 50) / (55 - 5) = 6.7.
  const std::vector<Term> t{Term::triangle("rise", 0.0, 10.0, 10.0)};
  const std::vector<double> clip{1.0};
  EXPECT_NEAR(sampledCentroid(t, clip, 0.0, 10.0, 11).centroid, 7.0, 1e-12);
  const CentroidResult trapz = sampledTrapzCentroid(t, clip, 0.0, 10.0, 11);
  EXPECT_NEAR(trapz.centroid, 6.7, 1e-12);
  EXPECT_NEAR(trapz.area, 5.0, 1e-12);  // trapz(y, mu): exact for a line
  EXPECT_NEAR(exactCentroid(t, clip, 0.0, 10.0).centroid, 20.0 / 3.0, 1e-12);
  // Where the aggregate is 0 at both ends the two sampled modes agree.
  const std::vector<Term> mid{Term::triangle("mid", 2.0, 5.0, 9.0)};
  EXPECT_NEAR(sampledCentroid(mid, clip, 0.0, 10.0, 101).centroid, sampledTrapzCentroid(mid, clip, 0.0, 10.0, 101).centroid,
              1e-12);
}

TEST(Centroid, TrapzModeIsAModelSettingLikeTheOthers) {
  Engine e = paperTargetSubjectModel();
  e.defuzzifier = {DefuzzMode::CentroidSampledTrapz, 1};
  EXPECT_FALSE(validate(e).ok());
  e.defuzzifier.samples = 101;
  EXPECT_TRUE(validate(e).ok());
  Evaluator trapz(e);
  Engine s = e;
  s.defuzzifier.mode = DefuzzMode::CentroidSampled;
  Evaluator sum(s);
  // At the lowest inputs the shortest step-length term fires at the output's
  // lower end (a shoulder at 20 cm), where the two formulas differ.
  const double low[2] = {3.0, 2.0};
  EXPECT_GT(std::fabs(trapz.evaluate(low) - sum.evaluate(low)), 1e-3);
  EXPECT_EQ(toString(DefuzzMode::CentroidSampledTrapz), "centroid-sampled-trapz");
  for (DefuzzMode m : {DefuzzMode::CentroidExact, DefuzzMode::CentroidSampled, DefuzzMode::CentroidSampledTrapz})
    EXPECT_EQ(defuzzModeFromString(toString(m)), m);
  EXPECT_FALSE(defuzzModeFromString("centroid").has_value());
}

TEST(Centroid, ReloadWithNewOutputTermsUpdatesThePreparedGeometry) {
  // Same rules and term counts: reload takes the fast path, which must still
  // refresh the exact centroid's prepared output (and input) terms.
  Engine a = paperTargetSubjectModel();
  Engine b = a;
  for (std::size_t i = 1; i + 1 < b.output.terms.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) b.output.terms[i].params[k] += 1.5;
  b.inputs[1].terms[3].params = {8.0, 12.0, 16.0, 0.0};
  ASSERT_TRUE(validate(b).ok()) << validate(b).summary();
  Evaluator reused(a);
  reused.reload(b, AssumeValid{});
  Evaluator fresh(b);
  for (double f : {0.7, 1.3, 2.2, 2.9})
    for (double s : {3.0, 9.5, 13.0, 17.0, 24.0}) EXPECT_DOUBLE_EQ(reused.stepLength(f, s), fresh.stepLength(f, s));
  // And from a sampled model to the exact mode.
  Engine c = b;
  c.defuzzifier = {DefuzzMode::CentroidSampled, 101};
  Evaluator fromSampled(c);
  fromSampled.reload(b, AssumeValid{});
  EXPECT_DOUBLE_EQ(fromSampled.stepLength(1.5, 12.0), fresh.stepLength(1.5, 12.0));
}
