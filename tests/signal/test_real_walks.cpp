// Step counting on real walks, scored by the evaluate library as `stepfis
// evaluate` scores them: movingreality-lumbar (28 treadmill walks of 7
// people after stroke, mounting not given) per person, and mobgap-lab.
// Floors are the measured figures less a few steps (docs/signal-chain.md); the
// issue's target is >= 98 % for every person.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "evaluate/evaluate_recording.h"
#include "evaluate/evaluate_summary.h"
#include "io/recording_reader.h"
#include "io/recording_kind.h"
#include "signal/mounting.h"
#include "subject/process.h"
#include "subject/subject.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {

fs::path datasetDir(const std::string& name) { return fs::path(STEPFIS_SHARED_DIR) / "datasets" / name; }

std::vector<io::Recording> readAll(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<io::Recording> out;
  for (const auto& f : files) out.push_back(io::readRecording(f));
  return out;
}

std::vector<evaluate::EvaluationSummary> perPerson(const std::vector<io::Recording>& recs,
                                                   const evaluate::EvaluateOptions& options) {
  std::vector<evaluate::RecordingEvaluation> rows;
  for (const auto& r : recs) rows.push_back(evaluate::evaluateRecording(r, nullptr, options));
  return evaluate::summarize(rows, evaluate::GroupBy::Subject);
}

void checkFloors(const std::vector<evaluate::EvaluationSummary>& people, const std::map<std::string, double>& floor) {
  int reference = 0, error = 0;
  for (const auto& p : people) {
    ASSERT_TRUE(p.countAccuracyPercent()) << p.group;
    std::printf("  %-8s reference %5d  in windows %5d  count %.1f %%\n", p.group.c_str(), p.reference,
                p.detectedInWindow, *p.countAccuracyPercent());
    ASSERT_TRUE(floor.count(p.group)) << "unexpected person " << p.group;
    EXPECT_GE(*p.countAccuracyPercent(), floor.at(p.group)) << p.group;
    reference += p.reference;
    error += p.countError;
  }
  EXPECT_EQ(people.size(), floor.size());
  std::printf("  all: %.1f %%\n", 100.0 * (1.0 - static_cast<double>(error) / reference));
}

}  // namespace

TEST(RealWalksMovingReality, EstimatedMountingCountsPerPerson) {
  const fs::path dir = datasetDir("movingreality-lumbar");
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no movingreality-lumbar under " << dir;
  // Measured (estimated mounting, default chain): pp01 98.6, pp02 100.0,
  // pp05 99.1, pp06 99.7, pp07 99.7, pp08 99.8, pp09 98.7 %; before the
  // stride rhythm (signal/stride_autocorrelation.h) 88.4, 100.0, 98.7, 99.7,
  // 99.7, 99.6, 97.0 %; before the two-step rhythm and the merge of short intervals 81.2, 99.9, 97.0, 97.4,
  // 99.2, 98.2, 86.8 %; before the limping and stale-rhythm rules 61.6, 69.0,
  // 91.1, 40.1, 97.7, 97.8, 37.6 %. Floors a few steps below the measured
  // figures, so a regression of the step detector fails here.
  checkFloors(perPerson(readAll(dir), {}), {{"mr-pp01", 98.0},
                                            {"mr-pp02", 99.8},
                                            {"mr-pp05", 98.8},
                                            {"mr-pp06", 99.4},
                                            {"mr-pp07", 99.4},
                                            {"mr-pp08", 99.5},
                                            {"mr-pp09", 98.3}});
}

TEST(RealWalksMovingReality, HandMountingCountsPerPerson) {
  const fs::path dir = datasetDir("movingreality-lumbar");
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no movingreality-lumbar under " << dir;
  // Every walk's sensor: x up, forward along -z (checked by eye on the
  // signals of two walks per person: Vx swings once per step, its valleys at
  // the other foot's mid-swing). Measured: pp01 98.6, pp02 100.0, pp05 99.4,
  // pp06 99.6, pp07 99.2, pp08 99.8, pp09 98.5 % (before the stride rhythm
  // 89.2, 100.0, 98.9, 99.6, 99.2, 99.5, 96.3 %; before the two-step rhythm
  // and the merge: 81.8, 99.9, 98.1, 95.3, 99.2, 97.9, 84.1 %).
  evaluate::EvaluateOptions hand;
  hand.subject.overrides.sensorToBody = signal::parseSensorToBody("-z,+y,+x");
  checkFloors(perPerson(readAll(dir), hand), {{"mr-pp01", 98.0},
                                              {"mr-pp02", 99.8},
                                              {"mr-pp05", 99.0},
                                              {"mr-pp06", 99.3},
                                              {"mr-pp07", 98.9},
                                              {"mr-pp08", 99.5},
                                              {"mr-pp09", 98.1}});
}

TEST(RealWalksMobgap, Test5WithinOneStepTest11Matched) {
  const fs::path dir = datasetDir("mobgap-lab");
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no mobgap-lab under " << dir;
  int matched = 0, total = 0, inBouts = 0;
  for (const auto& rec : readAll(dir)) {
    const auto e = evaluate::evaluateRecording(rec, nullptr, {});
    if (rec.stem().find("-test5-") != std::string::npos) {
      ASSERT_TRUE(e.steps.reference && e.steps.detectedInWindow) << rec.stem();
      EXPECT_LE(std::abs(*e.steps.detectedInWindow - *e.steps.reference), 1) << rec.stem();
    } else {
      matched += e.steps.matched;
      total += e.steps.referenceSteps;
      inBouts += e.steps.detectedInReferenced;
    }
  }
  std::printf("  test11: %d of %d matched, %d detected inside the bouts\n", matched, total, inBouts);
  EXPECT_GE(matched, 116);
  EXPECT_LE(inBouts, total + total / 10);
}

namespace {

// One configuration of the short-interval merge, scored on every person and
// checked against the constraints every fold keeps: mobgap-lab test5 every walk
// within one step, test11 >= 116 true steps matched, the demo subject's walks
// every one exact.
struct Candidate {
  signal::SignalConfig config;
  std::map<std::string, std::pair<int, int>> person;  // count error, reference
  bool keepsConstraints = true;
};

// The constraints alone when mr is empty.
Candidate score(const signal::SignalConfig& config, const std::vector<io::Recording>& mr,
                const std::vector<io::Recording>& mobgap, const std::vector<io::Recording>& demo,
                const subject::Subject& demoSubject) {
  Candidate c{config, {}, true};
  evaluate::EvaluateOptions o;
  o.config = config;
  if (!mr.empty())
    for (const auto& p : perPerson(mr, o)) c.person[p.group] = {p.countError, p.reference};
  int matched = 0;
  for (const auto& rec : mobgap) {
    const auto e = evaluate::evaluateRecording(rec, nullptr, o);
    if (rec.stem().find("-test5-") != std::string::npos)
      c.keepsConstraints = c.keepsConstraints && std::abs(*e.steps.detectedInWindow - *e.steps.reference) <= 1;
    else
      matched += e.steps.matched;
  }
  c.keepsConstraints = c.keepsConstraints && matched >= 116;
  subject::ProcessOptions po;
  po.signal = o.config;
  for (const auto& rec : demo)
    c.keepsConstraints = c.keepsConstraints &&
                         static_cast<int>(subject::processRecording(rec, demoSubject, po).steps.size()) == *rec.info.referenceStepCount;
  return c;
}

double percent(std::pair<int, int> errorAndReference) {
  return 100.0 * (1.0 - static_cast<double>(errorAndReference.first) / errorAndReference.second);
}

struct RealSets {
  std::vector<io::Recording> mr, mobgap, demo;
  subject::Subject demoSubject;
};

// nullopt when the datasets are absent.
std::optional<RealSets> readRealSets() {
  const fs::path dir = datasetDir("movingreality-lumbar"), mob = datasetDir("mobgap-lab");
  const fs::path demoDir = fs::path(STEPFIS_SOURCE_DIR) / "recordings" / "demo-subject";
  if (!fs::is_directory(dir) || !fs::is_directory(mob)) return std::nullopt;
  RealSets sets{readAll(dir), readAll(mob), {}, subject::loadSubject(fs::path(STEPFIS_SOURCE_DIR) / "subject_profiles" / "demo-subject.json")};
  for (auto& r : readAll(demoDir))
    if (r.info.referenceStepCount && io::isWalk(r.info.kind)) sets.demo.push_back(std::move(r));
  return sets;
}

// Each fold: the candidate with the least count error on the six others
// (among those keeping the constraints), its held-out figure against the floor.
template <typename Describe>
void checkLeaveOnePersonOut(const std::vector<Candidate>& grid, const std::map<std::string, double>& floor,
                            Describe describe) {
  for (const auto& [out, unused] : grid.front().person) {
    const Candidate* best = nullptr;
    long bestError = 0;
    for (const auto& c : grid) {
      if (!c.keepsConstraints) continue;
      long error = 0;
      for (const auto& [who, e] : c.person)
        if (who != out) error += e.first;
      if (!best || error < bestError) best = &c, bestError = error;
    }
    ASSERT_NE(best, nullptr);
    std::printf("  held out %s: chosen %s, held-out %.1f %%; in-sample", out.c_str(), describe(best->config).c_str(),
                percent(best->person.at(out)));
    for (const auto& [who, e] : best->person)
      if (who != out) std::printf(" %s %.1f", who.c_str() + 3, percent(e));
    std::printf("\n");
    EXPECT_GE(percent(best->person.at(out)), floor.at(out)) << out;
  }
}

}  // namespace

TEST(RealWalksMovingReality, MergeChosenLeaveOnePersonOut) {
  // The merge's two fractions chosen on six people (least count error, subject
  // to the constraints above), counted on the seventh, for each of the seven
  // folds (the rest of the chain at its defaults). The held-out figure must
  // reach the floor for every person: a choice that only fits the people it
  // was chosen on fails here.
  const auto sets = readRealSets();
  if (!sets) GTEST_SKIP() << "no movingreality-lumbar or mobgap-lab under " << datasetDir("");
  std::vector<Candidate> grid;
  const auto merge = [&](double f, double d) {
    signal::SignalConfig c;
    c.mergeShortIntervalRatio = f;
    c.mergeValleyDepthRatio = d;
    grid.push_back(score(c, sets->mr, sets->mobgap, sets->demo, sets->demoSubject));
  };
  merge(0.0, 0.3);  // the merge off
  for (double f : {0.7, 0.8})
    for (double d : {0.2, 0.25, 0.3, 0.35, 0.4}) merge(f, d);
  checkLeaveOnePersonOut(grid,
                         {{"mr-pp01", 98.0}, {"mr-pp02", 99.8}, {"mr-pp05", 98.8}, {"mr-pp06", 99.4},
                          {"mr-pp07", 99.4}, {"mr-pp08", 99.5}, {"mr-pp09", 98.3}},
                         [](const signal::SignalConfig& c) {
                           char text[64];
                           std::snprintf(text, sizeof text, "F %.2f D %.2f", c.mergeShortIntervalRatio, c.mergeValleyDepthRatio);
                           return std::string(text);
                         });
}

TEST(RealWalksMovingReality, StrideRhythmChosenLeaveOnePersonOut) {
  // The stride rhythm's three constants (SignalConfig::mergeStrideStepRatio G,
  // splitStrideStepRatio S, strideMinCoefficient C). The full study
  // (docs/signal-chain.md) admitted only points whose grid neighbours also
  // keep the constraints: mobgap test11 falls to 115 at G 0.9, at S 1.5 and
  // at C 0.25, so G <= 0.85 with S <= 1.4 and C >= 0.3 keep them, and the
  // robust points are G <= 0.8, S <= 1.3, C >= 0.35. Here: the shipped
  // defaults' six neighbours keep the constraints, and the choice among the
  // robust points is repeated per fold.
  const auto sets = readRealSets();
  if (!sets) GTEST_SKIP() << "no movingreality-lumbar or mobgap-lab under " << datasetDir("");
  const signal::SignalConfig shipped;
  for (const auto& [dg, ds, dc] : std::vector<std::tuple<double, double, double>>{
           {0.05, 0, 0}, {-0.05, 0, 0}, {0, 0.1, 0}, {0, -0.1, 0}, {0, 0, 0.05}, {0, 0, -0.05}}) {
    signal::SignalConfig c = shipped;
    c.mergeStrideStepRatio += dg;
    c.splitStrideStepRatio += ds;
    c.strideMinCoefficient += dc;
    EXPECT_TRUE(score(c, {}, sets->mobgap, sets->demo, sets->demoSubject).keepsConstraints)
        << "G " << c.mergeStrideStepRatio << " S " << c.splitStrideStepRatio << " C " << c.strideMinCoefficient;
  }
  std::vector<Candidate> grid;
  signal::SignalConfig off = shipped;
  off.mergeStrideStepRatio = off.splitStrideStepRatio = 0.0;
  grid.push_back(score(off, sets->mr, sets->mobgap, sets->demo, sets->demoSubject));
  for (double g : {0.75, 0.8})
    for (double sr : {1.2, 1.3})
      for (double cf : {0.35, 0.4}) {
        signal::SignalConfig c = shipped;
        c.mergeStrideStepRatio = g;
        c.splitStrideStepRatio = sr;
        c.strideMinCoefficient = cf;
        grid.push_back(score(c, sets->mr, sets->mobgap, sets->demo, sets->demoSubject));
      }
  checkLeaveOnePersonOut(grid,
                         {{"mr-pp01", 98.0}, {"mr-pp02", 99.8}, {"mr-pp05", 98.8}, {"mr-pp06", 99.4},
                          {"mr-pp07", 99.4}, {"mr-pp08", 99.5}, {"mr-pp09", 98.3}},
                         [](const signal::SignalConfig& c) {
                           char text[64];
                           std::snprintf(text, sizeof text, "G %.2f S %.2f C %.2f", c.mergeStrideStepRatio,
                                         c.splitStrideStepRatio, c.strideMinCoefficient);
                           return std::string(text);
                         });
}
