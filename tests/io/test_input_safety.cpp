// Readers that let nothing silently wrong through: absurd samples and rates
// are refused with file and line or field, spikes are warned about, messages
// quote short excerpts, JSON keys are unique, .fis has one encoding rule that
// writer and reader share, and models the arithmetic cannot carry are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fis/paper_model.h"
#include "fis/validation.h"
#include "io/fis_file.h"
#include "io/io_error.h"
#include "io/json_fields.h"
#include "io/model_file.h"
#include "io/recording_reader.h"
#include "io/subject_profile.h"
#include "support/text.h"

using namespace stepfis;
using io::IoError;

namespace {

const std::string kSidecar = R"({"format": "stepfis-trial/1", "subject": "s1", "kind": "free", "sample_rate_hz": 100})";

using stepfis::testing::contains;

std::string csvRows(int n) {
  std::string s = "t,ax,ay,az,gx,gy,gz\n";
  for (int k = 0; k < n; ++k) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.2f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f\n", k * 0.01, 0.01 * std::sin(k * 0.3),
                  0.02 * std::cos(k * 0.2), 1.0 + 0.05 * std::sin(k * 0.7), 20.0 * std::sin(k * 0.1), 10.0 * std::cos(k * 0.13),
                  5.0 * std::sin(k * 0.05));
    s += buf;
  }
  return s;
}

// Replaces the ay cell of sample k (line k + 2).
std::string withAy(std::string csv, int k, const std::string& value) {
  std::size_t line = csv.find('\n');
  for (int i = 0; i < k; ++i) line = csv.find('\n', line + 1);
  const std::size_t a = csv.find(',', line + 1);
  const std::size_t ay = csv.find(',', a + 1);
  const std::size_t end = csv.find(',', ay + 1);
  return csv.replace(ay + 1, end - ay - 1, value);
}

IoError parseError(const std::string& csv, const std::string& json = kSidecar) {
  try {
    (void)io::parseRecording(csv, json, "trial.csv", "trial.json");
  } catch (const IoError& e) {
    return e;
  }
  ADD_FAILURE() << "no IoError";
  return IoError("", 0, "", "none");
}

IoError fisError(const std::string& text) {
  try {
    (void)io::parseFis(text, "m.fis");
  } catch (const IoError& e) {
    return e;
  }
  ADD_FAILURE() << "no IoError for .fis text";
  return IoError("", 0, "", "none");
}

std::string paperFis() { return io::fisText(fis::paperTargetSubjectModel()); }

}  // namespace

TEST(SampleRange, AValueBeyondAnyImuIsRefusedWithItsLine) {
  for (const char* bad : {"1e20", "1e308", "-1001"}) {
    const IoError e = parseError(withAy(csvRows(50), 20, bad));
    EXPECT_EQ(e.line(), 22) << bad;
    EXPECT_TRUE(contains(e.problem(), "column 'ay'") && contains(e.problem(), "beyond any accelerometer")) << e.what();
  }
  const IoError g = parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n0.01,0,0,1,60000,0,0\n");
  EXPECT_EQ(g.line(), 3);
  EXPECT_TRUE(contains(g.problem(), "beyond any gyroscope")) << g.what();
  // rad/s converted to deg/s: 1e300 rad/s overflows nothing silently.
  const std::string radSidecar =
      R"({"format": "stepfis-trial/1", "subject": "s1", "kind": "free", "sample_rate_hz": 100, "gyro_unit": "rad/s"})";
  EXPECT_TRUE(contains(parseError("t,ax,ay,az,gx,gy,gz\n0,0,0,1,1e307,0,0\n", radSidecar).problem(), "beyond any gyroscope"));
}

TEST(SampleRange, ASingleSampleSpikeIsAWarningWithItsLine) {
  const io::Recording r = io::parseRecording(withAy(csvRows(50), 20, "40"), kSidecar, "trial.csv", "trial.json");
  bool found = false;
  for (const auto& w : r.warnings)
    if (w.where == "trial.csv:22" && contains(w.message, "spike")) found = true;
  EXPECT_TRUE(found);
  const io::Recording clean = io::parseRecording(csvRows(50), kSidecar, "trial.csv", "trial.json");
  for (const auto& w : clean.warnings) EXPECT_FALSE(contains(w.message, "spike")) << w.message;
}

TEST(SampleRange, TheSidecarRateIsValidatedOnceInTheReader) {
  for (const char* rate : {"1e308", "0", "-5", "0.001", "1e9"}) {
    const std::string json =
        std::string(R"({"format": "stepfis-trial/1", "subject": "s", "kind": "free", "sample_rate_hz": )") + rate + "}";
    try {
      (void)io::parseTrialInfoText(json, "trial.json");
      ADD_FAILURE() << rate << " accepted";
    } catch (const IoError& e) {
      EXPECT_EQ(e.field(), "sample_rate_hz") << e.what();
      EXPECT_EQ(e.file(), "trial.json");
    }
  }
  EXPECT_NO_THROW((void)io::parseTrialInfoText(kSidecar, "trial.json"));
}

TEST(Messages, QuoteAShortExcerptAndSurviveANul) {
  std::string csv = csvRows(5);
  const std::string longCell(100000, 'x');
  csv = withAy(csv, 2, longCell);
  const IoError e = parseError(csv);
  EXPECT_LT(std::string(e.what()).size(), 300u) << "a 100 KB cell is not quoted whole";
  EXPECT_TRUE(contains(e.problem(), "...")) << e.what();
  const IoError nul = parseError(withAy(csvRows(5), 2, std::string("1\0z", 3)));
  EXPECT_TRUE(contains(nul.problem(), "\\x00z")) << nul.what();
  EXPECT_TRUE(contains(nul.problem(), "column 'ay'")) << "the message goes on after the NUL: " << nul.what();
  EXPECT_EQ(io::quoteExcerpt("abc"), "'abc'");
  EXPECT_EQ(io::quoteExcerpt(std::string(70, 'a')), "'" + std::string(60, 'a') + "'...");
}

TEST(Json, DuplicateKeysAreRefusedWithTheKey) {
  try {
    (void)io::parseJsonText(R"({"a": 1, "calibration": {"accel": {}, "accel": {}}})", "p.json");
    ADD_FAILURE() << "duplicate accepted";
  } catch (const IoError& e) {
    EXPECT_EQ(e.field(), "calibration.accel") << e.what();
    EXPECT_TRUE(contains(e.problem(), "twice")) << e.what();
  }
  // Every reader uses it: sidecar, profile, model.
  EXPECT_THROW((void)io::parseTrialInfoText(R"({"format": "stepfis-trial/1", "subject": "a", "subject": "b", "kind": "free"})",
                                            "t.json"),
               IoError);
  const std::string model = io::modelToJson(fis::paperTargetSubjectModel());
  const std::string twice = "{\n  \"format\": \"stepfis-fis/1\"," + model.substr(1);
  EXPECT_THROW((void)io::parseModelJson(twice, "m.json"), IoError);
  // The same key in two objects is fine.
  EXPECT_NO_THROW((void)io::parseJsonText(R"([{"a": 1}, {"a": 2}])", "x.json"));
}

TEST(Json, AnEmptyModelPathIsAnErrorLikeAnEmptyTrial) {
  const std::string base = R"({"format": "stepfis-profile/1", "id": "p")";
  for (const std::string& tail : {std::string(R"(, "model": ""})"), std::string(R"(, "trials": [""]})")}) {
    try {
      (void)io::parseProfile(io::parseJsonText(base + tail, "p.json"), "p.json");
      ADD_FAILURE() << tail;
    } catch (const IoError& e) {
      EXPECT_TRUE(e.field() == "model" || e.field() == "trials[0]") << e.what();
      EXPECT_TRUE(contains(e.problem(), "empty")) << e.what();
    }
  }
  EXPECT_TRUE(io::parseProfile(io::parseJsonText(base + "}", "p.json"), "p.json").model.empty());
  EXPECT_TRUE(io::parseProfile(io::parseJsonText(base + R"(, "model": null})", "p.json"), "p.json").model.empty());
}

TEST(FisEncoding, ABomIsReadAndLatin1IsRefusedWithTheLine) {
  const std::string text = paperFis();
  EXPECT_TRUE(io::parseFis("\xEF\xBB\xBF" + text, "m.fis").engine == io::parseFis(text, "m.fis").engine);
  std::string latin1 = text;
  latin1.replace(latin1.find("Name='"), 6, "Name='caf\xE9");
  const IoError e = fisError(latin1);
  EXPECT_GT(e.line(), 0);
  EXPECT_TRUE(contains(e.problem(), "UTF-8")) << e.what();
  EXPECT_FALSE(contains(e.what(), "json.exception")) << e.what();
  // UTF-8 is read.
  std::string utf8 = text;
  utf8.replace(utf8.find("Name='"), 6, "Name='caf\xC3\xA9");
  EXPECT_NO_THROW((void)io::parseFis(utf8, "m.fis"));
}

TEST(FisEncoding, ControlCharactersInNamesOneRuleForWriterAndReader) {
  fis::Engine e = fis::paperTargetSubjectModel();
  e.inputs[0].terms[0].name = std::string("lo\x01w");
  EXPECT_THROW((void)io::fisText(e), std::invalid_argument);
  e = fis::paperTargetSubjectModel();
  e.metadata.name = "tab\there\x02";
  const std::string written = io::fisText(e);  // the [System] Name is informative: control characters become '_'
  EXPECT_NO_THROW((void)io::parseFis(written, "m.fis"));
  std::string text = paperFis();
  text.replace(text.find("Name='"), 6, std::string("Name='a\x01", 8));
  EXPECT_TRUE(contains(fisError(text).problem(), "control character")) << fisError(text).what();
  e = fis::paperTargetSubjectModel();
  e.metadata.notes = "caf\xE9";
  try {
    (void)io::modelText(e, "m.fis");
    ADD_FAILURE() << "invalid UTF-8 written";
  } catch (const IoError& x) {
    EXPECT_FALSE(contains(x.what(), "json.exception")) << x.what();
    EXPECT_TRUE(contains(x.what(), "UTF-8")) << x.what();
  }
}

TEST(FisMessages, ACountBeyondTheLimitSaysTheLimitAndLongLinesAreCut) {
  std::string text = paperFis();
  text.replace(text.find("NumRules="), 11, "NumRules=1500035\n%");
  const IoError e = fisError(text);
  EXPECT_TRUE(contains(e.problem(), "100000")) << e.what();
  std::string junk = paperFis();
  junk.insert(junk.find("[Input1]"), "garbage" + std::string(100000, 'g') + "\n");
  const IoError j = fisError(junk);
  EXPECT_LT(std::string(j.what()).size(), 300u);
}

TEST(ModelValidation, RangesTheArithmeticCannotCarryAreRefused) {
  // The paper model's output scaled by a factor: a valid model at any sane scale.
  const auto scaled = [](double factor) {
    fis::Engine e = fis::paperTargetSubjectModel();
    e.output.min *= factor;
    e.output.max *= factor;
    for (auto& t : e.output.terms)
      for (auto& p : t.params) p *= factor;
    return e;
  };
  EXPECT_TRUE(fis::validate(scaled(1e-3)).ok()) << fis::validate(scaled(1e-3)).summary();
  EXPECT_TRUE(fis::validate(scaled(1e6)).ok()) << fis::validate(scaled(1e6)).summary();
  for (double factor : {1e298, 1e-302}) {
    const fis::ValidationReport r = fis::validate(scaled(factor));
    EXPECT_FALSE(r.ok()) << factor;
    EXPECT_TRUE(contains(r.summary(), "arithmetic")) << r.summary();
  }
  fis::Engine param = fis::paperTargetSubjectModel();
  param.output.terms[0].params[0] = -1e200;
  EXPECT_TRUE(contains(fis::validate(param).summary(), "arithmetic")) << fis::validate(param).summary();
}

TEST(FisMessages, DefuzzifierSamplesThatAreNoIntegerOrOutOfRangeAreRefused) {
  const std::string text = paperFis();
  const std::string field = "\"samples\":101";
  const auto at = text.find(field);
  ASSERT_NE(at, std::string::npos) << "the '% stepfis:' line no longer writes " << field << " in one piece";
  for (const auto& [value, says] : std::vector<std::pair<std::string, std::string>>{
           {"1e51", "expected an integer"}, {"-3.5", "expected an integer"}, {"1", "outside [2, 1000000]"},
           {"99999999999", "outside [2, 1000000]"}}) {
    std::string bad = text;
    bad.replace(at, field.size(), "\"samples\":" + value);
    const IoError e = fisError(bad);
    EXPECT_TRUE(contains(e.problem(), says)) << value << ": " << e.what();
  }
}
