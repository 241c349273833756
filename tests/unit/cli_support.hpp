// Helpers for the end-to-end tests: run the real csmp binary, read its CSV.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace csmp::testing {

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes a deck into the test temporary folder under `name`; returns its path.
inline std::string WriteTempDeck(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// Runs `csmp <args>` from the source directory (so deck paths are relative and
/// diagnostics name them as written).
inline Outcome RunCsmp(const std::string& args) {
  static int counter = 0;
  std::string base = ::testing::TempDir() + "csmp_e2e_" + std::to_string(::getpid()) + "_" +
                     std::to_string(counter++);
  // stdin is /dev/null unless the arguments redirect it (`run - < deck`): theirs comes later.
  std::string cmd = std::string("cd '") + CSMP_SOURCE_DIR + "' && '" + CSMP_BINARY +
                    "' </dev/null " + args + " >'" + base + ".out' 2>'" + base + ".err'";
  int status = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = ReadFile(base + ".out");
  o.err = ReadFile(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return o;
}

/// A CSV table as written by `csmp run --format csv`: header names -> columns.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
  double Value(size_t row, const std::string& name) const {
    return std::strtod(rows.at(row).at(static_cast<size_t>(Column(name))).c_str(), nullptr);
  }
};

/// Splits simple CSV (no quoted fields in numeric tables). A repeated header
/// line (a new column set) is skipped when it equals the first.
inline Csv ParseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream ls(line);
    while (std::getline(ls, field, ',')) fields.push_back(field);
    if (csv.header.empty()) {
      csv.header = fields;
    } else if (fields == csv.header) {
      continue;
    } else {
      csv.rows.push_back(fields);
    }
  }
  return csv;
}

}  // namespace csmp::testing
