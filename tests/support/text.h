#pragma once
// Text checks the tests share (std::string::contains is C++23).

#include <string>

namespace stepfis::testing {

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace stepfis::testing
