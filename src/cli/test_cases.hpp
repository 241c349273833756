// What `csmp test` runs: the decks under the given paths, each with the
// expected output beside it and the options for its run and its comparison.
// The rules (names, per-deck options) are in docs/regression.md.
#pragma once

#include <string>
#include <vector>

#include "compare/compare.hpp"

namespace csmp::cli {

enum class ExpectedKind { kNone, kTable, kCsv, kJson };

/// The options of one deck: from a `* csmp-test:` card in the deck, then from a
/// `# csmp-test:` line at the top of the expected file (which wins).
struct CaseOptions {
  compare::Options compare;
  std::vector<std::string> run_args;  ///< for `csmp run`: --set, --method, ...
  double timeout = 0;                 ///< > 0: this deck's own time limit in seconds
};

struct TestCase {
  std::string deck;      ///< as found (relative paths stay relative)
  std::string expected;  ///< DECK.expected.EXT, empty if none
  ExpectedKind kind = ExpectedKind::kNone;
  CaseOptions options;
  std::string problem;  ///< set: the case cannot run (shown as "error")
};

/// The `* csmp-test:` / `# csmp-test:` words of `text`: for a deck its comment
/// cards, for an expected file its header (its leading lines that start with
/// `#`, comments or options). The header is blanked in `text` (line numbers
/// stay) when `blank` is set.
std::vector<std::string> OptionWords(std::string& text, bool deck, bool blank);

/// Applies option words; returns an error message, empty if all were understood.
std::string ApplyOptions(const std::vector<std::string>& words, CaseOptions& options);

/// The decks under `paths` (files or folders, searched recursively), sorted,
/// with their expected files. Unreadable paths are appended to `errors`.
std::vector<TestCase> FindCases(const std::vector<std::string>& paths,
                                std::vector<std::string>& errors);

/// The header (leading `#` lines) of an expected file, kept by --bless.
std::string HeaderLines(const std::string& text);

}  // namespace csmp::cli
