// Small text helpers of the command line: case folding and trimming of option values,
// deck cards and file lines.
#pragma once

#include <cctype>
#include <string>
#include <string_view>

namespace csmp::cli {

inline std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

/// `s` without leading and trailing blanks, tabs and carriage returns.
inline std::string Trim(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return "";
  return std::string(s.substr(a, s.find_last_not_of(" \t\r") - a + 1));
}

}  // namespace csmp::cli
