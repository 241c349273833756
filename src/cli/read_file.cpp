// ReadWholeFile: an input file as one string, or why it cannot be read. A directory
// opens as an empty stream on Linux, so it is named as such instead of being read as
// an empty deck.
#include "cli/read_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace csmp::cli {

std::optional<std::string> ReadWholeFile(const std::string& path, std::string& why) {
  if (path == "-") {  // standard input
    std::stringstream buf;
    buf << std::cin.rdbuf();
    if (std::cin.bad()) {
      why = "read error";
      return std::nullopt;
    }
    return std::move(buf).str();
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    why = "it is a directory";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    why = "read error";
    return std::nullopt;
  }
  return std::move(buf).str();
}

}  // namespace csmp::cli
