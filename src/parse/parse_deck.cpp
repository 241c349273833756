// Parser driver: deck::LogicalStatement -> ast::Statement, one X3 parse per
// statement, and whole card decks -> ast::Deck.
//
// The grammar leaves its first expectation failure in grammar::ParseState; this
// file turns that, or a statement whose first word is no keyword, into exactly
// one diagnostic at the failure position.
#include "parse/parse_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/variant/get.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/common.hpp"
#include "grammar/config.hpp"
#include "grammar/statement.hpp"

namespace csmp::parse {

namespace {

using grammar::IsAlnum;
using grammar::IsAlpha;
using grammar::IsDigit;

const std::vector<std::string>& KeywordNames() {
  static const std::vector<std::string> names = {
#define CSMP_KEYWORD(id, spelling, shape) spelling,
#include "grammar/keywords.def"
  };
  return names;
}

size_t SkipBlanks(const std::string& s, size_t i) {
  while (i < s.size() && s[i] == ' ') ++i;
  return i;
}

/// The name that ends just before offset `end` (blanks skipped), or "".
std::string WordBefore(const std::string& s, size_t end) {
  size_t j = std::min(end, s.size());
  while (j > 0 && s[j - 1] == ' ') --j;
  size_t i = j;
  while (i > 0 && IsAlnum(s[i - 1])) --i;
  if (i == j || !IsAlpha(s[i])) return "";
  return s.substr(i, j - i);
}

/// True for a PARAM, CONST, CONSTANT or INCON card, whose "NAME=(v1,v2,...)" is a list.
bool IsDataCard(const std::string& s) {
  size_t i = SkipBlanks(s, 0), j = i;
  while (j < s.size() && IsAlnum(s[j])) ++j;
  std::string_view w = std::string_view(s).substr(i, j - i);
  return w == "PARAM" || w == "CONST" || w == "CONSTANT" || w == "INCON";
}

/// True if the innermost '(' still open before `end` opens an argument list (a name
/// precedes it) or a data card's list of values ("K=("), where ',' may come as well
/// as ')'.
bool InArgumentList(const std::string& s, size_t end) {
  int depth = 0;
  for (size_t i = std::min(end, s.size()); i > 0; --i) {
    if (s[i - 1] == ')') ++depth;
    if (s[i - 1] != '(' || depth-- != 0) continue;
    if (!WordBefore(s, i - 1).empty()) return true;
    size_t k = i - 1;
    while (k > 0 && s[k - 1] == ' ') --k;
    return k > 0 && s[k - 1] == '=' && IsDataCard(s);
  }
  return false;
}

/// `end` moved back over blanks and one trailing subscript "(...)".
size_t BeforeSubscript(const std::string& s, size_t end) {
  while (end > 0 && s[end - 1] == ' ') --end;
  if (end == 0 || s[end - 1] != ')') return end;
  int depth = 0;
  for (size_t i = end; i > 0; --i) {
    if (s[i - 1] == ')') ++depth;
    if (s[i - 1] == '(' && --depth == 0) return i - 1;
  }
  return end;
}

/// The names a statement that did not parse appears to define: the name before every
/// '=' (not '=='), so "PARAM K=1.0, J=2" gives K and J, and each name of a list before
/// the first '=' at the top level, so "Y1, Y2 = MODEL(...)" gives Y1 and Y2.
void AddDefinedNames(const std::string& s, std::set<std::string>& names) {
  int depth = 0;
  bool first = true;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')') --depth;
    if (s[i] != '=') continue;
    if ((i + 1 < s.size() && s[i + 1] == '=') || (i > 0 && s[i - 1] == '=')) continue;
    std::string word = WordBefore(s, BeforeSubscript(s, i));
    if (!word.empty()) names.insert(word);
    if (!first || depth != 0) continue;
    first = false;
    int d = 0;
    for (size_t j = 0; j < i; ++j) {
      if (s[j] == '(') ++d;
      if (s[j] == ')') --d;
      if (s[j] != ',' || d != 0) continue;
      word = WordBefore(s, BeforeSubscript(s, j));
      if (!word.empty()) names.insert(word);
    }
  }
}

/// The first word of s ("" when it does not start with a name).
std::string FirstWord(const std::string& s) {
  size_t i = SkipBlanks(s, 0), j = i;
  while (j < s.size() && IsAlnum(s[j])) ++j;
  return i < j && IsAlpha(s[i]) ? s.substr(i, j - i) : "";
}

/// A data card without '=' ("PARAM K") defines the names of its items all the same.
void AddDataCardNames(const std::string& s, std::set<std::string>& names) {
  if (!IsDataCard(s) || s.find('=') != std::string::npos) return;
  size_t i = SkipBlanks(s, 0);
  while (i < s.size() && IsAlnum(s[i])) ++i;  // the keyword
  int depth = 0;
  for (size_t j = i; j <= s.size(); ++j) {
    if (j < s.size() && s[j] == '(') ++depth;
    if (j < s.size() && s[j] == ')') --depth;
    if (j < s.size() && (s[j] != ',' || depth != 0)) continue;
    std::string word = WordBefore(s, BeforeSubscript(s, j));
    if (!word.empty()) names.insert(word);
  }
}

/// A MACRO or PROCEDURE card without its label "OUTPUTS = NAME(INPUTS)": what to say.
std::string HeaderWithoutLabel(const std::string& s) {
  if (s.find('=') != std::string::npos) return "";
  // Nothing after the keyword, or only NAME or NAME(...): no outputs at all. With outputs
  // ("PROCEDURE A,B NAME(X)") the missing '=' is said where it belongs.
  size_t i = SkipBlanks(s, 0);
  while (i < s.size() && IsAlnum(s[i])) ++i;
  i = SkipBlanks(s, i);
  while (i < s.size() && IsAlnum(s[i])) ++i;
  i = SkipBlanks(s, i);
  if (i < s.size() && s[i] != '(') return "";
  std::string w = FirstWord(s);
  if (w == "MACRO") return "MACRO needs its label, as in MACRO Y = NAME(X)";
  if (w == "PROCEDURE")
    return "PROCEDURE needs its outputs and inputs, as in PROCEDURE Z = CLIP(Y)";
  return "";
}

/// True when the first word of s is followed by '=' or '(': an assignment to it.
bool Assigns(const std::string& s) {
  size_t i = SkipBlanks(s, 0);
  while (i < s.size() && IsAlnum(s[i])) ++i;
  i = SkipBlanks(s, i);
  return i < s.size() && (s[i] == '=' || s[i] == '(');
}

/// The segment and block cards that nothing follows: INITIAL ... ENDMAC.
std::optional<ast::Keyword> BlockKeyword(const std::string& w) {
  using ast::Keyword;
  static const std::pair<const char*, Keyword> cards[] = {{"INITIAL", Keyword::kInitial},
                                                          {"DYNAMIC", Keyword::kDynamic},
                                                          {"TERMINAL", Keyword::kTerminal},
                                                          {"NOSORT", Keyword::kNoSort},
                                                          {"SORT", Keyword::kSort},
                                                          {"ENDPRO", Keyword::kEndPro},
                                                          {"ENDPROCEDURE", Keyword::kEndProcedure},
                                                          {"ENDMAC", Keyword::kEndMac}};
  for (const auto& [spelling, k] : cards)
    if (w == spelling) return k;
  return std::nullopt;
}

bool IsListCard(const std::string& w) {
  return w == "PRINT" || w == "OUTPUT" || w == "PREPARE" || w == "PRTPLT" || w == "FIXED" ||
         w == "STORAGE" || w == "MEMORY" || w == "HISTORY" || w == "RESET";
}

bool IsValueCard(const std::string& w) {
  return w == "PARAM" || w == "CONST" || w == "CONSTANT" || w == "INCON" || w == "TIMER" ||
         w == "RELERR" || w == "ABSERR" || w == "FINISH";
}

/// The start of the number literal that ends at `end` (digits and points), or npos.
size_t NumberBefore(const std::string& s, size_t end) {
  size_t i = std::min(end, s.size());
  while (i > 0 && (IsDigit(s[i - 1]) || s[i - 1] == '.')) --i;
  if (i == end || (i > 0 && IsAlnum(s[i - 1]))) return std::string::npos;
  bool digit = false;
  for (size_t k = i; k < end; ++k) digit = digit || IsDigit(s[k]);
  return digit ? i : std::string::npos;
}

/// A clearer word for some failures than "expected X" at the offset: a malformed number, an
/// unknown dot operator, a bad item after a comma, an expression where a card takes a
/// number or a name. Sets `at` and returns the message, or "".
std::string Refine(const std::string& s, size_t where, const std::string& which, size_t& at) {
  const std::string card = FirstWord(s);
  const char c = where < s.size() ? s[where] : '\0';
  // "FUNCTION =0.0,1.0": read as an assignment to a variable FUNCTION, which then fails at
  // the first comma; what is missing is the table's name.
  if (card == "FUNCTION" || card == "TABLE" || card == "AFGEN" || card == "NLFGEN") {
    const size_t eq = SkipBlanks(s, SkipBlanks(s, 0) + card.size());
    if (eq < s.size() && s[eq] == '=') {
      at = eq;
      return fmt::format("expected the table's name between {} and '='", card);
    }
  }
  // "1.0E+" or "1.0.5": a number that goes on past where the grammar could read it.
  if (size_t n = NumberBefore(s, where);
      n != std::string::npos && (c == 'E' || c == 'D' || c == '.')) {
    size_t e = where;
    while (e < s.size() && (IsAlnum(s[e]) || s[e] == '.' || s[e] == '+' || s[e] == '-')) ++e;
    while (e > where + 1 && (s[e - 1] == '+' || s[e - 1] == '-')) {
      if (s[e - 2] == 'E' || s[e - 2] == 'D') break;
      --e;
    }
    at = n;
    const std::string text = s.substr(n, e - n);
    if (c == '.') return fmt::format("malformed number '{}': a number has one decimal point", text);
    if (e == where + 1 || !IsDigit(s[e - 1]))
      return fmt::format("malformed number '{}': digits expected after the exponent", text);
    return fmt::format("malformed number '{}'", text);
  }
  // ".GRT.": a dot operator FORTRAN does not have.
  if (c == '.') {
    size_t e = where + 1;
    while (e < s.size() && IsAlpha(s[e])) ++e;
    // A known operator where a value belongs (Y = .NE. 2) is left to the plain message.
    if (e > where + 1 && e < s.size() && s[e] == '.' &&
        !grammar::DottedOperatorFollows(std::string_view(s).substr(where + 1))) {
      at = where;
      return fmt::format("unknown operator '{}'", s.substr(where, e + 1 - where));
    }
  }
  // -'ONE'*Y: text in apostrophes stands only on TITLE, LABEL and FORTRAN cards.
  if (which == "argument" || which == "expression" || which == "subscript") {
    size_t q = where < s.size() && (c == '-' || c == '+') ? SkipBlanks(s, where + 1) : where;
    if (q < s.size() && s[q] == '\'') {
      at = q;
      return "a quoted string is not a value";
    }
  }
  const bool end_expected = which == "end of statement";
  if (end_expected && c == ',') {
    size_t next = SkipBlanks(s, where + 1);
    at = next;
    if (IsListCard(card)) return "expected name";
    if (card == "FUNCTION" || card == "TABLE" || card == "AFGEN" || card == "NLFGEN")
      return "expected number";
    if (IsDataCard(s) || card == "TIMER") return "expected NAME=value after ','";
    at = where;
    return "";
  }
  const bool op = c == '*' || c == '/' || c == '+' || c == '-';
  if (end_expected && op && IsValueCard(card) && card != "FINISH") {
    at = where;
    return fmt::format("{} takes a number, not an expression", card);
  }
  if (end_expected && op && IsListCard(card)) {
    at = where;
    return fmt::format("{} takes names, not expressions", card);
  }
  // "2.5*2.0" or "99999999999999999999*1.0" in a list: a repeat count that is no count.
  if (which == "')'" && c == '*' && IsDataCard(s)) {
    if (size_t n = NumberBefore(s, where); n != std::string::npos) {
      at = n;
      const std::string count = s.substr(n, where - n);
      if (count.find('.') != std::string::npos)
        return fmt::format("a repeat count n*v is a whole number, not {}", count);
      return fmt::format("the repeat count {} is too large", count);
    }
  }
  if (card == "FINISH" && which == "')'" && c == ',') {
    at = where;
    return "FINISH takes one value for each variable";
  }
  if (card == "FINISH" && c == '(') {
    at = where;
    return "FINISH names a variable, not an array element";
  }
  if (which == "name" && card == "METHOD") {
    at = where;
    return "METHOD needs the name of a method: RKS, RKSDP, MILNE, STIFF, RKSFX, RECT, TRAPZ, "
           "SIMP or ADAMS";
  }
  return "";
}

void ReportExpectation(const deck::LogicalStatement& st, const grammar::ParseState& state,
                       DiagnosticSink& diag) {
  if (std::string header = HeaderWithoutLabel(st.text); !header.empty()) {
    diag.Error(st.At(SkipBlanks(st.text, 0)), std::move(header));
    return;
  }
  size_t where = state.Offset(state.where);
  // A "..." that continues a statement onto a card that begins a statement of its own.
  for (size_t b = 1; b < st.text.size() && b <= SkipBlanks(st.text, where); ++b) {
    if (st.locs[b].line == st.locs[0].line || st.text[b - 1] != ' ') continue;
    std::string next = FirstWord(st.text.substr(b));
    const auto& keywords = KeywordNames();
    if (std::find(keywords.begin(), keywords.end(), next) == keywords.end()) break;
    diag.Error(st.At(b - 1), fmt::format("the statement is continued ('...') onto the {} card "
                                         "after it",
                                         next));
    return;
  }
  {
    size_t at = SkipBlanks(st.text, where);
    if (std::string better = Refine(st.text, at, state.which, at); !better.empty()) {
      Diagnostic& d = diag.Error(st.At(at), better);
      if (better.rfind("unknown operator", 0) == 0) {
        std::string op = better.substr(better.find('\'') + 1);
        op.pop_back();
        std::string closest = ClosestName(
            op, {".GT.", ".GE.", ".LT.", ".LE.", ".EQ.", ".NE.", ".AND.", ".OR.", ".NOT."});
        if (!closest.empty())
          DiagnosticSink::AddNote(d, st.At(at), fmt::format("did you mean '{}'?", closest));
      }
      return;
    }
  }
  std::string message = "expected " + state.which;
  if (state.which == "')'" && InArgumentList(st.text, where)) message = "expected ',' or ')'";
  // "expected '=' after 'FINTIM'" says which item is incomplete.
  if (state.which == "'='" || state.which == "'TO'") {
    std::string word = WordBefore(st.text, where);
    if (!word.empty()) message += fmt::format(" after '{}'", word);
  }
  diag.Error(st.At(SkipBlanks(st.text, where)), std::move(message));
}

/// The first word is neither an assignment target nor a keyword.
void ReportUnknownStatement(const deck::LogicalStatement& st, DiagnosticSink& diag) {
  size_t i = SkipBlanks(st.text, 0);
  // "2.0 = TIME": a number where the name of the variable belongs, not a statement number.
  if (i < st.text.size() && (IsDigit(st.text[i]) || st.text[i] == '.')) {
    size_t j = i;
    while (j < st.text.size() && (IsDigit(st.text[j]) || st.text[j] == '.')) ++j;
    size_t k = SkipBlanks(st.text, j);
    if (k < st.text.size() && st.text[k] == '=') {
      diag.Error(st.At(i), "the left side of '=' must be the name of a variable, not a number");
      return;
    }
  }
  if (i < st.text.size() && IsDigit(st.text[i])) {  // statement number
    while (i < st.text.size() && IsDigit(st.text[i])) ++i;
    i = SkipBlanks(st.text, i);
  }
  size_t j = i;
  while (j < st.text.size() && IsAlnum(st.text[j])) ++j;
  if (i == j || !IsAlpha(st.text[i])) {
    diag.Error(st.At(i), "expected statement");
    return;
  }
  std::string word = st.text.substr(i, j - i);
  Diagnostic& d = diag.Error(st.At(i), fmt::format("unknown statement '{}'", word));
  std::string closest = ClosestName(word, KeywordNames());
  if (!closest.empty())
    DiagnosticSink::AddNote(d, st.At(i), fmt::format("did you mean '{}'?", closest));
}

// The grammar is recursive descent: each '(' and each '**' or '.NOT.' it
// nests adds stack frames. A bound keeps hostile decks from exhausting the
// stack; no real deck comes near it.
constexpr int kMaxNesting = 100;

int NestingDepth(const std::string& s) {
  int depth = 0, max_depth = 0, chained = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '(') max_depth = std::max(max_depth, ++depth);
    if (c == ')') --depth;
    if ((c == '*' && s.compare(i, 2, "**") == 0) || (c == '.' && s.compare(i, 5, ".NOT.") == 0))
      ++chained;
  }
  return max_depth + chained;
}

/// TITLE and LABEL carry free text, not numbers.
bool IsTextStatement(const std::string& s) {
  size_t b = SkipBlanks(s, 0);
  auto starts = [&](std::string_view w) {
    return s.compare(b, w.size(), w) == 0 &&
           (b + w.size() == s.size() || !IsAlnum(s[b + w.size()]));
  };
  return starts("TITLE") || starts("LABEL");
}

// A literal a double cannot hold would run as infinity (or zero) without a word:
// the grammar keeps its value, this scan says so at the literal. Names are
// skipped whole (X1E400 is a name), apostrophe strings too.
void CheckNumberRanges(const deck::LogicalStatement& st, DiagnosticSink& diag) {
  if (IsTextStatement(st.text)) return;
  const std::string& s = st.text;
  for (size_t i = 0; i < s.size();) {
    if (s[i] == '\'') {
      size_t close = s.find('\'', i + 1);
      i = close == std::string::npos ? s.size() : close + 1;
    } else if (IsAlpha(s[i])) {
      while (i < s.size() && IsAlnum(s[i])) ++i;
    } else if (!grammar::CanStartNumber(s[i])) {
      ++i;  // a blank or an operator: no call for each
    } else if (grammar::ScannedNumber n = grammar::ScanNumber(std::string_view(s).substr(i));
               n.length > 0) {
      std::string text = st.original().size() == s.size() ? st.original().substr(i, n.length)
                                                          : s.substr(i, n.length);
      if (n.overflow)
        diag.Error(st.At(i), fmt::format("number out of range: {} is larger than the largest "
                                         "double, about 1.8E308",
                                         text));
      else if (n.underflow)
        diag.Warning(st.At(i), fmt::format("number {} is smaller than the smallest double, about "
                                           "4.9E-324, and reads as 0",
                                           text));
      i += n.length;
    } else {
      ++i;
    }
  }
}

}  // namespace

std::optional<ast::Statement> ParseStatement(const deck::LogicalStatement& st,
                                             DiagnosticSink& diag) {
  namespace x3 = boost::spirit::x3;
  // The card reader blanks non-ASCII bytes; a statement built elsewhere gets the same rule.
  // TITLE and LABEL text may be UTF-8 (the card reader has checked it).
  const bool text_statement = IsTextStatement(st.text);
  for (size_t i = 0; i < st.text.size() && !text_statement; ++i) {
    if (static_cast<unsigned char>(st.text[i]) >= 0x80) {
      diag.Error(st.At(i), "invalid byte in statement: CSMP decks are ASCII text");
      return std::nullopt;
    }
  }
  if (NestingDepth(st.text) > kMaxNesting) {
    diag.Error(st.loc(), fmt::format("statement nested too deeply (more than {} levels of "
                                     "parentheses, '**' and '.NOT.')",
                                     kMaxNesting));
    return std::nullopt;
  }
  CheckNumberRanges(st, diag);
  grammar::ParseState state;
  state.begin = st.text.begin();
  state.locs = &st.locs;
  state.raw = st.original().size() == st.text.size() ? &st.original() : nullptr;

  ast::Statement out;
  grammar::iterator_type first = st.text.begin();
  const grammar::iterator_type last = st.text.end();
  bool ok =
      x3::phrase_parse(first, last, x3::with<grammar::parse_state_tag>(state)[grammar::statement()],
                       grammar::skipper, out);
  if (ok && first == last) {
    // A FORTRAN statement's text is the end of the statement: give it its positions.
    if (auto* f = boost::get<ast::FortranStatement>(&out.body.get())) {
      size_t begin = st.text.size() - std::min(f->text.size(), st.text.size());
      for (size_t i = begin; i <= st.text.size(); ++i) f->text_locs.push_back(st.At(i));
      f->raw = st.original().size() == st.text.size() ? st.original().substr(begin) : f->text;
    }
    return out;
  }
  if (state.failed)
    ReportExpectation(st, state, diag);
  else
    ReportUnknownStatement(st, diag);
  return std::nullopt;
}

namespace {

bool IsWord(const std::string& text, std::string_view word) {
  size_t b = text.find_first_not_of(' ');
  size_t e = text.find_last_not_of(' ');
  return b != std::string::npos && std::string_view(text).substr(b, e - b + 1) == word;
}

/// S/360 CSMP's DATA ... ENDDATA: the cards between are not CSMP statements
/// (sema reports the DATA card); the index of the ENDDATA that closes the DATA
/// card at i, or i when none does.
size_t EndOfData(const std::vector<deck::LogicalStatement>& statements, size_t i) {
  if (!IsWord(statements[i].text, "DATA")) return i;
  for (size_t j = i + 1; j < statements.size(); ++j)
    if (IsWord(statements[j].text, "ENDDATA")) return j - 1;
  return i;
}

}  // namespace

ast::Deck ParseDeck(const deck::CardDeck& cards, DiagnosticSink& diag) {
  ast::Deck deck;
  deck.file = cards.file;
  deck.statements.reserve(cards.statements.size());
  for (size_t i = 0; i < cards.statements.size(); ++i) {
    const deck::LogicalStatement& st = cards.statements[i];
    size_t skip_to = EndOfData(cards.statements, i);
    // A statement with invalid bytes has its error already; a syntax error
    // caused by the blanked bytes would only repeat it.
    std::optional<ast::Statement> statement;
    if (st.damaged) {
      DiagnosticSink scratch;
      statement = ParseStatement(st, scratch);
    } else {
      statement = ParseStatement(st, diag);
    }
    if (statement) {
      deck.statements.push_back(std::move(*statement));
    } else {
      ++deck.unparsed;
      AddDefinedNames(st.text, deck.unparsed_names);
      AddDataCardNames(st.text, deck.unparsed_names);
      // A MACRO or PROCEDURE card still opens its block, so that its body and its ENDMAC
      // or ENDPRO are not errors too: a header without a name stands in for it.
      // So does a segment or block card with text after it ("INITIAL NOW"): the card is
      // read as the keyword, and the structure it gives holds.
      std::string w = FirstWord(st.text);
      ast::Statement stand_in;
      stand_in.loc = st.At(SkipBlanks(st.text, 0));
      if (w == "MACRO" || w == "PROCEDURE") {
        ast::HeaderStatement h;
        h.keyword = w == "MACRO" ? ast::Keyword::kMacro : ast::Keyword::kProcedure;
        h.loc = stand_in.loc;
        stand_in.body = h;
        deck.statements.push_back(std::move(stand_in));
      } else if (std::optional<ast::Keyword> k = BlockKeyword(w); k && !Assigns(st.text)) {
        ast::BareStatement b;
        b.keyword = *k;
        b.loc = stand_in.loc;
        stand_in.body = b;
        deck.statements.push_back(std::move(stand_in));
      }
    }
    i = skip_to;
  }
  for (const deck::FortranCard& card : cards.fortran) deck.fortran.push_back({card.text, card.loc});
  return deck;
}

ast::Deck ParseText(SourceSet& sources, std::string path, std::string_view text,
                    DiagnosticSink& diag) {
  uint32_t file = sources.Add(SourceFile(std::move(path), text));
  deck::CardDeck cards = deck::ReadCards(sources, file, diag);
  return ParseDeck(cards, diag);
}

}  // namespace csmp::parse
