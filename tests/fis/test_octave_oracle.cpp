// The engine against Octave's fuzzy-logic-toolkit (evalfis) as an oracle,
// through the .fis files stepfis exports. One octave-cli run for all models;
// each model's inputs go to evalfis as one matrix.
//
// What the toolkit 0.4.6 computes (read from its sources):
//   - inputs must lie inside the variable ranges (evalfis refuses others;
//     MATLAB clamps, as the engine does), so the inputs here are in range;
//   - memberships trimf/trapmf/gaussmf, AND = min, OR = max, NOT = 1 - mu,
//     firing = weight * min/max, implication min, aggregation max, on
//     linspace(lo, hi, num_points) of the output range (default 101);
//   - centroid = trapz(x, x.*y) / trapz(x, y): the trapezoidal rule, which
//     halves the two end samples -- the engine's centroid-sampled-trapz mode.
//     MATLAB's defuzz (the engine's centroid-sampled mode) takes
//     sum(x.*y) / sum(y) instead. The two agree exactly where the aggregate is
//     0 at both ends of the output range and differ elsewhere (by up to about
//     1 cm on these models; the test prints it);
//   - where no rule fires the toolkit returns NaN (0/0); the engine returns
//     the middle of the output range and flags it (MATLAB does the same).
// So the tests check, per input: (1) the engine's centroid-sampled-trapz
// value equals evalfis within 1e-6 cm, at 101 and at 51 points, through a .fis
// that records the mode in its "% stepfis:" comment (Octave must still load
// it); (2) the sampled modes are the discrete-sum and trapezoidal centroids
// of the engine's aggregate, recomputed here; (3) where the two formulas
// coincide, the engine's centroid-sampled (MATLAB) value equals evalfis within
// 1e-6 cm directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "fis/centroid.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "fis/rule_table.h"
#include "fis/validation.h"
#include "io/fis_file.h"

using namespace stepfis;
using fis::Engine;

namespace {

constexpr int kRandomModels = 20;
constexpr int kToolkitPoints = 101;
constexpr int kOtherPoints = 51;  // evalfis(x, fis, 51): the point count is honoured, not just 101

// The default run sends each model a stratified set (stratifiedInputs: every
// rule region once, the corners and the edges) -- about 32 inputs, half a
// minute of Octave CPU for all 21 models. The full run (label oracle-full,
// STEPFIS_ORACLE_FULL=1) sends 1,000 random inputs per model, the set the
// stratified one is sized against; STEPFIS_ORACLE_INPUTS=N changes its count.
// The toolkit takes about 25-40 ms of CPU per evaluation, matrix input or not.
int fullOracleInputs() {
  if (const char* s = std::getenv("STEPFIS_ORACLE_INPUTS")) {
    const int n = std::atoi(s);
    if (n > 0) return n;
  }
  return 1000;
}
bool fullOracleRequested() {
  const char* s = std::getenv("STEPFIS_ORACLE_FULL");
  return s && std::string(s) == "1";
}

Engine withDefuzzifier(Engine e, fis::DefuzzMode mode, int points) {
  e.defuzzifier = {mode, points};
  return e;
}
Engine sampled101(Engine e) { return withDefuzzifier(std::move(e), fis::DefuzzMode::CentroidSampled, kToolkitPoints); }
Engine trapz(Engine e, int points) { return withDefuzzifier(std::move(e), fis::DefuzzMode::CentroidSampledTrapz, points); }

// Random valid model of the paper's shape: sorted random peaks, overlapping
// triangles or trapezoids, ends either true shoulders (vertical edge at the
// range end) or terms reaching past the range; a random full rule table.
Engine randomModel(std::mt19937& rng) {
  Engine e = fis::paperTargetSubjectModel();
  e.metadata.name = "random";
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (fis::Variable* v : {&e.inputs[0], &e.inputs[1], &e.output}) {
    const int n = v->termCount();
    const double w = v->max - v->min;
    std::vector<double> peaks(static_cast<std::size_t>(n));
    for (auto& p : peaks) p = v->min + u(rng) * w;
    std::sort(peaks.begin(), peaks.end());
    peaks.front() = v->min;
    peaks.back() = v->max;
    for (int i = 0; i < n; ++i) {
      const auto idx = static_cast<std::size_t>(i);
      const double p = peaks[idx];
      double a = i == 0 ? (u(rng) < 0.5 ? v->min : v->min - 0.1 * w * u(rng)) : peaks[idx - 1] - u(rng) * 0.1 * w;
      double c = i == n - 1 ? (u(rng) < 0.5 ? v->max : v->max + 0.1 * w * u(rng)) : peaks[idx + 1] + u(rng) * 0.1 * w;
      a = std::min(a, p);
      c = std::max(c, p);
      if (u(rng) < 0.25 && i > 0 && i < n - 1) {
        const double half = 0.3 * std::min(p - a, c - p) * u(rng);
        v->terms[idx] = fis::Term::trapezoid(v->terms[idx].name, a, p - half, p + half, c);
      } else {
        v->terms[idx] = fis::Term::triangle(v->terms[idx].name, a, p, c);
      }
    }
  }
  fis::RuleTable t(5, 7);
  std::uniform_int_distribution<int> pick(0, 6);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 7; ++c) t.set(r, c, pick(rng));
  fis::setRuleTable(e, t);
  return e;
}

std::vector<Engine> oracleModels() {
  std::vector<Engine> models{fis::paperTargetSubjectModel()};
  std::mt19937 rng(20261213);
  while (static_cast<int>(models.size()) < kRandomModels + 1) {
    Engine e = randomModel(rng);
    if (fis::validate(e).ok()) models.push_back(std::move(e));
  }
  return models;
}

std::vector<std::array<double, 2>> randomInputs(const Engine& e, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> f(e.inputs[0].min, e.inputs[0].max);
  std::uniform_real_distribution<double> s(e.inputs[1].min, e.inputs[1].max);
  // The corners too: the range ends are where shoulders are rewritten.
  std::vector<std::array<double, 2>> in{{e.inputs[0].min, e.inputs[1].min}, {e.inputs[0].max, e.inputs[1].max}};
  while (static_cast<int>(in.size()) < n) in.push_back({f(rng), s(rng)});
  return in;
}

// The distinct peaks of a variable's terms inside its range, with both range
// ends: between two neighbours at most two terms are active, so each cell of
// the grid these make (per input) is one region of at most 2 x 2 rules.
std::vector<double> cellEdges(const fis::Variable& v) {
  std::vector<double> edges{v.min, v.max};
  for (const auto& t : v.terms)
    if (t.peak() > v.min && t.peak() < v.max) edges.push_back(t.peak());
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The default oracle set: the 4 corners (where shoulders are rewritten for
// .fis), one random point on each edge of the input box (a range end with the
// other input free), then one random point inside every rule region.
std::vector<std::array<double, 2>> stratifiedInputs(const Engine& e, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const fis::Variable& f = e.inputs[0];
  const fis::Variable& s = e.inputs[1];
  const auto at = [&](const fis::Variable& v, double w) { return v.min + w * (v.max - v.min); };
  std::vector<std::array<double, 2>> in{{f.min, s.min}, {f.max, s.max}, {f.min, s.max}, {f.max, s.min}};
  in.push_back({f.min, at(s, u(rng))});
  in.push_back({f.max, at(s, u(rng))});
  in.push_back({at(f, u(rng)), s.min});
  in.push_back({at(f, u(rng)), s.max});
  const auto fe = cellEdges(f), se = cellEdges(s);
  for (std::size_t i = 0; i + 1 < fe.size(); ++i)
    for (std::size_t j = 0; j + 1 < se.size(); ++j)
      in.push_back({fe[i] + u(rng) * (fe[i + 1] - fe[i]), se[j] + u(rng) * (se[j + 1] - se[j])});
  return in;
}

// The aggregate at the toolkit's sample points, from the engine's clip levels.
std::vector<double> aggregate(const Engine& e, const std::vector<double>& clip, std::vector<double>& xs, int points) {
  const double lo = e.output.min, hi = e.output.max;
  const double step = (hi - lo) / (points - 1);
  xs.resize(static_cast<std::size_t>(points));
  std::vector<double> mu(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) {
    const auto i = static_cast<std::size_t>(k);
    xs[i] = k == points - 1 ? hi : lo + k * step;
    mu[i] = fis::aggregateMembership(e.output.terms, clip, xs[i]);
  }
  return mu;
}

double trapzCentroid(const std::vector<double>& x, const std::vector<double>& y) {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double dx = x[k + 1] - x[k];
    num += dx * 0.5 * (x[k] * y[k] + x[k + 1] * y[k + 1]);
    den += dx * 0.5 * (y[k] + y[k + 1]);
  }
  return num / den;
}

double sumCentroid(const std::vector<double>& x, const std::vector<double>& y) {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    num += x[k] * y[k];
    den += y[k];
  }
  return num / den;
}

std::string findOnPath(const std::string& exe) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const auto p = std::filesystem::path(dir) / exe;
    if (std::filesystem::exists(p)) return p.string();
  }
  return {};
}

enum class OracleSet { Stratified, FullRandom };

struct OracleRun {
  OracleSet set = OracleSet::Stratified;
  bool skipped = false;
  std::string why;
  std::vector<Engine> models;  // in centroid-sampled-trapz mode, 101 points, as exported
  std::vector<std::vector<std::array<double, 2>>> inputs;
  // evalfis per model and input (NaN where the toolkit gives NaN): at 101
  // points on every input, at kOtherPoints on the first otherInputs.
  int otherInputs = 0;
  std::vector<std::vector<double>> octave, octaveOther;
  std::string timing;  // what Octave measured for the evalfis calls
};

std::vector<double> readColumn(const std::filesystem::path& file) {
  std::ifstream out(file);
  std::vector<double> y;
  std::string tok;
  while (out >> tok) y.push_back(tok == "NaN" || tok == "nan" ? std::nan("") : std::stod(tok));
  return y;
}

std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The toolkit evaluates row by row (a matrix input is no faster than single
// calls), so the models are split over one octave-cli process per core.
OracleRun runOracle(OracleSet set) {
  OracleRun r;
  r.set = set;
  // The 51-point check: the corners and edges (stratified), or the first 100 random inputs.
  r.otherInputs = set == OracleSet::Stratified ? 8 : 100;
  const std::string octave = findOnPath("octave-cli");
  if (octave.empty()) {
    r.skipped = true;
    r.why = "octave-cli is not on PATH (install octave and octave-fuzzy-logic-toolkit to run the oracle)";
    return r;
  }
  for (const Engine& e : oracleModels()) r.models.push_back(trapz(e, kToolkitPoints));
  const auto dir = std::filesystem::temp_directory_path() / ("stepfis-oracle-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::size_t procs = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 4);
  std::vector<std::string> scripts(procs);
  for (auto& script : scripts)
    script = "try\n  pkg load fuzzy-logic-toolkit\ncatch\n  disp('STEPFIS_NO_TOOLKIT');\n  exit(3);\nend\n";
  for (std::size_t m = 0; m < r.models.size(); ++m) {
    const std::string stem = (dir / ("m" + std::to_string(m))).string();
    // The file carries "centroid-sampled-trapz" in its "% stepfis:" comment; Octave must ignore it.
    std::ofstream(stem + ".fis") << io::fisText(r.models[m]);
    r.inputs.push_back(set == OracleSet::Stratified ? stratifiedInputs(r.models[m], static_cast<unsigned>(3000 + m))
                                                    : randomInputs(r.models[m], fullOracleInputs(), static_cast<unsigned>(1000 + m)));
    std::ofstream in(stem + ".in");
    char buf[80];
    for (const auto& x : r.inputs.back()) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g\n", x[0], x[1]);
      in << buf;
    }
    scripts[m % procs] += "fis = readfis('" + stem + ".fis');\nx = load('" + stem + ".in');\n" +
                          "c0 = cputime; y = evalfis(x, fis); t = cputime - c0;\n" +
                          "z = evalfis(x(1:min(rows(x), " + std::to_string(r.otherInputs) + "), :), fis, " +
                          std::to_string(kOtherPoints) + ");\n" +
                          "fid = fopen('" + stem + ".out', 'w'); fprintf(fid, '%.17g\\n', y); fclose(fid);\n" +
                          "fid = fopen('" + stem + ".other', 'w'); fprintf(fid, '%.17g\\n', z); fclose(fid);\n" +
                          "fid = fopen('" + stem + ".time', 'w'); fprintf(fid, '%.6f', t); fclose(fid);\n";
  }
  std::string cmd = "cd '" + dir.string() + "' && ( ";
  for (std::size_t p = 0; p < procs; ++p) {
    const std::string name = "oracle" + std::to_string(p);
    std::ofstream(dir / (name + ".m")) << scripts[p];
    cmd += "{ '" + octave + "' --no-gui -q " + name + ".m > " + name + ".log 2>&1; echo $? > " + name + ".rc; } & ";
  }
  cmd += "wait )";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t p = 0; p < procs && r.why.empty() && !r.skipped; ++p) {
    const std::string name = "oracle" + std::to_string(p);
    const std::string rc = fileText(dir / (name + ".rc"));
    const int code = status != 0 || rc.empty() ? -1 : std::atoi(rc.c_str());
    if (code == 3) {
      r.skipped = true;
      r.why = "Octave's fuzzy-logic-toolkit is not installed (pkg load fuzzy-logic-toolkit failed)";
    } else if (code != 0) {
      r.why = "octave-cli failed (exit " + std::to_string(code) + "):\n" + fileText(dir / (name + ".log"));
    }
  }
  if (!r.skipped && r.why.empty()) {
    double cpu = 0.0;
    for (std::size_t m = 0; m < r.models.size(); ++m) {
      const std::string stem = "m" + std::to_string(m);
      r.octave.push_back(readColumn(dir / (stem + ".out")));
      r.octaveOther.push_back(readColumn(dir / (stem + ".other")));
      cpu += std::atof(fileText(dir / (stem + ".time")).c_str());
    }
    std::size_t evaluations = 0;
    for (const auto& in : r.inputs) evaluations += in.size();
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%s set: evalfis at 101 points: %.1f CPU s for %zu evaluations over %zu models (%.1f ms each); %zu "
                  "octave-cli processes, %.0f s wall in all (with the 51-point check and start-up)",
                  set == OracleSet::Stratified ? "stratified" : "full random", cpu, evaluations, r.models.size(),
                  1000.0 * cpu / static_cast<double>(evaluations), procs, wall);
    r.timing = buf;
  }
  if (!r.why.empty()) r.models.clear();
  std::filesystem::remove_all(dir);
  return r;
}

// The engine's trapz mode at `points` against the toolkit's values (the first
// `perModel` inputs of each model).
void expectTrapzModeMatches(const OracleRun& r, int points, const std::vector<std::vector<double>>& octave, int perModel) {
  double worst = 0.0;
  int compared = 0, nan = 0, sent = 0;
  const auto count = static_cast<std::size_t>(perModel);
  for (std::size_t m = 0; m < r.models.size(); ++m) {
    fis::Evaluator ev(trapz(r.models[m], points));
    ASSERT_EQ(octave[m].size(), std::min(count, r.inputs[m].size())) << "model " << m;
    sent += static_cast<int>(octave[m].size());
    for (std::size_t i = 0; i < octave[m].size(); ++i) {
      const fis::Evaluation e = ev.evaluateDetailed(r.inputs[m][i]);
      const double oct = octave[m][i];
      if (std::isnan(oct)) {
        ++nan;
        EXPECT_TRUE(e.noRuleFired) << "toolkit NaN but the engine has a centroid: model " << m << " input " << i;
        continue;
      }
      ASSERT_FALSE(e.noRuleFired) << "model " << m << " input " << i << ": engine fallback, toolkit " << oct;
      worst = std::max(worst, std::fabs(e.value - oct));
      ASSERT_NEAR(e.value, oct, 1e-6) << "model " << m << " at (" << r.inputs[m][i][0] << ", " << r.inputs[m][i][1] << ")";
      ++compared;
    }
  }
  std::printf("[ oracle   ] centroid-sampled-trapz, %d points: %zu models, %d evaluations compared, %d NaN; "
              "max |engine - evalfis| = %.3g cm\n",
              points, r.models.size(), compared, nan, worst);
  EXPECT_GT(compared, sent * 9 / 10);
}

// The sampled modes are the discrete-sum and trapezoidal centroids of the
// engine's aggregate (recomputed here), and MATLAB's formula equals evalfis
// where the two coincide (aggregate 0 at both output ends).
void expectSampledModesAreDiscreteCentroids(const OracleRun& r) {
  double worstAll = 0.0, worstCoincide = 0.0;
  int coincide = 0, total = 0;
  for (std::size_t m = 0; m < r.models.size(); ++m) {
    fis::Evaluator sum(sampled101(r.models[m]));
    fis::Evaluator trap(r.models[m]);
    for (std::size_t i = 0; i < r.inputs[m].size(); ++i) {
      const fis::Evaluation e = sum.evaluateDetailed(r.inputs[m][i]);
      const double oct = r.octave[m][i];
      if (std::isnan(oct)) continue;
      std::vector<double> xs;
      const auto mu = aggregate(sum.engine(), e.clipLevels, xs, kToolkitPoints);
      // Both formulas recomputed here from the engine's aggregate.
      ASSERT_NEAR(e.value, sumCentroid(xs, mu), 1e-9) << "model " << m << " input " << i;
      ASSERT_NEAR(trap.evaluate(r.inputs[m][i]), trapzCentroid(xs, mu), 1e-9) << "model " << m << " input " << i;
      ++total;
      worstAll = std::max(worstAll, std::fabs(e.value - oct));
      if (mu.front() == 0.0 && mu.back() == 0.0) {
        ++coincide;
        worstCoincide = std::max(worstCoincide, std::fabs(e.value - oct));
        ASSERT_NEAR(e.value, oct, 1e-6) << "model " << m << " at (" << r.inputs[m][i][0] << ", " << r.inputs[m][i][1] << ")";
      }
    }
  }
  std::printf("[ oracle   ] engine centroid-sampled (MATLAB's sum) vs evalfis: %d of %d points with zero aggregate at "
              "both output ends, max diff there %.3g cm; max diff overall %.3g cm (sum vs trapz centroid)\n",
              coincide, total, worstCoincide, worstAll);
  // Random models often have shoulders at the output ends, so the formulas
  // coincide at only a few per cent of the points; they must still be there.
  EXPECT_GE(coincide, total / 50);
  // And the difference the trapz mode exists for must show up somewhere.
  EXPECT_GT(worstAll, 1e-3);
}

// Every check against Octave in one run: ctest runs each test in its own
// process, and the toolkit takes a while for all inputs.
void checkAgainstOctave(OracleSet set) {
  const OracleRun r = runOracle(set);
  if (r.skipped) GTEST_SKIP() << r.why;
  ASSERT_FALSE(r.models.empty()) << r.why;
  std::printf("[ oracle   ] %s\n", r.timing.c_str());
  {
    SCOPED_TRACE("centroid-sampled-trapz, 101 points");
    expectTrapzModeMatches(r, kToolkitPoints, r.octave, static_cast<int>(r.inputs.front().size()));
  }
  {
    SCOPED_TRACE("centroid-sampled-trapz, 51 points");
    expectTrapzModeMatches(r, kOtherPoints, r.octaveOther, r.otherInputs);
  }
  {
    SCOPED_TRACE("centroid-sampled (MATLAB's formula)");
    expectSampledModesAreDiscreteCentroids(r);
  }
}

}  // namespace

// The default: every model on its stratified set (about half a minute of CPU).
TEST(OctaveOracle, EvalfisAgreesWithTheEngine) { checkAgainstOctave(OracleSet::Stratified); }

// The full set, 1,000 random inputs per model (5-30 minutes): run with
// STEPFIS_ORACLE_FULL=1 ctest --preset release -L oracle-full
TEST(OctaveOracle, EvalfisAgreesWithTheEngineOnTheFullRandomSet) {
  if (!fullOracleRequested()) GTEST_SKIP() << "the full oracle runs with STEPFIS_ORACLE_FULL=1 (ctest -L oracle-full)";
  checkAgainstOctave(OracleSet::FullRandom);
}


TEST(OctaveOracle, ExportedTrapzModelsRoundTrip) {
  // The files Octave evaluated above read back into the same models, mode included.
  for (const Engine& e : oracleModels()) {
    const Engine t = trapz(e, kToolkitPoints);
    const io::FisImport imp = io::parseFis(io::fisText(t), "oracle.fis");
    EXPECT_TRUE(imp.unsupported.empty());
    ASSERT_TRUE(imp.engine == t);
  }
}

TEST(OctaveOracle, ExactModeAgreesWithDenseSampling) {
  // Same models as the oracle; needs no Octave.
  const auto models = oracleModels();
  double worst = 0.0;
  for (std::size_t m = 0; m < models.size(); ++m) {
    Engine exact = models[m];
    exact.defuzzifier = {fis::DefuzzMode::CentroidExact, 101};
    Engine dense = models[m];
    dense.defuzzifier = {fis::DefuzzMode::CentroidSampled, 100001};
    fis::Evaluator a(exact), b(dense);
    for (const auto& x : randomInputs(models[m], 30, static_cast<unsigned>(5000 + m))) {
      const double va = a.evaluate(x), vb = b.evaluate(x);
      worst = std::max(worst, std::fabs(va - vb));
      ASSERT_NEAR(va, vb, 0.01) << "model " << m << " at (" << x[0] << ", " << x[1] << ")";
    }
  }
  std::printf("[ oracle   ] exact vs sampled-100001: max diff %.3g cm\n", worst);
}
