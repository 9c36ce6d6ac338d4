// The grids' cover (ObjectiveOptions::gridCover, TuneOptions::gridOverModel):
// the smoothness / anchor / ensemble grid spans the steps' inputs and the cover.
#include <gtest/gtest.h>

#include <algorithm>

#include "synthetic_fixture.h"

#include "fis/paper_model.h"
#include "tuning/objective.h"
#include "tuning/tuner.h"

using namespace stepfis;
using namespace stepfis::tuning;

namespace {

struct Span {
  double f0, f1, g0, g1;
};

Span spanOf(const std::vector<std::pair<double, double>>& grid) {
  Span s{1e300, -1e300, 1e300, -1e300};
  for (const auto& [f, g] : grid) {
    s.f0 = std::min(s.f0, f);
    s.f1 = std::max(s.f1, f);
    s.g0 = std::min(s.g0, g);
    s.g1 = std::max(s.g1, g);
  }
  return s;
}

}  // namespace

TEST(GridCover, ModelBoxIsItsInputRanges) {
  const fis::Engine model = fis::paperTargetSubjectModel();
  const InputBox box = inputBoxOf(model);
  EXPECT_DOUBLE_EQ(box.frequencyLoHz, model.inputs[0].min);
  EXPECT_DOUBLE_EQ(box.frequencyHiHz, model.inputs[0].max);
  EXPECT_DOUBLE_EQ(box.strengthLoG, model.inputs[1].min);
  EXPECT_DOUBLE_EQ(box.strengthHiG, model.inputs[1].max);
}

TEST(GridCover, GridSpansTheStepsAndTheCover) {
  const Span steps = spanOf(Objective::inputGrid(trials(), 6));
  // A cover wider than the steps on every side: the grid's ends are the cover's.
  const InputBox wide{steps.f0 - 0.3, steps.f1 + 0.4, steps.g0 / 2.0, steps.g1 * 2.0};
  const Span covered = spanOf(Objective::inputGrid(trials(), 6, 0.0, wide));
  EXPECT_NEAR(covered.f0, wide.frequencyLoHz, 1e-9);
  EXPECT_NEAR(covered.f1, wide.frequencyHiHz, 1e-9);
  EXPECT_NEAR(covered.g0, wide.strengthLoG, 1e-9);
  EXPECT_NEAR(covered.g1, wide.strengthHiG, 1e-9);
  // A cover inside the steps' box changes nothing.
  const InputBox inside{steps.f0 + 0.1, steps.f1 - 0.1, steps.g0 * 1.1, steps.g1 * 0.9};
  EXPECT_EQ(Objective::inputGrid(trials(), 6, 0.0, inside), Objective::inputGrid(trials(), 6));
}

TEST(GridCover, WidensTheSmoothnessTerm) {
  const fis::Engine model = fis::paperTargetSubjectModel();
  ObjectiveOptions o;
  o.threads = 1;
  o.smoothnessWeight = 1.0;
  const double narrow = Objective(trials(), o).dataLoss(model);
  o.gridCover = inputBoxOf(model);
  EXPECT_NE(Objective(trials(), o).dataLoss(model), narrow) << "the roughness is measured over another grid";
}

TEST(GridCover, OverModelIsTheStartsBoxAsCover) {
  const fis::Engine start = fis::paperTargetSubjectModel();
  TuneOptions o;
  o.maxEvaluations = 150;
  o.workers = 1;
  o.objective.threads = 1;
  o.objective.smoothnessWeight = 3.0;
  o.objective.anchorWeight = 10.0;
  TuneOptions byFlag = o;
  byFlag.gridOverModel = true;
  TuneOptions byBox = o;
  byBox.objective.gridCover = inputBoxOf(start);
  NullProgress quiet;
  const TuneResult a = tune(start, trials(), byFlag, quiet);
  const TuneResult b = tune(start, trials(), byBox, quiet);
  const TuneResult plain = tune(start, trials(), o, quiet);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_NE(a.parameters, plain.parameters) << "the cover changed nothing";
}
