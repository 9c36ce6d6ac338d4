#include "fis/centroid.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <limits>
#include <vector>

namespace stepfis::fis {

namespace {

// Each clipped term g_i(y) = min(h_i, mu_i(y)) is a polyline: zero, rising
// from a to xr, flat at h up to xf, falling to d, zero. Sweeping the sorted
// breakpoints, every term's current piece is a line c0 + c1 y, changed only
// at its own breakpoints, so each interval costs a few multiply-adds.
enum class Piece : unsigned char { Zero, Rise, Flat, Fall };

struct Line {  // f(y) = c0 + c1 y; no default initialisers: arrays of it stay uninitialised
  double c0;
  double c1;
};

struct Event {
  double x;
  unsigned char term;  // index into the active terms
  Piece piece;         // the piece that starts at x
};

constexpr int kMaxTerms = 32;  // active terms are bits of a 32-bit mask
using Mask = std::uint32_t;

// Integrals of f and y f over [u, w] for f = c0 + c1 y, about the midpoint m:
// h f(m) and h (m f(m) + c1 h^2 / 12), exact for a line.
inline void integrate(const Line& l, double u, double w, double& area, double& moment) noexcept {
  const double h = w - u;
  const double m = 0.5 * (u + w);
  const double fm = l.c0 + l.c1 * m;
  area += h * fm;
  moment += h * (m * fm + l.c1 * h * h * (1.0 / 12.0));
}

inline double at(const Line& l, double x) noexcept { return l.c0 + l.c1 * x; }

// Upper envelope of three or more lines on [x0, x1] (all >= 0 there): start
// with the top line at x0 and follow the steeper lines that overtake it.
void integrateEnvelope(const Line* lines, Mask live, double x0, double x1, double& area, double& moment) noexcept {
  int cur = std::countr_zero(live);
  double best = at(lines[cur], x0);
  for (Mask m = live & (live - 1); m; m &= m - 1) {
    const int i = std::countr_zero(m);
    const double v = at(lines[i], x0);
    if (v > best || (v == best && lines[i].c1 > lines[cur].c1)) {
      best = v;
      cur = i;
    }
  }
  double pos = x0;
  for (int guard = 0; guard <= kMaxTerms; ++guard) {
    double next = x1;
    int nextLine = cur;
    for (Mask m = live; m; m &= m - 1) {
      const int j = std::countr_zero(m);
      if (lines[j].c1 <= lines[cur].c1) continue;
      // A steeper line overtakes cur at t; t <= pos (ties, rounding) means
      // it is already on top right after pos. Slopes only rise, so this ends.
      double t = (lines[cur].c0 - lines[j].c0) / (lines[j].c1 - lines[cur].c1);
      if (t < pos) t = pos;
      if (t < next || (t == next && nextLine != cur && lines[j].c1 > lines[nextLine].c1)) {
        next = t;
        nextLine = j;
      }
    }
    integrate(lines[cur], pos, next, area, moment);
    if (nextLine == cur) break;
    pos = next;
    cur = nextLine;
  }
}

// Two lines on [x0, x1]: the upper one, switching once where they cross.
inline void integrateUpperOfTwo(const Line& p, const Line& q, double x0, double x1, double& area, double& moment) noexcept {
  const double dp0 = at(p, x0) - at(q, x0);
  const double dp1 = at(p, x1) - at(q, x1);
  if (dp0 >= 0.0 && dp1 >= 0.0) return integrate(p, x0, x1, area, moment);
  if (dp0 <= 0.0 && dp1 <= 0.0) return integrate(q, x0, x1, area, moment);
  // They cross inside (x0, x1): the difference changes sign.
  double t = (q.c0 - p.c0) / (p.c1 - q.c1);
  t = t < x0 ? x0 : (t > x1 ? x1 : t);
  const Line& left = dp0 > 0.0 ? p : q;
  const Line& right = dp0 > 0.0 ? q : p;
  integrate(left, x0, t, area, moment);
  integrate(right, t, x1, area, moment);
}

}  // namespace

CentroidTerm centroidTerm(const Term& t) noexcept {
  const auto& p = t.params;
  CentroidTerm k{};
  if (t.shape == TermShape::Triangle) k = {p[0], p[1], p[1], p[2], 0.0, 0.0, 0.0, 0.0};
  else k = {p[0], p[1], p[2], p[3], 0.0, 0.0, 0.0, 0.0};
  if (k.b > k.a) {
    const double s = 1.0 / (k.b - k.a);
    k.riseC0 = -k.a * s;
    k.riseC1 = s;
  }
  if (k.d > k.c) {
    const double s = 1.0 / (k.d - k.c);
    k.fallC0 = k.d * s;
    k.fallC1 = -s;
  }
  return k;
}

CentroidResult exactCentroid(std::span<const Term> terms, std::span<const double> clip, double lo, double hi) {
  std::vector<CentroidTerm> prepared;
  prepared.reserve(terms.size());
  for (const Term& t : terms) prepared.push_back(centroidTerm(t));
  return exactCentroid(prepared, clip, lo, hi);
}

CentroidResult exactCentroid(std::span<const CentroidTerm> terms, std::span<const double> clip, double lo, double hi) {
  assert(terms.size() == clip.size());
  // Left uninitialised on purpose: zeroing them cost more than the integration.
  std::array<const CentroidTerm*, kMaxTerms> active;
  std::array<double, kMaxTerms> height;
  std::array<Line, kMaxTerms> lines;
  std::array<Event, 4 * kMaxTerms> events;
  std::size_t nActive = 0;
  std::size_t nEvents = 0;
  for (std::size_t i = 0; i < terms.size() && nActive < kMaxTerms; ++i) {
    const double h = clip[i] > 1.0 ? 1.0 : clip[i];
    if (!(h > 0.0)) continue;
    const CentroidTerm& k = terms[i];
    const auto id = static_cast<unsigned char>(nActive);
    active[nActive] = &k;
    height[nActive] = h;
    ++nActive;
    // Where the edges meet the clip level, kept inside [a, b] and [c, d]:
    // rounding must never put xf before xr (at h = 1 a triangle's flat piece
    // would then start after its fall and run on to d).
    const double xr = std::min(k.a + h * (k.b - k.a), k.b);
    const double xf = std::max(k.d - h * (k.d - k.c), k.c);
    if (k.b > k.a) events[nEvents++] = {k.a, id, Piece::Rise};
    events[nEvents++] = {xr, id, Piece::Flat};
    if (k.d > k.c) events[nEvents++] = {xf, id, Piece::Fall};
    events[nEvents++] = {k.d, id, Piece::Zero};
  }
  CentroidResult result;
  if (nActive == 0) return result;
  // Insertion sort by x (nearly in order already: each term's own events are,
  // and models list their terms left to right); ties keep insertion order so
  // that a term's later piece wins at a shared x.
  for (std::size_t i = 1; i < nEvents; ++i) {
    const Event e = events[i];
    std::size_t j = i;
    for (; j > 0 && events[j - 1].x > e.x; --j) events[j] = events[j - 1];
    events[j] = e;
  }

  // The terms whose current piece is not Zero, as bits: an interval touches
  // only the one or two terms present there.
  Mask live = 0;
  const auto apply = [&](const Event& e) {
    const CentroidTerm& k = *active[e.term];
    const Mask bit = Mask{1} << e.term;
    switch (e.piece) {
      case Piece::Zero: live &= ~bit; return;
      case Piece::Rise: lines[e.term] = {k.riseC0, k.riseC1}; break;
      case Piece::Flat: lines[e.term] = {height[e.term], 0.0}; break;
      case Piece::Fall: lines[e.term] = {k.fallC0, k.fallC1}; break;
    }
    live |= bit;
  };
  double area = 0.0;
  double moment = 0.0;
  std::size_t q = 0;
  for (; q < nEvents && events[q].x <= lo; ++q) apply(events[q]);
  // Past the last event every term is zero.
  for (double x0 = lo; x0 < hi && q < nEvents;) {
    const double x1 = events[q].x < hi ? events[q].x : hi;
    if (x1 > x0 && live) {
      const Mask rest = live & (live - 1);
      if (!rest) integrate(lines[static_cast<std::size_t>(std::countr_zero(live))], x0, x1, area, moment);
      else if (!(rest & (rest - 1)))
        integrateUpperOfTwo(lines[static_cast<std::size_t>(std::countr_zero(live))],
                            lines[static_cast<std::size_t>(std::countr_zero(rest))], x0, x1, area, moment);
      else integrateEnvelope(lines.data(), live, x0, x1, area, moment);
    }
    x0 = x1;
    for (; q < nEvents && events[q].x <= x0; ++q) apply(events[q]);
  }
  result.area = area;
  result.centroid = area > 0.0 ? moment / area : 0.0;
  return result;
}

bool orderedForMergedCentroid(std::span<const CentroidTerm> terms) noexcept {
  if (terms.size() > kMaxTerms) return false;
  // Written so that NaN fails too.
  return std::all_of(terms.begin(), terms.end(),
                     [](const CentroidTerm& k) { return k.a <= k.b && k.b <= k.c && k.c <= k.d; });
}

CentroidResult exactCentroidMerged(std::span<const CentroidTerm> terms, std::span<const double> clip, Mask fired, double lo,
                                   double hi) noexcept {
  assert(terms.size() == clip.size() && terms.size() <= kMaxTerms);
  // The sweep above with its bookkeeping trimmed; the arithmetic and its
  // order are untouched. What the sweep integrates over an interval depends
  // only on which piece each term is on there, i.e. on the events at or
  // before it, and a term's own events are in x order (a <= xr <= xf <= d):
  // so every term gets all four events (a missing rise, a == b, or fall,
  // c == d, then sits where the next event is, xr == a or xf == d, and is
  // never the piece between two intervals), ties between terms may fall
  // either way, and the events are kept as flat arrays. Slots are the
  // sweep's active indices (fired terms in index order), so its envelope
  // helpers see the same lines in the same order.
  constexpr std::size_t kMaxEvents = 4 * kMaxTerms;
  // Uninitialised on purpose, as in the sweep. ex[0] is a sentinel below
  // every event, so the insertion sort needs no bounds test.
  std::array<double, kMaxEvents + 1> ex;
  std::array<unsigned char, kMaxEvents + 1> et;  // event code: slot * 4 + piece (0 rise, 1 flat, 2 fall, 3 zero)
  std::array<Line, kMaxEvents> pieceLine;        // by event code: the line that starts there
  std::array<Mask, kMaxEvents> toggle;           // by event code: the slot's bit at its rise and its zero
  std::array<const Line*, kMaxTerms> line;       // per slot: its current line
  ex[0] = -std::numeric_limits<double>::infinity();
  std::size_t nEvents = 0;
  unsigned slot = 0;
  for (Mask m = fired; m; m &= m - 1) {
    const auto i = static_cast<std::size_t>(std::countr_zero(m));
    const double h = clip[i] > 1.0 ? 1.0 : clip[i];
    if (!(h > 0.0)) continue;
    const CentroidTerm& k = terms[i];
    // As in the sweep.
    const double xr = std::min(k.a + h * (k.b - k.a), k.b);
    const double xf = std::max(k.d - h * (k.d - k.c), k.c);
    const unsigned code = 4 * slot;
    pieceLine[code] = {k.riseC0, k.riseC1};
    pieceLine[code + 1] = {h, 0.0};
    pieceLine[code + 2] = {k.fallC0, k.fallC1};
    const Mask bit = Mask{1} << slot;
    toggle[code] = bit;
    toggle[code + 1] = 0;
    toggle[code + 2] = 0;
    toggle[code + 3] = bit;
    // Insertion sort as the events come: a term's own come in order, and
    // the terms of a model listed left to right move few places.
    const double xs[4] = {k.a, xr, xf, k.d};
    for (unsigned e = 0; e < 4; ++e) {
      const double x = xs[e];
      std::size_t j = ++nEvents;
      for (; ex[j - 1] > x; --j) {
        ex[j] = ex[j - 1];
        et[j] = et[j - 1];
      }
      ex[j] = x;
      et[j] = static_cast<unsigned char>(code + e);
    }
    ++slot;
  }
  CentroidResult result;
  if (slot == 0) return result;
  double area = 0.0;
  double moment = 0.0;
  Mask live = 0;  // slots on their rise, flat or fall piece
  double x0 = lo;
  for (std::size_t q = 1; q <= nEvents; ++q) {
    const double x = ex[q];
    if (x > x0) {
      // Every event <= x0 is applied: the sweep's interval [x0, min(x, hi)].
      if (!(x0 < hi)) break;
      const double x1 = x < hi ? x : hi;
      if (live) {
        const Mask rest = live & (live - 1);
        if (!rest) integrate(*line[static_cast<std::size_t>(std::countr_zero(live))], x0, x1, area, moment);
        else if (!(rest & (rest - 1)))
          integrateUpperOfTwo(*line[static_cast<std::size_t>(std::countr_zero(live))],
                              *line[static_cast<std::size_t>(std::countr_zero(rest))], x0, x1, area, moment);
        else {
          std::array<Line, kMaxTerms> lines;  // the envelope helper wants them by slot
          for (Mask r = live; r; r &= r - 1) {
            const auto s = static_cast<std::size_t>(std::countr_zero(r));
            lines[s] = *line[s];
          }
          double a = area, mo = moment;  // copies: area and moment stay in registers elsewhere
          integrateEnvelope(lines.data(), live, x0, x1, a, mo);
          area = a;
          moment = mo;
        }
      }
      x0 = x1;
      if (x > x0) break;  // x0 == hi: the rest lies beyond
    }
    const unsigned code = et[q];
    line[code >> 2] = &pieceLine[code];
    live ^= toggle[code];
  }
  result.area = area;
  result.centroid = area > 0.0 ? moment / area : 0.0;
  return result;
}

double aggregateMembership(std::span<const Term> terms, std::span<const double> clip, double y) noexcept {
  double mu = 0.0;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (!(clip[i] > 0.0)) continue;
    mu = std::max(mu, std::min(clip[i], terms[i].membership(y)));
  }
  return mu;
}

namespace {
struct SampleSums {
  double sum = 0.0;     // sum of mu(y_k)
  double moment = 0.0;  // sum of y_k mu(y_k)
  double first = 0.0;   // mu(lo)
  double last = 0.0;    // mu(hi)
};

// Over n >= 2 evenly spaced y_k from lo to hi inclusive.
SampleSums sampleSums(std::span<const Term> terms, std::span<const double> clip, double lo, double hi, int n) {
  SampleSums s;
  const double step = (hi - lo) / (n - 1);
  s.first = aggregateMembership(terms, clip, lo);
  s.sum = s.first;
  s.moment = lo * s.first;
  double mu = s.first;
  for (int k = 1; k < n; ++k) {
    const double y = k == n - 1 ? hi : lo + k * step;
    mu = aggregateMembership(terms, clip, y);
    s.sum += mu;
    s.moment += y * mu;
  }
  s.last = mu;
  return s;
}
}  // namespace

CentroidResult sampledCentroid(std::span<const Term> terms, std::span<const double> clip, double lo, double hi, int n) {
  CentroidResult result;
  if (n < 2) return result;
  const SampleSums s = sampleSums(terms, clip, lo, hi, n);
  result.area = s.sum;
  result.centroid = s.sum > 0.0 ? s.moment / s.sum : 0.0;
  return result;
}

CentroidResult sampledTrapzCentroid(std::span<const Term> terms, std::span<const double> clip, double lo, double hi, int n) {
  CentroidResult result;
  if (n < 2) return result;
  const SampleSums s = sampleSums(terms, clip, lo, hi, n);
  // The trapezoidal rule: the two end samples weigh 1/2.
  const double sum = s.sum - 0.5 * (s.first + s.last);
  const double moment = s.moment - 0.5 * (lo * s.first + hi * s.last);
  result.area = sum * (hi - lo) / (n - 1);  // trapz(y, mu), an integral like the exact mode's area
  result.centroid = sum > 0.0 ? moment / sum : 0.0;
  return result;
}

}  // namespace stepfis::fis
