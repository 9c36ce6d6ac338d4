#include "tuning/walk_coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tuning/median.h"
#include "tuning/objective.h"
#include "tuning/walk_selection.h"

namespace stepfis::tuning {

namespace {

// A floor for the spreads: a walk of identical steps must not make every
// other walk "far".
constexpr double kMinLogStrengthSd = 0.01;
constexpr double kMinFrequencySdHz = 0.005;

// The steady part of a walk's steps, as the objective counts gait initiation
// and termination (one road: ObjectiveOptions' defaults).
std::pair<std::size_t, std::size_t> steadyRange(std::size_t n) {
  const ObjectiveOptions defaults;
  const auto first = static_cast<std::size_t>(defaults.initiationSteps);
  const auto last = static_cast<std::size_t>(defaults.terminationSteps);
  if (n <= first + last) return {0, 0};
  return {first, n - last};
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

// One design length: its walks by cadence, and its pooled step-to-step spreads.
struct LengthGroup {
  double lengthCm = 0.0;
  std::vector<const fis::TuningWalk*> walks;  // by frequency
  double logStrengthSd = 0.0;
  double frequencySdHz = 0.0;

  [[nodiscard]] bool holdsCadence(double f) const {
    const double margin = kCadenceMarginSpreads * frequencySdHz;
    return f >= walks.front()->frequencyHz - margin && f <= walks.back()->frequencyHz + margin;
  }
  // ln g of this length's walks at cadence f: linear between its walks' cadences, flat beyond.
  [[nodiscard]] double logStrengthAt(double f) const {
    if (f <= walks.front()->frequencyHz) return std::log(walks.front()->strengthG);
    for (std::size_t i = 1; i < walks.size(); ++i) {
      const fis::TuningWalk& a = *walks[i - 1];
      const fis::TuningWalk& b = *walks[i];
      if (f <= b.frequencyHz) {
        const double t = b.frequencyHz > a.frequencyHz ? (f - a.frequencyHz) / (b.frequencyHz - a.frequencyHz) : 0.0;
        return std::log(a.strengthG) + t * (std::log(b.strengthG) - std::log(a.strengthG));
      }
    }
    return std::log(walks.back()->strengthG);
  }
};

std::vector<LengthGroup> lengthGroupsOf(std::span<const fis::TuningWalk> tuningWalks) {
  std::vector<const fis::TuningWalk*> byLength;
  for (const fis::TuningWalk& w : tuningWalks) byLength.push_back(&w);
  std::sort(byLength.begin(), byLength.end(), [](auto* a, auto* b) { return a->lengthCm < b->lengthCm; });
  std::vector<LengthGroup> groups;
  for (const fis::TuningWalk* w : byLength) {
    if (groups.empty() || w->lengthCm > groups.back().lengthCm * (1.0 + kSameMarkerLengthTolerance))
      groups.push_back({w->lengthCm, {}, 0.0, 0.0});
    groups.back().walks.push_back(w);
  }
  for (LengthGroup& g : groups) {
    double lengthSum = 0.0, varG = 0.0, varF = 0.0;
    for (const fis::TuningWalk* w : g.walks) {
      lengthSum += w->lengthCm;
      varG += w->logStrengthSd * w->logStrengthSd;
      varF += w->frequencySdHz * w->frequencySdHz;
    }
    const auto n = static_cast<double>(g.walks.size());
    g.lengthCm = lengthSum / n;
    g.logStrengthSd = std::max(kMinLogStrengthSd, std::sqrt(varG / n));
    g.frequencySdHz = std::max(kMinFrequencySdHz, std::sqrt(varF / n));
    std::sort(g.walks.begin(), g.walks.end(), [](auto* a, auto* b) { return a->frequencyHz < b->frequencyHz; });
  }
  return groups;
}

// A length's strength at the walk's cadence and the walk's distance from it.
struct Bracket {
  const LengthGroup* group;
  double logStrength;
  double spreads;  // signed: + when the walk is stronger
};

WalkCoverage placeAmong(std::vector<Bracket> at, WalkCoverage c) {
  const double lg = std::log(c.strengthG);
  const auto nearest = std::min_element(at.begin(), at.end(), [](const Bracket& a, const Bracket& b) {
    return std::abs(a.spreads) < std::abs(b.spreads);
  });
  c.nearLengthCm = nearest->group->lengthCm;
  c.spreads = std::abs(nearest->spreads);
  if (c.spreads <= kOnLengthSpreads) {
    c.kind = CoverageKind::OnLength;
    return c;
  }
  std::sort(at.begin(), at.end(), [](const Bracket& a, const Bracket& b) { return a.logStrength < b.logStrength; });
  if (lg < at.front().logStrength) {
    c.kind = CoverageKind::BelowShortest;
    return c;
  }
  if (lg > at.back().logStrength) {
    c.kind = CoverageKind::AboveLongest;
    return c;
  }
  for (std::size_t i = 1; i < at.size(); ++i) {
    if (lg > at[i].logStrength) continue;
    const Bracket& lo = at[i - 1];
    const Bracket& hi = at[i];
    c.kind = CoverageKind::BetweenLengths;
    c.nearLengthCm = std::abs(lo.spreads) <= std::abs(hi.spreads) ? lo.group->lengthCm : hi.group->lengthCm;
    c.otherLengthCm = c.nearLengthCm == lo.group->lengthCm ? hi.group->lengthCm : lo.group->lengthCm;
    c.position = (lg - lo.logStrength) / (hi.logStrength - lo.logStrength);
    if (lo.group->lengthCm > hi.group->lengthCm) c.position = 1.0 - c.position;
    return c;
  }
  return c;
}

std::string number(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string cm(double v) { return number("%.0f cm", v); }

}  // namespace

std::vector<fis::TuningWalk> summarizeTuningWalks(const std::vector<TrialData>& trials) {
  std::vector<fis::TuningWalk> walks;
  for (const TrialData& t : trials) {
    const std::size_t n = std::min(t.steps.size(), t.targetCm.size());
    const auto [begin, end] = steadyRange(n);
    std::vector<double> f, lg, target;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(t.targetCm[i]) || !(t.steps[i].strengthG > 0.0)) continue;
      f.push_back(t.steps[i].frequencyHz);
      lg.push_back(std::log(t.steps[i].strengthG));
      target.push_back(t.targetCm[i]);
    }
    if (static_cast<int>(f.size()) < kMinCoverageSteps) continue;
    double sum = 0.0;
    for (double x : target) sum += x;
    walks.push_back({sum / static_cast<double>(target.size()), median(f), std::exp(median(lg)), sd(lg), sd(f),
                     static_cast<int>(f.size())});
  }
  std::stable_sort(walks.begin(), walks.end(), [](const auto& a, const auto& b) { return a.lengthCm < b.lengthCm; });
  return walks;
}

std::vector<double> tuningLengthsCm(std::span<const fis::TuningWalk> tuningWalks) {
  std::vector<double> lengths;
  for (const LengthGroup& g : lengthGroupsOf(tuningWalks)) lengths.push_back(g.lengthCm);
  return lengths;
}

std::string tuningLengthsText(std::span<const fis::TuningWalk> tuningWalks) {
  const std::vector<double> lengths = tuningLengthsCm(tuningWalks);
  std::string text;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (i > 0) text += i + 1 == lengths.size() ? " and " : ", ";
    text += number("%.0f", lengths[i]);
  }
  return lengths.empty() ? text : text + " cm";
}

WalkCoverage pointCoverage(std::span<const fis::TuningWalk> tuningWalks, double frequencyHz, double strengthG, int steps) {
  WalkCoverage c;
  c.frequencyHz = frequencyHz;
  c.strengthG = strengthG;
  c.steps = steps;
  if (tuningWalks.empty() || steps < kMinCoverageSteps || !(strengthG > 0.0)) return c;
  const std::vector<LengthGroup> groups = lengthGroupsOf(tuningWalks);
  std::vector<Bracket> at;
  for (const LengthGroup& g : groups) {
    if (!g.holdsCadence(frequencyHz)) continue;
    const double lg = g.logStrengthAt(frequencyHz);
    at.push_back({&g, lg, (std::log(strengthG) - lg) / g.logStrengthSd});
  }
  if (at.empty()) {
    c.kind = CoverageKind::OutsideCadence;
    return c;
  }
  return placeAmong(std::move(at), c);
}

WalkCoverage walkCoverage(std::span<const fis::TuningWalk> tuningWalks, std::span<const signal::StepFeatures> walkSteps) {
  const auto [begin, end] = steadyRange(walkSteps.size());
  std::vector<double> f, lg;
  for (std::size_t i = begin; i < end; ++i) {
    if (!(walkSteps[i].strengthG > 0.0)) continue;
    f.push_back(walkSteps[i].frequencyHz);
    lg.push_back(std::log(walkSteps[i].strengthG));
  }
  if (f.empty()) return pointCoverage(tuningWalks, 0.0, 0.0, 0);
  return pointCoverage(tuningWalks, median(f), std::exp(median(lg)), static_cast<int>(f.size()));
}

std::string coverageText(const WalkCoverage& c) {
  const std::string where = "steady steps (" + number("%.2f Hz", c.frequencyHz) + ", " + number("%.1f g", c.strengthG) + ")";
  const std::string spreads = number("%.1f", c.spreads) + " step spreads";
  switch (c.kind) {
    case CoverageKind::OnLength:
      return where + " on the " + cm(c.nearLengthCm) + " tuning walks (" + spreads + " away)";
    case CoverageKind::BetweenLengths: {
      const double shorter = std::min(c.nearLengthCm, c.otherLengthCm), longer = std::max(c.nearLengthCm, c.otherLengthCm);
      return where + " between the " + number("%.0f", shorter) + " and " + cm(longer) + " tuning walks (" +
             number("%.0f", 100.0 * c.position) + " % of the way, " + spreads + " from the " + cm(c.nearLengthCm) +
             " walks): no tuning walk holds the model there, its estimate is the model's interpolation";
    }
    case CoverageKind::BelowShortest:
      return where + " weaker than the " + cm(c.nearLengthCm) + " tuning walks at this cadence (" + spreads +
             "): the model extrapolates";
    case CoverageKind::AboveLongest:
      return where + " stronger than the " + cm(c.nearLengthCm) + " tuning walks at this cadence (" + spreads +
             "): the model extrapolates";
    case CoverageKind::OutsideCadence:
      return where + " at a cadence no design length was walked at: the model extrapolates";
    case CoverageKind::Unknown:
      break;
  }
  return c.steps < kMinCoverageSteps ? "too few steady steps (" + std::to_string(c.steps) + ") to place the walk" : "";
}

std::string coverageLabel(const WalkCoverage& c) {
  switch (c.kind) {
    case CoverageKind::OnLength: return "on " + cm(c.nearLengthCm);
    case CoverageKind::BetweenLengths: {
      const double shorter = std::min(c.nearLengthCm, c.otherLengthCm), longer = std::max(c.nearLengthCm, c.otherLengthCm);
      return number("%.0f", shorter) + "-" + cm(longer) + " (" + number("%.0f", 100.0 * c.position) + " %)";
    }
    case CoverageKind::BelowShortest: return "below " + cm(c.nearLengthCm);
    case CoverageKind::AboveLongest: return "above " + cm(c.nearLengthCm);
    case CoverageKind::OutsideCadence: return "outside cadences";
    case CoverageKind::Unknown: break;
  }
  return "";
}

std::string_view coverageKindName(CoverageKind kind) noexcept {
  switch (kind) {
    case CoverageKind::OnLength: return "on_length";
    case CoverageKind::BetweenLengths: return "between_lengths";
    case CoverageKind::BelowShortest: return "below_shortest";
    case CoverageKind::AboveLongest: return "above_longest";
    case CoverageKind::OutsideCadence: return "outside_cadence";
    case CoverageKind::Unknown: break;
  }
  return "unknown";
}

}  // namespace stepfis::tuning
