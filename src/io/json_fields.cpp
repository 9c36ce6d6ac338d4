#include "io/json_fields.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include "io/io_error.h"

namespace stepfis::io {

namespace {

// Refuses a key given twice in one object (nlohmann would keep the last one
// silently): a parser callback keeping the keys seen in each open object.
class DuplicateKeyGuard {
 public:
  explicit DuplicateKeyGuard(const std::string& file) : file_(file), open_(std::make_shared<std::vector<Scope>>()) {}
  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) const {
    using E = nlohmann::json::parse_event_t;
    auto& open = *open_;
    switch (event) {
      case E::object_start: open.push_back({pendingName(), {}, {}}); break;
      case E::array_start: open.push_back({pendingName() + "[]", {}, {}}); break;
      case E::object_end:
      case E::array_end:
        if (!open.empty()) open.pop_back();
        break;
      case E::key: {
        Scope& scope = open.back();
        const std::string key = parsed.get<std::string>();
        if (!scope.keys.insert(key).second)
          throw IoError(file_, 0, scope.path.empty() ? key : scope.path + "." + key,
                        "the key appears twice in one object (which one is meant?)");
        scope.lastKey = key;
        break;
      }
      case E::value: break;
    }
    return true;
  }

 private:
  struct Scope {
    std::string path;
    std::set<std::string> keys;
    std::string lastKey;
  };
  // The name of a container about to open: the key it is the value of.
  std::string pendingName() const {
    if (open_->empty()) return "";
    const Scope& parent = open_->back();
    if (!parent.path.empty() && parent.path.back() == ']') return parent.path;
    return parent.path.empty() ? parent.lastKey : parent.path + "." + parent.lastKey;
  }
  const std::string& file_;
  std::shared_ptr<std::vector<Scope>> open_;  // shared: nlohmann copies the callback
};

}  // namespace

nlohmann::json parseJsonText(std::string_view text, const std::string& sourceName) {
  try {
    return nlohmann::json::parse(text.begin(), text.end(), DuplicateKeyGuard(sourceName));
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based, the position just past what was read.
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    int line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < end; ++i)
      if (text[i] == '\n') {
        ++line;
        lineStart = i + 1;
      }
    std::string what = e.what();
    // Drop nlohmann's "[json.exception...] parse error at line L, column C: " prefix: we say it ourselves.
    if (auto col = what.find("column "); col != std::string::npos) {
      if (auto colon = what.find(": ", col); colon != std::string::npos) what = what.substr(colon + 2);
    }
    // nlohmann quotes everything "last read" -- a whole long string value, say: keep its end.
    if (auto lr = what.find("; last read: '"); lr != std::string::npos && what.size() - lr > 60)
      what = what.substr(0, lr + 14) + "..." + what.substr(what.size() - 40);
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) what = "the file is empty";
    throw IoError(sourceName, line, "", "not valid JSON (column " + std::to_string(end - lineStart + 1) + "): " + printableExcerpt(what, 200));
  } catch (const nlohmann::json::exception& e) {
    // e.g. "number overflow parsing '1e999'": no position given, so find the token.
    std::string what = e.what();
    if (auto b = what.find("] "); b != std::string::npos) what = what.substr(b + 2);
    int line = 0;
    const auto q1 = what.find('\'');
    const auto q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
    if (q2 != std::string::npos) {
      if (auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1)); at != std::string_view::npos)
        line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    }
    throw IoError(sourceName, line, "", "not valid JSON: " + printableExcerpt(what, 200));
  }
}

std::string jsonErrorText(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (auto b = what.find("] "); what.rfind("[json.exception.", 0) == 0 && b != std::string::npos) what = what.substr(b + 2);
  return printableExcerpt(what, 200);
}

std::string dumpJson(const nlohmann::json& j, const std::string& fileName, int indent) {
  try {
    return j.dump(indent);
  } catch (const nlohmann::json::type_error&) {
    throw IoError(fileName, 0, "", "cannot write: a text field is not valid UTF-8 (stepfis files are UTF-8)");
  }
}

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
