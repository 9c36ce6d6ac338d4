#include "io/io_error.h"

namespace stepfis::io {

namespace {
std::string compose(const std::string& file, int line, const std::string& field, const std::string& what) {
  // append() rather than operator+ chains: GCC 12 warns falsely (-Wrestrict) on the latter.
  std::string s;
  s.append(file.empty() ? std::string("<input>") : file);
  if (line > 0) s.append(":").append(std::to_string(line));
  if (!field.empty()) s.append(": field '").append(field).append("'");
  s.append(": ").append(what);
  return s;
}
}  // namespace

std::string quoteExcerpt(std::string_view text, std::size_t maxChars) {
  std::string out = "'" + printableExcerpt(text, maxChars);
  if (out.size() >= 4 && out.compare(out.size() - 3, 3, "...") == 0) return out.insert(out.size() - 3, "'");
  return out + "'";
}

std::string printableExcerpt(std::string_view text, std::size_t maxChars) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < maxChars; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    }
  }
  if (text.size() > maxChars) out += "...";
  return out;
}

IoError::IoError(std::string file, int line, std::string field, const std::string& what)
    : std::runtime_error(compose(file, line, field, what)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      problem_(what) {}

}  // namespace stepfis::io
