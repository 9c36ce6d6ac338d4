#include "io/json_fields.h"

#include <cmath>

#include "io/io_error.h"

namespace stepfis::io {

const char* jsonTypeName(const nlohmann::json& v) noexcept {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

void JsonFields::fail(const std::string& field, const std::string& what) const {
  throw IoError(file_, 0, prefix_ + field, what);
}

const nlohmann::json* JsonFields::find(const std::string& field) const {
  auto it = j_.find(field);
  if (it == j_.end() || it->is_null()) return nullptr;
  return &*it;
}

std::optional<std::string> JsonFields::string(const std::string& field) const {
  const auto* v = find(field);
  if (!v) return std::nullopt;
  if (!v->is_string()) fail(field, std::string("must be a string, not ") + jsonTypeName(*v));
  return v->get<std::string>();
}

std::optional<double> JsonFields::number(const std::string& field, bool positive, bool nonNegative) const {
  const auto* v = find(field);
  if (!v) return std::nullopt;
  return checkNumber(*v, field, positive, nonNegative);
}

double JsonFields::checkNumber(const nlohmann::json& v, const std::string& field, bool positive, bool nonNegative) const {
  if (!v.is_number())
    fail(field, std::string("must be a number, not ") + jsonTypeName(v) +
                    (v.is_string() ? " (\"" + v.get<std::string>() + "\")" : ""));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(field, "must be finite");
  if (positive && !(x > 0.0)) fail(field, "must be > 0, not " + v.dump());
  if (nonNegative && x < 0.0) fail(field, "must be >= 0, not " + v.dump());
  return x;
}

std::optional<bool> JsonFields::boolean(const std::string& field) const {
  const auto* v = find(field);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) fail(field, std::string("must be true or false, not ") + jsonTypeName(*v));
  return v->get<bool>();
}

std::optional<signal::Vec3> JsonFields::vec3(const std::string& field) const {
  const auto* v = find(field);
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 3) fail(field, "must be an array of 3 numbers [x, y, z]");
  signal::Vec3 out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& e = (*v)[i];
    if (!e.is_number() || !std::isfinite(e.get<double>()))
      fail(field + "[" + std::to_string(i) + "]", std::string("must be a finite number, not ") + jsonTypeName(e));
    out[i] = e.get<double>();
  }
  return out;
}

void setMountingOrErase(nlohmann::json& j, const char* key, const std::optional<signal::Rotation>& r,
                        const std::string& file) {
  if (!r) {
    j.erase(key);
    return;
  }
  if (const auto it = j.find(key); it != j.end() && it->is_string()) {
    try {
      if (signal::parseSensorToBody(it->get<std::string>()) == *r) return;
    } catch (const signal::MountingError&) {
      // replaced below
    }
  }
  const std::optional<std::string> text = signal::formatSensorToBody(*r);
  if (!text) throw IoError(file, 0, key, "is not an axis-aligned mounting (three signed axes such as \"+z,-y,+x\")");
  j[key] = *text;
}

}  // namespace stepfis::io
