#pragma once
// The per-trial table in the layout of the paper's Table 4 (step counts,
// fuzzy and 4th-root mean and standard deviation of step length, reference,
// fuzzy and 4th-root distance, totals), with cross-validated figures beside
// the fitted ones, as Markdown, JSON or CSV.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fis/engine.h"
#include "tuning/cross_validation.h"
#include "tuning/trial_data.h"
#include "tuning/trial_estimate.h"
#include "tuning/walk_coverage.h"

namespace stepfis::tuning {

struct ReportRow {
  std::string trial;
  std::optional<int> referenceSteps;
  int detectedSteps = 0;
  double referenceMeanCm = 0.0;  // NaN when the trial does not say
  std::optional<double> referenceDistanceM;
  TrialEstimate fuzzy;
  TrialEstimate weinberg;
  std::optional<TrialEstimate> cvFuzzy;     // leave-one-trial-out
  std::optional<TrialEstimate> cvWeinberg;
  // Where the trial lies against the model's tuning walks; none when the
  // model records none.
  std::optional<WalkCoverage> coverage;
};

// Errors of one method over the rows (fitted or cross-validated).
struct MethodSummary {
  double distanceM = 0.0;           // over rows with a reference distance
  double distanceErrorPct = 0.0;    // |total - reference| / reference * 100
  double maxMeanErrorCm = 0.0;      // max over rows of |mean - reference mean|
  std::string maxMeanErrorTrial;
  double perStepRmseCm = 0.0;       // pooled over steps with per-step truth
  int perStepCount = 0;
  double meanAbsTrialDistanceErrorPct = 0.0;  // mean over rows of |d - ref| / ref * 100
};

struct Table4Report {
  std::string title;
  std::string model;        // model name / file
  double weinbergK = 0.0;
  std::vector<ReportRow> rows;
  int referenceSteps = 0;   // totals over rows with a reference count
  int detectedSteps = 0;
  double referenceDistanceM = 0.0;
  MethodSummary fuzzy;
  MethodSummary weinberg;
  std::optional<MethodSummary> cvFuzzy;
  std::optional<MethodSummary> cvWeinberg;
  std::vector<std::string> notes;  // e.g. the command that made it
  std::vector<fis::TuningWalk> tuningWalks;  // the model's (the rows' coverage is against them)
};

// cv: folds from crossValidate (matched by trial name), or empty.
[[nodiscard]] Table4Report buildReport(const fis::Engine& model, double weinbergK, const std::vector<TrialData>& trials,
                                       const std::vector<FoldResult>& cv = {});

[[nodiscard]] std::string toMarkdown(const Table4Report& report);
[[nodiscard]] std::string toJson(const Table4Report& report);
[[nodiscard]] std::string toCsv(const Table4Report& report);

enum class ReportFormat : unsigned char { Markdown, Json, Csv };
// The text of the report in a format.
[[nodiscard]] std::string reportText(const Table4Report& report, ReportFormat format);
// By format; atomic (io::writeFileAtomically). Throws io::IoError.
void writeReport(const Table4Report& report, const std::filesystem::path& path, ReportFormat format);
// .md / .json / .csv; Markdown for anything else.
[[nodiscard]] ReportFormat formatFromExtension(const std::filesystem::path& path);

}  // namespace stepfis::tuning
