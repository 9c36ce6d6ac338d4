#include "io/tuning_walks_json.h"

#include <cmath>
#include <array>
#include <string_view>

#include "io/io_error.h"

namespace stepfis::io {

namespace {

constexpr std::array<std::string_view, 6> kFields = {"length_cm",       "frequency_hz",    "strength_g",
                                                    "log_strength_sd", "frequency_sd_hz", "steps"};

class WalkReader {
 public:
  WalkReader(const nlohmann::json& j, std::string path, const std::string& source, int line)
      : j_(j), path_(std::move(path)), source_(source), line_(line) {}

  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    throw IoError(source_, line_, key.empty() ? path_ : path_ + "." + std::string(key), what);
  }
  void onlyKnownFields() const {
    if (!j_.is_object()) fail("", "expected an object");
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      bool known = false;
      for (std::string_view k : kFields) known = known || it.key() == k;
      if (!known) fail(it.key(), "unknown field");
    }
  }
  [[nodiscard]] double number(const char* key, bool zeroAllowed) const {
    const auto it = j_.find(key);
    if (it == j_.end()) fail(key, "missing (required)");
    if (!it->is_number()) fail(key, "expected a number");
    const double v = it->get<double>();
    if (!std::isfinite(v)) fail(key, "number is not finite");
    if (zeroAllowed ? v < 0.0 : !(v > 0.0)) fail(key, std::string(zeroAllowed ? "must be >= 0" : "must be > 0") + ", got " + it->dump());
    return v;
  }
  [[nodiscard]] int steps() const {
    const auto it = j_.find("steps");
    if (it == j_.end()) fail("steps", "missing (required)");
    if (!it->is_number_integer()) fail("steps", "expected an integer");
    const auto v = it->get<long long>();
    if (v < 1 || v > 100000000) fail("steps", "must be >= 1 (and at most 1e8), got " + it->dump());
    return static_cast<int>(v);
  }

 private:
  const nlohmann::json& j_;
  std::string path_;
  const std::string& source_;
  int line_;
};

}  // namespace

nlohmann::ordered_json tuningWalkJson(const fis::TuningWalk& w) {
  nlohmann::ordered_json j;
  j["length_cm"] = w.lengthCm;
  j["frequency_hz"] = w.frequencyHz;
  j["strength_g"] = w.strengthG;
  j["log_strength_sd"] = w.logStrengthSd;
  j["frequency_sd_hz"] = w.frequencySdHz;
  j["steps"] = w.steps;
  return j;
}

std::vector<fis::TuningWalk> tuningWalksFromJson(const nlohmann::json& array, const std::string& source, int line) {
  if (!array.is_array()) throw IoError(source, line, "tuning_walks", "expected an array");
  std::vector<fis::TuningWalk> walks;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const WalkReader r(array[i], "tuning_walks[" + std::to_string(i) + "]", source, line);
    r.onlyKnownFields();
    fis::TuningWalk w;
    w.lengthCm = r.number("length_cm", false);
    w.frequencyHz = r.number("frequency_hz", false);
    w.strengthG = r.number("strength_g", false);
    w.logStrengthSd = r.number("log_strength_sd", true);
    w.frequencySdHz = r.number("frequency_sd_hz", true);
    w.steps = r.steps();
    walks.push_back(w);
  }
  return walks;
}

}  // namespace stepfis::io
