// The exported header, compiled by the real C and C++ compilers and compared
// with the engine; determinism; refusals that leave existing files alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "export/c_export.h"
#include "export/c_text.h"
#include "export/export_error.h"
#include "export/fnv1a.h"
#include "export/accuracy.h"
#include "export/lut_nodes.h"
#include "export_test_support.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/rule_table.h"

using namespace stepfis;
using namespace stepfis::cexport;
using namespace exporttest;

namespace {

constexpr const char* kCFlags = "-std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wsign-conversion -Wshadow "
                                "-Wdouble-promotion -Wstrict-prototypes -O2";
constexpr const char* kCxxFlags = "-std=c++17 -pedantic -Wall -Wextra -Werror -Wconversion -Wsign-conversion -Wshadow "
                                  "-Wdouble-promotion -Wold-style-cast -O2";

CExportOptions optionsFor(CVariant variant, int side = 33, LutSpacing spacing = LutSpacing::Vertices) {
  CExportOptions o;
  o.variant = variant;
  o.lutSpacing = spacing;
  o.lutRows = side;
  o.lutCols = side;
  o.sourceName = "paperTargetSubjectModel()";
  o.exportTime = "2026-01-01T00:00:00Z";
  return o;
}

struct Compiled {
  Comparison c99;
  Comparison cxx17;
};

// Writes the header and both drivers, compiles them as C99 and as C++17,
// runs them on a 101x101 grid plus 10,000 random inputs, and compares.
Compiled compileAndCompare(const std::string& testName, const fis::Engine& engine, const CExport& exported,
                           const std::string& prefix = "StepFis") {
  const auto dir = freshDir(testName);
  writeFile(dir / "stepfis_model.h", exported.header);
  writeFile(dir / "driver.c", cDriver(prefix));
  writeFile(dir / "driver.cpp", cxxDriver(prefix));
  auto inputs = testInputs(engine, 101, 10000, 0xC0FFEEULL);
  inputs.emplace_back(NAN, 10.0f);
  inputs.emplace_back(1.5f, NAN);
  writeInputs(dir / "inputs.txt", inputs);
  Compiled out;
  const std::string cc = "gcc " + std::string(kCFlags) + " -I" + quote(dir) + " " + quote(dir / "driver.c") + " -o " +
                         quote(dir / "driver_c") + " 2> " + quote(dir / "c.log");
  EXPECT_EQ(run(cc), 0) << "C99 compile failed:\n" << readFile(dir / "c.log");
  const std::string cxx = "g++ " + std::string(kCxxFlags) + " -I" + quote(dir) + " " + quote(dir / "driver.cpp") +
                          " -o " + quote(dir / "driver_cxx") + " 2> " + quote(dir / "cxx.log");
  EXPECT_EQ(run(cxx), 0) << "C++17 compile failed:\n" << readFile(dir / "cxx.log");
  for (const auto& [exe, result] : {std::pair{"driver_c", &out.c99}, std::pair{"driver_cxx", &out.cxx17}}) {
    const auto outFile = dir / (std::string(exe) + ".out");
    EXPECT_EQ(run(quote(dir / exe) + " " + quote(dir / "inputs.txt") + " " + quote(outFile)), 0) << exe;
    const auto outputs = readNumbers(outFile);
    EXPECT_EQ(outputs.size(), inputs.size()) << exe;
    *result = compare(engine, exported, inputs, outputs);
  }
  return out;
}

void report(const char* what, const CExport& e, const Compiled& c) {
  std::printf("[%s] %s\n  reported: max %.4g cm (measured %.6g, rms %.4g) on %dx%d + %d points\n"
              "  C99:   max |header - engine| %.6g cm, |header - twin| %.3g cm, %d/%d bit-identical to twin\n"
              "  C++17: max |header - engine| %.6g cm, |header - twin| %.3g cm, %d/%d bit-identical to twin\n",
              what, e.summary.c_str(), e.reportedMaxError, e.accuracy.maxAbsError, e.accuracy.rmsError,
              e.accuracy.gridRows, e.accuracy.gridCols, e.accuracy.randomPoints, c.c99.maxVsEngine, c.c99.maxVsTwin,
              c.c99.bitIdenticalToTwin, c.c99.count, c.cxx17.maxVsEngine, c.cxx17.maxVsTwin,
              c.cxx17.bitIdenticalToTwin, c.cxx17.count);
}

// The paper model with weights, an OR rule, a NOT rule, and no rule for the
// VH frequency term, so that the rule list is not a table and f = 3 Hz fires
// nothing (the fallback).
fis::Engine generalRuleModel() {
  fis::Engine e = fis::paperTargetSubjectModel();
  std::vector<fis::Rule> rules;
  for (const fis::Rule& r : e.rules)
    if (r.antecedents[0].term != 4) rules.push_back(r);
  rules[3].weight = 0.5;
  rules[10].weight = 0.25;
  rules[7].connective = fis::Connective::Or;
  rules[12].antecedents[1].negated = true;
  rules[12].weight = 0.3;
  rules.push_back(fis::Rule{{fis::Antecedent{-1, false}, fis::Antecedent{6, false}}, 6, 0.8, fis::Connective::And});
  e.rules = rules;
  return e;
}

// The paper table with a weight on every cell (a model tuned with free
// weights): not a plain table, so each variant takes the weighted rule list.
fis::Engine weightedTableModel() {
  fis::Engine e = fis::paperTargetSubjectModel();
  for (std::size_t r = 0; r < e.rules.size(); ++r) e.rules[r].weight = 0.05 + 0.95 * static_cast<double>((r * 13) % 35) / 34.0;
  return e;
}

// The exact header of a model whose rules are not a plain table (they carry
// weights), compiled and compared with the engine.
CExport exactRuleListHeader(const std::string& name, const fis::Engine& engine) {
  EXPECT_FALSE(fis::ruleTableOf(engine).has_value());
  const CExport e = exportC(engine, optionsFor(CVariant::Exact));
  EXPECT_NE(e.header.find("StepFisRuleWeights"), std::string::npos);
  const Compiled c = compileAndCompare(name, engine, e);
  report(name.c_str(), e, c);
  EXPECT_LT(c.c99.maxVsEngine, 0.01);
  EXPECT_LT(c.cxx17.maxVsEngine, 0.01);
  return e;
}

std::string withoutTimeLine(const std::string& header) {
  const auto at = header.find(" * Exported:");
  if (at == std::string::npos) return header;
  return header.substr(0, at) + header.substr(header.find('\n', at));
}

}  // namespace

TEST(CExport, ExactHeaderCompilesAsC99AndCxx17AndMatchesTheEngineWithin001Cm) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  const CExport e = exportC(engine, optionsFor(CVariant::Exact));
  const Compiled c = compileAndCompare("exact", engine, e);
  report("exact", e, c);
  EXPECT_LT(c.c99.maxVsEngine, 0.01);
  EXPECT_LT(c.cxx17.maxVsEngine, 0.01);
  EXPECT_LT(e.accuracy.maxAbsError, 0.01);
  EXPECT_LE(c.c99.maxVsEngine, std::max(e.reportedMaxError, 1e-3));
  EXPECT_LT(c.c99.maxVsTwin, 1e-3);  // the C++ twin that measured the figure is the header's arithmetic
}

TEST(CExport, ExactHeaderWithWeightsOrNotAndHolesMatchesTheEngine) {
  const CExport e = exactRuleListHeader("exact_rules", generalRuleModel());
  // No rule fires at 3 Hz: the engine's fallback, the middle of the output range.
  EXPECT_FLOAT_EQ(e.stepLength(3.0f, 10.0f), 62.5f);
}

TEST(CExport, EveryVariantOfAModelWithWeightedCellsMatchesTheEngine) {
  const fis::Engine engine = weightedTableModel();
  const CExport exact = exactRuleListHeader("exact_weighted", engine);
  // The weights matter: the same header without them would be another model.
  const CExport plain = exportC(fis::paperTargetSubjectModel(), optionsFor(CVariant::Exact));
  EXPECT_GT(std::abs(exact.stepLength(1.2f, 6.0f) - plain.stepLength(1.2f, 6.0f)), 0.05f);
  for (CVariant v : {CVariant::Lut, CVariant::Q15}) {
    const CExport e = exportC(engine, optionsFor(v, 33));
    const Compiled c = compileAndCompare(v == CVariant::Lut ? "lut_weighted" : "q15_weighted", engine, e);
    report(v == CVariant::Lut ? "lut 33x33, weighted cells" : "q15 33x33, weighted cells", e, c);
    EXPECT_LE(c.c99.maxVsEngine, e.reportedMaxError);
    EXPECT_LE(c.cxx17.maxVsEngine, e.reportedMaxError);
  }
}

TEST(CExport, ExactHeaderOfASampledCentroidModelMatchesTheEngine) {
  // What a MATLAB .fis import gives: the discrete centroid over 101 points.
  fis::Engine engine = fis::paperTargetSubjectModel();
  engine.defuzzifier = {fis::DefuzzMode::CentroidSampled, 101};
  const CExport e = exportC(engine, optionsFor(CVariant::Exact));
  EXPECT_NE(e.header.find("#define STEP_FIS_CENTROID_SAMPLES 101"), std::string::npos);
  const Compiled c = compileAndCompare("exact_sampled", engine, e);
  report("exact, sampled centroid", e, c);
  EXPECT_LT(c.c99.maxVsEngine, 0.01);
  EXPECT_LT(c.cxx17.maxVsEngine, 0.01);
}

TEST(CExport, LutHeaderStaysWithinTheErrorItReports) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  const CExport e = exportC(engine, optionsFor(CVariant::Lut, 33));
  const Compiled c = compileAndCompare("lut33", engine, e);
  report("lut 33x33", e, c);
  EXPECT_LE(c.c99.maxVsEngine, e.reportedMaxError);
  EXPECT_LE(c.cxx17.maxVsEngine, e.reportedMaxError);
  EXPECT_LT(c.c99.maxVsTwin, 1e-4);
  EXPECT_NE(e.header.find("StepFisFindCell"), std::string::npos);  // the default: nodes on the term vertices
  EXPECT_NE(e.header.find("values fitted so that the bilinear interpolation"), std::string::npos);
  std::printf("  lut 33x33 reported worst case: %.4g cm (target 0.5 cm)\n", e.reportedMaxError);
}

TEST(CExport, Q15HeaderStaysWithinTheErrorItReportsAndIsBitIdenticalToItsTwin) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  const CExport e = exportC(engine, optionsFor(CVariant::Q15, 33));
  const Compiled c = compileAndCompare("q15_33", engine, e);
  report("q15 33x33", e, c);
  EXPECT_LE(c.c99.maxVsEngine, e.reportedMaxError);
  EXPECT_LE(c.cxx17.maxVsEngine, e.reportedMaxError);
  EXPECT_EQ(c.c99.bitIdenticalToTwin, c.c99.count);  // integer arithmetic: exact
  EXPECT_EQ(c.cxx17.bitIdenticalToTwin, c.cxx17.count);
}

TEST(CExport, A97x97GridMeetsHalfACentimetreOnTheDefaultModel) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  for (LutSpacing spacing : {LutSpacing::Vertices, LutSpacing::Uniform})
    for (CVariant v : {CVariant::Lut, CVariant::Q15}) {
      const CExport e = exportC(engine, optionsFor(v, 97, spacing));
      std::printf("[%s 97x97 %s] reported worst case %.4g cm, rms %.4g cm\n", std::string(toString(v)).c_str(),
                  std::string(toString(spacing)).c_str(), e.reportedMaxError, e.accuracy.rmsError);
      EXPECT_LE(e.reportedMaxError, 0.5) << toString(v) << " " << toString(spacing);
    }
}

TEST(CExport, AVertexAligned77x77GridMeetsHalfACentimetreOnTheDefaultModel) {
  // Over 65x65 nodes the table holds samples, not fitted values (kMaxFittedNodes).
  ASSERT_FALSE(holdsFittedValues(LutSpacing::Vertices, 77, 77));
  const fis::Engine engine = fis::paperTargetSubjectModel();
  for (CVariant v : {CVariant::Lut, CVariant::Q15}) {
    const CExport e = exportC(engine, optionsFor(v, 77));
    std::printf("[%s 77x77 vertices] reported worst case %.4g cm, rms %.4g cm\n", std::string(toString(v)).c_str(),
                e.reportedMaxError, e.accuracy.rmsError);
    EXPECT_LE(e.reportedMaxError, 0.5) << toString(v);
  }
}

TEST(CExport, UniformLutAndQ15HeadersStayWithinTheErrorTheyReport) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  for (CVariant v : {CVariant::Lut, CVariant::Q15}) {
    const CExport e = exportC(engine, optionsFor(v, 33, LutSpacing::Uniform));
    EXPECT_NE(e.header.find("_SCALE"), std::string::npos);
    EXPECT_EQ(e.header.find("FindCell"), std::string::npos);
    EXPECT_EQ(e.header.find("NodePositionQ15"), std::string::npos);
    const Compiled c = compileAndCompare("uniform_" + std::string(toString(v)), engine, e);
    report((std::string(toString(v)) + " 33x33 uniform").c_str(), e, c);
    EXPECT_LE(c.c99.maxVsEngine, e.reportedMaxError);
    EXPECT_LE(c.cxx17.maxVsEngine, e.reportedMaxError);
    EXPECT_LT(c.c99.maxVsTwin, 1e-4);
  }
}

TEST(CExport, VertexGridHasANodeOnEveryTermVertexAndTheHeaderHoldsTheNodes) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  const GridNodes nodes = gridNodes(engine, 33, 33, LutSpacing::Vertices);
  ASSERT_EQ(nodes.frequency.size(), 33U);
  ASSERT_EQ(nodes.strength.size(), 33U);
  for (const auto* axis : {&nodes.frequency, &nodes.strength})
    for (std::size_t k = 0; k + 1 < axis->size(); ++k) EXPECT_LT((*axis)[k], (*axis)[k + 1]);
  for (std::size_t v = 0; v < 2; ++v) {
    const auto& axis = v == 0 ? nodes.frequency : nodes.strength;
    EXPECT_EQ(axis.front(), engine.inputs[v].min);
    EXPECT_EQ(axis.back(), engine.inputs[v].max);
    for (const fis::Term& t : engine.inputs[v].terms)
      for (int k = 0; k < t.parameterCount(); ++k) {
        const double x = t.params[static_cast<std::size_t>(k)];
        // Vertices that differ by rounding only (one term's c, the next one's b) share a node.
        const double tolerance = 1e-6 * (engine.inputs[v].max - engine.inputs[v].min);
        EXPECT_TRUE(std::any_of(axis.begin(), axis.end(), [&](double n) { return std::fabs(n - x) <= tolerance; }))
            << "no node on vertex " << x;
      }
  }
  EXPECT_EQ(termVertices(engine.inputs[1]).size(), 7U);  // 2 .. 25 g in steps of 23/6 g
  // Deterministic: the same nodes every time.
  EXPECT_EQ(gridNodes(engine, 33, 33, LutSpacing::Vertices).strength, nodes.strength);
  const CExport lut = exportC(engine, optionsFor(CVariant::Lut));
  EXPECT_NE(lut.header.find("static const float StepFisFrequencyNodes[STEP_FIS_LUT_ROWS] = { /* Hz */"),
            std::string::npos);
  EXPECT_NE(lut.header.find("static const float StepFisStrengthNodes[STEP_FIS_LUT_COLS] = { /* g */"),
            std::string::npos);
  EXPECT_NE(lut.header.find(floatLiteral(static_cast<float>(2.0 + 23.0 / 6.0 * 2.0))), std::string::npos);
  const CExport q15 = exportC(engine, optionsFor(CVariant::Q15));
  EXPECT_NE(q15.header.find("static const int32_t StepFisStrengthNodesQ16[STEP_FIS_LUT_COLS]"), std::string::npos);
  EXPECT_NE(q15.header.find("static const uint64_t StepFisStrengthCellScales"), std::string::npos);
  // More vertices than samples: refused, naming the way out.
  try {
    (void)exportC(engine, optionsFor(CVariant::Lut, 4));
    FAIL() << "8 strength vertices fitted in 4 samples";
  } catch (const ExportError& x) {
    EXPECT_NE(std::string(x.what()).find("--lut-spacing uniform"), std::string::npos) << x.what();
  }
  EXPECT_NO_THROW((void)exportC(engine, optionsFor(CVariant::Lut, 4, LutSpacing::Uniform)));
  // A gaussian input axis is spaced evenly.
  fis::Engine gauss = engine;
  gauss.inputs[1].terms[3] = fis::Term::gaussian("M", 2.0, 13.5);
  const GridNodes g = gridNodes(gauss, 33, 33, LutSpacing::Vertices);
  for (std::size_t k = 0; k < 33; ++k) EXPECT_DOUBLE_EQ(g.strength[k], 2.0 + 23.0 * static_cast<double>(k) / 32.0);
}

// The target for the default grid: 0.5 cm at 33x33. Sampled values on
// vertex-aligned nodes gave 1.57 cm (uniform: 1.59); what meets it is the
// node placement by equidistribution and the minimax-fitted values (see
// lut_nodes.h). The compiled headers are checked against the figure they
// report in LutHeaderStays... and Q15HeaderStays...
TEST(CExport, VertexAligned33x33MeetsHalfACentimetreOnTheDefaultModel) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  for (CVariant v : {CVariant::Lut, CVariant::Q15}) {
    const CExport e = exportC(engine, optionsFor(v, 33));
    std::printf("[%s 33x33 vertices] reported worst case %.4g cm, rms %.4g cm, on %dx%d + %d points\n",
                std::string(toString(v)).c_str(), e.reportedMaxError, e.accuracy.rmsError, e.accuracy.gridRows,
                e.accuracy.gridCols, e.accuracy.randomPoints);
    EXPECT_LE(e.reportedMaxError, 0.5) << toString(v);
    EXPECT_GE(e.accuracy.gridRows, 33 * 16 - 15);  // every cell measured 16 times each way
    EXPECT_EQ(e.accuracy.randomPoints, 10000);
  }
}

TEST(CExport, FittedValuesBeatTheSamplesOnTheSameNodes) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  const GridNodes nodes = gridNodes(engine, 33, 33, LutSpacing::Vertices);
  const std::vector<double> fitted = fittedValues(engine, nodes.frequency, nodes.strength);
  fis::Evaluator evaluator(engine);
  std::vector<double> samples;
  for (double f : nodes.frequency)
    for (double s : nodes.strength) samples.push_back(evaluator.stepLength(f, s));
  ASSERT_EQ(fitted.size(), samples.size());
  // Not samples: the fit moves most values (by up to about the error).
  int moved = 0;
  double largestMove = 0.0;
  for (std::size_t k = 0; k < fitted.size(); ++k) {
    if (std::fabs(fitted[k] - samples[k]) > 1e-3) ++moved;
    largestMove = std::max(largestMove, std::fabs(fitted[k] - samples[k]));
  }
  EXPECT_GT(moved, static_cast<int>(fitted.size()) / 2);
  EXPECT_LT(largestMove, 1.0);
  // On points the fit never saw (each cell cut into 13 parts), it beats the samples.
  const auto worstOn = [&](const std::vector<double>& values) {
    double worst = 0.0;
    for (double f : refinedAxis(nodes.frequency, 13))
      for (double s : refinedAxis(nodes.strength, 13))
        worst = std::max(worst, std::fabs(bilinearAt(nodes.frequency, nodes.strength, values, f, s) -
                                          evaluator.stepLength(f, s)));
    return worst;
  };
  const double sampledError = worstOn(samples);
  const double fittedError = worstOn(fitted);
  std::printf("  33x33 on the same nodes: sampled %.4f cm, fitted %.4f cm\n", sampledError, fittedError);
  EXPECT_LT(fittedError, 0.75 * sampledError);
  EXPECT_LE(fittedError, 0.5);
}

TEST(CExport, MinimaxFitHalvesTheErrorOfInterpolatingAParabola) {
  // z = f^2 on one cell [0, 1] x [0, 1]: interpolation is off by 1/4 at f =
  // 1/2; the best line (Chebyshev) by 1/8, at f = 0, 1/2 and 1.
  const std::vector<double> nodes{0.0, 1.0};
  std::vector<double> pf;
  std::vector<double> ps;
  std::vector<double> pz;
  for (int a = 0; a <= 64; ++a)
    for (int b = 0; b <= 4; ++b) {
      pf.push_back(a / 64.0);
      ps.push_back(b / 4.0);
      pz.push_back(a / 64.0 * (a / 64.0));
    }
  const std::vector<double> start{0.0, 0.0, 1.0, 1.0};  // the samples: off by 1/4
  const MinimaxFit fit = minimaxBilinear(nodes, nodes, pf, ps, pz, start, 60);
  const std::vector<double>& v = fit.values;
  EXPECT_NEAR(fit.worstError, 0.125, 2e-3);
  EXPECT_NEAR(v[0], -0.125, 4e-3);  // the line f - 1/8
  EXPECT_NEAR(v[3], 0.875, 4e-3);
  EXPECT_DOUBLE_EQ(bilinearAt(nodes, nodes, v, 1.0, 0.0), v[2]);
}

TEST(CExport, TwoHeadersWithDifferentPrefixesLiveInOneProgram) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  CExportOptions a = optionsFor(CVariant::Exact);
  a.prefix = "WalkerFis";
  CExportOptions b = optionsFor(CVariant::Q15);
  b.prefix = "runner";
  const CExport ea = exportC(engine, a);
  const CExport eb = exportC(engine, b);
  EXPECT_NE(ea.header.find("#ifndef WALKER_FIS_MODEL_H"), std::string::npos);
  EXPECT_NE(eb.header.find("#ifndef RUNNER_MODEL_H"), std::string::npos);
  EXPECT_NE(eb.header.find("runnerStepLengthFixed"), std::string::npos);
  const auto dir = freshDir("two_prefixes");
  writeFile(dir / "a.h", ea.header);
  writeFile(dir / "b.h", eb.header);
  writeFile(dir / "main.c",
            "#include \"a.h\"\n#include \"b.h\"\n#include \"a.h\"\n"
            "int main(void) {\n"
            "    const float d = WalkerFisStepLength(1.5f, 10.0f) - runnerStepLength(1.5f, 10.0f);\n"
            "    return d < 1.0f && d > -1.0f ? 0 : 1;\n}\n");
  EXPECT_EQ(run("gcc " + std::string(kCFlags) + " " + quote(dir / "main.c") + " -o " + quote(dir / "main") + " && " +
                quote(dir / "main")),
            0);
}

TEST(CExport, SameModelGivesTheSameHeaderButForTheTimeLine) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  for (CVariant v : {CVariant::Exact, CVariant::Lut, CVariant::Q15}) {
    CExportOptions o = optionsFor(v);
    o.sourceHash = "FNV-1a 64 " + fnv1a64Hex("model bytes");
    const CExport first = exportC(engine, o);
    o.exportTime = "2030-06-15T12:34:56Z";
    const CExport second = exportC(engine, o);
    EXPECT_NE(first.header, second.header);
    EXPECT_EQ(withoutTimeLine(first.header), withoutTimeLine(second.header)) << toString(v);
    EXPECT_NE(second.header.find(" * Exported:    2030-06-15T12:34:56Z\n"), std::string::npos);
  }
}

TEST(CExport, HeaderCommentNamesModelSourceGeneratorAndError) {
  CExportOptions o = optionsFor(CVariant::Exact);
  o.sourceName = "target.json";
  o.sourceHash = "FNV-1a 64 " + fnv1a64Hex("abc");
  const CExport e = exportC(fis::paperTargetSubjectModel(), o);
  for (const char* want : {" * Model:       paper-target-subject", " * Subject:     paper target subject",
                           " * Source:      target.json, FNV-1a 64 e71fa2190541574b", " * Generator:   stepfis ",
                           "exact centroid", " * Error:       against the stepfis engine", "extern \"C\"",
                           "static inline float StepFisStepLength(float frequency_hz, float strength_g)",
                           "static const float StepFisFrequencyTerms", "static const signed char StepFisRuleTable"})
    EXPECT_NE(e.header.find(want), std::string::npos) << want;
  EXPECT_EQ(e.header.find("icense"), std::string::npos);  // no licence terms in generated code
  EXPECT_EQ(e.header.find("static float"), std::string::npos);  // no mutable static state
  EXPECT_EQ(e.header.find("malloc"), std::string::npos);
}

TEST(CExport, Fnv1aMatchesPublishedVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64Hex("foobar"), "85944171f73967e8");
}

TEST(CExport, RefusesAnInvalidModelAndLeavesTheExistingHeaderByteIdentical) {
  const auto dir = freshDir("refusal");
  const auto target = dir / "stepfis_model.h";
  const std::string before = "/* the header firmware ships with */\n";
  writeFile(target, before);
  fis::Engine bad = fis::paperTargetSubjectModel();
  bad.inputs[0].terms[1].params = {1.5, 1.2, 0.9, 0.0};  // not ordered
  try {
    (void)exportCToFile(bad, optionsFor(CVariant::Exact), target);
    FAIL() << "an invalid model was exported";
  } catch (const ExportError& e) {
    EXPECT_NE(std::string(e.what()).find("fails validation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inputs[0].terms[1]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(target), before);
  // A structure the variant cannot express: also refused, also untouched.
  fis::Engine gaussIn = fis::paperTargetSubjectModel();
  gaussIn.inputs[1].terms[3] = fis::Term::gaussian("M", 2.0, 13.5);
  EXPECT_THROW((void)exportCToFile(gaussIn, optionsFor(CVariant::Exact), target), ExportError);
  EXPECT_EQ(readFile(target), before);
  EXPECT_TRUE(std::filesystem::is_regular_file(target));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1)
      << "a temporary file was left behind";
  // And a good export replaces it.
  (void)exportCToFile(fis::paperTargetSubjectModel(), optionsFor(CVariant::Exact), target);
  EXPECT_NE(readFile(target).find("StepFisStepLength"), std::string::npos);
}

TEST(CExport, RefusesWhatAVariantCannotExpressWithAClearMessage) {
  const auto message = [](const fis::Engine& e, CExportOptions o) -> std::string {
    try {
      (void)exportC(e, o);
    } catch (const ExportError& x) {
      return x.what();
    }
    return "(exported)";
  };
  // Gaussian output terms: the exact variant refuses; lut samples the engine.
  fis::Engine gauss = fis::paperTargetSubjectModel();
  gauss.output.terms[3] = fis::Term::gaussian("M", 6.0, 62.5);
  gauss.defuzzifier = {fis::DefuzzMode::CentroidSampled, 101};
  EXPECT_NE(message(gauss, optionsFor(CVariant::Exact)).find("gaussian"), std::string::npos);
  EXPECT_EQ(message(gauss, optionsFor(CVariant::Lut)), "(exported)");
  // Three inputs: no variant takes them.
  fis::Engine three = fis::paperTargetSubjectModel();
  three.inputs.push_back(three.inputs[0]);
  three.inputs.back().name = "cadence";
  for (auto& r : three.rules) r.antecedents.push_back(fis::Antecedent{-1, false});
  for (CVariant v : {CVariant::Exact, CVariant::Lut, CVariant::Q15})
    EXPECT_NE(message(three, optionsFor(v)).find("exactly 2 inputs"), std::string::npos) << toString(v);
  // Inputs too wide for Q16.16.
  fis::Engine wide = fis::paperTargetSubjectModel();
  wide.inputs[1].max = 40000.0;
  wide.inputs[1].terms.back() = fis::Term::trapezoid("VS", 21.1666, 25.0, 40000.0, 40000.0);
  EXPECT_NE(message(wide, optionsFor(CVariant::Q15)).find("Q16.16"), std::string::npos);
  // Unusable prefix and grid.
  CExportOptions o = optionsFor(CVariant::Exact);
  o.prefix = "9lives";
  EXPECT_NE(message(fis::paperTargetSubjectModel(), o).find("--prefix"), std::string::npos);
  o.prefix = "_Reserved";
  EXPECT_NE(message(fis::paperTargetSubjectModel(), o).find("reserved"), std::string::npos);
  EXPECT_NE(message(fis::paperTargetSubjectModel(), optionsFor(CVariant::Lut, 1)).find("--lut"), std::string::npos);
}

TEST(CExport, TwinsClampLikeTheEngineAndPassNaN) {
  const fis::Engine engine = fis::paperTargetSubjectModel();
  for (CVariant v : {CVariant::Exact, CVariant::Lut, CVariant::Q15}) {
    const CExport e = exportC(engine, optionsFor(v));
    EXPECT_EQ(e.stepLength(-5.0f, 100.0f), e.stepLength(0.6f, 25.0f)) << toString(v);
    EXPECT_EQ(e.stepLength(10.0f, -3.0f), e.stepLength(3.0f, 2.0f)) << toString(v);
    EXPECT_TRUE(std::isnan(e.stepLength(NAN, 10.0f))) << toString(v);
  }
}
