#pragma once
// The one error type every reader throws: it names the file, and the line
// (text formats) or field (JSON) where the problem is.

#include <stdexcept>
#include <string>
#include <string_view>

namespace stepfis::io {

class IoError : public std::runtime_error {
 public:
  // line <= 0: no line; field empty: no field.
  IoError(std::string file, int line, std::string field, const std::string& what);

  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] int line() const noexcept { return line_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string problem_;
};

// Text from a file as a message quotes it: in single quotes, at most
// maxChars characters (then "..."), control and non-ASCII bytes as \xNN, so
// that a NUL does not cut the message and a 100 KB line does not flood it.
[[nodiscard]] std::string quoteExcerpt(std::string_view text, std::size_t maxChars = 60);
// The same without the quotes.
[[nodiscard]] std::string printableExcerpt(std::string_view text, std::size_t maxChars = 60);

}  // namespace stepfis::io
