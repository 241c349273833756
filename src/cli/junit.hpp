// `csmp test --junit FILE`: the suite as a JUnit XML report, the format CI
// services display (one testcase per deck; tests/junit.xsd is the schema the
// tests check it against; docs/regression.md).
#pragma once

#include <string>
#include <vector>

#include "cli/test_outcome.hpp"

namespace csmp::cli {

struct JunitCase {
  std::string name;       ///< the deck (and expected file kind)
  std::string classname;  ///< the deck's folder, dots for slashes
  const CaseResult* result = nullptr;
};

/// The whole XML document.
std::string JunitReport(const std::vector<JunitCase>& cases, double seconds);

/// Text with &, <, >, " and ' escaped and characters XML 1.0 forbids dropped.
std::string XmlEscape(const std::string& text);

}  // namespace csmp::cli
