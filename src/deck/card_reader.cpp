// Card reader: SourceFile cards -> LogicalStatements (see card_reader.hpp).
#include "deck/card_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace csmp::deck {

namespace {

bool IsBlank(std::string_view s) {
  for (char c : s)
    if (c != ' ') return false;
  return true;
}

std::string_view FirstWord(std::string_view s) {
  size_t i = 0;
  while (i < s.size() && s[i] == ' ') ++i;
  size_t j = i;
  while (j < s.size() && std::isalnum(static_cast<unsigned char>(s[j]))) ++j;
  return s.substr(i, j - i);
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

/// ASCII upper case, as std::toupper in the "C" locale, without the call.
char UpperAscii(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }

/// True if the first word of s is `word` (upper case), in any case: no string is made,
/// and the scan stops at the first character that differs (it runs several times a card).
bool FirstWordIs(std::string_view s, std::string_view word) {
  size_t i = 0;
  while (i < s.size() && s[i] == ' ') ++i;
  if (s.size() - i < word.size()) return false;
  for (size_t k = 0; k < word.size(); ++k)
    if (UpperAscii(s[i + k]) != word[k]) return false;
  const size_t end = i + word.size();
  return end == s.size() || !std::isalnum(static_cast<unsigned char>(s[end]));
}

// Keywords whose statements are lists of NAME=value items: after ';' an item
// without a keyword of its own continues the same statement kind (FST's
// "TIMER STTIME = 58.; FINTIM = 300.").
bool IsListKeyword(const std::string& w) {
  static const char* const kList[] = {"PARAM", "PARAMETER", "CONST",  "CONSTANT", "INCON",
                                      "TIMER", "RELERR",    "ABSERR", "FINISH"};
  for (const char* k : kList)
    if (w == k) return true;
  return false;
}

/// True if s is valid UTF-8 holding at least one non-ASCII character.
bool IsUtf8(std::string_view s) {
  bool wide = false;
  for (size_t i = 0; i < s.size();) {
    auto u = static_cast<unsigned char>(s[i]);
    size_t n = u < 0x80 ? 1 : (u >> 5) == 6 ? 2 : (u >> 4) == 14 ? 3 : (u >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size() || (n == 2 && u < 0xC2)) return false;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return false;
    wide = wide || n > 1;
    i += n;
  }
  return wide;
}

/// The byte offset of 1-based column `col` (past the end: the size). Columns are
/// characters in UTF-8 text, bytes otherwise.
size_t ByteOfColumn(std::string_view s, size_t col, bool utf8) {
  if (!utf8) return std::min(s.size(), col - 1);
  size_t chars = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) >> 6) == 2) continue;  // a continuation byte
    if (++chars == col) return i;
  }
  return s.size();
}

std::string_view Trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

/// Columns 73-80 as a sequence field holds them: blank, or one word of letters and
/// digits ("DECK0010"). Anything else is most likely a statement that ran long.
bool IsSequenceField(std::string_view s) {
  for (char c : Trimmed(s))
    if (!std::isalnum(static_cast<unsigned char>(c))) return false;
  return true;
}

class Reader {
 public:
  Reader(const SourceSet& sources, uint32_t file, DiagnosticSink& diag, const ReaderOptions& opt)
      : file_(sources.Get(file)), file_id_(file), diag_(diag), opt_(opt) {}

  CardDeck Run();

 private:
  // Card image columns [1, last_column], non-ASCII bytes reported and blanked; the
  // reference is to a buffer the next call reuses.
  const std::string& Columns(uint32_t line);
  void Append(std::string_view part, uint32_t line, uint32_t first_col);
  void Flush();
  void SplitAndEmit(LogicalStatement st);

  const SourceFile& file_;
  uint32_t file_id_;
  DiagnosticSink& diag_;
  const ReaderOptions& opt_;
  CardDeck deck_;
  LogicalStatement pending_;
  bool in_fortran_ = false;
  SourceLoc continuation_;     ///< the last "..." mark read
  bool card_damaged_ = false;  ///< the card just read by Columns() had invalid bytes
  std::string card_;           ///< the card Columns() returned
};

const std::string& Reader::Columns(uint32_t line) {
  card_damaged_ = false;
  std::string& card = card_;
  card.assign(file_.Line(line));
  // TITLE and LABEL text may be UTF-8 (a name with an accent): it is printed as
  // written, and its columns are characters, not bytes.
  const bool free_text = (FirstWordIs(card, "TITLE") || FirstWordIs(card, "LABEL")) && IsUtf8(card);
  const size_t last =
      opt_.last_column == 0 ? 0 : ByteOfColumn(card, opt_.last_column + 1, free_text);
  if (opt_.last_column > 0 && card.size() > last) {
    // Columns 73-80 are the sequence field. Text past column 80 is no part of a
    // card at all: say so, since it is most likely a statement that ran long.
    const size_t col81 = ByteOfColumn(card, 81, free_text);
    if (card.size() > col81 && !IsBlank(std::string_view(card).substr(col81)))
      diag_.Warning({file_id_, line, 81},
                    fmt::format("text beyond column 80 is ignored (CSMP reads columns 1-{})",
                                opt_.last_column));
    std::string_view sequence = std::string_view(card).substr(last, col81 - std::min(col81, last));
    if (!IsSequenceField(sequence))
      diag_.Warning({file_id_, line, opt_.last_column + 1},
                    fmt::format("columns {}-80 hold '{}', which is ignored: CSMP reads a "
                                "statement from columns 1-{} only (73-80 are the sequence "
                                "field); continue a long statement with '...'",
                                opt_.last_column + 1, Trimmed(sequence), opt_.last_column));
    card.resize(last);
  }
  // One error per run of bad bytes: a UTF-8 character is two to four bytes, and
  // one report (at its first byte) is enough.
  bool in_run = false;
  for (size_t i = 0; i < card.size(); ++i) {
    auto u = static_cast<unsigned char>(card[i]);
    // DEL and control bytes too; tabs are already expanded
    bool bad = (u >= 0x7f && !(free_text && u >= 0x80)) || u < 0x20;
    if (bad && !in_run)
      diag_.Error({file_id_, line, static_cast<uint32_t>(i + 1)},
                  fmt::format("invalid byte 0x{:02X} in card: CSMP decks are ASCII text", u));
    if (bad) {
      card[i] = ' ';
      card_damaged_ = true;
    }
    in_run = bad;
  }
  return card;
}

void Reader::Append(std::string_view part, uint32_t line, uint32_t first_col) {
  pending_.damaged = pending_.damaged || card_damaged_;
  if (!pending_.text.empty()) {  // the blank that joins the cards stands for the "..."
    pending_.text.push_back(' ');
    pending_.locs.push_back(continuation_.valid() ? continuation_ : pending_.locs.back());
  }
  pending_.text.append(part);
  pending_.locs.AppendColumns({file_id_, line, first_col}, part.size());
}

void Reader::Flush() {
  if (pending_.text.empty()) return;
  // Upper-case outside apostrophe strings; the original kept only if that changes it.
  bool quoted = false, lower = false;
  for (char c : pending_.text) {
    if (c == '\'') quoted = !quoted;
    lower = lower || (!quoted && c >= 'a' && c <= 'z');
  }
  if (lower) {
    pending_.raw = pending_.text;
    quoted = false;
    for (char& c : pending_.text) {
      if (c == '\'') quoted = !quoted;
      if (!quoted) c = UpperAscii(c);
    }
  }
  SourceLoc end = pending_.locs.back();
  end.column += 1;
  pending_.locs.push_back(end);
  SplitAndEmit(std::move(pending_));
  pending_ = LogicalStatement{};
}

void Reader::SplitAndEmit(LogicalStatement st) {
  // TITLE and LABEL carry free text, which may hold ';'.
  const bool splittable = !FirstWordIs(st.text, "TITLE") && !FirstWordIs(st.text, "LABEL");
  if ((!splittable || st.text.find(';') == std::string::npos) && st.text.front() != ' ' &&
      st.text.back() != ' ') {
    // One statement with no blanks to trim (the common case): its end position is
    // the one Flush added, so it is emitted as it is, without a copy.
    deck_.statements.push_back(std::move(st));
    return;
  }
  std::string first = Upper(FirstWord(st.text));
  std::vector<std::pair<size_t, size_t>> pieces;  // [begin, end) offsets
  size_t begin = 0;
  bool quoted = false;
  for (size_t i = 0; i < st.text.size() && splittable; ++i) {
    if (st.text[i] == '\'') quoted = !quoted;
    if (st.text[i] == ';' && !quoted) {
      pieces.emplace_back(begin, i);
      begin = i + 1;
    }
  }
  pieces.emplace_back(begin, st.text.size());

  for (size_t p = 0; p < pieces.size(); ++p) {
    auto [b, e] = pieces[p];
    while (b < e && st.text[b] == ' ') ++b;
    while (e > b && st.text[e - 1] == ' ') --e;
    if (b == e) continue;
    LogicalStatement piece;
    piece.damaged = st.damaged;
    std::string_view body = std::string_view(st.text).substr(b, e - b);
    if (p > 0 && IsListKeyword(first) && Upper(FirstWord(body)) != first) {
      // "NAME = value" after ';' continues the first piece's statement kind.
      size_t w = FirstWord(body).size();
      size_t k = w;
      while (k < body.size() && body[k] == ' ') ++k;
      if (w > 0 && k < body.size() && body[k] == '=') {
        std::string prefix = first + " ";
        piece.text = prefix;
        if (!st.raw.empty()) piece.raw = prefix;
        for (size_t j = 0; j < prefix.size(); ++j) piece.locs.push_back(st.locs[b]);
      }
    }
    piece.text.append(st.text, b, e - b);
    if (!st.raw.empty()) piece.raw.append(st.raw, b, e - b);
    piece.locs.Append(st.locs, b, e);
    SourceLoc end = st.locs[e > 0 ? e - 1 : 0];
    end.column += 1;
    piece.locs.push_back(end);
    deck_.statements.push_back(std::move(piece));
  }
}

CardDeck Reader::Run() {
  deck_.file = file_id_;
  for (uint32_t line = 1; line <= file_.line_count(); ++line) {
    // A comment card is skipped before it is checked: a comment may hold any text
    // (a name with an accent, a long line). After STOP, '*' is a FORTRAN card.
    if (!in_fortran_ && file_.Line(line).substr(0, 1) == "*") continue;
    const std::string& card = Columns(line);
    if (in_fortran_) {
      if (FirstWordIs(card, "ENDJOB")) {
        in_fortran_ = false;
        Append(card.substr(card.find_first_not_of(' ')), line,
               static_cast<uint32_t>(card.find_first_not_of(' ') + 1));
        Flush();
        continue;
      }
      deck_.fortran.push_back({card, {file_id_, line, 1}});
      continue;
    }
    if (IsBlank(card)) continue;  // blank card
    size_t first = card.find_first_not_of(' ');
    size_t last = card.find_last_not_of(' ') + 1;
    std::string_view text = std::string_view(card).substr(first, last - first);
    bool continued = text.size() >= 3 && text.substr(text.size() - 3) == "...";
    if (continued) {
      text.remove_suffix(3);
      while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    }
    Append(text, line, static_cast<uint32_t>(first + 1));  // joined at the mark before it
    if (continued) continuation_ = {file_id_, line, static_cast<uint32_t>(last - 2)};
    if (!continued) {
      Flush();
      if (pending_.text.empty() && !deck_.statements.empty() &&
          FirstWordIs(deck_.statements.back().text, "STOP") &&
          FirstWord(deck_.statements.back().text).size() == deck_.statements.back().text.size())
        in_fortran_ = true;
    }
  }
  if (!pending_.text.empty()) {
    // A continuation mark on the last card: keep the statement, but say so.
    diag_.Warning(continuation_, "deck ends inside a continued statement ('...')");
    Flush();
  }
  return std::move(deck_);
}

}  // namespace

CardDeck ReadCards(const SourceSet& sources, uint32_t file, DiagnosticSink& diag,
                   const ReaderOptions& options) {
  return Reader(sources, file, diag, options).Run();
}

}  // namespace csmp::deck
