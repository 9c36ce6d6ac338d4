#include "export/c_text.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "export/export_error.h"

namespace stepfis::cexport {

std::string macroCase(std::string_view prefix) {
  std::string out;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    const auto c = static_cast<unsigned char>(prefix[i]);
    const bool upper = std::isupper(c) != 0;
    if (upper && i > 0) {
      const auto prev = static_cast<unsigned char>(prefix[i - 1]);
      if (std::islower(prev) || std::isdigit(prev)) out += '_';
    }
    out += static_cast<char>(std::toupper(c));
  }
  return out;
}

CNames namesFor(const std::string& prefix) {
  const auto bad = [&](const std::string& why) {
    return ExportError("--prefix '" + prefix + "' is not usable as a C name prefix: " + why);
  };
  if (prefix.empty()) throw bad("it is empty");
  if (prefix.size() > 40) throw bad("longer than 40 characters");
  if (prefix[0] == '_') throw bad("names starting with '_' are reserved in C");
  if (std::isdigit(static_cast<unsigned char>(prefix[0]))) throw bad("it starts with a digit");
  for (const char c : prefix)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      throw bad(std::string("character '") + c + "' is not allowed (letters, digits and '_' only)");
  return CNames{prefix, macroCase(prefix)};
}

std::string expand(std::string_view cTemplate, const CNames& names) {
  std::string out;
  out.reserve(cTemplate.size() + 256);
  for (std::size_t i = 0; i < cTemplate.size(); ++i) {
    if (cTemplate[i] == '$' && i + 1 < cTemplate.size() && (cTemplate[i + 1] == 'P' || cTemplate[i + 1] == 'M')) {
      out += cTemplate[i + 1] == 'P' ? names.prefix : names.macro;
      ++i;
    } else {
      out += cTemplate[i];
    }
  }
  return out;
}

std::string floatLiteral(float v) {
  // C has no literal for inf or nan: a constant beyond float range cannot be exported.
  if (!std::isfinite(v))
    throw ExportError("a constant of the header is " + shortNumber(static_cast<double>(v)) +
                      " in float (beyond +-3.4e38): the model cannot be exported as C; nothing exported");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s + "f";
}

std::string shortNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string commentText(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t') out += ' ';
    else if (u < 0x20 || u > 0x7e) out += '?';
    else {
      // Neither "*/" (would end the comment) nor "/*" (-Wcomment) may appear.
      if ((c == '/' || c == '*') && !out.empty() && (out.back() == '*' || out.back() == '/')) out += ' ';
      out += c;
    }
  }
  return out;
}

}  // namespace stepfis::cexport
