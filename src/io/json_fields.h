#pragma once
// Typed, checked access to the fields of one JSON object, for every reader
// in io/: absent and null both mean "not given"; a wrong type or value throws
// IoError naming the file and the field (with an optional path prefix such as
// "calibration.accel.").

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "signal/mounting.h"

#include "signal/imu_sample.h"

namespace stepfis::io {

// "a number", "a string", ... for messages.
[[nodiscard]] const char* jsonTypeName(const nlohmann::json& v) noexcept;

class JsonFields {
 public:
  JsonFields(const nlohmann::json& object, const std::string& file, std::string prefix = "")
      : j_(object), file_(file), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const;
  [[nodiscard]] const nlohmann::json* find(const std::string& field) const;
  [[nodiscard]] std::optional<std::string> string(const std::string& field) const;
  [[nodiscard]] std::optional<double> number(const std::string& field, bool positive = false,
                                             bool nonNegative = false) const;
  // The checks of number() on a value found elsewhere (e.g. an array element).
  [[nodiscard]] double checkNumber(const nlohmann::json& v, const std::string& field, bool positive,
                                   bool nonNegative) const;
  [[nodiscard]] std::optional<bool> boolean(const std::string& field) const;
  [[nodiscard]] std::optional<signal::Vec3> vec3(const std::string& field) const;
  [[nodiscard]] const std::string& file() const noexcept { return file_; }

 private:
  const nlohmann::json& j_;
  const std::string& file_;
  std::string prefix_;
};

// Writes the value, or removes the key when there is none (so a rewrite
// does not keep a stale field).
template <typename T>
void setOrErase(nlohmann::json& j, const char* key, const std::optional<T>& v) {
  if (v)
    j[key] = *v;
  else
    j.erase(key);
}

// A mounting as the formats spell it ("+z,-y,+x"). A text already in j that
// names the same rotation is kept as written (spacing, case); a rotation that
// is not axis-aligned cannot be written (IoError naming file and key).
void setMountingOrErase(nlohmann::json& j, const char* key, const std::optional<signal::Rotation>& r,
                        const std::string& file);

}  // namespace stepfis::io
