#include "evaluate/evaluate_recording.h"

#include <algorithm>
#include <cmath>

#include "io/json_fields.h"
#include "subject/process.h"
#include "signal/step_matching.h"

namespace stepfis::evaluate {

const char* toString(ReferenceKind k) noexcept {
  switch (k) {
    case ReferenceKind::None: return "none";
    case ReferenceKind::TrueSteps: return "true_steps";
    case ReferenceKind::FootMidswing: return "foot_midswing";
  }
  return "?";
}

std::optional<double> DistanceEvaluation::errorPercent() const {
  if (!referenceM || !estimatedM || !(*referenceM > 0.0)) return std::nullopt;
  return 100.0 * (*estimatedM - *referenceM) / *referenceM;
}

namespace {

// The angle between a and b seen from above: both projected onto the plane
// normal to `up` (unit), degrees.
double horizontalAngleDeg(const signal::Vec3& a, const signal::Vec3& b, const signal::Vec3& up) {
  const auto flat = [&](const signal::Vec3& v) {
    const double d = v[0] * up[0] + v[1] * up[1] + v[2] * up[2];
    return signal::Vec3{v[0] - d * up[0], v[1] - d * up[1], v[2] - d * up[2]};
  };
  return signal::angleBetweenDeg(flat(a), flat(b));
}

std::string sidecarName(const io::Recording& r) { return r.jsonPath.empty() ? r.stem() : r.jsonPath.string(); }

// The mid-swing times of both feet, sorted; empty without foot_midswing_s.
std::vector<double> midswingTimes(const io::Recording& rec) {
  const std::string file = sidecarName(rec);
  const io::JsonFields top(rec.info.raw, file);
  const nlohmann::json* m = top.find("foot_midswing_s");
  if (!m) return {};
  if (!m->is_object()) top.fail("foot_midswing_s", std::string("must be an object {\"left\": [...], \"right\": [...]}, got ") + io::jsonTypeName(*m));
  const io::JsonFields feet(*m, file, "foot_midswing_s.");
  std::vector<double> t;
  for (const char* foot : {"left", "right"}) {
    const nlohmann::json* list = feet.find(foot);
    if (!list) continue;
    if (!list->is_array()) feet.fail(foot, std::string("must be an array of times (s), got ") + io::jsonTypeName(*list));
    for (const auto& v : *list) t.push_back(feet.checkNumber(v, foot, false, true));
  }
  std::sort(t.begin(), t.end());
  return t;
}

// One reference step per event, from halfway to the previous event to halfway
// to the next (the first and last reach as far out as their one neighbour).
std::vector<io::TrueStep> stepsAroundEvents(const std::vector<double>& t) {
  std::vector<io::TrueStep> out;
  if (t.size() < 2) return out;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double before = k > 0 ? 0.5 * (t[k] - t[k - 1]) : 0.5 * (t[1] - t[0]);
    const double after = k + 1 < t.size() ? 0.5 * (t[k + 1] - t[k]) : before;
    out.push_back(io::TrueStep{t[k] - before, t[k] + after, 0.0});
  }
  return out;
}

// Detections whose closing valley lies inside a referenced bout: a run of
// reference steps each starting where the previous one ended (within 10 ms).
int detectedInBouts(const std::vector<signal::StepFeatures>& steps, const std::vector<io::TrueStep>& ref) {
  std::vector<std::array<double, 2>> bouts;
  for (const auto& r : ref) {
    if (!bouts.empty() && std::abs(r.tStart - bouts.back()[1]) < 0.01)
      bouts.back()[1] = r.tEnd;
    else
      bouts.push_back({r.tStart, r.tEnd});
  }
  return static_cast<int>(std::count_if(steps.begin(), steps.end(), [&](const signal::StepFeatures& s) {
    return std::any_of(bouts.begin(), bouts.end(), [&](const auto& b) { return s.tEnd >= b[0] && s.tEnd < b[1]; });
  }));
}

bool inWindow(const signal::StepFeatures& s, const std::optional<std::array<double, 2>>& w) {
  return !w || (s.tEnd >= (*w)[0] && s.tEnd <= (*w)[1]);
}

}  // namespace

std::optional<KnownMounting> knownMounting(const io::Recording& rec) {
  const io::JsonFields top(rec.info.raw, sidecarName(rec));
  if (const nlohmann::json* m = top.find("true_sensor_to_body")) {
    if (!m->is_array() || m->size() != 9) top.fail("true_sensor_to_body", "must be 9 numbers (a rotation, row-major, body = R sensor)");
    signal::Rotation r;
    for (std::size_t k = 0; k < 9; ++k) r.m[k] = top.checkNumber((*m)[k], "true_sensor_to_body", false, false);
    if (std::abs(r.determinant() - 1.0) > 1e-3) top.fail("true_sensor_to_body", "is not a rotation (determinant " + std::to_string(r.determinant()) + ")");
    return KnownMounting{r, "true_sensor_to_body"};
  }
  if (rec.info.sensorToBody) return KnownMounting{*rec.info.sensorToBody, "sensor_to_body"};
  return std::nullopt;
}

std::vector<io::TrueStep> referenceSteps(const io::Recording& rec, ReferenceKind* kind) {
  ReferenceKind k = ReferenceKind::None;
  std::vector<io::TrueStep> out;
  if (!rec.info.trueSteps.empty()) {
    k = ReferenceKind::TrueSteps;
    out = rec.info.trueSteps;
  } else if (auto events = stepsAroundEvents(midswingTimes(rec)); !events.empty()) {
    k = ReferenceKind::FootMidswing;
    out = std::move(events);
  }
  if (kind) *kind = k;
  return out;
}

StepEvaluation scoreSteps(const std::vector<signal::StepFeatures>& steps, const io::Recording& rec) {
  StepEvaluation e;
  e.reference = rec.info.referenceStepCount;
  e.detected = static_cast<int>(steps.size());
  if (rec.info.walkWindowS)
    e.detectedInWindow = static_cast<int>(
        std::count_if(steps.begin(), steps.end(), [&](const auto& s) { return inWindow(s, rec.info.walkWindowS); }));
  const std::vector<io::TrueStep> ref = referenceSteps(rec, &e.matchedAgainst);
  e.referenceSteps = static_cast<int>(ref.size());
  if (!ref.empty()) {
    const std::vector<int> match = signal::matchStepsToTruth(steps, ref);
    e.matched = static_cast<int>(std::count_if(match.begin(), match.end(), [](int m) { return m >= 0; }));
    e.detectedInReferenced = detectedInBouts(steps, ref);
  }
  return e;
}

RecordingEvaluation evaluateRecording(const io::Recording& rec, fis::Evaluator* model, const EvaluateOptions& o) {
  RecordingEvaluation ev;
  ev.name = rec.stem();
  ev.folder = rec.csvPath.parent_path().filename().string();
  ev.subject = rec.info.subject;
  const io::JsonFields top(rec.info.raw, sidecarName(rec));
  ev.treadmill = top.boolean("treadmill").value_or(false);
  const std::optional<KnownMounting> truth = knownMounting(rec);

  io::Recording input = rec;  // only the mountings given may be dropped
  subject::Subject who = o.subject;
  if (o.estimateMounting) {
    input.info.sensorToBody.reset();
    if (who.profile) who.profile->sensorToBody.reset();
  }
  const subject::ProcessedRecording r = subject::processRecording(input, who, subject::ProcessOptions{o.config});
  const signal::Rotation& used = r.mounting().sensorToBody;
  ev.sampleRateHz = r.sampleRateHz();
  ev.warnings = r.warnings;
  ev.steps = scoreSteps(r.steps, rec);

  MountingEvaluation& m = ev.mounting;
  m.source = r.mounting().source;
  m.sensorToBody = signal::nearestAxisAligned(used).text;
  if (r.mounting().estimate) m.confidence = r.mounting().estimate->confidence;
  if (truth) {
    m.truth = truth->field;
    m.errorDeg = signal::angleBetweenDeg(truth->rotation, used);
    m.forwardErrorDeg = signal::angleBetweenDeg(truth->rotation.row(0), used.row(0));
    m.headingErrorDeg = horizontalAngleDeg(truth->rotation.row(0), used.row(0), used.row(2));
  }

  DistanceEvaluation& d = ev.distance;
  if (rec.info.referenceDistanceM) {
    d.referenceM = rec.info.referenceDistanceM;
    d.referenceSource = "reference_distance_m";
  } else if (!rec.info.trueSteps.empty() && rec.info.trueStepsComplete.value_or(false)) {
    double sum = 0.0;
    for (const auto& t : rec.info.trueSteps) sum += t.lengthCm / 100.0;
    d.referenceM = sum;
    d.referenceSource = "true_steps";
  }
  if (model && !ev.treadmill) {
    double sum = 0.0;
    for (const auto& s : r.steps)
      if (inWindow(s, rec.info.walkWindowS)) sum += model->stepLength(s.frequencyHz, s.strengthG) / 100.0;
    d.estimatedM = sum;
  }
  return ev;
}

}  // namespace stepfis::evaluate
