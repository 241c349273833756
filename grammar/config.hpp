// The parser's iterator, skipper and context types, in one place.
//
// Every rule is instantiated for exactly these types (src/parse/statement.cpp),
// and the driver (src/parse/parse_deck.cpp) calls the grammar with them, so a
// change here is a change to both.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <string>
#include <vector>

#include "base/source.hpp"

namespace csmp::grammar {

namespace x3 = boost::spirit::x3;

using iterator_type = std::string::const_iterator;

/// What the grammar needs to know about the statement it parses, and where it
/// leaves the first expectation failure. Reached through the X3 context
/// (x3::with<parse_state_tag>), so the rules stay free of semantic actions.
struct ParseState {
  iterator_type begin;                ///< start of LogicalStatement::text
  const PositionMap* locs = nullptr;  ///< LogicalStatement::locs
  const std::string* raw = nullptr;   ///< LogicalStatement::raw (original case)

  bool failed = false;  ///< an expectation failed (set by the outermost rule's on_error)
  iterator_type where;  ///< position of the failure
  std::string which;    ///< what was expected there (a rule name or a quoted literal)

  size_t Offset(iterator_type it) const { return static_cast<size_t>(it - begin); }
  SourceLoc At(iterator_type it) const {
    if (locs == nullptr || locs->empty()) return {};
    size_t i = Offset(it);
    return i < locs->size() ? (*locs)[i] : locs->back();
  }
};

struct parse_state_tag;

// Blanks are the only separators: the card reader has expanded tabs and blanked
// control bytes. A literal (not x3::ascii::space) never classifies a byte, so
// no input byte can reach an X3 character-class assertion.
using skipper_type = x3::literal_char<boost::spirit::char_encoding::ascii, x3::unused_type>;
inline constexpr skipper_type skipper{' '};

using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type = x3::context<parse_state_tag, ParseState, phrase_context_type>;

}  // namespace csmp::grammar
