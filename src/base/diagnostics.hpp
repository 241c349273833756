// Diagnostics: every stage reports into a DiagnosticSink; only the CLI renders.
//
// Rendered GCC style, with the card and a caret:
//   deck.csmp:14:12: error: undefined variable 'THETAD'
//      14 |       THETA = INTGRL(THETA0, THETAD)
//         |                              ^
//   deck.csmp:14:12: note: did you mean 'THETDT'?
#pragma once

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "base/source.hpp"

namespace csmp {

enum class Severity { kError, kWarning, kNote };

struct Diagnostic {
  Severity severity = Severity::kError;
  SourceLoc loc;
  std::string message;
  std::vector<Diagnostic> notes;  ///< follow-up lines (severity kNote)
  /// "in expansion of macro 'M' called here" notes, innermost call first, when
  /// loc lies in an expanded MACRO; rendered after the notes.
  std::vector<Diagnostic> expansion_notes = {};
  /// Without a position: what the message is about (a file name), shown in place of
  /// "csmp" ("empty.csmp: error: the deck has no statements").
  std::string subject = {};
};

class DiagnosticSink {
 public:
  /// Adds a diagnostic and returns it, so that notes can be attached.
  Diagnostic& Error(SourceLoc loc, std::string message);
  Diagnostic& Warning(SourceLoc loc, std::string message);
  static void AddNote(Diagnostic& d, SourceLoc loc, std::string message);

  /// Records one expansion of macro `name` by the call at `call` (which may
  /// itself lie in an expansion) and returns the id for SourceLoc::expansion.
  /// Error and Warning at a location with that id add the chain of calls.
  uint32_t AddExpansion(std::string name, SourceLoc call);

  bool has_errors() const { return error_count_ > 0; }
  int error_count() const { return error_count_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  void Clear();
  /// Hands over the diagnostics collected so far and forgets them (the expansions stay):
  /// a worker's sink, copied from the job's, gives its run's diagnostics to Append.
  std::vector<Diagnostic> Take();
  /// Adds a diagnostic made by another sink (Take), notes and expansions as they are.
  void Append(Diagnostic d);

 private:
  struct Expansion {
    std::string name;
    SourceLoc call;
  };
  Diagnostic& Add(Severity severity, SourceLoc loc, std::string message);

  std::vector<Diagnostic> diagnostics_;
  std::vector<Expansion> expansions_;  ///< kept by Clear: positions still refer to them
  int error_count_ = 0;
  /// Diagnostics made inside macro expansions, by severity, position in the definition
  /// and message: a body's error is said at its first expansion only (a macro used a
  /// thousand times would otherwise say it a thousand times). Repeats are counted as
  /// errors but kept in `repeat_`, which is not reported.
  std::set<std::tuple<Severity, uint32_t, uint32_t, uint32_t, std::string>> in_expansions_;
  Diagnostic repeat_;
};

/// "path:line:col: error: message", the card with a caret, then the notes.
/// A diagnostic without a position renders as "csmp: error: message" (or with its
/// subject in place of "csmp").
std::string Render(const Diagnostic& d, const SourceSet& sources);

/// Closest candidate by edit distance, for "did you mean"; empty if none is close.
std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace csmp
