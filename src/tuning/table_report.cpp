#include "tuning/table_report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace stepfis::tuning {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double v, int digits = 2) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

MethodSummary summarise(const std::vector<ReportRow>& rows, const TrialEstimate* (*pick)(const ReportRow&)) {
  MethodSummary s;
  double ref = 0.0;
  double sq = 0.0;
  double pct = 0.0;
  int withDistance = 0;
  for (const ReportRow& r : rows) {
    const TrialEstimate* e = pick(r);
    if (!e) continue;
    if (r.referenceDistanceM) {
      s.distanceM += e->distanceM;
      ref += *r.referenceDistanceM;
      pct += std::abs(e->distanceM - *r.referenceDistanceM) / *r.referenceDistanceM * 100.0;
      ++withDistance;
    }
    if (!std::isnan(r.referenceMeanCm)) {
      const double err = std::abs(e->meanCm - r.referenceMeanCm);
      if (err > s.maxMeanErrorCm || s.maxMeanErrorTrial.empty()) {
        s.maxMeanErrorCm = err;
        s.maxMeanErrorTrial = r.trial;
      }
    }
    sq += e->perStepRmseCm * e->perStepRmseCm * e->perStepCount;
    s.perStepCount += e->perStepCount;
  }
  s.distanceErrorPct = ref > 0.0 ? std::abs(s.distanceM - ref) / ref * 100.0 : kNaN;
  s.meanAbsTrialDistanceErrorPct = withDistance > 0 ? pct / withDistance : kNaN;
  s.perStepRmseCm = s.perStepCount > 0 ? std::sqrt(sq / s.perStepCount) : kNaN;
  return s;
}

nlohmann::json estimateJson(const TrialEstimate& e) {
  return {{"mean_cm", e.meanCm},
          {"std_cm", e.stdCm},
          {"distance_m", e.distanceM},
          {"per_step_count", e.perStepCount},
          {"per_step_rmse_cm", e.perStepCount > 0 ? nlohmann::json(e.perStepRmseCm) : nlohmann::json()},
          {"lengths_cm", e.lengthsCm}};
}

nlohmann::json summaryJson(const MethodSummary& s) {
  const auto num = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  return {{"distance_m", s.distanceM},
          {"distance_error_pct", num(s.distanceErrorPct)},
          {"mean_abs_trial_distance_error_pct", num(s.meanAbsTrialDistanceErrorPct)},
          {"max_mean_error_cm", s.maxMeanErrorCm},
          {"max_mean_error_trial", s.maxMeanErrorTrial},
          {"per_step_rmse_cm", num(s.perStepRmseCm)},
          {"per_step_count", s.perStepCount}};
}

}  // namespace

Table4Report buildReport(const fis::Engine& model, double weinbergK, const std::vector<TrialData>& trials,
                         const std::vector<FoldResult>& cv) {
  Table4Report rep;
  rep.model = model.metadata.name;
  rep.tuningWalks = model.metadata.tuningWalks;
  rep.weinbergK = weinbergK;
  bool allCv = !cv.empty();
  for (const TrialData& t : trials) {
    ReportRow row;
    row.trial = t.name;
    row.referenceSteps = t.referenceStepCount;
    row.detectedSteps = t.stepCount();
    row.referenceMeanCm = t.referenceMeanStepCm();
    row.referenceDistanceM = t.referenceDistanceM;
    row.fuzzy = estimateFuzzy(model, t);
    row.weinberg = estimateWeinberg(weinbergK, t);
    if (!model.metadata.tuningWalks.empty()) row.coverage = walkCoverage(model.metadata.tuningWalks, t.steps);
    bool failed = false;
    for (const FoldResult& f : cv)
      if (f.trial == t.name && f.tuned()) {
        row.cvFuzzy = f.fuzzy;
        row.cvWeinberg = f.weinberg;
      } else if (f.trial == t.name) {
        failed = true;
        rep.notes.push_back("cross-validation: the fold without " + t.name + " could not be tuned (" + f.failure +
                            "); the held-out totals leave " + t.name + " out for both methods");
      }
    allCv = allCv && (row.cvFuzzy.has_value() || failed);
    if (row.referenceSteps) rep.referenceSteps += *row.referenceSteps;
    rep.detectedSteps += row.detectedSteps;
    if (row.referenceDistanceM) rep.referenceDistanceM += *row.referenceDistanceM;
    rep.rows.push_back(std::move(row));
  }
  rep.fuzzy = summarise(rep.rows, [](const ReportRow& r) -> const TrialEstimate* { return &r.fuzzy; });
  rep.weinberg = summarise(rep.rows, [](const ReportRow& r) -> const TrialEstimate* { return &r.weinberg; });
  if (!cv.empty()) {
    rep.cvFuzzy = summarise(rep.rows, [](const ReportRow& r) -> const TrialEstimate* { return r.cvFuzzy ? &*r.cvFuzzy : nullptr; });
    rep.cvWeinberg =
        summarise(rep.rows, [](const ReportRow& r) -> const TrialEstimate* { return r.cvWeinberg ? &*r.cvWeinberg : nullptr; });
    if (!allCv) rep.notes.push_back("cross-validation is incomplete: some trials have no fold (cancelled)");
  }
  return rep;
}

// The trials that do not lie on a tuning length, one line each; one line when all do.
void coverageMarkdown(std::ostringstream& o, const Table4Report& r) {
  if (r.tuningWalks.empty()) return;
  const std::string lengths = " (" + tuningLengthsText(r.tuningWalks) + ")";
  int rated = 0, held = 0;
  for (const ReportRow& row : r.rows) {
    if (!row.coverage) continue;
    ++rated;
    if (row.coverage->heldByTuningWalks()) ++held;
  }
  if (rated == 0) return;
  if (held == rated) {
    o << "\nAgainst the model's tuning walks" << lengths << ": all " << rated << " trials lie on their lengths.\n";
    return;
  }
  o << "\nAgainst the model's tuning walks" << lengths << ", " << held << " of " << rated << " trials on their lengths:\n";
  for (const ReportRow& row : r.rows)
    if (row.coverage && !row.coverage->heldByTuningWalks()) o << "- " << row.trial << ": " << coverageText(*row.coverage) << "\n";
}

std::string toMarkdown(const Table4Report& r) {
  std::ostringstream o;
  const bool cv = r.cvFuzzy.has_value();
  if (!r.title.empty()) o << "# " << r.title << "\n\n";
  o << "Model: " << (r.model.empty() ? "(unnamed)" : r.model) << "; Weinberg K = " << fixed(r.weinbergK, 3)
    << " cm/g^0.25.\n\n";
  o << "| Test | Ref. steps | Est. steps | Ref. mean (cm) | FL mean | FL std | 4th-r mean | 4th-r std | Ref. dist (m) | FL dist | "
       "4th-r dist |";
  if (cv) o << " CV FL mean | CV FL dist | CV 4th-r mean | CV 4th-r dist |";
  o << "\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|";
  if (cv) o << "---:|---:|---:|---:|";
  o << "\n";
  int i = 0;
  for (const ReportRow& row : r.rows) {
    o << "| " << ++i << ". " << row.trial << " | " << (row.referenceSteps ? std::to_string(*row.referenceSteps) : "-") << " | "
      << row.detectedSteps << " | " << fixed(row.referenceMeanCm) << " | " << fixed(row.fuzzy.meanCm) << " | "
      << fixed(row.fuzzy.stdCm) << " | " << fixed(row.weinberg.meanCm) << " | " << fixed(row.weinberg.stdCm) << " | "
      << (row.referenceDistanceM ? fixed(*row.referenceDistanceM) : "-") << " | " << fixed(row.fuzzy.distanceM) << " | "
      << fixed(row.weinberg.distanceM) << " |";
    if (cv) {
      if (row.cvFuzzy)
        o << " " << fixed(row.cvFuzzy->meanCm) << " | " << fixed(row.cvFuzzy->distanceM) << " | " << fixed(row.cvWeinberg->meanCm)
          << " | " << fixed(row.cvWeinberg->distanceM) << " |";
      else
        o << " - | - | - | - |";
    }
    o << "\n";
  }
  o << "| Total | " << r.referenceSteps << " | " << r.detectedSteps << " | | | | | | " << fixed(r.referenceDistanceM) << " | "
    << fixed(r.fuzzy.distanceM) << " | " << fixed(r.weinberg.distanceM) << " |";
  if (cv) o << " | " << fixed(r.cvFuzzy->distanceM) << " | | " << fixed(r.cvWeinberg->distanceM) << " |";
  o << "\n\n";
  o << "| Errors | FL | 4th-r |" << (cv ? " FL (cross-validated) | 4th-r (cross-validated) |" : "") << "\n";
  o << "|---|---:|---:|" << (cv ? "---:|---:|" : "") << "\n";
  const auto line = [&](const char* label, auto get) {
    o << "| " << label << " | " << get(r.fuzzy) << " | " << get(r.weinberg) << " |";
    if (cv) o << " " << get(*r.cvFuzzy) << " | " << get(*r.cvWeinberg) << " |";
    o << "\n";
  };
  line("total distance error (%)", [](const MethodSummary& s) { return fixed(s.distanceErrorPct); });
  line("mean per-trial distance error (%)", [](const MethodSummary& s) { return fixed(s.meanAbsTrialDistanceErrorPct); });
  line("max per-trial mean step error (cm)",
       [](const MethodSummary& s) { return fixed(s.maxMeanErrorCm) + (s.maxMeanErrorTrial.empty() ? "" : " (" + s.maxMeanErrorTrial + ")"); });
  line("per-step RMSE (cm)", [](const MethodSummary& s) {
    return fixed(s.perStepRmseCm) + " (" + std::to_string(s.perStepCount) + " steps)";
  });
  coverageMarkdown(o, r);
  for (const std::string& n : r.notes) o << "\n" << n << "\n";
  return o.str();
}

std::string toJson(const Table4Report& r) {
  nlohmann::json j;
  j["format"] = "stepfis-tuning-report/1";
  j["title"] = r.title;
  j["model"] = r.model;
  j["weinberg_k"] = r.weinbergK;
  nlohmann::json rows = nlohmann::json::array();
  for (const ReportRow& row : r.rows) {
    nlohmann::json x;
    x["trial"] = row.trial;
    x["reference_steps"] = row.referenceSteps ? nlohmann::json(*row.referenceSteps) : nlohmann::json();
    x["detected_steps"] = row.detectedSteps;
    x["reference_mean_cm"] = std::isnan(row.referenceMeanCm) ? nlohmann::json() : nlohmann::json(row.referenceMeanCm);
    x["reference_distance_m"] = row.referenceDistanceM ? nlohmann::json(*row.referenceDistanceM) : nlohmann::json();
    x["fuzzy"] = estimateJson(row.fuzzy);
    x["weinberg"] = estimateJson(row.weinberg);
    if (row.cvFuzzy) {
      x["cv_fuzzy"] = estimateJson(*row.cvFuzzy);
      x["cv_weinberg"] = estimateJson(*row.cvWeinberg);
    }
    if (row.coverage)
      x["tuning_coverage"] = {{"kind", std::string(coverageKindName(row.coverage->kind))},
                              {"label", coverageLabel(*row.coverage)},
                              {"text", coverageText(*row.coverage)}};
    rows.push_back(std::move(x));
  }
  j["trials"] = std::move(rows);
  j["totals"] = {{"reference_steps", r.referenceSteps},
                 {"detected_steps", r.detectedSteps},
                 {"reference_distance_m", r.referenceDistanceM}};
  j["fuzzy"] = summaryJson(r.fuzzy);
  j["weinberg"] = summaryJson(r.weinberg);
  if (r.cvFuzzy) {
    j["cv_fuzzy"] = summaryJson(*r.cvFuzzy);
    j["cv_weinberg"] = summaryJson(*r.cvWeinberg);
  }
  j["notes"] = r.notes;
  // A trial named by a file name that is not UTF-8 is shown with U+FFFD, not refused: the report is for reading.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string toCsv(const Table4Report& r) {
  std::ostringstream o;
  o << "trial,reference_steps,detected_steps,reference_mean_cm,fl_mean_cm,fl_std_cm,wb_mean_cm,wb_std_cm,reference_distance_m,"
       "fl_distance_m,wb_distance_m,fl_step_rmse_cm,wb_step_rmse_cm,cv_fl_mean_cm,cv_fl_distance_m,cv_wb_mean_cm,cv_wb_distance_m\n";
  const auto num = [](double v, int d = 4) { return std::isnan(v) ? std::string() : fixed(v, d); };
  for (const ReportRow& row : r.rows) {
    std::string name = row.trial;
    if (name.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      name = q + "\"";
    }
    o << name << "," << (row.referenceSteps ? std::to_string(*row.referenceSteps) : "") << "," << row.detectedSteps << ","
      << num(row.referenceMeanCm) << "," << num(row.fuzzy.meanCm) << "," << num(row.fuzzy.stdCm) << ","
      << num(row.weinberg.meanCm) << "," << num(row.weinberg.stdCm) << ","
      << (row.referenceDistanceM ? num(*row.referenceDistanceM) : "") << "," << num(row.fuzzy.distanceM) << ","
      << num(row.weinberg.distanceM) << "," << (row.fuzzy.perStepCount ? num(row.fuzzy.perStepRmseCm) : "") << ","
      << (row.weinberg.perStepCount ? num(row.weinberg.perStepRmseCm) : "") << ",";
    if (row.cvFuzzy)
      o << num(row.cvFuzzy->meanCm) << "," << num(row.cvFuzzy->distanceM) << "," << num(row.cvWeinberg->meanCm) << ","
        << num(row.cvWeinberg->distanceM);
    else
      o << ",,,";
    o << "\n";
  }
  return o.str();
}

ReportFormat formatFromExtension(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".json") return ReportFormat::Json;
  if (ext == ".csv") return ReportFormat::Csv;
  return ReportFormat::Markdown;
}

std::string reportText(const Table4Report& report, ReportFormat format) {
  switch (format) {
    case ReportFormat::Json: return toJson(report);
    case ReportFormat::Csv: return toCsv(report);
    case ReportFormat::Markdown: break;
  }
  return toMarkdown(report);
}

void writeReport(const Table4Report& report, const std::filesystem::path& path, ReportFormat format) {
  io::writeFileAtomically(path, reportText(report, format));
}

}  // namespace stepfis::tuning
