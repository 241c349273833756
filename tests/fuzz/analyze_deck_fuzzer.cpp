// libFuzzer entry: arbitrary bytes -> card reader -> parser -> FORTRAN subset compiler
// -> semantic analysis (macros, procedural code, arrays, sorting, runs) -> evaluation
// program. Nothing is run, so nothing can legitimately take long: any crash,
// sanitizer report or hang is a bug; diagnostics are the expected outcome.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/source.hpp"
#include "deck/card_reader.hpp"
#include "eval/program.hpp"
#include "fortran/fortran.hpp"
#include "parse/parse_deck.hpp"
#include "sema/analyze.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  csmp::SourceSet sources;
  uint32_t file = sources.Add(csmp::SourceFile("fuzz.csmp", text));
  csmp::DiagnosticSink diag;
  csmp::deck::CardDeck cards = csmp::deck::ReadCards(sources, file, diag);
  csmp::ast::Deck deck = csmp::parse::ParseDeck(cards, diag);
  csmp::sema::Options options;
  // A 1 KB deck of nested macros may make 100000 statements by right, a test of the
  // front end's speed (benchmarked), not of its logic: the limit's logic is the same
  // at 1000. Under ASan a 5000-statement expansion took 0.5 s, and past the 1 s limit
  // per input on a loaded machine (tests/fuzz/corpus/slow-macro-*.csmp).
  options.max_macro_statements = 1000;
  if (!cards.fortran.empty()) {
    // The subprograms are compiled for their own sake; the model sees none of them
    // (their calls are then taken as already reported, as after a FORTRAN error).
    (void)csmp::fortran::Library::Compile(cards.fortran, diag);
    options.subprograms = std::vector<csmp::sema::UserSubprogram>{};
    options.subprograms_failed = true;
  }
  // Given up, as the CLI gives it (run_setup.cpp): sema frees the trees as it goes.
  std::optional<csmp::sema::Model> model = csmp::sema::Analyze(std::move(deck), diag, options);
  if (model && !diag.has_errors()) (void)csmp::eval::Compile(*model);
  for (const csmp::Diagnostic& d : diag.diagnostics()) (void)csmp::Render(d, sources);
  return 0;
}
