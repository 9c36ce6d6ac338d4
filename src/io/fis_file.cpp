#include "io/fis_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/io_error.h"
#include "io/json_fields.h"
#include "io/model_file.h"
#include "io/tuning_walks_json.h"

// The MATLAB .fis text format, as written by MATLAB's writefis and read by
// MATLAB's readfis and the Octave fuzzy-logic-toolkit's readfis:
//   [System] Name=, Type=, Version=, NumInputs=, NumOutputs=, NumRules=,
//            AndMethod=, OrMethod=, ImpMethod=, AggMethod=, DefuzzMethod=
//   [InputN]/[OutputN] Name=, Range=[lo hi], NumMFs=, MFk='name':'type',[params]
//   [Rules] "i j, k (w) : c" -- 1-based term numbers, negative = NOT,
//           0 = don't care, c: 1 = AND, 2 = OR.
// Lines starting with '%' or '#' are comments for both readers (the toolkit
// also reads the [System] keys in exactly this order). What MATLAB has no
// field for (units, metadata, the defuzzifier, exact shoulder vertices) goes
// into "% stepfis:" comment lines, so .json -> .fis -> .json loses nothing.

namespace stepfis::io {

namespace {

using nlohmann::json;

constexpr std::string_view kCommentTag = "% stepfis: ";
constexpr std::size_t kCommentChunk = 100;  // short comment lines: some .fis readers use fixed line buffers
constexpr double kMaxCount = 100000;  // NumInputs, NumMFs, NumRules: far beyond any hand-made model
constexpr long long kMaxFisSamples = 1'000'000;  // the centroid's samples: the JSON model reader's integer range

std::string num(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  if (ec != std::errc()) throw std::invalid_argument("cannot format a number");
  return std::string(buf, end);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n\f\v");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\f\v");
  return std::string(s.substr(b, e - b + 1));
}

// Control characters (C0 and DEL) end up in no .fis line, on either side.
bool isControl(char ch) {
  const auto c = static_cast<unsigned char>(ch);
  return c < 0x20 || c == 0x7F;
}

// The position of the first byte that does not belong to a well-formed UTF-8
// sequence (overlong forms, surrogates and code points beyond U+10FFFF
// included), or npos.
std::size_t firstInvalidUtf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) n = 0;
    else if (c >= 0xC2 && c <= 0xDF) n = 1;
    else if (c == 0xE0) n = 2, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC) n = 2;
    else if (c == 0xED) n = 2, hi = 0x9F;
    else if (c >= 0xEE && c <= 0xEF) n = 2;
    else if (c == 0xF0) n = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 3;
    else if (c == 0xF4) n = 3, hi = 0x8F;
    else return i;
    if (n > 0 && i + n >= s.size()) return i;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return i;
    }
    i += n + 1;
  }
  return std::string_view::npos;
}

// Names the toolkit's readfis can split back out of "MFk='name':'type',[...]"
// and read with sscanf("%s"): no separators, quotes or blanks.
void checkName(const std::string& what, const std::string& name) {
  if (name.empty()) throw std::invalid_argument(what + " has no name; .fis needs one");
  for (char ch : name) {
    if (std::string_view("=':,[]()").find(ch) != std::string_view::npos || std::isspace(static_cast<unsigned char>(ch)))
      throw std::invalid_argument(what + " name '" + name + "' contains '" + std::string(1, ch) +
                                  "', which .fis readers (MATLAB, Octave) split on; rename it to export");
    if (isControl(ch))
      throw std::invalid_argument(what + " name " + quoteExcerpt(name) +
                                  " contains a control character, which .fis files do not carry; rename it to export");
  }
  if (firstInvalidUtf8(name) != std::string::npos)
    throw std::invalid_argument(what + " name " + quoteExcerpt(name) + " is not valid UTF-8 (.fis files are UTF-8)");
}

// The [System] Name is informative (the exact name travels in the stepfis
// comment): characters no .fis line can carry become '_'.
std::string systemName(const std::string& name) {
  std::string s = name.empty() || firstInvalidUtf8(name) != std::string::npos ? "stepfis-model" : name;
  for (char& ch : s)
    if (ch == '\'' || std::isspace(static_cast<unsigned char>(ch)) || isControl(ch)) ch = '_';
  return s;
}

struct WrittenTerm {
  std::string type;
  std::vector<double> params;
  bool rewritten = false;
};

// Both readers refuse a vertical edge (trimf needs a < b < c, trapmf a < b,
// c < d). A shoulder whose edge lies at or outside the range is written with
// a vertex moved outside the range (a mirrored vertex for triangles): the
// membership inside the range is the same to the last bit. An edge inside the
// range cannot be written.
WrittenTerm writtenTerm(const fis::Variable& v, const fis::Term& t, const std::string& where) {
  const auto& p = t.params;
  const double width = v.max - v.min;
  WrittenTerm w;
  auto interior = [&](double x) {
    return std::invalid_argument(where + " ('" + t.name + "'): vertical edge at " + num(x) + " inside the range [" + num(v.min) +
                                 ", " + num(v.max) + "] cannot be written to .fis (MATLAB/Octave trimf and trapmf need " +
                                 "strictly increasing vertices); move the vertex to the range end or give the edge a slope");
  };
  switch (t.shape) {
    case fis::TermShape::Triangle: {
      double a = p[0], b = p[1], c = p[2];
      if (a == b && b == c) throw std::invalid_argument(where + ": degenerate triangle (a == b == c)");
      if (a == b) {
        if (b > v.min) throw interior(b);
        a = b - (c - b);
        w.rewritten = true;
      }
      if (b == c) {
        if (b < v.max) throw interior(b);
        c = b + (b - a);
        w.rewritten = true;
      }
      w.type = "trimf";
      w.params = {a, b, c};
      break;
    }
    case fis::TermShape::Trapezoid: {
      double a = p[0], b = p[1], c = p[2], d = p[3];
      if (a == d) throw std::invalid_argument(where + ": degenerate trapezoid (zero width)");
      if (a == b) {
        if (b > v.min) throw interior(b);
        a = b - width;
        w.rewritten = true;
      }
      if (c == d) {
        if (c < v.max) throw interior(c);
        d = c + width;
        w.rewritten = true;
      }
      w.type = "trapmf";
      w.params = {a, b, c, d};
      break;
    }
    case fis::TermShape::Gaussian:
      w.type = "gaussmf";
      w.params = {p[0], p[1]};
      break;
  }
  return w;
}

json metadataJson(const fis::ModelMetadata& m) {
  json j = json::object();
  j["name"] = m.name;
  j["subject"] = m.subject;
  j["notes"] = m.notes;
  j["provenance"] = m.provenance;
  json extra = json::object();
  for (const auto& [k, v] : m.extra) extra[k] = v;
  j["extra"] = extra;
  return j;
}

void writeVariable(std::string& out, const std::string& section, const fis::Variable& v, const std::string& where,
                   json& shoulders) {
  checkName(where, v.name);
  out += "\n[" + section + "]\n";
  out += "Name='" + v.name + "'\n";
  out += "Range=[" + num(v.min) + " " + num(v.max) + "]\n";
  out += "NumMFs=" + std::to_string(v.terms.size()) + "\n";
  for (std::size_t i = 0; i < v.terms.size(); ++i) {
    const fis::Term& t = v.terms[i];
    const std::string tw = where + ".terms[" + std::to_string(i) + "]";
    checkName(tw, t.name);
    const WrittenTerm w = writtenTerm(v, t, tw);
    out += "MF" + std::to_string(i + 1) + "='" + t.name + "':'" + w.type + "',[";
    for (std::size_t k = 0; k < w.params.size(); ++k) out += (k ? " " : "") + num(w.params[k]);
    out += "]\n";
    if (w.rewritten) {
      json params = json::array();
      for (int k = 0; k < t.parameterCount(); ++k) params.push_back(t.params[static_cast<std::size_t>(k)]);
      shoulders.push_back(json{{"at", tw}, {"params", params}});
    }
  }
}

// ---- reading ---------------------------------------------------------------

struct Entry {
  std::string value;
  int line = 0;
};

struct Section {
  int line = 0;
  std::map<std::string, Entry> keys;
  std::map<int, Entry> mfs;  // MFk, by k
};

class FisReader {
 public:
  FisReader(std::string_view text, const std::string& source) : source_(source) { scan(text); }
  FisImport build();

 private:
  [[noreturn]] void fail(int line, const std::string& what) const { throw IoError(source_, line, "", what); }
  void scan(std::string_view text);
  void checkLineText(std::string_view raw, int lineNo) const;
  double number(const Entry& e, const std::string& what) const;
  int count(const Section& s, const std::string& sec, const char* key) const;
  std::string quoted(const Entry& e, const std::string& what) const;
  std::vector<double> vector(std::string_view text, int line, const std::string& what) const;
  fis::Variable variable(const Section& s, const std::string& sec, FisImport& imp) const;
  void rule(const Entry& e, int nInputs, int nOutputs, const fis::Engine& engine, FisImport& imp) const;
  void applyStepfisComment(FisImport& imp) const;

  std::string source_;
  std::optional<Section> system_;
  std::map<int, Section> inputs_;
  std::map<int, Section> outputs_;
  std::optional<int> rulesLine_;
  std::vector<Entry> rules_;
  std::string stepfisComment_;
  int stepfisLine_ = 0;
};

void FisReader::scan(std::string_view text) {
  Section* current = nullptr;
  bool inRules = false;
  int lineNo = 0;
  std::size_t pos = 0;
  // .fis is UTF-8 (ASCII is a subset); a byte-order mark is skipped as for JSON and CSV.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++lineNo;
    checkLineText(raw, lineNo);
    const std::string line = trim(raw);
    if (line.rfind(kCommentTag.substr(0, kCommentTag.size() - 1), 0) == 0) {  // "% stepfis:" (value may be empty)
      if (stepfisLine_ == 0) stepfisLine_ = lineNo;
      stepfisComment_ += trim(std::string_view(line).substr(kCommentTag.size() - 1));
      continue;
    }
    if (line.empty() || line[0] == '%' || line[0] == '#') continue;
    if (line.front() == '[' && line.back() == ']') {  // rule lines never start with '['

      const std::string name = line.substr(1, line.size() - 2);
      inRules = false;
      auto sectionNumber = [&](std::size_t prefix) {
        int n = 0;
        auto [p, ec] = std::from_chars(name.data() + prefix, name.data() + name.size(), n);
        if (ec != std::errc() || p != name.data() + name.size() || n < 1) fail(lineNo, "bad section header " + quoteExcerpt(line));
        return n;
      };
      std::map<int, Section>* group = nullptr;
      int n = 0;
      if (name == "System") {
        if (system_) fail(lineNo, "second [System] section");
        system_.emplace();
        current = &*system_;
      } else if (name == "Rules") {
        if (rulesLine_) fail(lineNo, "second [Rules] section");
        rulesLine_ = lineNo;
        inRules = true;
        current = nullptr;
      } else if (name.rfind("Input", 0) == 0) {
        group = &inputs_;
        n = sectionNumber(5);
      } else if (name.rfind("Output", 0) == 0) {
        group = &outputs_;
        n = sectionNumber(6);
      } else {
        fail(lineNo, "unknown section " + quoteExcerpt(line) + " (expected [System], [InputN], [OutputN] or [Rules])");
      }
      if (group) {
        if (group->count(n)) fail(lineNo, "second " + line + " section");
        current = &(*group)[n];
      }
      if (current) current->line = lineNo;
      continue;
    }
    if (inRules) {
      rules_.push_back({line, lineNo});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos || eq == 0)
      fail(lineNo, "expected [Section] or Key=Value, got " + quoteExcerpt(line));
    if (!current) fail(lineNo, "Key=Value line before any [System] section: not a .fis file?");
    const std::string key = trim(std::string_view(line).substr(0, eq));
    Entry entry{trim(std::string_view(line).substr(eq + 1)), lineNo};
    if ((!system_ || current != &*system_) && key.size() > 2 && key.rfind("MF", 0) == 0 &&
        key.find_first_not_of("0123456789", 2) == std::string::npos) {
      int k = 0;
      std::from_chars(key.data() + 2, key.data() + key.size(), k);
      if (k < 1) fail(lineNo, "bad membership function key " + quoteExcerpt(key));
      if (!current->mfs.emplace(k, entry).second) fail(lineNo, "second " + key);
      continue;
    }
    if (!current->keys.emplace(key, entry).second) fail(lineNo, "key " + quoteExcerpt(key) + " given twice in this section");
  }
}

// The encoding rule (docs/model-format.md): UTF-8, no control characters but
// tab (and the CR of CRLF line ends).
void FisReader::checkLineText(std::string_view raw, int lineNo) const {
  if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
  if (const auto bad = firstInvalidUtf8(raw); bad != std::string_view::npos)
    fail(lineNo, "not UTF-8: byte " + printableExcerpt(raw.substr(bad, 1)) + " at column " + std::to_string(bad + 1) +
                     " (.fis files are read as UTF-8; re-save the file as UTF-8)");
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (isControl(raw[i]) && raw[i] != '\t')
      fail(lineNo, (raw[i] == '\0' ? std::string("binary data (NUL byte) at column ") : "control character " + printableExcerpt(raw.substr(i, 1)) + " at column ") +
                       std::to_string(i + 1) + ": not a .fis text line");
}

double FisReader::number(const Entry& e, const std::string& what) const {
  double v = 0.0;
  const char* b = e.value.data();
  const char* end = b + e.value.size();
  auto [p, ec] = std::from_chars(b, end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v)) fail(e.line, what + ": " + quoteExcerpt(e.value) + " is not a finite number");
  return v;
}

int FisReader::count(const Section& s, const std::string& sec, const char* key) const {
  auto it = s.keys.find(key);
  if (it == s.keys.end()) fail(s.line, "[" + sec + "] has no " + key + "= line");
  const double v = number(it->second, "[" + sec + "] " + key);
  if (v < 0 || v != std::floor(v) || v > kMaxCount)
    fail(it->second.line, "[" + sec + "] " + key + " must be a whole number from 0 to " + std::to_string(static_cast<int>(kMaxCount)) + ", got " +
                              quoteExcerpt(it->second.value));
  return static_cast<int>(v);
}

std::string FisReader::quoted(const Entry& e, const std::string& what) const {
  if (e.value.size() < 2 || e.value.front() != '\'' || e.value.back() != '\'')
    fail(e.line, what + ": expected a quoted string like 'name', got " + quoteExcerpt(e.value));
  return e.value.substr(1, e.value.size() - 2);
}

std::vector<double> FisReader::vector(std::string_view text, int line, const std::string& what) const {
  const std::string t = trim(text);
  if (t.size() < 2 || t.front() != '[' || t.back() != ']') fail(line, what + ": expected [numbers], got " + quoteExcerpt(t));
  std::vector<double> out;
  std::string_view body = std::string_view(t).substr(1, t.size() - 2);
  std::size_t i = 0;
  while (i < body.size()) {
    if (body[i] == ' ' || body[i] == '\t' || body[i] == ',') {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < body.size() && body[j] != ' ' && body[j] != '\t' && body[j] != ',') ++j;
    out.push_back(number(Entry{std::string(body.substr(i, j - i)), line}, what));
    i = j;
  }
  return out;
}

fis::Variable FisReader::variable(const Section& s, const std::string& sec, FisImport& imp) const {
  fis::Variable v;
  auto name = s.keys.find("Name");
  if (name == s.keys.end()) fail(s.line, "[" + sec + "] has no Name= line");
  v.name = quoted(name->second, "[" + sec + "] Name");
  auto range = s.keys.find("Range");
  if (range == s.keys.end()) fail(s.line, "[" + sec + "] has no Range= line");
  const auto r = vector(range->second.value, range->second.line, "[" + sec + "] Range");
  if (r.size() != 2) fail(range->second.line, "[" + sec + "] Range: expected [min max], got " + std::to_string(r.size()) + " numbers");
  v.min = r[0];
  v.max = r[1];
  const int n = count(s, sec, "NumMFs");
  for (const auto& [k, e] : s.mfs)
    if (k > n) fail(e.line, "[" + sec + "] MF" + std::to_string(k) + " but NumMFs=" + std::to_string(n));
  for (const auto& [key, e] : s.keys)
    if (key != "Name" && key != "Range" && key != "NumMFs") imp.unsupported.push_back("[" + sec + "] " + printableExcerpt(key + "=" + e.value) + " (unknown key)");
  for (int k = 1; k <= n; ++k) {
    auto it = s.mfs.find(k);
    if (it == s.mfs.end()) fail(s.line, "[" + sec + "] NumMFs=" + std::to_string(n) + " but there is no MF" + std::to_string(k) + " (truncated file?)");
    const Entry& e = it->second;
    const std::string what = "[" + sec + "] MF" + std::to_string(k);
    // 'name':'type',[params]
    const std::string& val = e.value;
    const auto q1 = val.find('\'');
    const auto q2 = q1 == std::string::npos ? q1 : val.find('\'', q1 + 1);
    const auto colon = q2 == std::string::npos ? q2 : val.find(':', q2 + 1);
    const auto q3 = colon == std::string::npos ? colon : val.find('\'', colon + 1);
    const auto q4 = q3 == std::string::npos ? q3 : val.find('\'', q3 + 1);
    const auto comma = q4 == std::string::npos ? q4 : val.find(',', q4 + 1);
    if (q1 != 0 || comma == std::string::npos || trim(std::string_view(val).substr(q2 + 1, colon - q2 - 1)) != "" ||
        trim(std::string_view(val).substr(colon + 1, q3 - colon - 1)) != "" ||
        trim(std::string_view(val).substr(q4 + 1, comma - q4 - 1)) != "")
      fail(e.line, what + ": expected 'name':'type',[params], got " + quoteExcerpt(val));
    fis::Term t;
    t.name = val.substr(q1 + 1, q2 - q1 - 1);
    const std::string type = val.substr(q3 + 1, q4 - q3 - 1);
    const auto params = vector(std::string_view(val).substr(comma + 1), e.line, what + " params");
    std::size_t want = 0;
    if (type == "trimf") {
      t.shape = fis::TermShape::Triangle;
      want = 3;
    } else if (type == "trapmf") {
      t.shape = fis::TermShape::Trapezoid;
      want = 4;
    } else if (type == "gaussmf") {
      t.shape = fis::TermShape::Gaussian;
      want = 2;
    }
    if (want == 0) {
      imp.unsupported.push_back(what + "='" + t.name + "':'" + type + "' (membership function type not supported; " +
                                "stepfis has trimf, trapmf and gaussmf)");
      // Placeholder so that the term numbering of the rules stays intact.
      t = fis::Term::triangle(t.name, v.min, 0.5 * (v.min + v.max), v.max);
    } else {
      if (params.size() != want)
        fail(e.line, what + ": " + type + " takes " + std::to_string(want) + " parameters, got " + std::to_string(params.size()));
      for (std::size_t i = 0; i < want; ++i) t.params[i] = params[i];
    }
    v.terms.push_back(std::move(t));
  }
  return v;
}

void FisReader::rule(const Entry& e, int nInputs, int nOutputs, const fis::Engine& engine, FisImport& imp) const {
  const std::string& s = e.value;
  const auto comma = s.find(',');
  const auto open = s.find('(', comma == std::string::npos ? 0 : comma);
  const auto close = open == std::string::npos ? open : s.find(')', open);
  const auto colon = close == std::string::npos ? close : s.find(':', close);
  if (comma == std::string::npos || open == std::string::npos || close == std::string::npos || colon == std::string::npos)
    fail(e.line, "rule: expected 'i j, k (weight) : connective', got " + quoteExcerpt(s));
  const std::string where = "[Rules] line " + std::to_string(e.line);
  auto numbers = [&](std::string_view part, const char* what) {
    std::vector<double> out;
    std::size_t i = 0;
    while (i < part.size()) {
      if (part[i] == ' ' || part[i] == '\t') {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < part.size() && part[j] != ' ' && part[j] != '\t') ++j;
      out.push_back(number(Entry{std::string(part.substr(i, j - i)), e.line}, std::string("rule ") + what));
      i = j;
    }
    return out;
  };
  const auto ante = numbers(std::string_view(s).substr(0, comma), "antecedent");
  const auto cons = numbers(std::string_view(s).substr(comma + 1, open - comma - 1), "consequent");
  if (static_cast<int>(ante.size()) != nInputs)
    fail(e.line, "rule has " + std::to_string(ante.size()) + " antecedent numbers, NumInputs=" + std::to_string(nInputs));
  if (static_cast<int>(cons.size()) != nOutputs)
    fail(e.line, "rule has " + std::to_string(cons.size()) + " consequent numbers, NumOutputs=" + std::to_string(nOutputs));
  const double weight = number(Entry{trim(std::string_view(s).substr(open + 1, close - open - 1)), e.line}, "rule weight");
  const std::string conn = trim(std::string_view(s).substr(colon + 1));
  if (conn != "1" && conn != "2") fail(e.line, "rule connective must be 1 (AND) or 2 (OR), got " + quoteExcerpt(conn));

  fis::Rule r;
  r.weight = weight;
  r.connective = conn == "1" ? fis::Connective::And : fis::Connective::Or;
  for (int k = 0; k < nInputs; ++k) {
    const double a = ante[static_cast<std::size_t>(k)];
    const double idx = std::trunc(std::fabs(a));
    if (idx != std::fabs(a))
      imp.unsupported.push_back(where + ": antecedent " + num(a) + " uses a hedge (fractional term number)");
    if (idx > engine.inputs[static_cast<std::size_t>(k)].termCount())
      fail(e.line, "rule: input " + std::to_string(k + 1) + " term " + num(idx) + " out of range 1.." +
                       std::to_string(engine.inputs[static_cast<std::size_t>(k)].termCount()));
    r.antecedents.push_back(idx == 0 ? fis::Antecedent{} : fis::Antecedent{static_cast<int>(idx) - 1, a < 0});
  }
  const double c = cons.front();
  if (c != std::trunc(c)) imp.unsupported.push_back(where + ": consequent " + num(c) + " uses a hedge");
  if (c < 0) imp.unsupported.push_back(where + ": negated consequent " + num(c));
  if (c == 0) imp.unsupported.push_back(where + ": rule has no consequent for Output1 (0)");
  const double ci = std::trunc(std::fabs(c));
  if (ci > engine.output.termCount())
    fail(e.line, "rule: output term " + num(ci) + " out of range 1.." + std::to_string(engine.output.termCount()));
  r.outputTerm = ci == 0 ? 0 : static_cast<int>(ci) - 1;
  imp.engine.rules.push_back(std::move(r));
}

fis::Term* termAt(fis::Engine& e, const std::string& at) {
  // "inputs[k].terms[i]" or "output.terms[i]"
  fis::Variable* v = nullptr;
  std::size_t rest = 0;
  if (at.rfind("output.terms[", 0) == 0) {
    v = &e.output;
    rest = std::string("output.terms[").size();
  } else if (at.rfind("inputs[", 0) == 0) {
    std::size_t k = 0;
    auto [p, ec] = std::from_chars(at.data() + 7, at.data() + at.size(), k);
    if (ec != std::errc() || k >= e.inputs.size()) return nullptr;
    const std::string_view tail(p, static_cast<std::size_t>(at.data() + at.size() - p));
    if (tail.rfind("].terms[", 0) != 0) return nullptr;
    v = &e.inputs[k];
    rest = static_cast<std::size_t>(p - at.data()) + 8;
  } else {
    return nullptr;
  }
  std::size_t i = 0;
  auto [p, ec] = std::from_chars(at.data() + rest, at.data() + at.size(), i);
  if (ec != std::errc() || i >= v->terms.size() || std::string_view(p, static_cast<std::size_t>(at.data() + at.size() - p)) != "]")
    return nullptr;
  return &v->terms[i];
}

void FisReader::applyStepfisComment(FisImport& imp) const {
  if (stepfisComment_.empty()) return;
  json j;
  try {
    j = parseJsonText(stepfisComment_, source_);
  } catch (const IoError& ex) {
    fail(stepfisLine_, std::string("the '% stepfis:' comment lines are not valid JSON (edited by hand?): ") +
                           (ex.field().empty() ? "" : "field '" + ex.field() + "': ") + ex.problem());
  }
  const std::string src = source_;
  auto bad = [&](const std::string& what) { throw IoError(src, stepfisLine_, "", "'% stepfis:' comment: " + what); };
  if (!j.is_object()) bad("expected a JSON object");
  fis::Engine& e = imp.engine;
  try {
    if (auto m = j.find("metadata"); m != j.end()) {
      e.metadata = {};
      e.metadata.name = m->value("name", "");
      e.metadata.subject = m->value("subject", "");
      e.metadata.notes = m->value("notes", "");
      e.metadata.provenance = m->value("provenance", "");
      if (auto x = m->find("extra"); x != m->end())
        for (auto it = x->begin(); it != x->end(); ++it) e.metadata.extra[it.key()] = it.value().get<std::string>();
    }
    if (auto w = j.find("tuning_walks"); w != j.end()) e.metadata.tuningWalks = tuningWalksFromJson(*w, src, stepfisLine_);
    if (auto u = j.find("units"); u != j.end()) {
      // Inputs added or removed in MATLAB since: the units no longer apply.
      if (u->is_array() && u->size() == e.inputs.size())
        for (std::size_t k = 0; k < e.inputs.size(); ++k) e.inputs[k].unit = (*u)[k].get<std::string>();
    }
    if (auto u = j.find("output_unit"); u != j.end()) e.output.unit = u->get<std::string>();
    if (auto d = j.find("defuzzifier"); d != j.end()) {
      const std::string mode = d->value("mode", "centroid-sampled");
      if (const auto m = fis::defuzzModeFromString(mode)) e.defuzzifier.mode = *m;
      else bad("unknown defuzzifier mode '" + mode + "' (expected " + std::string(fis::kDefuzzModeNames) + ")");
      if (auto n = d->find("samples"); n != d->end()) {
        // value<int>() would convert 1e51 (or -3.5) to int: undefined, not an error.
        if (!n->is_number_integer()) bad("defuzzifier samples: expected an integer, got " + n->dump());
        const auto samples = n->get<long long>();
        if (samples < 2 || samples > kMaxFisSamples)
          bad("defuzzifier samples: " + std::to_string(samples) + " is outside [2, " + std::to_string(kMaxFisSamples) + "]");
        e.defuzzifier.samples = static_cast<int>(samples);
      }
    }
    // Shoulders were written with a vertex moved outside the range; restore
    // the exact vertices, but only if the term in the file is still the one we
    // wrote (it may have been edited in MATLAB since).
    if (auto s = j.find("shoulders"); s != j.end()) {
      for (const auto& item : *s) {
        const std::string at = item.at("at").get<std::string>();
        fis::Term* t = termAt(e, at);
        if (!t) continue;
        fis::Term original = *t;
        const auto params = item.at("params").get<std::vector<double>>();
        if (params.size() != static_cast<std::size_t>(original.parameterCount())) continue;
        for (std::size_t i = 0; i < params.size(); ++i) original.params[i] = params[i];
        const fis::Variable& v = at.rfind("output", 0) == 0 ? e.output : e.inputs[std::stoul(at.substr(7))];
        try {
          const WrittenTerm w = writtenTerm(v, original, at);
          bool same = w.rewritten;
          for (std::size_t i = 0; i < w.params.size() && same; ++i) same = w.params[i] == t->params[i];
          if (same) *t = original;
        } catch (const std::invalid_argument&) {
        }
      }
    }
  } catch (const json::exception& ex) {
    bad(jsonErrorText(ex));
  }
}

FisImport FisReader::build() {
  if (!system_) fail(0, "no [System] section: not a MATLAB .fis file (or truncated before [System])");
  FisImport imp;
  fis::Engine& e = imp.engine;
  const Section& sys = *system_;
  auto str = [&](const char* key) -> std::optional<Entry> {
    auto it = sys.keys.find(key);
    if (it == sys.keys.end()) return std::nullopt;
    return it->second;
  };
  if (auto n = str("Name")) e.metadata.name = quoted(*n, "[System] Name");
  e.metadata.provenance = "imported from MATLAB .fis file '" + std::filesystem::path(source_).filename().string() + "'";
  const std::pair<const char*, const char*> fixed[] = {{"Type", "mamdani"},      {"AndMethod", "min"}, {"OrMethod", "max"},
                                                       {"ImpMethod", "min"},     {"AggMethod", "max"},
                                                       {"DefuzzMethod", "centroid"}};
  for (const auto& [key, want] : fixed) {
    auto v = str(key);
    if (!v) continue;
    const std::string got = quoted(*v, std::string("[System] ") + key);
    if (got != want) {
      std::string why = std::string(key) == "Type" ? "stepfis is a Mamdani engine" :
                        std::string(key) == "DefuzzMethod" ? "stepfis defuzzifies by centroid" :
                        "stepfis uses " + std::string(want) + " here";
      imp.unsupported.push_back("[System] " + std::string(key) + "='" + got + "' (" + why + ")");
    }
  }
  for (const auto& [key, entry] : sys.keys) {
    static const std::set<std::string> known = {"Name",       "Type",     "Version",  "NumInputs", "NumOutputs", "NumRules",
                                                "AndMethod", "OrMethod", "ImpMethod", "AggMethod", "DefuzzMethod"};
    if (!known.count(key)) imp.unsupported.push_back("[System] " + printableExcerpt(key + "=" + entry.value) + " (unknown key)");
  }
  const int nIn = count(sys, "System", "NumInputs");
  const int nOut = count(sys, "System", "NumOutputs");
  const int nRules = count(sys, "System", "NumRules");
  for (const auto& [k, s] : inputs_)
    if (k > nIn) fail(s.line, "[Input" + std::to_string(k) + "] but NumInputs=" + std::to_string(nIn));
  for (const auto& [k, s] : outputs_)
    if (k > nOut) fail(s.line, "[Output" + std::to_string(k) + "] but NumOutputs=" + std::to_string(nOut));
  for (int k = 1; k <= nIn; ++k) {
    auto it = inputs_.find(k);
    if (it == inputs_.end()) fail(0, "NumInputs=" + std::to_string(nIn) + " but there is no [Input" + std::to_string(k) + "] section (truncated file?)");
    e.inputs.push_back(variable(it->second, "Input" + std::to_string(k), imp));
  }
  for (int k = 1; k <= nOut; ++k)
    if (!outputs_.count(k)) fail(0, "NumOutputs=" + std::to_string(nOut) + " but there is no [Output" + std::to_string(k) + "] section (truncated file?)");
  if (nOut == 0) fail(sys.line, "NumOutputs=0: the model has no output");
  if (nOut > 1)
    imp.unsupported.push_back("[System] NumOutputs=" + std::to_string(nOut) + " (stepfis models have one output; only [Output1] was read)");
  e.output = variable(outputs_.at(1), "Output1", imp);
  for (int k = 2; k <= nOut; ++k) {
    FisImport ignored;
    (void)variable(outputs_.at(k), "Output" + std::to_string(k), ignored);  // syntax check only
  }
  if (!rulesLine_) fail(0, "no [Rules] section (truncated file?)");
  if (static_cast<int>(rules_.size()) != nRules)
    fail(rules_.empty() ? *rulesLine_ : rules_.back().line,
         "NumRules=" + std::to_string(nRules) + " but [Rules] has " + std::to_string(rules_.size()) + " rule lines" +
             (static_cast<int>(rules_.size()) < nRules ? " (truncated file?)" : ""));
  for (const Entry& r : rules_) rule(r, nIn, nOut, e, imp);
  e.defuzzifier = {fis::DefuzzMode::CentroidSampled, 101};  // what MATLAB and Octave compute
  applyStepfisComment(imp);
  return imp;
}

}  // namespace

FisImport parseFis(std::string_view text, const std::string& sourceName) { return FisReader(text, sourceName).build(); }

std::string fisText(const fis::Engine& e) {
  if (e.inputs.empty()) throw std::invalid_argument("the model has no inputs");
  std::string body;
  json shoulders = json::array();
  for (std::size_t k = 0; k < e.inputs.size(); ++k)
    writeVariable(body, "Input" + std::to_string(k + 1), e.inputs[k], "inputs[" + std::to_string(k) + "]", shoulders);
  writeVariable(body, "Output1", e.output, "output", shoulders);
  body += "\n[Rules]\n";
  for (std::size_t r = 0; r < e.rules.size(); ++r) {
    const fis::Rule& rule = e.rules[r];
    if (rule.antecedents.size() != e.inputs.size())
      throw std::invalid_argument("rules[" + std::to_string(r) + "] has " + std::to_string(rule.antecedents.size()) +
                                  " antecedents, the model has " + std::to_string(e.inputs.size()) + " inputs");
    std::string line;
    for (const fis::Antecedent& a : rule.antecedents) {
      const int n = a.term < 0 ? 0 : (a.negated ? -(a.term + 1) : a.term + 1);
      line += (line.empty() ? "" : " ") + std::to_string(n);
    }
    line += ", " + std::to_string(rule.outputTerm + 1) + " (" + num(rule.weight) + ") : " +
            (rule.connective == fis::Connective::And ? "1" : "2");
    body += line + "\n";
  }

  json meta;
  meta["format"] = "stepfis-fis/1";
  meta["metadata"] = metadataJson(e.metadata);
  json units = json::array();
  for (const auto& v : e.inputs) units.push_back(v.unit);
  meta["units"] = units;
  meta["output_unit"] = e.output.unit;
  meta["defuzzifier"] = {{"mode", std::string(fis::toString(e.defuzzifier.mode))},
                         {"samples", e.defuzzifier.samples}};
  meta["shoulders"] = shoulders;
  if (!e.metadata.tuningWalks.empty()) {
    json walks = json::array();
    for (const fis::TuningWalk& w : e.metadata.tuningWalks) walks.push_back(json::parse(tuningWalkJson(w).dump()));
    meta["tuning_walks"] = walks;
  }
  std::string metaText;
  try {
    metaText = meta.dump(-1, ' ', true);  // one line, ASCII only
  } catch (const json::type_error&) {
    throw std::invalid_argument("a name, unit or note is not valid UTF-8 (.fis files are UTF-8)");
  }

  std::string out;
  out += "% Written by stepfis " STEPFIS_VERSION ": a Mamdani max-min model with centroid defuzzification.\n";
  out += "% MATLAB and Octave evaluate it with a 101-point centroid. The '% stepfis:' lines keep what .fis\n";
  out += "% has no field for (units, metadata, the stepfis defuzzifier, exact shoulder vertices).\n";
  // Readers trim lines, so no chunk may start or end with a blank.
  for (std::size_t i = 0; i < metaText.size();) {
    std::size_t end = std::min(i + kCommentChunk, metaText.size());
    while (end < metaText.size() && (metaText[end] == ' ' || metaText[end - 1] == ' ')) ++end;
    out += std::string(kCommentTag) + metaText.substr(i, end - i) + "\n";
    i = end;
  }
  out += "[System]\n";
  out += "Name='" + systemName(e.metadata.name) + "'\n";
  out += "Type='mamdani'\n";
  out += "Version=2.0\n";
  out += "NumInputs=" + std::to_string(e.inputs.size()) + "\n";
  out += "NumOutputs=1\n";
  out += "NumRules=" + std::to_string(e.rules.size()) + "\n";
  out += "AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n";
  out += body;
  return out;
}

}  // namespace stepfis::io
