// Analyze: runs the sema passes over a parsed deck and hands back the Model
// when none of them found an error.
#include "sema/analyze.hpp"

#include <fmt/format.h>

#include "sema/builtin_table.hpp"
#include "sema/context.hpp"

namespace csmp::sema {

namespace {

/// A FORTRAN FUNCTION named like one of CSMP's functions: the model's calls of that name
/// would be the built-in's and the FUNCTION never called, so it is refused as a MACRO of
/// that name is (docs/semantics.md, "FORTRAN subprograms").
void CheckSubprogramNames(const Options& options, DiagnosticSink& diag) {
  if (!options.subprograms) return;
  for (const UserSubprogram& u : *options.subprograms) {
    if (!u.is_function || detail::FindBuiltin(u.name) == nullptr) continue;
    diag.Error(u.loc, fmt::format("a FUNCTION cannot be named '{}', the name of a built-in "
                                  "function: the model's calls of {} would not reach it",
                                  u.name, u.name));
  }
}

/// Analyze's work; `owned` is `parsed` itself when the caller gave it up.
std::optional<Model> AnalyzeDeck(const ast::Deck& parsed, ast::Deck* owned, DiagnosticSink& diag,
                                 const Options& options) {
  const int errors_before = diag.error_count();
  detail::Context ctx(diag, options);
  CheckSubprogramNames(options, diag);
  detail::DeclareRenames(parsed, ctx);
  ast::Deck expanded;
  const ast::Deck& deck = detail::ExpandMacros(parsed, ctx, expanded);
  ctx.deck_incomplete = deck.unparsed > 0;
  ctx.unparsed_names.insert(deck.unparsed_names.begin(), deck.unparsed_names.end());
  detail::DeclareFixed(deck, ctx);
  detail::DeclareArrays(deck, ctx);
  detail::DeclareTables(deck, ctx);
  detail::DeclareStorageOrder(deck, ctx);
  // The expanded copy is this function's own; the parsed deck, when the caller gave it up.
  detail::CollectStatements(deck, ctx, &deck == &expanded ? &expanded : owned);
  detail::ClassifySymbols(ctx);
  detail::SortSegments(ctx);
  detail::BuildRuns(ctx);
  if (diag.error_count() != errors_before) return std::nullopt;
  return std::move(ctx.model);
}

}  // namespace

std::optional<Model> Analyze(const ast::Deck& parsed, DiagnosticSink& diag,
                             const Options& options) {
  return AnalyzeDeck(parsed, nullptr, diag, options);
}

std::optional<Model> Analyze(ast::Deck&& parsed, DiagnosticSink& diag, const Options& options) {
  return AnalyzeDeck(parsed, &parsed, diag, options);
}

}  // namespace csmp::sema
