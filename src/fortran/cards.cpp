// Card joining: FortranCards -> Statements with label, raw text and the
// blank-free upper-case text the parser reads (see cards.hpp).
#include "fortran/cards.hpp"

#include <cctype>
#include <string_view>

namespace csmp::fortran {

namespace {

SourceLoc Column(const deck::FortranCard& card, size_t index0) {
  SourceLoc loc = card.loc;
  loc.column = static_cast<uint32_t>(index0 + 1);
  return loc;
}

bool IsBlank(const std::string& s) {
  for (char c : s)
    if (c != ' ') return false;
  return true;
}

// Columns 1-5: blanks and digits; returns false (and reports) otherwise.
bool ReadLabel(const deck::FortranCard& card, Statement& st, DiagnosticSink& diag) {
  int label = 0;
  bool any = false;
  for (size_t i = 0; i < 5 && i < card.text.size(); ++i) {
    char c = card.text[i];
    if (c == ' ') continue;
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      auto& d = diag.Error(Column(card, i),
                           "columns 1-5 of a FORTRAN card hold the statement "
                           "number; found '" +
                               std::string(1, c) + "'");
      DiagnosticSink::AddNote(d, Column(card, 6), "FORTRAN statements start in column 7");
      return false;
    }
    if (!any) st.label_loc = Column(card, i);
    any = true;
    label = label * 10 + (c - '0');
  }
  st.label = label;
  if (any && label == 0) {
    diag.Error(st.label_loc, "statement number 0 is not allowed");
    return false;
  }
  return true;
}

// "CONTINUE" from column 1, nothing after it: a CSMP card placed after STOP by mistake.
bool IsContinueCard(const std::string& t) {
  constexpr std::string_view kWord = "CONTINUE";
  if (t.size() < kWord.size()) return false;
  for (size_t i = 0; i < kWord.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(t[i])) != kWord[i]) return false;
  return IsBlank(t.substr(kWord.size()));
}

void AppendText(const deck::FortranCard& card, Statement& st) {
  for (size_t i = 6; i < card.text.size() && i < 72; ++i) {
    st.raw.push_back(card.text[i]);
    st.raw_locs.push_back(Column(card, i));
  }
}

// Removes blanks outside '...' and upper-cases outside them.
void Squeeze(Statement& st) {
  bool quoted = false;
  for (size_t i = 0; i < st.raw.size(); ++i) {
    char c = st.raw[i];
    if (c == '\'') quoted = !quoted;
    if (!quoted && c == ' ') continue;
    st.text.push_back(quoted ? c : static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    st.text_raw.push_back(i);
  }
  st.text_raw.push_back(st.raw.size());
}

}  // namespace

std::vector<Statement> JoinCards(std::span<const deck::FortranCard> cards, DiagnosticSink& diag) {
  std::vector<Statement> out;
  bool open = false;  // the last statement may still be continued
  for (const auto& card : cards) {
    const std::string& t = card.text;
    if (IsContinueCard(t)) {
      diag.Warning(Column(card, 0),
                   "after STOP, a card with C in column 1 is a FORTRAN comment: this CONTINUE "
                   "is ignored (CSMP's CONTINUE card goes before STOP; FORTRAN's CONTINUE "
                   "statement starts in column 7)");
      continue;
    }
    if (t.empty() || t[0] == 'C' || t[0] == 'c' || t[0] == '*' || IsBlank(t)) continue;
    bool label_ok = true;
    for (size_t i = 0; i < 5 && i < t.size(); ++i)
      label_ok = label_ok && (t[i] == ' ' || std::isdigit(static_cast<unsigned char>(t[i])));
    bool continuation = label_ok && t.size() > 5 && t[5] != ' ' && t[5] != '0';
    if (continuation) {
      if (!open) {
        diag.Error(Column(card, 5), "continuation card (column 6) with no statement to continue");
        continue;
      }
      if (!IsBlank(t.substr(0, 5)))
        diag.Error(Column(card, 0), "a continuation card has blank columns 1-5");
      out.back().raw_locs.pop_back();
      AppendText(card, out.back());
      out.back().raw_locs.push_back(Column(card, t.size() < 72 ? t.size() : 72));
      continue;
    }
    Statement st;
    open = ReadLabel(card, st, diag);
    if (!open) continue;
    AppendText(card, st);
    st.raw_locs.push_back(Column(card, t.size() < 72 ? t.size() : 72));
    out.push_back(std::move(st));
  }
  for (auto& st : out) Squeeze(st);
  return out;
}

}  // namespace csmp::fortran
