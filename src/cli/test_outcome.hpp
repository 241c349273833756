// The verdict on one deck of `csmp test` once its child csmp has ended: the
// run's exit, then its output compared with the expected file by the
// compare library (src/compare), or written into it under --bless.
#pragma once

#include <string>

#include "cli/child_process.hpp"
#include "cli/test_cases.hpp"

namespace csmp::cli {

enum class Verdict { kOk, kDiffers, kFailed, kTimedOut, kError, kNoExpected };

/// "ok", "differs", "failed", "timed out", "error", "no expected output".
const char* VerdictName(Verdict v);

struct CaseResult {
  Verdict verdict = Verdict::kError;
  double seconds = 0;
  std::string details;      ///< lines for the report and the JUnit message
  bool unreadable = false;  ///< an input file could not be read or parsed (exit 2)
  bool blessed = false;     ///< --bless rewrote the expected file
};

/// The verdict for a case that could not run at all (c.problem, no expected file).
CaseResult Unrunnable(const TestCase& c, bool strict);

/// The verdict once the child has ended; `out` and `err` are its output files,
/// `abs_deck` the deck's path as the child saw it (replaced by c.deck in messages).
CaseResult Judge(const TestCase& c, const Child& child, double limit, const std::string& out,
                 const std::string& err, const std::string& abs_deck, bool bless);

}  // namespace csmp::cli
