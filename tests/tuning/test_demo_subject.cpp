// The demo subject (simulated recordings, src/sim): tuned on its design
// trials, evaluated on the 50-step validation walks it never saw, against the
// paper's Table 4 figures. Skips when the recordings are not there.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "io/model_file.h"
#include "io/subject_profile.h"
#include "tuning/recommended_options.h"
#include "tuning/table_report.h"
#include "tuning/trial_loader.h"
#include "tuning/tuner.h"
#include "tuning/weinberg.h"

using namespace stepfis;
using namespace stepfis::tuning;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = STEPFIS_SOURCE_DIR;

std::vector<TrialData> load(const std::string& prefix, const LoadOptions& options) {
  std::vector<TrialData> out;
  for (const fs::path& p : walkRecordingsIn(kRoot / "recordings/demo-subject"))
    if (p.stem().string().rfind(prefix, 0) == 0) out.push_back(loadTrial(p, options));
  return out;
}


struct DemoResult {
  Table4Report report;
  std::string table;
  double detectedOnlyErrorPct = 0.0;
};

// Tuned on the design walks, K fitted on the same walks, both evaluated on the validation walks.
std::optional<DemoResult> runDemo(const TuneOptions& tuneOptions = recommendedOptions()) {
  const fs::path profileFile = kRoot / "subject_profiles/demo-subject.json";
  if (!fs::exists(profileFile) || !fs::exists(kRoot / "recordings/demo-subject")) return std::nullopt;
  const io::SubjectProfile profile = io::loadProfile(profileFile);
  const LoadOptions options = loadOptionsFor(profile);
  const std::vector<TrialData> design = load("design-", options);
  const std::vector<TrialData> validation = load("validation-", options);
  EXPECT_GE(design.size(), 9u);
  EXPECT_EQ(validation.size(), 9u);
  const fis::Engine start = io::loadModel(io::resolveProfilePath(profileFile, profile.model));
  NullProgress quiet;
  const TuneResult tuned = tune(start, design, tuneOptions, quiet);
  DemoResult r;
  r.report = buildReport(tuned.model, fitWeinberg(design).k, validation);
  r.table = toMarkdown(r.report);
  // The distance over the steps the chain detected (and matched to a true step).
  double reference = 0.0;
  double fuzzy = 0.0;
  for (std::size_t t = 0; t < validation.size(); ++t)
    for (std::size_t i = 0; i < validation[t].targetCm.size(); ++i)
      if (!std::isnan(validation[t].targetCm[i])) {
        reference += validation[t].targetCm[i];
        fuzzy += r.report.rows[t].fuzzy.lengthsCm[i];
      }
  r.detectedOnlyErrorPct = std::abs(fuzzy - reference) / reference * 100.0;
  std::printf("%s\ntotal distance error %.2f %% (reference distance), %.2f %% (detected steps only)\n", r.table.c_str(),
              r.report.fuzzy.distanceErrorPct, r.detectedOnlyErrorPct);
  return r;
}

// The recommended options' run, shared by the tests that read it.
const std::optional<DemoResult>& recommendedDemo() {
  static const std::optional<DemoResult> r = runDemo();
  return r;
}

}  // namespace

TEST(DemoSubject, TunedFuzzyMeetsTheTable4TargetsAndBeatsWeinbergPerStep) {
  const auto& r = recommendedDemo();
  if (!r) GTEST_SKIP() << "no demo-subject recordings";
  EXPECT_LT(r->report.fuzzy.perStepRmseCm, r->report.weinberg.perStepRmseCm) << r->table;
  EXPECT_LE(r->report.fuzzy.maxMeanErrorCm, 1.73) << r->table;    // paper Table 4: worst mean error 1.73 cm
  EXPECT_LE(r->report.fuzzy.distanceErrorPct, 1.4) << r->table;   // paper Table 4: total distance error < 1.4 %
  EXPECT_LT(r->report.fuzzy.meanAbsTrialDistanceErrorPct, r->report.weinberg.meanAbsTrialDistanceErrorPct) << r->table;
}

// The "fuzzy ahead of Weinberg on the total distance error". Weinberg's
// 0.53 % is cancellation (its 30 cm walks ~15 cm a step long, its 90 cm walks
// ~15 cm short); one tuning run's total moved between 0.1 and 3.6 % with
// rounding-level changes, the 8-member ensemble's between -0.32 and +0.39 % over
// 27 nearby runs (docs/tuning.md, "Ensemble").
TEST(DemoSubject, FuzzyAheadOfWeinbergOnTotalDistance) {
  const auto& r = recommendedDemo();
  if (!r) GTEST_SKIP() << "no demo-subject recordings";
  EXPECT_LT(r->report.fuzzy.distanceErrorPct, r->report.weinberg.distanceErrorPct) << r->table;
}

// Not one lucky run: the same at two nearby pulls (27 of 27 in the study).
TEST(DemoSubject, RecommendedHoldsAtNearbyPulls) {
  for (const double pull : {4.9, 5.1}) {
    TuneOptions o = recommendedOptions();
    o.objective.pullWeight = pull;
    const auto r = runDemo(o);
    if (!r) GTEST_SKIP() << "no demo-subject recordings";
    EXPECT_LE(r->report.fuzzy.maxMeanErrorCm, 1.73) << "pull " << pull << "\n" << r->table;
    EXPECT_LE(r->report.fuzzy.distanceErrorPct, 1.4) << "pull " << pull << "\n" << r->table;
    EXPECT_LT(r->report.fuzzy.distanceErrorPct, r->report.weinberg.distanceErrorPct) << "pull " << pull << "\n" << r->table;
  }
}
