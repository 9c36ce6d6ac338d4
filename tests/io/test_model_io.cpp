// Model files: the stepfis JSON format and MATLAB .fis import/export.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "io/atomic_file.h"
#include "io/fis_file.h"
#include "io/io_error.h"
#include "io/model_file.h"
#include "support/text.h"

using namespace stepfis;
using fis::Engine;

namespace {

const std::filesystem::path kData = std::filesystem::path(STEPFIS_SOURCE_DIR) / "tests" / "data";
const std::filesystem::path kToolkit = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6";

std::filesystem::path tempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("stepfis-model-io-" + std::to_string(::getpid()) + "-" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The IoError a parse throws, or a failure if it throws nothing.
template <class F>
io::IoError ioErrorOf(F&& f) {
  try {
    f();
  } catch (const io::IoError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an IoError";
  return io::IoError("", 0, "", "none");
}

using stepfis::testing::contains;

// A random valid model that uses every feature of the format: any number of
// inputs, triangles, trapezoids and gaussians, shoulders at the range ends,
// negation, don't care, OR, weights, metadata extras, all three defuzzifiers.
Engine richRandomModel(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Engine e;
  e.metadata.name = "random-" + std::to_string(rng() % 1000);
  e.metadata.subject = "S" + std::to_string(rng() % 10);
  e.metadata.notes = "line one\nline two with \"quotes\" and a tab\t and unicode \xC3\xA9";
  e.metadata.provenance = "test";
  e.metadata.extra["tuned_on"] = "2026-12-13";
  e.metadata.extra["objective"] = "rmse";
  const bool gaussOk = rng() % 2 == 0;
  const auto sampledMode = rng() % 2 == 0 ? fis::DefuzzMode::CentroidSampled : fis::DefuzzMode::CentroidSampledTrapz;
  e.defuzzifier = gaussOk ? fis::Defuzzifier{sampledMode, 101 + static_cast<int>(rng() % 500)}
                          : fis::Defuzzifier{fis::DefuzzMode::CentroidExact, 101};
  const int nIn = 1 + static_cast<int>(rng() % 3);
  auto makeVar = [&](const std::string& name, bool allowGauss) {
    fis::Variable v;
    v.name = name;
    v.unit = "u" + name;
    v.min = -10.0 + 20.0 * u(rng);
    v.max = v.min + 1.0 + 50.0 * u(rng);
    const int n = 2 + static_cast<int>(rng() % 5);
    const double w = v.max - v.min;
    std::vector<double> peaks;
    for (int i = 0; i < n; ++i) peaks.push_back(v.min + w * i / (n - 1));
    for (int i = 0; i < n; ++i) {
      const double p = peaks[static_cast<std::size_t>(i)];
      const double step = w / (n - 1);
      const std::string tn = "t" + std::to_string(i);
      const double kind = u(rng);
      if (allowGauss && kind < 0.2) {
        v.terms.push_back(fis::Term::gaussian(tn, 0.2 * step + step * u(rng), p));
      } else if (kind < 0.6) {
        const double a = i == 0 ? (u(rng) < 0.5 ? v.min : v.min - step * u(rng)) : p - step * (1.0 + 0.2 * u(rng));
        const double c = i == n - 1 ? (u(rng) < 0.5 ? v.max : v.max + step * u(rng)) : p + step * (1.0 + 0.2 * u(rng));
        v.terms.push_back(fis::Term::triangle(tn, std::min(a, p), p, std::max(c, p)));
      } else {
        const double half = 0.2 * step * u(rng);
        const double b = i == 0 ? v.min : p - half;
        const double c = i == n - 1 ? v.max : p + half;
        const double a = i == 0 ? (u(rng) < 0.5 ? v.min : v.min - step) : b - step;
        const double d = i == n - 1 ? (u(rng) < 0.5 ? v.max : v.max + step) : c + step;
        v.terms.push_back(fis::Term::trapezoid(tn, a, b, c, d));
      }
    }
    return v;
  };
  for (int k = 0; k < nIn; ++k) e.inputs.push_back(makeVar("in" + std::to_string(k), true));
  e.output = makeVar("out", gaussOk);
  const int nRules = 1 + static_cast<int>(rng() % 12);
  for (int r = 0; r < nRules; ++r) {
    fis::Rule rule;
    for (int k = 0; k < nIn; ++k) {
      const int nt = e.inputs[static_cast<std::size_t>(k)].termCount();
      const int pick = static_cast<int>(rng() % static_cast<unsigned>(nt + 1)) - 1;
      rule.antecedents.push_back({pick, pick >= 0 && rng() % 4 == 0});
    }
    if (rule.antecedents[0].term < 0) rule.antecedents[0].term = 0;
    rule.outputTerm = static_cast<int>(rng() % static_cast<unsigned>(e.output.termCount()));
    rule.weight = rng() % 3 == 0 ? u(rng) : 1.0;
    rule.connective = rng() % 3 == 0 ? fis::Connective::Or : fis::Connective::And;
    e.rules.push_back(rule);
  }
  return e;
}

}  // namespace

TEST(ModelJson, ShippedPaperModelIsPaperTargetSubjectModel) {
  const auto path = std::filesystem::path(STEPFIS_SOURCE_DIR) / "fis_models" / "paper-target-subject.json";
  const Engine loaded = io::loadModel(path);
  EXPECT_TRUE(loaded == fis::paperTargetSubjectModel())
      << "fis_models/paper-target-subject.json drifted from fis::paperTargetSubjectModel(); regenerate it with\n"
         "  stepfis convert (or io::saveModel(fis::paperTargetSubjectModel(), ...))";
  // And the file is byte for byte what the writer produces today.
  EXPECT_EQ(io::readTextFile(path), io::modelToJson(fis::paperTargetSubjectModel()));
}

TEST(ModelJson, PaperModelIsWrittenAsARuleTable) {
  const std::string text = io::modelToJson(fis::paperTargetSubjectModel());
  EXPECT_TRUE(contains(text, "\"rule_table\"")) << text;
  EXPECT_FALSE(contains(text, "\"rules\""));
  EXPECT_TRUE(io::parseModelJson(text, "paper.json") == fis::paperTargetSubjectModel());
}

TEST(ModelJson, RuleListInAnotherOrderStaysAList) {
  Engine e = fis::paperTargetSubjectModel();
  std::reverse(e.rules.begin(), e.rules.end());
  const std::string text = io::modelToJson(e);
  EXPECT_TRUE(contains(text, "\"rules\""));
  EXPECT_TRUE(io::parseModelJson(text, "reversed.json") == e);
}

TEST(ModelJson, RandomModelsRoundTripExactly) {
  std::mt19937 rng(2026);
  int checked = 0;
  for (int m = 0; m < 200; ++m) {
    const Engine e = richRandomModel(rng);
    if (!fis::validate(e).ok()) continue;  // e.g. a rule with only don't-cares made invalid by chance
    const std::string text = io::modelToJson(e);
    const Engine back = io::parseModelJson(text, "random.json");
    ASSERT_TRUE(back == e) << text;
    EXPECT_EQ(io::modelToJson(back), text);
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(ModelJson, AcceptsTermNumbersAndNegationInRules) {
  const std::string text = R"({"format": "stepfis-fis/1",
    "inputs": [{"name": "x", "range": [0, 1], "terms": [
       {"name": "lo", "shape": "triangle", "params": [0, 0, 1]},
       {"name": "hi", "shape": "triangle", "params": [0, 1, 1]}]}],
    "output": {"name": "y", "unit": "cm", "range": [0, 10], "terms": [
       {"name": "small", "shape": "trapezoid", "params": [0, 0, 2, 6]},
       {"name": "big", "shape": "trapezoid", "params": [4, 8, 10, 10]}]},
    "defuzzifier": {"mode": "centroid-sampled", "samples": 101},
    "rules": [{"if": ["lo"], "then": 1}, {"if": [{"not": 1}], "then": "big", "weight": 0.5}]})";
  const Engine e = io::parseModelJson(text, "inline.json");
  ASSERT_EQ(e.rules.size(), 2U);
  EXPECT_EQ(e.rules[0].antecedents[0].term, 0);
  EXPECT_EQ(e.rules[0].outputTerm, 0);
  EXPECT_TRUE(e.rules[1].antecedents[0].negated);
  EXPECT_EQ(e.rules[1].antecedents[0].term, 0);
  EXPECT_EQ(e.rules[1].outputTerm, 1);
  EXPECT_DOUBLE_EQ(e.rules[1].weight, 0.5);
  EXPECT_EQ(e.defuzzifier.mode, fis::DefuzzMode::CentroidSampled);
  EXPECT_TRUE(e.metadata.name.empty());
}

TEST(ModelJson, ErrorsNameTheField) {
  const std::string good = io::modelToJson(fis::paperTargetSubjectModel());
  struct Case {
    std::string from, to, field, words;
  };
  const Case cases[] = {
      {"\"params\": [9.666666666666666, 13.5, 17.333333333333332]", "\"params\": [9.666666666666666, 13.5]",
       "inputs[1].terms[3].params", "takes 3 parameters"},
      {"\"shape\": \"triangle\", \"params\": [0.6, 1.2", "\"shape\": \"bell\", \"params\": [0.6, 1.2", "inputs[0].terms[1].shape",
       "unknown shape 'bell'"},
      {"\"range\": [20.0, 105.0]", "\"range\": [20.0]", "output.range", "expected [min, max]"},
      {"\"range\": [20.0, 105.0]", "\"range\": [20.0, \"105\"]", "output.range[1]", "expected a number"},
      {"[\"MS\", \"M\", \"ML\"", "[\"MS\", \"XX\", \"ML\"", "rule_table[0][1]", "no term 'XX'"},
      {"\"and\": \"min\"", "\"and\": \"prod\"", "methods.and", "'prod' is not supported"},
      {"\"aggregation\": \"max\"", "\"aggregation\": \"sum\"", "methods.aggregation", "not supported"},
      {"\"mode\": \"centroid-exact\"", "\"mode\": \"bisector\"", "defuzzifier.mode", "unknown mode"},
      {"\"samples\": 101", "\"samples\": 1", "defuzzifier.samples", "at least 2"},
      {"\"unit\": \"Hz\"", "\"unit\": \"Hz\", \"colour\": \"red\"", "inputs[0].colour", "unknown field"},
      {"\"format\": \"stepfis-fis/1\"", "\"format\": \"stepfis-fis/2\"", "format", "unsupported format 'stepfis-fis/2'"},
      {"\"format\": \"stepfis-fis/1\",", "", "format", "not a stepfis model file"},
      {"\"name\": \"paper-target-subject\"", "\"name\": 7", "metadata.name", "expected a string"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const io::IoError e = ioErrorOf([&] { (void)io::parseModelJson(text, "model.json"); });
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_TRUE(contains(e.what(), c.words)) << e.what();
    EXPECT_TRUE(contains(e.what(), "model.json")) << e.what();
  }
}

TEST(ModelJson, RulesRefersToInputsInOrder) {
  std::string text = io::modelToJson(fis::paperTargetSubjectModel());
  const auto at = text.find("\"rule_table\"");
  text = text.substr(0, at) + R"("rules": [{"if": ["VL", "VW"], "then": "MS"}, {"if": ["VW", "VL"], "then": "MS"}]})";
  const io::IoError e = ioErrorOf([&] { (void)io::parseModelJson(text, "m.json"); });
  EXPECT_EQ(e.field(), "rules[1].if[0]");
  EXPECT_TRUE(contains(e.what(), "'frequency' has no term 'VW'")) << e.what();
}

TEST(ModelJson, TruncatedAndGarbageJsonGiveFileAndLine) {
  {
    const io::IoError e = ioErrorOf([] { (void)io::loadModel(kData / "model-truncated.json"); });
    EXPECT_TRUE(contains(e.what(), "model-truncated.json")) << e.what();
    EXPECT_GT(e.line(), 5) << e.what();
    EXPECT_TRUE(contains(e.what(), "not valid JSON")) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::loadModel(kData / "model-garbage.json"); });
    EXPECT_EQ(e.line(), 1) << e.what();
    EXPECT_TRUE(contains(e.what(), "model-garbage.json:1")) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::parseModelJson("{\n  \"format\": \"stepfis-fis/1\",\n  \"inputs\": [}", "x.json"); });
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::parseModelJson("{\n  \"format\": \"stepfis-fis/1\",\n  \"x\": 1e999}", "big.json"); });
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_TRUE(contains(e.what(), "overflow")) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::parseModelJson("  \n", "empty.json"); });
    EXPECT_TRUE(contains(e.what(), "empty")) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::parseModelJson("[1, 2]", "array.json"); });
    EXPECT_TRUE(contains(e.what(), "expected a JSON object")) << e.what();
  }
}

TEST(ModelJson, WrongFormatIsRefused) {
  const io::IoError e = ioErrorOf([] { (void)io::loadModel(kData / "model-wrong-format.json"); });
  EXPECT_EQ(e.field(), "format");
  EXPECT_TRUE(contains(e.what(), "fuzzylite-json/6")) << e.what();
}

TEST(ModelJson, EmptyRuleTableIsAnErrorNotASilentModel) {
  const io::IoError e = ioErrorOf([] { (void)io::loadModel(kData / "model-empty-rules.json"); });
  EXPECT_TRUE(contains(e.what(), "invalid")) << e.what();
  EXPECT_TRUE(contains(e.what(), "no rules")) << e.what();
  std::string text = io::modelToJson(fis::paperTargetSubjectModel());
  text = text.substr(0, text.find("\"rule_table\"")) + "\"rules\": []}";
  EXPECT_THROW((void)io::parseModelJson(text, "m.json"), io::IoError);
}

TEST(ModelJson, InvalidModelIsRefusedWithValidatorErrors) {
  Engine bad = fis::paperTargetSubjectModel();
  bad.inputs[1].terms[2].params = {10.0, 8.0, 12.0, 0.0};  // not ordered
  bad.rules[4].weight = 1.5;                                // outside [0, 1]
  const std::string text = io::modelToJson(bad);            // writing an invalid model is allowed (work in progress)
  const io::IoError e = ioErrorOf([&] { (void)io::parseModelJson(text, "bad.json"); });
  EXPECT_TRUE(contains(e.what(), "inputs[1].terms[2]")) << e.what();
  EXPECT_TRUE(contains(e.what(), "not ordered")) << e.what();
  EXPECT_TRUE(contains(e.what(), "rules[4]: weight must be in [0, 1]")) << e.what();
  EXPECT_EQ(e.field(), "inputs[1].terms[2]");
}

TEST(ModelFile, SaveIsAtomicAndFailedSaveKeepsTheOldFile) {
  const auto dir = tempDir();
  const auto path = dir / "m.fis";
  io::saveModel(fis::paperTargetSubjectModel(), path);
  const std::string before = io::readTextFile(path);
  Engine interior = fis::paperTargetSubjectModel();
  interior.inputs[0].terms[2].params = {1.2, 1.2, 2.4, 0.0};  // vertical edge inside the range: no .fis form
  const io::IoError e = ioErrorOf([&] { io::saveModel(interior, path); });
  EXPECT_TRUE(contains(e.what(), "vertical edge")) << e.what();
  EXPECT_EQ(io::readTextFile(path), before);
  EXPECT_THROW(io::saveModel(fis::paperTargetSubjectModel(), dir / "no-such-dir" / "m.json"), io::IoError);
  EXPECT_THROW(io::saveModel(fis::paperTargetSubjectModel(), dir / "m.txt"), io::IoError);
  EXPECT_THROW((void)io::loadModel(dir / "missing.json"), io::IoError);
  // Nothing but the one file is left behind (no temporaries).
  int files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(FisFile, JsonToFisToJsonLosesNothing) {
  std::mt19937 rng(99);
  int checked = 0;
  for (int m = 0; m < 200; ++m) {
    const Engine e = m == 0 ? fis::paperTargetSubjectModel() : richRandomModel(rng);
    if (!fis::validate(e).ok()) continue;
    const std::string fisText = io::fisText(e);
    const io::FisImport imp = io::parseFis(fisText, "m.fis");
    EXPECT_TRUE(imp.unsupported.empty()) << imp.unsupported.front();
    ASSERT_TRUE(imp.engine == e) << fisText;
    EXPECT_EQ(io::modelToJson(imp.engine), io::modelToJson(e));
    ++checked;
  }
  EXPECT_GT(checked, 150);
  // Through files, as a user would.
  const auto dir = tempDir();
  io::saveModel(fis::paperTargetSubjectModel(), dir / "a.json");
  io::saveModel(io::loadModel(dir / "a.json"), dir / "b.fis");
  io::saveModel(io::loadModel(dir / "b.fis"), dir / "c.json");
  EXPECT_EQ(io::readTextFile(dir / "a.json"), io::readTextFile(dir / "c.json"));
  std::filesystem::remove_all(dir);
}

TEST(FisFile, TrapzDefuzzifierTravelsInJsonAndFis) {
  Engine e = fis::paperTargetSubjectModel();
  e.defuzzifier = {fis::DefuzzMode::CentroidSampledTrapz, 51};
  const std::string json = io::modelToJson(e);
  EXPECT_TRUE(contains(json, R"("defuzzifier": {"mode": "centroid-sampled-trapz", "samples": 51})")) << json;
  EXPECT_TRUE(io::parseModelJson(json, "trapz.json") == e);
  const std::string fisText = io::fisText(e);
  EXPECT_TRUE(contains(fisText, "DefuzzMethod='centroid'")) << "the [System] section keeps MATLAB's only centroid name";
  const Engine back = io::parseFis(fisText, "trapz.fis").engine;
  EXPECT_EQ(back.defuzzifier.mode, fis::DefuzzMode::CentroidSampledTrapz);
  EXPECT_EQ(back.defuzzifier.samples, 51);
  EXPECT_TRUE(back == e);
  // A misspelt mode names the field and lists the accepted ones.
  std::string bad = json;
  bad.replace(bad.find("centroid-sampled-trapz"), 22, "centroid-trapz");
  const io::IoError ex = ioErrorOf([&] { (void)io::parseModelJson(bad, "bad.json"); });
  EXPECT_EQ(ex.field(), "defuzzifier.mode") << ex.what();
  EXPECT_TRUE(contains(ex.what(), "centroid-sampled-trapz")) << ex.what();
}

TEST(FisFile, ShouldersAreWrittenAsToolkitAcceptsAndGiveIdenticalMembership) {
  std::mt19937 rng(5);
  for (int m = 0; m < 100; ++m) {
    const Engine e = m == 0 ? fis::paperTargetSubjectModel() : richRandomModel(rng);
    if (!fis::validate(e).ok()) continue;
    // Read the file as MATLAB or Octave would: without the "% stepfis:" lines.
    std::istringstream in(io::fisText(e));
    std::string line, plain;
    while (std::getline(in, line))
      if (line.rfind("% stepfis:", 0) != 0) plain += line + "\n";
    const Engine seen = io::parseFis(plain, "plain.fis").engine;
    auto check = [&](const fis::Variable& a, const fis::Variable& b) {
      ASSERT_EQ(a.termCount(), b.termCount());
      for (std::size_t t = 0; t < a.terms.size(); ++t) {
        const auto& p = b.terms[t].params;
        // The toolkit's trimf needs a < b < c, trapmf a < b <= c < d.
        if (b.terms[t].shape == fis::TermShape::Triangle) {
          EXPECT_LT(p[0], p[1]);
          EXPECT_LT(p[1], p[2]);
        } else if (b.terms[t].shape == fis::TermShape::Trapezoid) {
          EXPECT_LT(p[0], p[1]);
          EXPECT_LE(p[1], p[2]);
          EXPECT_LT(p[2], p[3]);
        }
        for (int i = 0; i <= 1000; ++i) {
          const double x = i == 1000 ? a.max : a.min + (a.max - a.min) * i / 1000.0;
          ASSERT_NEAR(a.terms[t].membership(x), b.terms[t].membership(x), 1e-15) << a.name << " term " << t << " at " << x;
        }
      }
    };
    for (std::size_t k = 0; k < e.inputs.size(); ++k) check(e.inputs[k], seen.inputs[k]);
    check(e.output, seen.output);
    // Without the comment the file means what MATLAB computes: a 101-point centroid.
    EXPECT_EQ(seen.defuzzifier.mode, fis::DefuzzMode::CentroidSampled);
    EXPECT_EQ(seen.defuzzifier.samples, 101);
  }
}

TEST(FisFile, InteriorVerticalEdgeCannotBeExported) {
  Engine e = fis::paperTargetSubjectModel();
  e.output.terms[3].params = {62.5, 62.5, 76.0, 0.0};
  EXPECT_THROW((void)io::fisText(e), std::invalid_argument);
  Engine t = fis::paperTargetSubjectModel();
  t.inputs[1].terms[6] = fis::Term::trapezoid("VS", 21.0, 24.0, 24.5, 24.5);  // c == d inside the range
  EXPECT_THROW((void)io::fisText(t), std::invalid_argument);
  Engine n = fis::paperTargetSubjectModel();
  n.inputs[0].terms[1].name = "very low";  // .fis readers split names on blanks
  EXPECT_THROW((void)io::fisText(n), std::invalid_argument);
}

TEST(FisFile, ImportsAMatlabStyleFileWithMatlabSemantics) {
  const Engine e = io::loadModel(kData / "model-matlab-style.fis");
  EXPECT_EQ(e.metadata.name, "matlab-style");
  EXPECT_EQ(e.defuzzifier.mode, fis::DefuzzMode::CentroidSampled);
  EXPECT_EQ(e.defuzzifier.samples, 101);
  ASSERT_EQ(e.inputs.size(), 2U);
  EXPECT_EQ(e.inputs[0].terms[0].params[0], 0.6);  // a == b kept: the engine has real shoulders
  EXPECT_EQ(e.output.terms[1].shape, fis::TermShape::Gaussian);
  ASSERT_EQ(e.rules.size(), 4U);
  EXPECT_EQ(e.rules[1].antecedents[1].term, 0);
  EXPECT_TRUE(e.rules[2].antecedents[0].negated);
  EXPECT_EQ(e.rules[2].antecedents[1].term, -1);
  EXPECT_DOUBLE_EQ(e.rules[2].weight, 0.5);
  EXPECT_EQ(e.rules[3].connective, fis::Connective::Or);
  fis::Evaluator ev(e);
  EXPECT_TRUE(std::isfinite(ev.stepLength(1.5, 12.0)));
}

TEST(FisFile, UnsupportedFeaturesAreListedNotDropped) {
  const io::FisImport imp = io::parseFis(io::readTextFile(kData / "model-sugeno.fis"), "model-sugeno.fis");
  std::string all;
  for (const auto& u : imp.unsupported) all += u + "\n";
  for (const char* want : {"Type='sugeno'", "AndMethod='prod'", "DefuzzMethod='bisector'", "'gbellmf'", "NumOutputs=2"})
    EXPECT_TRUE(contains(all, want)) << "missing " << want << " in:\n" << all;
  const io::IoError e = ioErrorOf([] { (void)io::loadModel(kData / "model-sugeno.fis"); });
  EXPECT_TRUE(contains(e.what(), "gbellmf")) << e.what();
  EXPECT_TRUE(contains(e.what(), "bisector")) << e.what();
}

TEST(FisFile, ReadsTheToolkitsExampleFiles) {
  if (!std::filesystem::exists(kToolkit)) GTEST_SKIP() << "Octave fuzzy-logic-toolkit not installed at " << kToolkit;
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(kToolkit)) {
    if (f.path().extension() != ".fis") continue;
    ++files;
    io::FisImport imp;
    ASSERT_NO_THROW(imp = io::parseFis(io::readTextFile(f.path()), f.path().string())) << f.path();
    // Every example uses something stepfis does not have (Sugeno, two outputs,
    // Einstein operators, zmf/smf, hedges): each must be reported.
    EXPECT_FALSE(imp.unsupported.empty()) << f.path();
    EXPECT_THROW((void)io::loadModel(f.path()), io::IoError) << f.path();
  }
  EXPECT_GE(files, 5);
}

TEST(FisFile, TruncatedAndGarbageFisGiveFileAndLine) {
  {
    const io::IoError e = ioErrorOf([] { (void)io::loadModel(kData / "model-truncated.fis"); });
    EXPECT_TRUE(contains(e.what(), "model-truncated.fis")) << e.what();
    EXPECT_TRUE(contains(e.what(), "NumRules=4")) << e.what();
    EXPECT_TRUE(contains(e.what(), "truncated")) << e.what();
    EXPECT_GT(e.line(), 30);
  }
  const std::string good = io::fisText(fis::paperTargetSubjectModel());
  {
    const std::string cut = good.substr(0, good.find("[Output1]"));
    const io::IoError e = ioErrorOf([&] { (void)io::parseFis(cut, "cut.fis"); });
    EXPECT_TRUE(contains(e.what(), "[Output1]")) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::parseFis("hello world\n", "garbage.fis"); });
    EXPECT_EQ(e.line(), 1) << e.what();
  }
  {
    const io::IoError e = ioErrorOf([] { (void)io::parseFis("{\"format\": \"stepfis-fis/1\"}", "json.fis"); });
    EXPECT_TRUE(contains(e.what(), "json.fis")) << e.what();
  }
  {
    std::string bad = good;
    const std::string from = "MF2='L':'trimf',[0.6 1.2 1.7999999999999998]";
    bad.replace(bad.find(from), from.size(), "MF2='L':'trimf',[0.6 1.2]");
    const io::IoError e = ioErrorOf([&] { (void)io::parseFis(bad, "p.fis"); });
    EXPECT_TRUE(contains(e.what(), "trimf takes 3 parameters")) << e.what();
    EXPECT_GT(e.line(), 0);
  }
  {
    std::string bad = good;
    const std::string from = "1 1, 3 (1) : 1";
    bad.replace(bad.find(from), from.size(), "1 9, 3 (1) : 1");
    const io::IoError e = ioErrorOf([&] { (void)io::parseFis(bad, "p.fis"); });
    EXPECT_TRUE(contains(e.what(), "out of range")) << e.what();
  }
  {
    std::string bad = good;
    const std::string from = "1 1, 3 (1) : 1";
    bad.replace(bad.find(from), from.size(), "1 1 3 1 1");
    EXPECT_THROW((void)io::parseFis(bad, "p.fis"), io::IoError);
  }
}

TEST(ModelFiles, EveryTruncationOrCorruptionIsAnIoErrorNeverACrash) {
  Engine e = fis::paperTargetSubjectModel();
  e.rules[3].weight = 0.5;  // a rule list, not a table
  e.rules[4].antecedents[1].negated = true;
  const std::string texts[] = {io::modelToJson(fis::paperTargetSubjectModel()), io::modelToJson(e), io::fisText(e)};
  std::mt19937 rng(3);
  int errors = 0, parsed = 0;
  for (int which = 0; which < 3; ++which) {
    const std::string& full = texts[which];
    auto parse = [&](const std::string& text) {
      try {
        if (which < 2) (void)io::parseModelJson(text, "t.json");
        else {
          const io::FisImport imp = io::parseFis(text, "t.fis");
          io::validateLoaded(imp.engine, "t.fis");
        }
        ++parsed;
      } catch (const io::IoError&) {
        ++errors;
      }
    };
    for (std::size_t n = 0; n < full.size(); n += 5) parse(full.substr(0, n));
    for (int k = 0; k < 300; ++k) {
      std::string text = full;
      for (int flips = 0; flips < 3; ++flips) text[rng() % text.size()] = static_cast<char>(rng() % 256);
      parse(text);
    }
  }
  EXPECT_GT(errors, 1000);
  RecordProperty("parsed", parsed);
}

// The walks a model was tuned on travel with it (tuning/walk_coverage.h);
// models without them are written as before.
TEST(ModelJson, TuningWalksRoundTripAndAreCheckedFieldByField) {
  Engine e = fis::paperTargetSubjectModel();
  EXPECT_EQ(io::modelToJson(e).find("tuning_walks"), std::string::npos);
  e.metadata.tuningWalks = {{29.76, 1.4925373134328, 3.9039795045005556, 0.0796, 0.0339, 17},
                            {89.72, 1.96, 24.137165982986865, 0.1015, 0.0439, 47}};
  const std::string text = io::modelToJson(e);
  const Engine back = io::parseModelJson(text, "tuned.json");
  EXPECT_TRUE(back == e);
  EXPECT_EQ(io::modelToJson(back), text);
  // .fis keeps them in its '% stepfis:' lines.
  EXPECT_EQ(io::parseFis(io::fisText(e), "tuned.fis").engine.metadata.tuningWalks, e.metadata.tuningWalks);

  struct Case {
    std::string from, to, field, words;
  };
  const Case cases[] = {
      {"\"strength_g\": 24.137165982986865", "\"strength_g\": -1.0", "tuning_walks[1].strength_g", "must be > 0"},
      {"\"steps\": 47", "\"steps\": 0", "tuning_walks[1].steps", "must be >= 1"},
      {"\"steps\": 47", "\"steps\": 47, \"colour\": 1", "tuning_walks[1].colour", "unknown field"},
      {"\"log_strength_sd\": 0.0796", "\"log_strength_sd\": -0.1", "tuning_walks[0].log_strength_sd", "must be >= 0"},
      {", \"frequency_sd_hz\": 0.0339", "", "tuning_walks[0].frequency_sd_hz", "missing"},
  };
  for (const Case& c : cases) {
    std::string bad = text;
    const auto at = bad.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    bad.replace(at, c.from.size(), c.to);
    const io::IoError err = ioErrorOf([&] { (void)io::parseModelJson(bad, "tuned.json"); });
    EXPECT_EQ(err.field(), c.field) << err.what();
    EXPECT_TRUE(contains(err.what(), c.words)) << err.what();
  }
}
