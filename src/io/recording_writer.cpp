#include "io/recording_writer.h"

#include <charconv>
#include <cmath>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/json_fields.h"

namespace stepfis::io {

namespace {

// Shortest text with `digits` significant digits ("0.01", "-0.98765", "1e-07");
// digits <= 0: the shortest text that reads back as v.
void appendNumber(std::string& out, double v, int digits) {
  char buf[32];
  const auto [ptr, ec] = digits > 0 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits)
                                    : std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? ptr : buf);
}

}  // namespace

std::string_view rateSourceName(RateSource s) {
  switch (s) {
    case RateSource::Option: return "option";
    case RateSource::Header: return "header";
    case RateSource::SampleTimeFine: return "SampleTimeFine";
    case RateSource::Timestamps: return "timestamps";
  }
  return "timestamps";
}

nlohmann::json importSourceToJson(const ImportSource& s) {
  nlohmann::json j = {{"vendor", s.vendor}, {"original_files", s.originalFiles}, {"columns", s.columns},
                      {"sample_rate_hz", s.rateHz}, {"rate_from", rateSourceName(s.rateFrom)}};
  if (!s.deviceId.empty()) j["device_id"] = s.deviceId;
  if (!s.firmware.empty()) j["firmware"] = s.firmware;
  if (!s.notes.empty()) j["notes"] = s.notes;
  return j;
}

nlohmann::json trialInfoToJson(const TrialInfo& info) {
  nlohmann::json j = info.raw.is_object() ? info.raw : nlohmann::json::object();
  j["format"] = kTrialFormat;
  j["subject"] = info.subject;
  j["kind"] = std::string(recordingKindName(info.kind));
  setOrErase(j, "sample_rate_hz", info.sampleRateHz);
  // The samples are held (and written) in g and deg/s.
  j["accel_unit"] = "g";
  j["gyro_unit"] = "deg/s";
  setMountingOrErase(j, "sensor_to_body", info.sensorToBody, "sidecar");
  setOrErase(j, "marker_step_length_cm", info.markerStepLengthCm);
  setOrErase(j, "cadence_hz", info.cadenceHz);
  setOrErase(j, "reference_step_count", info.referenceStepCount);
  setOrErase(j, "reference_distance_m", info.referenceDistanceM);
  if (info.closedLoop || j.contains("closed_loop")) j["closed_loop"] = info.closedLoop;
  if (info.walkWindowS)
    j["walk_window_s"] = {(*info.walkWindowS)[0], (*info.walkWindowS)[1]};
  else
    j.erase("walk_window_s");
  if (!info.trueSteps.empty()) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : info.trueSteps) steps.push_back({{"t_start", s.tStart}, {"t_end", s.tEnd}, {"length_cm", s.lengthCm}});
    j["true_steps"] = std::move(steps);
  } else {
    j.erase("true_steps");
  }
  setOrErase(j, "true_steps_complete", info.trueStepsComplete);
  setOrErase(j, "turntable_rate_dps", info.turntableRateDps);
  setOrErase(j, "subject_height_cm", info.subjectHeightCm);
  setOrErase(j, "subject_mass_kg", info.subjectMassKg);
  if (!info.notes.empty()) j["notes"] = info.notes; else j.erase("notes");
  if (!info.source.empty()) j["source"] = info.source; else j.erase("source");
  if (info.importedFrom) j["imported_from"] = importSourceToJson(*info.importedFrom);
  return j;
}

std::string samplesToCsv(const Recording& rec, SampleDigits digits) {
  const bool exact = digits == SampleDigits::RoundTrip;
  const int timeDigits = exact ? 0 : 9, valueDigits = exact ? 0 : 6;
  const bool mag = rec.hasMagnetometer && rec.magnetometer.size() == rec.samples.size();
  std::string out = std::string(rec.hasGyroscope ? "t,ax,ay,az,gx,gy,gz" : "t,ax,ay,az") + (mag ? ",mx,my,mz\n" : "\n");
  out.reserve(out.size() + rec.samples.size() * (mag ? 96 : 64));
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    const auto& s = rec.samples[k];
    appendNumber(out, s.t, timeDigits);  // time needs more digits than the values: 1234.56 s at 100 Hz
    for (double v : s.accel) out.push_back(','), appendNumber(out, v, valueDigits);
    if (rec.hasGyroscope)
      for (double v : s.gyro) out.push_back(','), appendNumber(out, v, valueDigits);
    if (mag)
      for (double v : rec.magnetometer[k]) {
        out.push_back(',');
        if (std::isfinite(v)) appendNumber(out, v, valueDigits);  // a missing value stays an empty cell
      }
    out.push_back('\n');
  }
  return out;
}

void writeRecording(const Recording& rec, const std::filesystem::path& stem, SampleDigits digits) {
  OutputBatch pair;  // both files or neither
  addRecording(pair, rec, stem, digits);
  pair.commit();
}

void addRecording(OutputBatch& batch, const Recording& rec, const std::filesystem::path& stemIn, SampleDigits digits) {
  std::filesystem::path stem = stemIn;
  if (stem.extension() == ".csv" || stem.extension() == ".json") stem.replace_extension();
  std::filesystem::path csv = stem, json = stem;
  csv += ".csv";
  json += ".json";
  if (rec.info.subject.empty()) throw IoError(json.string(), 0, "subject", "cannot write a recording without a subject");
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    const auto& s = rec.samples[k];
    bool finite = std::isfinite(s.t);
    for (double v : s.accel) finite = finite && std::isfinite(v);
    for (double v : s.gyro) finite = finite && std::isfinite(v);
    if (!finite) throw IoError(csv.string(), 0, "", "sample " + std::to_string(k) + " is not finite; nothing was written");
    if (k > 0 && !(s.t > rec.samples[k - 1].t))
      throw IoError(csv.string(), 0, "", "time is not strictly increasing at sample " + std::to_string(k) + "; nothing was written");
  }
  const std::string csvText = samplesToCsv(rec, digits);
  nlohmann::json sidecar = trialInfoToJson(rec.info);
  if (rec.hasGyroscope) sidecar.erase("gyroscope"); else sidecar["gyroscope"] = false;
  const std::string jsonText = dumpJson(sidecar, json.string(), 1) + "\n";
  batch.add(csv, csvText);
  batch.add(json, jsonText);
}

}  // namespace stepfis::io
