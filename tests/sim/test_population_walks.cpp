// A population person's walk plans (sim/population.h): the design walks and
// the walks at a length between them, each with a seed of its own.
#include <gtest/gtest.h>

#include <set>

#include "sim/population.h"

using namespace stepfis;

TEST(PopulationWalks, DesignWalksAreTheElevenOfTheProtocol) {
  const sim::Person p = sim::drawPerson(sim::PopulationKind::Development, 3);
  const auto walks = sim::markerWalks(p);
  ASSERT_EQ(walks.size(), 11U);
  EXPECT_EQ(walks.front().name, "marker-30cm-1.0hz");
  EXPECT_EQ(walks.back().name, "marker-90cm-2.0hz");
  for (std::size_t i = 0; i < walks.size(); ++i) {
    EXPECT_EQ(walks[i].options.seed, p.seed + 1 + i) << walks[i].name;
    EXPECT_EQ(walks[i].options.steps, 20);
    EXPECT_DOUBLE_EQ(walks[i].options.stepLengthCm.value_or(0.0), walks[i].markerStepLengthCm);
  }
}

TEST(PopulationWalks, IntermediateWalksHaveTheirOwnSeeds) {
  const sim::Person p = sim::drawPerson(sim::PopulationKind::HeldOut, 5);
  std::set<std::uint64_t> seeds;
  for (const auto& plans : {sim::markerWalks(p), sim::freeWalks(p)})
    for (const sim::PlannedWalk& w : plans) seeds.insert(w.options.seed);
  const std::size_t before = seeds.size();
  for (int index = 0; index < 3; ++index) {
    const auto extra = sim::intermediateMarkerWalks(p, 67.5, index);
    ASSERT_EQ(extra.size(), 2U);
    EXPECT_EQ(extra[0].name, "marker-67.5cm-1.5hz");
    EXPECT_DOUBLE_EQ(extra[1].cadenceHz, 2.0);
    for (const sim::PlannedWalk& w : extra) {
      EXPECT_TRUE(w.marker);
      EXPECT_DOUBLE_EQ(w.options.stepLengthCm.value_or(0.0), 67.5);
      EXPECT_DOUBLE_EQ(w.options.cadenceHz.value_or(0.0), w.cadenceHz);
      EXPECT_EQ(w.options.kind, io::RecordingKind::Marker);
      seeds.insert(w.options.seed);
    }
  }
  EXPECT_EQ(seeds.size(), before + 6) << "an intermediate walk reuses another walk's seed";
}
