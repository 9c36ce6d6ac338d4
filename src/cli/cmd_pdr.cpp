// stepfis pdr RECORDING: the whole PDR of the paper (heading + step-and-heading
// dead reckoning) over a recording, with the figures of its Tables 6 and 7.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/coverage_output.h"
#include "cli/signal_args.h"
#include "cli/subject_args.h"
#include "io/atomic_file.h"
#include "io/import/read_any.h"
#include "io/output_paths.h"
#include "io/recording_reader.h"
#include "pdr/run_pdr.h"
#include "signal/mounting.h"
#include "subject/subject.h"

namespace stepfis::cli {

namespace {

constexpr const char* kPdrHelp = R"(usage: stepfis pdr RECORDING [--profile P] [--model M] [--length fuzzy|weinberg|truth]
                   [--weinberg-k K] [--sensor-to-body AXES] [--gyro-range-dps R]
                   [--out TRACK.csv] [--json] [--bouts] [--feature-span step|pair|centred]

Runs the paper's pedestrian dead reckoning over a recording (a vendor file that
`stepfis import` reads works too, with its defaults; RECORDING is the
.csv, the .json or the stem): the step-detection chain, the gyro bias from the
quiet standing before the walk, the heading (body rates taken to the level
frame with the complementary filter's roll and pitch, Eq. 8), one heading per
step (the mean over the step), each step's length, and the track.
x is along the initial heading (the mean of the first 4 steps), y to its left;
headings are counter-clockwise positive.

Prints the step count, distance, end position and heading change; with the
sidecar's reference_distance_m the distance error, and when closed_loop is
set the loop-closure (start-end) error in m and % of the distance, as the
paper's Tables 6 and 7. Everything doubtful is a warning: no quiet standing
to estimate the gyro bias (and what was assumed), gyro saturation (flagged
per step), a start that is not straight, gaps, steps outside the model.

  --profile P        subject profile: sensor calibration, mounting (used when
                     the sidecar has no sensor_to_body), model, Weinberg K
  --model M          step-length model (.json or .fis); default: the profile's,
                     else the built-in paper-target-subject model
  --length SRC       fuzzy (default) | weinberg (K from --weinberg-k, else the
                     profile's, else 69) | truth (the sidecar's true_steps:
                     checks heading apart from step length)
  --weinberg-k K     Weinberg's K, cm per g^(1/4)
  --sensor-to-body S mounting, e.g. +z,-y,+x (overrides sidecar and profile)
  --gyro-range-dps R the gyro's full-scale range: samples at it are saturated
                     (identical raw values >= 30 deg/s for 3 samples always are)
  --out TRACK.csv    write the track (one row per step) atomically
  --json             print one JSON object (step_count, distance_m,
                     end_position_m, loop_closure_m, heading_change_deg, track...)
  --bouts            the heading change over each referenced walking bout
                     (consecutive true_steps) beside its motion-capture distance
)";

const char* biasText(pdr::BiasSource b) {
  switch (b) {
    case pdr::BiasSource::StaticStart: return "static-start";
    case pdr::BiasSource::Assumed: return "assumed";
    case pdr::BiasSource::None: break;
  }
  return "none";
}

nlohmann::json optionalJson(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// The command line of `stepfis pdr`, checked before any file is read.
struct PdrCliOptions {
  std::string lengthSource;
  std::optional<double> gyroRangeDps;
};

PdrCliOptions pdrOptionsFromArgs(const Args& args) {
  PdrCliOptions o;
  o.lengthSource = args.get("length").value_or("fuzzy");
  if (o.lengthSource != "fuzzy" && o.lengthSource != "weinberg" && o.lengthSource != "truth")
    throw UsageError("--length must be fuzzy, weinberg or truth, not '" + o.lengthSource + "'");
  o.gyroRangeDps = args.optionalNumber("gyro-range-dps");
  if (o.gyroRangeDps && !(*o.gyroRangeDps > 0.0)) throw UsageError("--gyro-range-dps must be positive");
  return o;
}

pdr::StepLengthModel weinbergModel(const subject::Subject& who) {
  const subject::Sourced<double> k = subject::resolveWeinbergK(who);
  char buf[64];
  std::snprintf(buf, sizeof buf, "Weinberg K = %.4g cm", k.value);
  std::string label = buf;
  if (k.source == subject::ValueSource::Default) label += " (the default: no --weinberg-k, no weinberg_k in a profile)";
  return pdr::StepLengthModel::weinberg(k.value, label);
}

// The step-length model --length asks for; a model file read is added to `inputs`
// so that --out cannot overwrite it. A fuzzy model sets the chain's feature span
// (signalConfigFor); the others run on --feature-span's. A fuzzy model's tuning
// walks go to `tuningWalks` (the walk is placed against them).
pdr::StepLengthModel stepLengthModel(const std::string& lengthSource, const subject::Subject& who, const io::Recording& rec,
                                     std::vector<std::filesystem::path>& inputs, const Args& args, signal::SignalConfig& chain,
                                     std::vector<fis::TuningWalk>& tuningWalks) {
  if (lengthSource == "truth") {
    try {
      return pdr::trueStepLengths(rec.info);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--length truth: ") + e.what());
    }
  }
  if (lengthSource == "weinberg") return weinbergModel(who);
  subject::ModelChoice m = subject::resolveModel(who);
  if (!m.file.empty()) inputs.push_back(m.file);
  chain = signalConfigFor(args, m, "pdr");
  tuningWalks = m.engine.metadata.tuningWalks;
  const std::string label = m.file.empty() ? "fuzzy: built-in paper-target-subject model" : "fuzzy: " + m.file.string();
  return pdr::StepLengthModel::fuzzy(std::move(m.engine), label);
}

nlohmann::json trackJson(const pdr::PdrResult& r) {
  nlohmann::json track = nlohmann::json::array();
  if (!r.steps.empty()) track.push_back({{"t", r.steps.front().features.tStart}, {"x", 0.0}, {"y", 0.0}, {"heading_deg", r.steps.front().headingDeg}});
  for (const auto& s : r.steps) {
    nlohmann::json p = {{"t", s.features.tEnd}, {"x", s.x}, {"y", s.y}, {"heading_deg", s.headingDeg}, {"step_length_cm", s.lengthCm}};
    if (s.gyroSaturated) p["gyro_saturated"] = true;
    track.push_back(p);
  }
  return track;
}

nlohmann::json boutsJson(const std::vector<pdr::BoutHeading>& bouts) {
  nlohmann::json jb = nlohmann::json::array();
  for (const auto& b : bouts)
    jb.push_back({{"t_start", b.tStart}, {"t_end", b.tEnd}, {"true_steps", b.trueSteps}, {"mocap_distance_m", b.trueDistanceM},
                  {"pdr_steps", b.detectedSteps}, {"pdr_distance_m", b.pdrDistanceM}, {"heading_change_deg", b.headingChangeDeg},
                  {"endpoint_heading_change_deg", b.endpointChangeDeg}, {"gyro_saturated", b.gyroSaturated}});
  return jb;
}

// `bouts` is null when --bouts was not given (no "bouts" key then).
nlohmann::json pdrJson(const io::Recording& rec, const pdr::PdrResult& r, const std::vector<pdr::BoutHeading>* bouts,
                       const std::vector<std::string>& notes, const std::optional<tuning::WalkCoverage>& coverage) {
  nlohmann::json j;
  j["recording"] = rec.csvPath.string();
  j["length_model"] = r.lengthModel;
  if (coverage) j["tuning_coverage"] = coverageJson(*coverage);
  j["sample_rate_hz"] = r.sampleRateHz;
  j["mounting_source"] = std::string(signal::mountingSourceName(r.mounting.source));
  j["gyro_bias"] = {{"source", biasText(r.biasSource)}, {"bias_dps", r.bias.biasDps}, {"static_s", r.bias.staticSeconds}};
  j["step_count"] = r.steps.size();
  j["reference_step_count"] = r.referenceStepCount ? nlohmann::json(*r.referenceStepCount) : nlohmann::json(nullptr);
  j["distance_m"] = r.distanceM;
  j["reference_distance_m"] = optionalJson(r.referenceDistanceM);
  j["distance_error_m"] = optionalJson(r.distanceErrorM);
  j["distance_error_percent"] = optionalJson(r.distanceErrorPercent);
  j["end_position_m"] = {r.endX, r.endY};
  j["closed_loop"] = r.closedLoop;
  j["loop_closure_m"] = optionalJson(r.loopClosureM);
  j["loop_closure_percent"] = optionalJson(r.loopClosurePercent);
  j["heading_change_deg"] = r.headingChangeDeg;
  j["gyro_saturated_samples"] = r.saturatedSamples;
  j["gyro_saturated_steps"] = r.saturatedSteps;
  j["track"] = trackJson(r);
  if (bouts) j["bouts"] = boutsJson(*bouts);
  nlohmann::json w = nlohmann::json::array();
  for (const auto& n : notes) w.push_back(n);
  for (const auto& x : r.warnings) w.push_back(x);
  j["warnings"] = w;
  return j;
}

void printBoutsTable(const std::vector<pdr::BoutHeading>& bouts) {
  std::printf("\nreferenced walking bouts (consecutive true_steps):\n");
  std::printf("| bout | t start s | t end s | true steps | mocap distance m | PDR steps | PDR distance m | heading change deg | end-point change deg |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < bouts.size(); ++k) {
    const auto& b = bouts[k];
    std::printf("| %zu | %.2f | %.2f | %d | %.2f | %d | %.2f | %+.1f | %+.1f |%s\n", k + 1, b.tStart, b.tEnd, b.trueSteps, b.trueDistanceM,
                b.detectedSteps, b.pdrDistanceM, b.headingChangeDeg, b.endpointChangeDeg, b.gyroSaturated ? " gyro saturated" : "");
  }
}

// The summary of Tables 6 and 7 for one recording; `bouts` and `trackFile` are null when not asked for.
void printPdrText(const io::Recording& rec, const pdr::PdrResult& r, const std::vector<pdr::BoutHeading>* bouts,
                  const std::string* trackFile, const std::vector<std::string>& notes,
                  const std::optional<tuning::WalkCoverage>& coverage) {
  std::printf("recording:  %s\n", rec.csvPath.string().c_str());
  std::printf("length:     %s\n", r.lengthModel.c_str());
  if (coverage) std::printf("coverage:   %s\n", tuning::coverageText(*coverage).c_str());
  std::printf("mounting:   %s; %.6g Hz\n", std::string(signal::mountingSourceName(r.mounting.source)).c_str(), r.sampleRateHz);
  if (r.biasSource == pdr::BiasSource::StaticStart)
    std::printf("gyro bias:  [%+.4f %+.4f %+.4f] deg/s from %.2f s of quiet standing before the walk\n", r.bias.biasDps[0],
                r.bias.biasDps[1], r.bias.biasDps[2], r.bias.staticSeconds);
  else
    std::printf("gyro bias:  NOT ESTIMATED (no quiet standing before the walk; see warnings)\n");
  if (r.referenceStepCount)
    std::printf("steps:      %zu (reference %d)\n", r.steps.size(), *r.referenceStepCount);
  else
    std::printf("steps:      %zu\n", r.steps.size());
  if (r.referenceDistanceM)
    std::printf("distance:   %.2f m (reference %.2f m, error %+.2f m, %.2f %%)\n", r.distanceM, *r.referenceDistanceM, *r.distanceErrorM,
                *r.distanceErrorPercent);
  else
    std::printf("distance:   %.2f m\n", r.distanceM);
  std::printf("end:        x %+.2f m, y %+.2f m\n", r.endX, r.endY);
  std::printf("heading:    %+.1f deg change (last step vs the initial heading)\n", r.headingChangeDeg);
  if (r.loopClosureM)
    std::printf("loop:       closed course; start-end error %.2f m = %.2f %% of the distance\n", *r.loopClosureM, *r.loopClosurePercent);
  if (r.saturatedSamples > 0)
    std::printf("saturation: GYRO SATURATED in %llu samples, %d steps flagged\n", static_cast<unsigned long long>(r.saturatedSamples),
                r.saturatedSteps);
  if (bouts) printBoutsTable(*bouts);
  if (trackFile) std::printf("track:      %s (%zu steps)\n", trackFile->c_str(), r.steps.size());
  const std::size_t nw = notes.size() + r.warnings.size();
  if (nw > 0) std::printf("warnings:   %zu\n", nw);
  for (const auto& n : notes) std::printf("  %s\n", n.c_str());
  for (const auto& w : r.warnings) std::printf("  %s\n", w.c_str());
}

}  // namespace

int cmdPdr(const std::vector<std::string>& argv) {
  const Args args(argv, {"profile", "model", "length", "weinberg-k", "sensor-to-body", "gyro-range-dps", "out", "feature-span"},
                  {"json", "bouts"});
  if (args.help()) {
    std::fputs(kPdrHelp, stdout);
    std::fputs(kFeatureSpanHelp, stdout);
    return 0;
  }
  args.expectPositionals({"RECORDING"});
  const PdrCliOptions cli = pdrOptionsFromArgs(args);

  const subject::Subject who = subjectFromArgs(args);
  const io::Recording rec = io::readAnyRecording(args.positionals()[0]);

  pdr::PdrOptions options;
  options.signal = signalConfigFromArgs(args);
  std::vector<std::string> notes;
  if (!who.profile) notes.push_back("no --profile: identity sensor calibration");
  options.pdr.gyroRangeDps = cli.gyroRangeDps;

  std::vector<std::filesystem::path> inputs = {rec.csvPath, rec.jsonPath};
  if (who.profile) inputs.push_back(who.profileFile);
  std::vector<fis::TuningWalk> tuningWalks;
  pdr::StepLengthModel model = stepLengthModel(cli.lengthSource, who, rec, inputs, args, options.signal, tuningWalks);

  const pdr::PdrResult r = pdr::runPdr(rec, who, std::move(model), options);
  std::vector<signal::StepFeatures> features;
  for (const auto& s : r.steps) features.push_back(s.features);
  const std::optional<tuning::WalkCoverage> coverage = coverageOf(tuningWalks, features, rec.info);
  std::vector<pdr::BoutHeading> bouts;
  const bool withBouts = args.flag("bouts");
  if (withBouts) {
    if (rec.info.trueSteps.empty()) throw UsageError("--bouts: the recording has no true_steps");
    bouts = pdr::referencedBouts(rec.info, r);
  }
  const std::optional<std::string> out = args.get("out");
  if (out) {
    io::refuseOutputsOverInputs(std::vector<std::filesystem::path>{*out}, inputs);
    io::writeFileAtomically(*out, pdr::trackCsv(r));
  }

  if (r.mounting.lowConfidence())
    std::fprintf(stderr, "stepfis pdr: warning: %s\n", signal::lowMountingConfidenceWarning(*r.mounting.estimate).c_str());
  if (args.flag("json")) {
    std::printf("%s\n", pdrJson(rec, r, withBouts ? &bouts : nullptr, notes, coverage).dump(2).c_str());
    return 0;
  }
  printPdrText(rec, r, withBouts ? &bouts : nullptr, out ? &*out : nullptr, notes, coverage);
  return 0;
}

}  // namespace stepfis::cli
