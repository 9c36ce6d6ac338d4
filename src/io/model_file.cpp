#include "io/model_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "fis/rule_table.h"
#include "fis/validation.h"
#include "io/atomic_file.h"
#include "io/fis_file.h"
#include "io/io_error.h"
#include "io/json_fields.h"
#include "io/tuning_walks_json.h"

namespace stepfis::io {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::string child(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string item(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string typeName(const json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

// Reads typed values out of the parsed document; every failure names the
// JSON path of the offending field.
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const { throw IoError(file_, 0, path, what); }

  const json& object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object, got " + typeName(j));
    return j;
  }
  const json& array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "expected an array, got " + typeName(j));
    return j;
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + typeName(j));
    return j.get<std::string>();
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number, got " + typeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "number is not finite");
    return v;
  }
  int integer(const json& j, const std::string& path) const {
    if (!j.is_number_integer()) fail(path, "expected an integer, got " + typeName(j));
    const auto v = j.get<long long>();
    if (v < -1000000 || v > 1000000) fail(path, "integer out of range: " + std::to_string(v));
    return static_cast<int>(v);
  }
  // The member, or nullptr when absent (and not required).
  const json* member(const json& obj, const std::string& path, const char* key, bool required) const {
    auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) fail(child(path, key), "missing (required)");
      return nullptr;
    }
    return &*it;
  }
  void onlyKeys(const json& obj, const std::string& path, std::initializer_list<std::string_view> known) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(child(path, it.key()), "unknown field (known here: " + list + ")");
      }
    }
  }

 private:
  const std::string& file_;
};

constexpr const char* kMetaKeys[] = {"name", "subject", "notes", "provenance"};

fis::Term readTerm(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.onlyKeys(j, path, {"name", "shape", "params"});
  fis::Term t;
  t.name = r.string(*r.member(j, path, "name", true), child(path, "name"));
  const std::string shape = r.string(*r.member(j, path, "shape", true), child(path, "shape"));
  if (shape == "triangle") t.shape = fis::TermShape::Triangle;
  else if (shape == "trapezoid") t.shape = fis::TermShape::Trapezoid;
  else if (shape == "gaussian") t.shape = fis::TermShape::Gaussian;
  else r.fail(child(path, "shape"), "unknown shape '" + shape + "' (expected triangle, trapezoid or gaussian)");
  const std::string ppath = child(path, "params");
  const json& params = r.array(*r.member(j, path, "params", true), ppath);
  const auto n = static_cast<std::size_t>(t.parameterCount());
  if (params.size() != n) {
    r.fail(ppath, "a " + shape + " takes " + std::to_string(n) + " parameters" +
                      (t.shape == fis::TermShape::Gaussian ? " [sigma, mean]" : "") + ", got " +
                      std::to_string(params.size()));
  }
  for (std::size_t i = 0; i < n; ++i) t.params[i] = r.number(params[i], item(ppath, i));
  return t;
}

fis::Variable readVariable(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.onlyKeys(j, path, {"name", "unit", "range", "terms"});
  fis::Variable v;
  v.name = r.string(*r.member(j, path, "name", true), child(path, "name"));
  if (const json* u = r.member(j, path, "unit", false)) v.unit = r.string(*u, child(path, "unit"));
  const std::string rpath = child(path, "range");
  const json& range = r.array(*r.member(j, path, "range", true), rpath);
  if (range.size() != 2) r.fail(rpath, "expected [min, max], got " + std::to_string(range.size()) + " numbers");
  v.min = r.number(range[0], item(rpath, 0));
  v.max = r.number(range[1], item(rpath, 1));
  const std::string tpath = child(path, "terms");
  const json& terms = r.array(*r.member(j, path, "terms", true), tpath);
  for (std::size_t i = 0; i < terms.size(); ++i) v.terms.push_back(readTerm(r, terms[i], item(tpath, i)));
  return v;
}

std::string termList(const fis::Variable& v) {
  std::string s;
  for (const auto& t : v.terms) s += (s.empty() ? "'" : ", '") + t.name + "'";
  return s.empty() ? "none" : s;
}

// A term reference: a name, or a 1-based number as in MATLAB (.fis) rules.
int termRef(const Reader& r, const json& j, const fis::Variable& v, const std::string& path, const char* role) {
  if (j.is_string()) {
    const std::string name = j.get<std::string>();
    auto idx = v.findTerm(name);
    if (!idx) r.fail(path, std::string(role) + " '" + v.name + "' has no term '" + name + "' (terms: " + termList(v) + ")");
    return *idx;
  }
  if (j.is_number_integer()) {
    const int n = r.integer(j, path);
    if (n < 1 || n > v.termCount())
      r.fail(path, "term number " + std::to_string(n) + " out of range 1.." + std::to_string(v.termCount()) + " of '" +
                       v.name + "'");
    return n - 1;
  }
  r.fail(path, "expected a term name (or 1-based term number), got " + typeName(j));
}

fis::Antecedent readAntecedent(const Reader& r, const json& j, const fis::Variable& v, const std::string& path) {
  if (j.is_null()) return {};
  if (j.is_object()) {
    r.onlyKeys(j, path, {"not"});
    const json* n = r.member(j, path, "not", true);
    return {termRef(r, *n, v, child(path, "not"), "input"), true};
  }
  return {termRef(r, j, v, path, "input"), false};
}

std::vector<fis::Rule> readRules(const Reader& r, const json& j, const fis::Engine& e, const std::string& path) {
  r.array(j, path);
  std::vector<fis::Rule> rules;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string rp = item(path, i);
    const json& rj = r.object(j[i], rp);
    r.onlyKeys(rj, rp, {"if", "then", "weight", "connective"});
    fis::Rule rule;
    const std::string ip = child(rp, "if");
    const json& ifs = r.array(*r.member(rj, rp, "if", true), ip);
    if (ifs.size() != e.inputs.size())
      r.fail(ip, "has " + std::to_string(ifs.size()) + " entries, the model has " + std::to_string(e.inputs.size()) +
                     " inputs (use null for \"don't care\")");
    for (std::size_t k = 0; k < ifs.size(); ++k) rule.antecedents.push_back(readAntecedent(r, ifs[k], e.inputs[k], item(ip, k)));
    rule.outputTerm = termRef(r, *r.member(rj, rp, "then", true), e.output, child(rp, "then"), "output");
    if (const json* w = r.member(rj, rp, "weight", false)) rule.weight = r.number(*w, child(rp, "weight"));
    if (const json* c = r.member(rj, rp, "connective", false)) {
      const std::string s = r.string(*c, child(rp, "connective"));
      if (s == "and") rule.connective = fis::Connective::And;
      else if (s == "or") rule.connective = fis::Connective::Or;
      else r.fail(child(rp, "connective"), "expected \"and\" or \"or\", got '" + s + "'");
    }
    rules.push_back(std::move(rule));
  }
  return rules;
}

std::vector<fis::Rule> readRuleTable(const Reader& r, const json& j, const fis::Engine& e, const std::string& path) {
  if (e.inputs.size() != 2) r.fail(path, "a rule table needs exactly 2 inputs, the model has " + std::to_string(e.inputs.size()));
  r.array(j, path);
  const int rows = e.inputs[0].termCount();
  const int cols = e.inputs[1].termCount();
  if (j.size() != static_cast<std::size_t>(rows))
    r.fail(path, "has " + std::to_string(j.size()) + " rows, '" + e.inputs[0].name + "' has " + std::to_string(rows) + " terms");
  fis::RuleTable table(rows, cols);
  for (std::size_t row = 0; row < j.size(); ++row) {
    const std::string rp = item(path, row);
    const json& rj = r.array(j[row], rp);
    if (rj.size() != static_cast<std::size_t>(cols))
      r.fail(rp, "has " + std::to_string(rj.size()) + " cells, '" + e.inputs[1].name + "' has " + std::to_string(cols) + " terms");
    for (std::size_t col = 0; col < rj.size(); ++col) {
      if (rj[col].is_null()) continue;
      table.set(static_cast<int>(row), static_cast<int>(col), termRef(r, rj[col], e.output, item(rp, col), "output"));
    }
  }
  fis::Engine tmp = e;
  fis::setRuleTable(tmp, table);
  return tmp.rules;
}

void readMethods(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.onlyKeys(j, path, {"and", "or", "implication", "aggregation"});
  const std::pair<const char*, const char*> fixed[] = {{"and", "min"}, {"or", "max"}, {"implication", "min"}, {"aggregation", "max"}};
  for (const auto& [key, want] : fixed) {
    const json* m = r.member(j, path, key, false);
    if (!m) continue;
    const std::string got = r.string(*m, child(path, key));
    if (got != want)
      r.fail(child(path, key), "'" + got + "' is not supported: stepfis is a Mamdani max-min engine (" + key + " = " + want + ")");
  }
}

fis::Defuzzifier readDefuzzifier(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.onlyKeys(j, path, {"mode", "samples"});
  fis::Defuzzifier d;
  const std::string mode = r.string(*r.member(j, path, "mode", true), child(path, "mode"));
  if (const auto m = fis::defuzzModeFromString(mode)) d.mode = *m;
  else r.fail(child(path, "mode"), "unknown mode '" + mode + "' (expected " + std::string(fis::kDefuzzModeNames) + ")");
  if (const json* s = r.member(j, path, "samples", false)) d.samples = r.integer(*s, child(path, "samples"));
  if (d.samples < 2) r.fail(child(path, "samples"), "need at least 2 samples, got " + std::to_string(d.samples));
  return d;
}

fis::ModelMetadata readMetadata(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  fis::ModelMetadata m;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string value = r.string(it.value(), child(path, it.key()));
    if (it.key() == "name") m.name = value;
    else if (it.key() == "subject") m.subject = value;
    else if (it.key() == "notes") m.notes = value;
    else if (it.key() == "provenance") m.provenance = value;
    else m.extra[it.key()] = value;
  }
  return m;
}


// ---- writing ---------------------------------------------------------------

std::string compact(const ordered_json& j) {
  // One-line JSON with a space after ':' and ',' (nlohmann's dump() has none).
  if (j.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + compact(j[i]);
    return s + "]";
  }
  if (j.is_object()) {
    std::string s = "{";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      s += (first ? "" : ", ") + ordered_json(it.key()).dump() + ": " + compact(it.value());
      first = false;
    }
    return s + "}";
  }
  return j.dump();
}

ordered_json termJson(const fis::Term& t) {
  ordered_json j;
  j["name"] = t.name;
  j["shape"] = std::string(fis::toString(t.shape));
  ordered_json p = ordered_json::array();
  for (int i = 0; i < t.parameterCount(); ++i) p.push_back(t.params[static_cast<std::size_t>(i)]);
  j["params"] = p;
  return j;
}

void writeVariable(std::string& out, const fis::Variable& v, const std::string& indent) {
  out += "{\n";
  out += indent + "  \"name\": " + ordered_json(v.name).dump() + ",\n";
  out += indent + "  \"unit\": " + ordered_json(v.unit).dump() + ",\n";
  out += indent + "  \"range\": " + compact(ordered_json::array({v.min, v.max})) + ",\n";
  out += indent + "  \"terms\": [";
  for (std::size_t i = 0; i < v.terms.size(); ++i) out += (i ? ",\n" : "\n") + indent + "    " + compact(termJson(v.terms[i]));
  out += v.terms.empty() ? "]\n" : "\n" + indent + "  ]\n";
  out += indent + "}";
}

// A term by name when the name picks exactly that term, else by 1-based number.
ordered_json termRefJson(const fis::Variable& v, int term) {
  if (term >= 0 && term < v.termCount()) {
    const std::string& name = v.terms[static_cast<std::size_t>(term)].name;
    if (!name.empty() && v.findTerm(name) == term) return name;
  }
  return term + 1;
}

ordered_json ruleJson(const fis::Engine& e, const fis::Rule& rule) {
  ordered_json j;
  ordered_json ifs = ordered_json::array();
  for (std::size_t k = 0; k < rule.antecedents.size(); ++k) {
    const fis::Antecedent& a = rule.antecedents[k];
    if (a.term < 0) {
      ifs.push_back(nullptr);
      continue;
    }
    ordered_json ref = k < e.inputs.size() ? termRefJson(e.inputs[k], a.term) : ordered_json(a.term + 1);
    if (a.negated) ifs.push_back(ordered_json{{"not", ref}});
    else ifs.push_back(ref);
  }
  j["if"] = ifs;
  j["then"] = termRefJson(e.output, rule.outputTerm);
  if (rule.weight != 1.0) j["weight"] = rule.weight;
  if (rule.connective == fis::Connective::Or) j["connective"] = "or";
  return j;
}

// The table form only when it gives back exactly the same rule list.
std::optional<fis::RuleTable> exactTable(const fis::Engine& e) {
  auto table = fis::ruleTableOf(e);
  if (!table || e.rules.empty()) return std::nullopt;
  fis::Engine copy = e;
  fis::setRuleTable(copy, *table);
  if (copy.rules != e.rules) return std::nullopt;
  for (int t = 0; t < e.output.termCount(); ++t)
    if (!termRefJson(e.output, t).is_string()) return std::nullopt;
  return table;
}

std::string lowerExtension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void validateLoaded(const fis::Engine& engine, const std::string& sourceName) {
  const fis::ValidationReport report = fis::validate(engine);
  if (report.ok()) return;
  const auto errors = report.errors();
  std::string msg = "the model is invalid (" + std::to_string(errors.size()) + (errors.size() == 1 ? " error" : " errors") + "):";
  for (const auto& e : errors) msg += "\n  " + e.where + ": " + e.message;
  throw IoError(sourceName, 0, errors.front().where, msg);
}

fis::Engine parseModelJson(std::string_view text, const std::string& sourceName) {
  const json doc = parseJsonText(text, sourceName);
  const Reader r(sourceName);
  if (!doc.is_object()) r.fail("", "expected a JSON object with \"format\": \"" + std::string(kModelFormat) + "\", got " + typeName(doc));
  const json* format = r.member(doc, "", "format", false);
  if (!format)
    r.fail("format", "missing: not a stepfis model file (expected \"format\": \"" + std::string(kModelFormat) + "\")");
  const std::string fmt = r.string(*format, "format");
  if (fmt != kModelFormat)
    r.fail("format", "unsupported format '" + fmt + "' (this version of stepfis reads '" + std::string(kModelFormat) + "')");
  r.onlyKeys(doc, "", {"format", "metadata", "tuning_walks", "inputs", "output", "methods", "defuzzifier", "rules", "rule_table"});

  fis::Engine e;
  if (const json* m = r.member(doc, "", "metadata", false)) e.metadata = readMetadata(r, *m, "metadata");
  if (const json* w = r.member(doc, "", "tuning_walks", false)) e.metadata.tuningWalks = tuningWalksFromJson(*w, sourceName);
  const json& inputs = r.array(*r.member(doc, "", "inputs", true), "inputs");
  for (std::size_t i = 0; i < inputs.size(); ++i) e.inputs.push_back(readVariable(r, inputs[i], item("inputs", i)));
  e.output = readVariable(r, *r.member(doc, "", "output", true), "output");
  if (const json* m = r.member(doc, "", "methods", false)) readMethods(r, *m, "methods");
  if (const json* d = r.member(doc, "", "defuzzifier", false)) e.defuzzifier = readDefuzzifier(r, *d, "defuzzifier");
  const json* rules = r.member(doc, "", "rules", false);
  const json* table = r.member(doc, "", "rule_table", false);
  if (rules && table) r.fail("rule_table", "give either \"rules\" or \"rule_table\", not both");
  if (!rules && !table) r.fail("rules", "missing (required: \"rules\", or \"rule_table\" for a two-input model)");
  e.rules = rules ? readRules(r, *rules, e, "rules") : readRuleTable(r, *table, e, "rule_table");

  validateLoaded(e, sourceName);
  return e;
}

// One walk per line; nothing when the model records none (files of untuned
// models stay as they were).
void writeTuningWalks(std::string& out, const std::vector<fis::TuningWalk>& walks) {
  if (walks.empty()) return;
  out += "  \"tuning_walks\": [";
  for (std::size_t i = 0; i < walks.size(); ++i) {
    out += (i ? ",\n    " : "\n    ") + compact(tuningWalkJson(walks[i]));
  }
  out += "\n  ],\n";
}

std::string modelToJson(const fis::Engine& e) {
  std::string out = "{\n";
  out += "  \"format\": " + ordered_json(std::string(kModelFormat)).dump() + ",\n";
  out += "  \"metadata\": {";
  ordered_json meta;
  meta["name"] = e.metadata.name;
  meta["subject"] = e.metadata.subject;
  meta["notes"] = e.metadata.notes;
  meta["provenance"] = e.metadata.provenance;
  for (const auto& [k, v] : e.metadata.extra) {
    if (std::find(std::begin(kMetaKeys), std::end(kMetaKeys), k) != std::end(kMetaKeys))
      throw std::invalid_argument("metadata.extra key '" + k + "' collides with the standard field of that name");
    meta[k] = v;
  }
  bool first = true;
  for (auto it = meta.begin(); it != meta.end(); ++it) {
    out += std::string(first ? "\n" : ",\n") + "    " + ordered_json(it.key()).dump() + ": " + it.value().dump();
    first = false;
  }
  out += "\n  },\n";
  writeTuningWalks(out, e.metadata.tuningWalks);
  out += "  \"inputs\": [";
  for (std::size_t i = 0; i < e.inputs.size(); ++i) {
    out += i ? ", " : "\n    ";
    writeVariable(out, e.inputs[i], "    ");
  }
  out += e.inputs.empty() ? "],\n" : "\n  ],\n";
  out += "  \"output\": ";
  writeVariable(out, e.output, "  ");
  out += ",\n";
  out += "  \"methods\": {\"and\": \"min\", \"or\": \"max\", \"implication\": \"min\", \"aggregation\": \"max\"},\n";
  out += "  \"defuzzifier\": {\"mode\": \"";
  out += fis::toString(e.defuzzifier.mode);
  out += "\", \"samples\": " + std::to_string(e.defuzzifier.samples) + "},\n";
  if (auto table = exactTable(e)) {
    out += "  \"rule_table\": [";
    for (int row = 0; row < table->rows(); ++row) {
      ordered_json cells = ordered_json::array();
      for (int col = 0; col < table->cols(); ++col) {
        const int t = table->at(row, col);
        if (t == fis::kNoRule) cells.push_back(nullptr);
        else cells.push_back(termRefJson(e.output, t));
      }
      out += (row ? ",\n    " : "\n    ") + compact(cells);
    }
    out += "\n  ]\n";
  } else {
    out += "  \"rules\": [";
    for (std::size_t i = 0; i < e.rules.size(); ++i) out += (i ? ",\n    " : "\n    ") + compact(ruleJson(e, e.rules[i]));
    out += e.rules.empty() ? "]\n" : "\n  ]\n";
  }
  out += "}\n";
  return out;
}

fis::Engine loadModel(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".json" && ext != ".fis")
    throw IoError(path.string(), 0, "", "unknown model file type '" + ext + "' (expected .json or .fis)");
  const std::string text = readTextFile(path);
  if (ext == ".json") return parseModelJson(text, path.string());
  FisImport imp = parseFis(text, path.string());
  if (!imp.unsupported.empty()) {
    std::string msg = "the .fis file uses features stepfis cannot represent:";
    for (const auto& u : imp.unsupported) msg += "\n  " + u;
    throw IoError(path.string(), 0, "", msg);
  }
  validateLoaded(imp.engine, path.string());
  return std::move(imp.engine);
}

std::string modelText(const fis::Engine& engine, const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  std::string text;
  try {
    if (ext == ".json") text = modelToJson(engine);
    else if (ext == ".fis") text = fisText(engine);
    else throw IoError(path.string(), 0, "", "unknown model file type '" + ext + "' (expected .json or .fis)");
  } catch (const std::invalid_argument& e) {
    throw IoError(path.string(), 0, "", std::string("cannot write this model: ") + e.what());
  } catch (const nlohmann::json::type_error&) {
    throw IoError(path.string(), 0, "", "cannot write this model: a name, unit or note is not valid UTF-8 (model files are UTF-8)");
  }
  return text;
}

void saveModel(const fis::Engine& engine, const std::filesystem::path& path) {
  writeFileAtomically(path, modelText(engine, path));
}

}  // namespace stepfis::io
