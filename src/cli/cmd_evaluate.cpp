// stepfis evaluate RECORDING_OR_DIR...: the chain scored against the
// references recordings carry (evaluate/evaluate_recording.h): one row per
// recording, a summary per folder (and per subject on request).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/signal_args.h"
#include "cli/subject_args.h"
#include "io/import/read_any.h"
#include "evaluate/evaluate_recording.h"
#include "evaluate/evaluate_summary.h"
#include "io/model_file.h"
#include "io/recording_reader.h"
#include "io/subject_profile.h"
#include "signal/mounting.h"

namespace stepfis::cli {

namespace {

namespace fs = std::filesystem;
using evaluate::EvaluationSummary;
using evaluate::RecordingEvaluation;

constexpr const char* kEvaluateHelp =
    "usage: stepfis evaluate RECORDING_OR_DIR... [--profile P] [--model M]\n"
    "                        [--sensor-to-body AXES] [--estimate-mounting]\n"
    "                        [--per-subject] [--json | --csv] [--feature-span S]\n"
    "\n"
    "Runs the step-detection chain over recordings that carry references and\n"
    "scores it: one row per recording, then a summary per folder. A folder\n"
    "stands for every recording in it with a reference (reference_step_count,\n"
    "true_steps or foot_midswing_s); calibration recordings are left out.\n"
    "\n"
    "  steps     ref: reference_step_count; det: every detection; in_win: those\n"
    "            whose closing valley lies in walk_window_s; count %: over a\n"
    "            folder 100 (1 - sum |in_win - ref| / sum ref).\n"
    "            matched: reference steps (true_steps, else one per foot\n"
    "            mid-swing of foot_midswing_s) matched one-to-one, in time order,\n"
    "            by the detection whose closing valley lies inside them; a\n"
    "            mid-swing event owns the time from halfway to the previous\n"
    "            event to halfway to the next (tolerance: half a step either\n"
    "            side). in_ref: detections inside referenced bouts (more than\n"
    "            the reference steps is over-counting).\n"
    "  mounting  source (sidecar, given, estimated), confidence when estimated,\n"
    "            error (deg) of the mounting and of its forward axis where the\n"
    "            truth is known: true_sensor_to_body (9 numbers, row-major, of a\n"
    "            re-mounted copy), else sensor_to_body with --estimate-mounting.\n"
    "  distance  the fuzzy model's lengths of the steps in the walk window\n"
    "            against reference_distance_m, else the sum of complete\n"
    "            true_steps; none on a treadmill.\n"
    "\n"
    "  --profile P           subject profile: calibration, mounting, model\n"
    "  --model M             fuzzy model; default: the profile's, else\n"
    "                        the built-in paper-target-subject model\n"
    "  --sensor-to-body S    mounting for every recording, e.g. +z,-y,+x\n"
    "  --estimate-mounting   ignore the sidecars' sensor_to_body and estimate the\n"
    "                        mounting (scored against the sidecar's)\n"
    "  --per-subject         a summary per subject too\n"
    "  --json                one JSON object: recordings[...], summaries[...]\n"
    "  --csv                 one CSV row per recording (no summary)\n";

bool hasReference(const io::Recording& r) {
  return r.info.referenceStepCount || !r.info.trueSteps.empty() || r.info.raw.contains("foot_midswing_s");
}

bool isCalibration(const io::Recording& r) {
  return io::isCalibration(r.info.kind);
}

// The recordings named: files as given, folders for their recordings with a
// reference, sorted by name.
std::vector<io::Recording> gather(const std::vector<std::string>& inputs) {
  std::vector<io::Recording> out;
  for (const std::string& in : inputs) {
    if (!fs::is_directory(in)) {
      out.push_back(io::readAnyRecording(in));
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(in))
      if (e.path().extension() == ".csv" && fs::exists(fs::path(e.path()).replace_extension(".json")))
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::size_t kept = 0;
    for (const auto& f : files) {
      io::Recording r = io::readRecording(f);
      if (isCalibration(r) || !hasReference(r)) continue;
      out.push_back(std::move(r));
      ++kept;
    }
    if (kept == 0) throw std::runtime_error(in + ": no recording with a reference (reference_step_count, true_steps or foot_midswing_s)");
  }
  return out;
}

template <typename T>
nlohmann::json orNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json rowJson(const RecordingEvaluation& r) {
  const auto& s = r.steps;
  const auto& m = r.mounting;
  return {{"recording", r.name},
          {"folder", r.folder},
          {"subject", r.subject},
          {"treadmill", r.treadmill},
          {"sample_rate_hz", r.sampleRateHz},
          {"steps",
           {{"reference", orNull(s.reference)},
            {"detected", s.detected},
            {"detected_in_window", orNull(s.detectedInWindow)},
            {"matched_against", evaluate::toString(s.matchedAgainst)},
            {"reference_steps", s.referenceSteps},
            {"matched", s.matched},
            {"detected_in_referenced", s.detectedInReferenced}}},
          {"mounting",
           {{"source", std::string(signal::mountingSourceName(m.source))},
            {"sensor_to_body", m.sensorToBody},
            {"confidence", orNull(m.confidence)},
            {"error_deg", orNull(m.errorDeg)},
            {"forward_error_deg", orNull(m.forwardErrorDeg)},
            {"heading_error_deg", orNull(m.headingErrorDeg)},
            {"truth", m.truth}}},
          {"distance",
           {{"reference_m", orNull(r.distance.referenceM)},
            {"reference_source", r.distance.referenceSource},
            {"estimated_m", orNull(r.distance.estimatedM)},
            {"error_percent", orNull(r.distance.errorPercent())}}},
          {"warnings", r.warnings}};
}

nlohmann::json summaryJson(const EvaluationSummary& s, const char* by) {
  return {{"group_by", by},
          {"group", s.group},
          {"recordings", s.recordings},
          {"reference", s.reference},
          {"detected", s.detected},
          {"detected_in_window", s.detectedInWindow},
          {"count_error", s.countError},
          {"count_accuracy_percent", orNull(s.countAccuracyPercent())},
          {"reference_steps", s.referenceSteps},
          {"matched", s.matched},
          {"matched_percent", orNull(s.matchedPercent())},
          {"detected_in_referenced", s.detectedInReferenced},
          {"mounting_known", s.mountingKnown},
          {"forward_within_5_deg", s.forwardWithin5Deg},
          {"worst_mounting_error_deg", orNull(s.worstMountingErrorDeg)},
          {"distance_recordings", s.distanceRecordings},
          {"distance_error_percent", orNull(s.distanceErrorPercent())}};
}

std::string fmt(const std::optional<double>& v, const char* f) {
  if (!v) return "-";
  char b[32];
  std::snprintf(b, sizeof b, f, *v);
  return b;
}
std::string fmtInt(const std::optional<int>& v) { return v ? std::to_string(*v) : "-"; }

void printCsv(const std::vector<RecordingEvaluation>& rows) {
  std::printf("recording,folder,subject,reference,detected,detected_in_window,matched_against,reference_steps,matched,"
              "detected_in_referenced,mounting_source,sensor_to_body,confidence,mounting_error_deg,forward_error_deg,"
              "reference_distance_m,estimated_distance_m,distance_error_percent\n");
  for (const auto& r : rows) {
    const auto& s = r.steps;
    std::printf("%s,%s,%s,%s,%d,%s,%s,%d,%d,%d,%s,\"%s\",%s,%s,%s,%s,%s,%s\n", r.name.c_str(), r.folder.c_str(),
                r.subject.c_str(), fmtInt(s.reference).c_str(), s.detected, fmtInt(s.detectedInWindow).c_str(),
                evaluate::toString(s.matchedAgainst), s.referenceSteps, s.matched, s.detectedInReferenced,
                std::string(signal::mountingSourceName(r.mounting.source)).c_str(), r.mounting.sensorToBody.c_str(),
                fmt(r.mounting.confidence, "%.3f").c_str(), fmt(r.mounting.errorDeg, "%.2f").c_str(),
                fmt(r.mounting.forwardErrorDeg, "%.2f").c_str(), fmt(r.distance.referenceM, "%.3f").c_str(),
                fmt(r.distance.estimatedM, "%.3f").c_str(), fmt(r.distance.errorPercent(), "%.2f").c_str());
  }
}

void printSummaryLine(const EvaluationSummary& s, const char* by) {
  std::printf("%s %s: %d recording(s); steps in window %d of %d reference (count %s %%), %d detected; matched %d of %d "
              "(%s %%), %d detected inside the referenced steps",
              by, s.group.c_str(), s.recordings, s.detectedInWindow, s.reference,
              fmt(s.countAccuracyPercent(), "%.1f").c_str(), s.detected, s.matched, s.referenceSteps,
              fmt(s.matchedPercent(), "%.1f").c_str(), s.detectedInReferenced);
  if (s.mountingKnown > 0)
    std::printf("; mounting known in %d, heading within 5 deg in %d, worst 3-D angle %.1f deg", s.mountingKnown,
                s.forwardWithin5Deg, *s.worstMountingErrorDeg);
  if (s.distanceRecordings > 0)
    std::printf("; distance error %s %% over %d", fmt(s.distanceErrorPercent(), "%+.1f").c_str(), s.distanceRecordings);
  std::printf("\n");
}

void printTable(const std::vector<RecordingEvaluation>& rows) {
  std::printf("%-24s %5s %5s %6s %7s %7s %6s  %-9s %-9s %5s %6s %8s %8s %7s\n", "recording", "ref", "det", "in_win",
              "ref_st", "matched", "in_ref", "mounting", "axes", "conf", "err_deg", "dist_ref", "dist_est", "dist_%");
  for (const auto& r : rows) {
    const auto& s = r.steps;
    std::printf("%-24s %5s %5d %6s %7d %7d %6d  %-9s %-9s %5s %6s %8s %8s %7s\n", r.name.c_str(),
                fmtInt(s.reference).c_str(), s.detected, fmtInt(s.detectedInWindow).c_str(), s.referenceSteps,
                s.matched, s.detectedInReferenced, std::string(signal::mountingSourceName(r.mounting.source)).c_str(), r.mounting.sensorToBody.c_str(),
                fmt(r.mounting.confidence, "%.2f").c_str(), fmt(r.mounting.errorDeg, "%.1f").c_str(),
                fmt(r.distance.referenceM, "%.2f").c_str(), fmt(r.distance.estimatedM, "%.2f").c_str(),
                fmt(r.distance.errorPercent(), "%+.1f").c_str());
  }
}

}  // namespace

int cmdEvaluate(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile", "model", "sensor-to-body", "feature-span"}, {"estimate-mounting", "per-subject", "json", "csv"});
  if (args.help()) {
    std::fputs(kEvaluateHelp, stdout);
    std::fputs(kFeatureSpanHelp, stdout);
    return 0;
  }
  if (args.positionals().empty()) throw UsageError("missing RECORDING_OR_DIR (see stepfis evaluate --help)");
  if (args.flag("json") && args.flag("csv")) throw UsageError("--json and --csv exclude each other");

  const subject::Subject who = subjectFromArgs(args);
  evaluate::EvaluateOptions options;
  options.subject = who;
  options.estimateMounting = args.flag("estimate-mounting");
  if (who.overrides.sensorToBody && options.estimateMounting)
    throw UsageError("--estimate-mounting and --sensor-to-body exclude each other");
  subject::ModelChoice choice = subject::resolveModel(who);
  const std::string modelName = choice.file.empty() ? choice.label() : choice.file.string();
  options.config = signalConfigFor(args, choice, "evaluate");
  fis::Evaluator model(std::move(choice.engine));

  std::vector<RecordingEvaluation> rows;
  for (const io::Recording& rec : gather(args.positionals()))
    rows.push_back(evaluate::evaluateRecording(rec, &model, options));

  if (args.flag("csv")) {
    printCsv(rows);
    return 0;
  }
  const auto folders = evaluate::summarize(rows, evaluate::GroupBy::Folder);
  std::vector<EvaluationSummary> subjects;
  if (args.flag("per-subject")) subjects = evaluate::summarize(rows, evaluate::GroupBy::Subject);
  if (args.flag("json")) {
    nlohmann::json list = nlohmann::json::array(), sums = nlohmann::json::array();
    for (const auto& r : rows) list.push_back(rowJson(r));
    for (const auto& s : folders) sums.push_back(summaryJson(s, "folder"));
    for (const auto& s : subjects) sums.push_back(summaryJson(s, "subject"));
    const nlohmann::json j = {{"model", modelName}, {"recordings", list}, {"summaries", sums}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  for (const auto& r : rows)
    for (const auto& w : r.warnings) std::fprintf(stderr, "stepfis evaluate: warning: %s\n", w.c_str());
  printTable(rows);
  for (const auto& s : subjects) printSummaryLine(s, "subject");
  for (const auto& s : folders) printSummaryLine(s, "folder");
  return 0;
}

}  // namespace stepfis::cli
