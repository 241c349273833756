// WRITE, FORMAT, RETURN and DIMENSION in procedural code: takes the FORTRAN text
// the grammar keeps and gives ProcStatements (kWriteBegin, one kWriteItem per
// value with implied DOs as kDo/kDoEnd around their items, kWrite; RETURN as a
// jump to the block's end) and Model::formats. A FORMAT is read by src/fortran's
// FORMAT parser, so it means the same here and in the subprograms after STOP
// (docs/semantics.md, "WRITE and FORMAT").
#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "sema/fortran_text.hpp"
#include "sema/procedural.hpp"

namespace csmp::sema::detail {

namespace {

using Kind = ProcStatement::Kind;

/// The one unit the model may write: the printed listing.
constexpr const char* kListingUnit = "6";

/// Offset of the first '=' at parenthesis level 0 in [begin, end), or npos.
size_t TopEquals(const std::string& s, size_t begin, size_t end) {
  int depth = 0;
  for (size_t i = begin; i < end; ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')') --depth;
    if (s[i] == '=' && depth == 0) return i;
  }
  return std::string::npos;
}

/// [begin, end) without the blanks around it.
std::pair<size_t, size_t> Trim(const std::string& s, size_t begin, size_t end) {
  while (begin < end && s[begin] == ' ') ++begin;
  while (end > begin && s[end - 1] == ' ') --end;
  return {begin, end};
}

bool IsName(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
}

/// Whether a FORMAT has an I, F or E edit (else it cannot take a value).
bool HasDataEdit(const std::vector<fortran::FormatItem>& items) {
  using FK = fortran::FormatItem::Kind;
  return std::any_of(items.begin(), items.end(), [](const fortran::FormatItem& it) {
    return it.kind == FK::kInt || it.kind == FK::kFixed || it.kind == FK::kExp ||
           (it.kind == FK::kGroup && HasDataEdit(it.group));
  });
}

}  // namespace

void ProceduralBuilder::Write(const ast::FortranStatement& f, SourceLoc loc) {
  Text t{f.text, f.text_locs, f.loc};
  Reader r(ctx_, t);
  // WRITE(6,10 Y: the ')' is missing after the FORMAT number, not at the end of the card.
  if (size_t open = t.Skip(0);
      open < t.s.size() && t.s[open] == '(' && Matching(t.s, open) == std::string::npos) {
    if (size_t comma = t.s.find(',', open); comma != std::string::npos) {
      size_t digits = t.Skip(comma + 1), i = digits;
      while (i < t.s.size() && std::isdigit(static_cast<unsigned char>(t.s[i]))) ++i;
      if (i > digits) {
        ctx_.diag.Error(t.At(t.Skip(i)), "expected ')' after the FORMAT statement number");
        return;
      }
    }
  }
  auto parens = LeadingParens(t, ctx_.diag, "expected '(' after WRITE: WRITE(6, n) list");
  if (!parens) return;
  auto [open, close] = *parens;
  std::vector<size_t> commas = TopCommas(t.s, open + 1, close);
  if (commas.size() != 1) {
    ctx_.diag.Error(t.At(open + 1),
                    "expected WRITE(6, n): the unit 6 and the number of a "
                    "FORMAT statement");
    return;
  }
  auto [ub, ue] = Trim(t.s, open + 1, commas[0]);
  std::string unit = t.s.substr(ub, ue - ub);
  if (unit != kListingUnit) {
    ctx_.diag.Error(t.At(ub), unit.empty()
                                  ? std::string("expected the unit number 6 (the printed listing)")
                                  : fmt::format("WRITE to unit {}: the model can write only unit "
                                                "6, the printed listing",
                                                unit));
    return;
  }
  size_t i = t.Skip(commas[0] + 1);
  if (i < close && t.s[i] == '*') {
    ctx_.diag.Error(t.At(i),
                    "list-directed WRITE (*) is not supported: give the number of a "
                    "FORMAT statement");
    return;
  }
  int label;
  SourceLoc lloc;
  if (!r.Label(i, label, lloc)) return;
  i = t.Skip(i);
  if (i != close) {
    ctx_.diag.Error(t.At(i), "expected ')' after the FORMAT statement number");
    return;
  }
  Emit({Kind::kWriteBegin, kNoSymbol, {}, {}, {}, -1, loc});
  const size_t before = Unit().block.statements.size();
  size_t items = t.Skip(close + 1);
  // After an error in the list the WRITE is left out (its FORMAT needs no check).
  if (items < t.s.size() && !WriteItems(f, items, t.s.size())) return;
  const auto& sts = Unit().block.statements;
  size_t values = static_cast<size_t>(
      std::count_if(sts.begin() + static_cast<long>(before), sts.end(),
                    [](const ProcStatement& s) { return s.kind == Kind::kWriteItem; }));
  ProcStatement w;
  w.kind = Kind::kWrite;
  w.loc = loc;
  size_t at = Emit(std::move(w));
  format_refs_.push_back({at, values, label, lloc});
}

bool ProceduralBuilder::WriteItems(const ast::FortranStatement& f, size_t begin, size_t end) {
  Text t{f.text, f.text_locs, f.loc};
  Reader r(ctx_, t);
  std::vector<size_t> commas = TopCommas(t.s, begin, end);
  commas.push_back(end);
  bool ok = true;
  for (size_t c : commas) {
    auto [b, e] = Trim(t.s, begin, c);
    begin = c + 1;
    if (b == e) {
      ctx_.diag.Error(t.At(b),
                      "expected a WRITE list item (a name, an array element, a "
                      "constant or an implied DO)");
      ok = false;
      continue;
    }
    if (t.s[b] == '(' && Matching(t.s, b) == e - 1 &&
        TopEquals(t.s, b + 1, e - 1) != std::string::npos) {
      ImpliedDo(f, b, e - 1);
      continue;
    }
    SourceLoc iloc = t.At(b);
    std::string piece = t.s.substr(b, e - b);
    std::vector<Use> uses;
    std::vector<Expr> values;
    if (const ArrayInfo* a = IsName(piece) ? ctx_.FindArray(piece) : nullptr) {
      // A whole array: its elements in order, as FORTRAN writes an array name.
      for (int32_t k = 0; k < a->size; ++k) {
        Expr v;
        v.kind = ExprKind::kSymbol;
        v.symbol = a->base + k;
        v.integer = ctx_.model.symbols[v.symbol].fixed;
        v.loc = iloc;
        uses.push_back({v.symbol, iloc});
        values.push_back(std::move(v));
      }
    } else if (std::optional<Expr> v = r.Expression(b, e, uses)) {
      values.push_back(std::move(*v));
    } else {
      ok = false;
    }
    Note(kNoSymbol, iloc, iloc, uses);
    for (Expr& v : values) {
      ProcStatement ps;
      ps.kind = Kind::kWriteItem;
      ps.value = std::move(v);
      ps.loc = iloc;
      Emit(std::move(ps));
    }
  }
  return ok;
}

// (items, I = m1, m2 [, m3]): a DO around the items, with a DO statement's rules.
void ProceduralBuilder::ImpliedDo(const ast::FortranStatement& f, size_t open, size_t close) {
  Text t{f.text, f.text_locs, f.loc};
  Reader r(ctx_, t);
  std::vector<size_t> cuts{open};  // part p lies between cuts[p] and cuts[p + 1]
  for (size_t c : TopCommas(t.s, open + 1, close)) cuts.push_back(c);
  cuts.push_back(close);
  const size_t parts = cuts.size() - 1;
  size_t p = 1;  // the part "I = m1"
  while (p < parts && TopEquals(t.s, cuts[p] + 1, cuts[p + 1]) == std::string::npos) ++p;
  if (p >= parts || parts - p < 2 || parts - p > 3) {
    ctx_.diag.Error(t.At(open), "expected an implied DO: (items, I = m1, m2 [, m3])");
    return;
  }
  const size_t eq = TopEquals(t.s, cuts[p] + 1, cuts[p + 1]);
  auto [nb, ne] = Trim(t.s, cuts[p] + 1, eq);
  std::string name = t.s.substr(nb, ne - nb);
  SourceLoc vloc = t.At(nb);
  if (!IsName(name)) {
    ctx_.diag.Error(vloc, "expected the implied DO's variable before '='");
    return;
  }
  std::vector<Use> uses;
  std::vector<Expr> bounds;
  bool ok = true;
  for (size_t q = p; q < parts; ++q) {
    size_t begin = q == p ? eq + 1 : cuts[q] + 1;
    std::optional<Expr> e = r.Expression(begin, cuts[q + 1], uses);
    if (e && !e->integer) {
      ctx_.diag.Error(t.At(t.Skip(begin)),
                      "an implied DO parameter must be INTEGER (a FIXED "
                      "name or an integer constant)");
      e.reset();
    }
    ok = ok && e.has_value();
    if (e) bounds.push_back(std::move(*e));
  }
  SymbolId var = ctx_.Intern(name);
  Note(var, vloc, vloc, uses);
  if (!ctx_.model.symbols[var].fixed) {
    ctx_.diag.Error(vloc,
                    fmt::format("the implied DO variable '{}' must be FIXED (INTEGER)", name));
    ok = false;
  }
  if (!ok) return;
  if (bounds.size() == 2) {
    Expr one;
    one.number = 1;
    one.integer = true;
    one.loc = vloc;
    bounds.push_back(std::move(one));
  }
  ProcStatement d;
  d.kind = Kind::kDo;
  d.target = var;
  d.args = std::move(bounds);
  d.jumps = {-1};
  d.loc = t.At(open);
  size_t at = Emit(std::move(d));
  WriteItems(f, open + 1, cuts[p]);
  size_t end = Emit({Kind::kDoEnd, kNoSymbol, {}, {}, {static_cast<int>(at)}, -1, t.At(open)});
  Unit().block.statements[at].jumps = {static_cast<int>(end)};
}

void ProceduralBuilder::FormatStatement(const ast::FortranStatement& f, SourceLoc loc, int label) {
  if (label == 0) {
    ctx_.diag.Error(loc, "a FORMAT statement needs a statement number (10 FORMAT(...))");
    unnumbered_format_ = true;
    return;
  }
  fortran::Format format;
  if (!fortran::ParseFormat(f.raw, f.text_locs, format, ctx_.diag)) {
    formats_[label] = -1;  // reported: its WRITEs need no second error
    return;
  }
  formats_[label] = static_cast<int32_t>(ctx_.model.formats.size());
  ctx_.model.formats.push_back(std::move(format));
}

void ProceduralBuilder::Return(const ast::FortranStatement& f, SourceLoc loc) {
  Text t{f.text, f.text_locs, f.loc};
  if (!Reader(ctx_, t).ExpectEnd(0)) return;
  returns_.push_back(Emit({Kind::kGoTo, kNoSymbol, {}, {}, {-1}, -1, loc}));
}

void ProceduralBuilder::Dimension(const ast::FortranStatement& f, SourceLoc loc) {
  auto [b, e] = Trim(f.text, 0, f.text.size());
  ctx_.diag.Error(loc, fmt::format("DIMENSION in the model: CSMP declares arrays on a STORAGE "
                                   "card (STORAGE {}); DIMENSION belongs to the FORTRAN "
                                   "subprograms after STOP",
                                   f.text.substr(b, e - b)));
}

/// A WRITE whose list is known before the run (no implied DO): each item's type against
/// the descriptor that edits it. With an implied DO the count is known only at run time.
void ProceduralBuilder::CheckEditTypes(size_t write, int label, const fortran::Format& format) {
  const auto& sts = Unit().block.statements;
  size_t begin = write;
  while (begin > 0 && sts[begin].kind != Kind::kWriteBegin) --begin;
  std::vector<fortran::IoValue> values;
  std::vector<const ProcStatement*> items;
  for (size_t i = begin + 1; i < write; ++i) {
    if (sts[i].kind != Kind::kWriteItem) return;
    values.push_back({0.0, sts[i].value.integer});
    items.push_back(&sts[i]);
  }
  const long k = fortran::FirstTypeMismatch(format, values);
  if (k < 0) return;
  const ProcStatement& item = *items[static_cast<size_t>(k)];
  const std::string what = item.value.kind == ExprKind::kSymbol
                               ? fmt::format("'{}'", ctx_.model.symbols[item.value.symbol].name)
                               : std::string("this value");
  ctx_.diag.Error(item.loc,
                  item.value.integer
                      ? fmt::format("FORMAT {} edits {}, an INTEGER (FIXED), with an F or E "
                                    "descriptor: they are for REAL values; use I",
                                    label, what)
                      : fmt::format("FORMAT {} edits {}, a REAL, with an I descriptor: it is for "
                                    "INTEGER (FIXED) values; use F or E",
                                    label, what));
}

void ProceduralBuilder::CloseIo() {
  auto& sts = Unit().block.statements;
  for (size_t r : returns_) sts[r].jumps = {static_cast<int>(sts.size())};
  for (const LabelRef& ref : format_refs_) {
    auto it = formats_.find(ref.label);
    if (it != formats_.end()) {
      if (it->second < 0) continue;
      sts[ref.statement].format = it->second;
      const fortran::Format& format = ctx_.model.formats[static_cast<size_t>(it->second)];
      if (ref.slot > 0 && !HasDataEdit(format.items))
        ctx_.diag.Error(ref.loc, fmt::format("FORMAT {} has no I, F or E edit for the values of "
                                             "this WRITE",
                                             ref.label));
      else if (ref.slot > 0)
        CheckEditTypes(ref.statement, ref.label, format);
      continue;
    }
    auto other = labels_.find(ref.label);
    if (other != labels_.end()) {
      Diagnostic& d = ctx_.diag.Error(
          ref.loc, fmt::format("statement {} is not a FORMAT statement", ref.label));
      DiagnosticSink::AddNote(d, other->second.second,
                              fmt::format("statement {} is here", ref.label));
      continue;
    }
    if (unnumbered_format_) continue;  // the FORMAT without its number, most likely
    ctx_.diag.Error(ref.loc, fmt::format("FORMAT statement {} is not in this {}: a WRITE needs "
                                         "its FORMAT in the same block",
                                         ref.label, BlockName()));
  }
  for (const LabelRef& ref : refs_) {
    if (formats_.count(ref.label) == 0) continue;
    ctx_.diag.Error(ref.loc, fmt::format("statement {} is a FORMAT: a jump needs an executable "
                                         "statement",
                                         ref.label));
  }
}

}  // namespace csmp::sema::detail
