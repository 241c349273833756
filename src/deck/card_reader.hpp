// Card reader: deck text -> logical statements.
//
// CSMP cards: columns 1-72 carry the statement (73-80 are a sequence field and
// are ignored); '*' in column 1 is a comment card; a card ending in "..." is
// continued on the next card; blank cards are skipped; ';' separates statements
// on one card (FST style). Names and keywords are case-insensitive: the text of
// a statement is upper-cased outside apostrophe strings. The cards after STOP
// (up to ENDJOB) are FORTRAN subprograms and are kept apart, verbatim.
//
// Diagnostics: a byte outside printable ASCII in columns 1-72 is an error (one per
// run of such bytes, so a UTF-8 character is reported once) and reads as a blank;
// non-blank text past column 80 is a warning; a deck that ends after "..." is a
// warning pointing at the "...". Comment cards are not checked at all.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/source.hpp"

namespace csmp::deck {

/// One statement as the parser sees it, with the deck position of every character.
struct LogicalStatement {
  std::string text;  ///< upper-cased outside '...' strings, cards joined by one blank
  /// Same length as text, original case (TITLE and LABEL text); empty when the cards
  /// had no lower-case letter, so that text is the original (most decks: one copy
  /// fewer per card). original() gives whichever holds it.
  std::string raw;
  PositionMap locs;  ///< locs[i] is the position of text[i]; one extra entry for the end
  /// A card of this statement had invalid bytes (already reported): the parser
  /// then reports nothing more about it, so one cause gives one error.
  bool damaged = false;
  const std::string& original() const { return raw.empty() ? text : raw; }
  SourceLoc loc() const { return locs.empty() ? SourceLoc{} : locs.front(); }
  SourceLoc At(size_t offset) const {
    if (locs.empty()) return {};
    return offset < locs.size() ? locs[offset] : locs.back();
  }
};

/// A card of a FORTRAN subprogram (after STOP): the card image, columns 1-72.
struct FortranCard {
  std::string text;
  SourceLoc loc;
};

struct CardDeck {
  uint32_t file = 0;
  std::vector<LogicalStatement> statements;  ///< in deck order, STOP and ENDJOB included
  std::vector<FortranCard> fortran;          ///< cards between STOP and ENDJOB
};

struct ReaderOptions {
  /// Last column read (72 for CSMP); 0 reads the whole card (free form).
  uint32_t last_column = 72;
};

CardDeck ReadCards(const SourceSet& sources, uint32_t file, DiagnosticSink& diag,
                   const ReaderOptions& options = {});

}  // namespace csmp::deck
