#include "io/subject_profile.h"

#include <cmath>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/json_fields.h"
#include "signal/mounting.h"

namespace stepfis::io {

namespace {

signal::TriadCalibration parseTriad(const nlohmann::json& j, const std::string& file, const std::string& name) {
  const JsonFields f(j, file, "calibration." + name + ".");
  if (!j.is_object()) throw IoError(file, 0, "calibration." + name, std::string("must be an object, not ") + jsonTypeName(j));
  signal::TriadCalibration t;
  if (auto s = f.vec3("scale")) {
    for (std::size_t i = 0; i < 3; ++i)
      if (!((*s)[i] > 0.0)) f.fail("scale[" + std::to_string(i) + "]", "must be > 0 (a scale factor)");
    t.scale = *s;
  }
  if (auto b = f.vec3("bias")) t.bias = *b;
  if (auto a = f.vec3("nonorthogonal_deg")) {
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs((*a)[i]) >= 45.0) f.fail("nonorthogonal_deg[" + std::to_string(i) + "]", "must be within +-45 degrees");
    t.nonorthogonalDeg = *a;
  }
  return t;
}

nlohmann::json triadToJson(const signal::TriadCalibration& t, nlohmann::json base) {
  if (!base.is_object()) base = nlohmann::json::object();
  base["scale"] = t.scale;
  base["bias"] = t.bias;
  base["nonorthogonal_deg"] = t.nonorthogonalDeg;
  return base;
}

}  // namespace

SubjectProfile parseProfile(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw IoError(file, 0, "", std::string("a profile must be a JSON object, not ") + jsonTypeName(j));
  const JsonFields f(j, file);
  SubjectProfile p;
  p.raw = j;
  const auto format = f.string("format");
  if (!format) f.fail("format", "missing required field (expected \"" + std::string(kProfileFormat) + "\")");
  if (*format != kProfileFormat) {
    std::string hint;
    if (format->rfind("stepfis-trial/", 0) == 0) hint = " (this is a recording sidecar, not a subject profile)";
    if (format->rfind("stepfis-fis/", 0) == 0) hint = " (this is a fuzzy model file, not a subject profile)";
    f.fail("format", "is \"" + *format + "\", expected \"" + std::string(kProfileFormat) + "\"" + hint);
  }
  const auto id = f.string("id");
  if (!id) f.fail("id", "missing required field");
  if (id->empty()) f.fail("id", "must not be empty");
  p.id = *id;
  p.heightCm = f.number("height_cm", true);
  p.massKg = f.number("mass_kg", true);
  p.legLengthCm = f.number("leg_length_cm", true);
  if (const auto* c = f.find("calibration")) {
    if (!c->is_object()) f.fail("calibration", std::string("must be an object {accel, gyro}, not ") + jsonTypeName(*c));
    if (c->contains("accel") && !c->at("accel").is_null()) p.calibration.accel = parseTriad(c->at("accel"), file, "accel");
    if (c->contains("gyro") && !c->at("gyro").is_null()) p.calibration.gyro = parseTriad(c->at("gyro"), file, "gyro");
  }
  if (auto m = f.string("sensor_to_body")) {
    try {
      p.sensorToBody = signal::parseSensorToBody(*m);
    } catch (const signal::MountingError& e) {
      f.fail("sensor_to_body", e.what());
    }
  }
  p.sampleRateHz = f.number("sample_rate_hz", true);
  p.model = f.string("model").value_or("");
  p.weinbergK = f.number("weinberg_k", true);
  if (const auto* t = f.find("trials")) {
    if (!t->is_array()) f.fail("trials", std::string("must be an array of recording paths, not ") + jsonTypeName(*t));
    for (std::size_t i = 0; i < t->size(); ++i) {
      if (!(*t)[i].is_string() || (*t)[i].get<std::string>().empty())
        f.fail("trials[" + std::to_string(i) + "]", "must be a non-empty string (a recording stem or path)");
      p.trials.push_back((*t)[i].get<std::string>());
    }
  }
  return p;
}

nlohmann::json profileToJson(const SubjectProfile& p) {
  nlohmann::json j = p.raw.is_object() ? p.raw : nlohmann::json::object();
  j["format"] = kProfileFormat;
  j["id"] = p.id;
  setOrErase(j, "height_cm", p.heightCm);
  setOrErase(j, "mass_kg", p.massKg);
  setOrErase(j, "leg_length_cm", p.legLengthCm);
  nlohmann::json cal = j.contains("calibration") && j["calibration"].is_object() ? j["calibration"] : nlohmann::json::object();
  cal["accel"] = triadToJson(p.calibration.accel, cal.value("accel", nlohmann::json::object()));
  cal["gyro"] = triadToJson(p.calibration.gyro, cal.value("gyro", nlohmann::json::object()));
  j["calibration"] = std::move(cal);
  setMountingOrErase(j, "sensor_to_body", p.sensorToBody, "profile");
  setOrErase(j, "sample_rate_hz", p.sampleRateHz);
  if (!p.model.empty()) j["model"] = p.model; else j.erase("model");
  setOrErase(j, "weinberg_k", p.weinbergK);
  j["trials"] = p.trials;
  return j;
}

SubjectProfile loadProfile(const std::filesystem::path& path) {
  const std::string text = readTextFile(path);
  const std::string file = path.string();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw IoError(file, 0, "", "empty file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t upTo = std::min<std::size_t>(e.byte, text.size());
    int line = 1;
    for (std::size_t i = 0; i + 1 < upTo; ++i) line += text[i] == '\n' ? 1 : 0;
    throw IoError(file, line, "", std::string("not valid JSON: ") + e.what());
  }
  return parseProfile(j, file);
}

void saveProfile(const SubjectProfile& profile, const std::filesystem::path& path) {
  if (profile.id.empty()) throw IoError(path.string(), 0, "id", "cannot save a profile without an id");
  if (profile.sensorToBody && !signal::formatSensorToBody(*profile.sensorToBody))
    throw IoError(path.string(), 0, "sensor_to_body", "is not an axis-aligned mounting (three signed axes such as \"+z,-y,+x\")");
  writeFileAtomically(path, profileToJson(profile).dump(2) + "\n");
}

std::filesystem::path resolveProfilePath(const std::filesystem::path& profileFile, const std::filesystem::path& relative) {
  if (relative.empty() || relative.is_absolute()) return relative;
  return (profileFile.parent_path() / relative).lexically_normal();
}

}  // namespace stepfis::io
