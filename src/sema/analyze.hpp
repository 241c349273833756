// Semantic analysis: AST -> Model (symbols, segments, sorting, runs).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "grammar/ast.hpp"
#include "sema/model.hpp"

namespace csmp::sema {

/// A user FORTRAN subprogram the model may call (compiled by the caller from
/// the deck's cards after STOP; see src/fortran/fortran.hpp).
struct UserSubprogram {
  std::string name;
  bool is_function = true;  ///< FUNCTION (callable in expressions) or SUBROUTINE
  /// Per dummy argument: 0 for a scalar, else the number of elements of the
  /// array it declares (SIZE_MAX when adjustable: the rest of the model's storage).
  std::vector<size_t> array_sizes;
  SourceLoc loc;
};

struct Options {
  /// CSMP's own rule for a name that is used but never given a value: set it to
  /// zero with a warning. Off by default: such a name is an error with "did you mean".
  bool unset_is_zero = false;
  /// The deck's FORTRAN subprograms, when the caller has compiled them. Without
  /// it, FORTRAN cards after STOP are reported as not supported.
  std::optional<std::vector<UserSubprogram>> subprograms;
  /// The FORTRAN cards had errors (already reported): calls of unknown
  /// functions are then not reported again, since they are most likely to
  /// the subprograms that did not compile.
  bool subprograms_failed = false;
  /// The most statements all macro expansions together may make (an error past it:
  /// each use copies a body, so nested macros multiply). CSMP's decks are far below
  /// the default; the fuzz harness lowers it so that its inputs test the expander's
  /// logic in milliseconds rather than the front end's speed on 100000 statements.
  size_t max_macro_statements = 100000;
};

/// Checks and sorts a parsed deck. Reports every independent error; returns
/// the model only when there were none (warnings do not stop it).
std::optional<Model> Analyze(const ast::Deck& deck, DiagnosticSink& diag,
                             const Options& options = {});
/// The same, for a deck the caller gives up: the expressions of its model statements are
/// released as soon as they have been converted, so that the AST's trees and the model's
/// do not both sit in memory through the sort (about half the peak of a large deck).
std::optional<Model> Analyze(ast::Deck&& deck, DiagnosticSink& diag, const Options& options = {});

}  // namespace csmp::sema
