// validateTuneOptions: the one check of the tuning options that the CLI, the
// workbench's panel and tune() share, and the recommended set as settings.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>
#include <string>

#include "tuning/recommended_options.h"
#include "tuning/tune_options_check.h"
#include "tuning/tuner.h"
#include "support/text.h"

using namespace stepfis::tuning;

namespace {

std::string problemText(const TuneOptions& o) {
  const auto p = validateTuneOptions(o);
  return p ? p->message : std::string();
}

using stepfis::testing::contains;

}  // namespace

TEST(TuneOptionsCheck, DefaultsAndRecommendedPass) {
  EXPECT_EQ(validateTuneOptions(TuneOptions{}), std::nullopt);
  EXPECT_EQ(validateTuneOptions(recommendedOptions()), std::nullopt);
}

TEST(TuneOptionsCheck, EachLimitIsInclusiveOrExclusiveAsDeclared) {
  TuneOptions o;
  o.starts = static_cast<int>(kStartsLimits.max);
  EXPECT_EQ(validateTuneOptions(o), std::nullopt);
  o.starts = static_cast<int>(kStartsLimits.max) + 1;
  const auto p = validateTuneOptions(o);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->field, TuneOptionField::Starts);
  EXPECT_EQ(p->message, "--starts must be an integer in [1, 1000]");

  o = {};
  o.map.minWidth = kMinWidthLimits.max;  // excluded
  EXPECT_EQ(problemText(o), "--min-width must be a number in [0, 0.5)");
  o.map.minWidth = 0.49;
  EXPECT_EQ(validateTuneOptions(o), std::nullopt);

  o = {};
  o.objective.huberDeltaCm = 0.0;  // excluded: "no Huber" is an empty optional
  EXPECT_TRUE(contains(problemText(o), "--huber must be a number in (0, 1000]")) << problemText(o);
  o.objective.huberDeltaCm = 4.0;
  EXPECT_EQ(validateTuneOptions(o), std::nullopt);
}

TEST(TuneOptionsCheck, StrengthSpacingAndAnchorHaveTheirRanges) {
  TuneOptions o;
  o.objective.smoothnessStrengthPower = kStrengthSpacingLimits.max;
  o.objective.anchorWeight = kAnchorLimits.max;
  EXPECT_EQ(validateTuneOptions(o), std::nullopt);
  o.objective.smoothnessStrengthPower = 1.5;
  EXPECT_EQ(problemText(o), "--strength-power must be a number in [0, 1]");
  o.objective.smoothnessStrengthPower = 0.33;
  o.objective.anchorWeight = -1.0;
  const auto p = validateTuneOptions(o);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->field, TuneOptionField::Anchor);
  EXPECT_TRUE(contains(p->message, "--anchor")) << p->message;
}

TEST(TuneOptionsCheck, NonFiniteNumbersAreRefused) {
  TuneOptions o;
  o.objective.pullWeight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(contains(problemText(o), "--pull")) << problemText(o);
  o = {};
  o.maxTimeS = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(contains(problemText(o), "--max-time")) << problemText(o);
}

TEST(TuneOptionsCheck, CombinationsNameBothFields) {
  TuneOptions o;
  o.ensemble = 2;
  o.starts = 2;
  EXPECT_EQ(problemText(o), "--ensemble and --starts do not combine: give one");
  o = {};
  o.monotone = true;
  const auto p = validateTuneOptions(o);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->field, TuneOptionField::Monotone);
  EXPECT_TRUE(contains(p->message, "--monotone needs --rules")) << p->message;
}

TEST(TuneOptionsCheck, TheCallerNamesTheField) {
  TuneOptions o;
  o.ensemble = 0;
  const auto p = validateTuneOptions(o, [](TuneOptionField f) { return f == TuneOptionField::Ensemble ? "'members'" : "?"; });
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->message, "'members' must be an integer in [1, 100]");
}

TEST(TuneOptionsCheck, UnknownAlgorithmIsReportedWithTheValidOnes) {
  TuneOptions o;
  o.algorithm = "BFGS";
  const std::string m = problemText(o);
  EXPECT_TRUE(contains(m, "--algorithm: unknown algorithm 'BFGS'")) << m;
  EXPECT_TRUE(contains(m, "LN_BOBYQA")) << m;
}

TEST(RecommendedSettings, ListExactlyWhereRecommendedDiffersFromTheDefaults) {
  const auto settings = recommendedSettings();
  EXPECT_EQ(joinSettings(settings, cliOptionName, " "),
            "--rules --monotone --pull 5 --smoothness 3 --transient-weight 0.36 --ensemble 8");
  // Setting them on the defaults gives recommendedOptions() back.
  TuneOptions o;
  for (const OptionSetting& s : settings) {
    switch (s.field) {
      case TuneOptionField::SearchRules: o.searchRules = true; break;
      case TuneOptionField::Monotone: o.monotone = true; break;
      case TuneOptionField::Pull: o.objective.pullWeight = std::stod(s.value); break;
      case TuneOptionField::Smoothness: o.objective.smoothnessWeight = std::stod(s.value); break;
      case TuneOptionField::TransientWeight: o.objective.transientWeight = std::stod(s.value); break;
      case TuneOptionField::Ensemble: o.ensemble = std::stoi(s.value); break;
      default: ADD_FAILURE() << "unexpected field " << tuneOptionName(s.field);
    }
  }
  const TuneOptions r = recommendedOptions();
  EXPECT_EQ(o.objective.pullWeight, r.objective.pullWeight);
  EXPECT_EQ(o.objective.smoothnessWeight, r.objective.smoothnessWeight);
  EXPECT_EQ(o.objective.transientWeight, r.objective.transientWeight);
  EXPECT_EQ(o.ensemble, r.ensemble);
}

TEST(PullCandidateList, ReadsCommaSeparatedNumbersWithSpaces) {
  EXPECT_EQ(parseWeightList("5,1000,1e5"), (std::vector<double>{5.0, 1000.0, 100000.0}));
  EXPECT_EQ(parseWeightList(" 5 , 1000 "), (std::vector<double>{5.0, 1000.0}));
  EXPECT_TRUE(parseWeightList("").empty());
  EXPECT_TRUE(parseWeightList("   ").empty());
  EXPECT_EQ(weightListText({5.0, 1000.0, 100000.0}), "5,1000,100000");
  EXPECT_EQ(parseWeightList(weightListText({0.5, 2.0})), (std::vector<double>{0.5, 2.0}));
}

TEST(PullCandidateList, NamesTheFirstItemThatIsNotANumber) {
  for (const auto& [text, item] : std::vector<std::pair<std::string, std::string>>{
           {"5,abc,7", "'abc'"}, {"5,,7", "''"}, {"5,", "''"}, {"5 1000", "'5 1000'"}, {"1e5x", "'1e5x'"}}) {
    try {
      (void)parseWeightList(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(item + " is not a number"), std::string::npos) << text << ": " << e.what();
    }
  }
}
