// Output cards: takes PRTPLT, OUTPUT, PAGE, RANGE and LABEL statements of an
// END block and gives the OutputSpec of the run (names resolved, PRTPLT scales,
// PAGE options and the card limits checked); unknown names are errors with a
// suggestion. The limits and PAGE options are in docs/output.md §2a.
#include "sema/output_cards.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/variant/get.hpp>
#include <cmath>
#include <optional>

namespace csmp::sema::detail {

namespace {

using ast::Keyword;

constexpr auto kTimeSymbol = static_cast<SymbolId>(SystemVariable::kTime);
constexpr int kMaxPrtpltCards = 10;    // S/360: "MORE THAN 10 PRTPLOT STATEMENTS"
constexpr std::size_t kMaxLabels = 5;  // CSMP III: up to 5 LABELs, 120 characters
constexpr std::size_t kMaxLabelLength = 120;
constexpr std::size_t kMaxOutputNames = 55;  // CSMP III: up to 55 variables per OUTPUT
constexpr int kMinPageSize = 11, kMaxPageSize = 101;
// A size with a decimal point is inches: a line printer prints 10 characters
// and 6 lines to the inch (docs/output.md §2a).
constexpr double kColumnsPerInch = 10, kLinesPerInch = 6;
constexpr int kMaxInchesWhole = 10;  // WIDTH=7 is inches too: no plot is under 11 positions

/// What one PRTPLT argument is: empty (a missing limit), a number, or a name.
struct Argument {
  enum class Kind { kEmpty, kNumber, kName, kOther } kind = Kind::kOther;
  double number = 0;
  bool integer = false;  ///< a number written without '.' or exponent
  const ast::Identifier* name = nullptr;
};

Argument Classify(const ast::Expression& e) {
  Argument a;
  if (!e.rest.empty()) return a;
  const auto& v = e.first.get();
  if (boost::get<ast::Nil>(&v)) {
    a.kind = Argument::Kind::kEmpty;
  } else if (const auto* n = boost::get<ast::Number>(&v)) {
    a.kind = Argument::Kind::kNumber;
    a.number = n->value;
    a.integer = n->integer;
  } else if (const auto* id = boost::get<ast::Identifier>(&v)) {
    a.kind = Argument::Kind::kName;
    a.name = id;
  } else if (const auto* u = boost::get<ast::x3::forward_ast<ast::Unary>>(&v)) {
    const auto* m = boost::get<ast::Number>(&u->get().operand.get());
    if (m != nullptr) {
      a.kind = Argument::Kind::kNumber;
      a.number = u->get().op == ast::OpCode::kNeg ? -m->value : m->value;
      a.integer = m->integer;
    }
  }
  return a;
}

// 4.0 as a deck writes it (fmt alone gives "4").
std::string FormatInches(double v) {
  std::string t = fmt::format("{}", v);
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  return t;
}

template <typename T>
void AddOnce(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

}  // namespace

void OutputCards::Replace(Kind k) {
  if (replaced_[k]) return;
  replaced_[k] = true;
  switch (k) {
    case kPrtplt:
      spec_.prtplt.clear();
      prtplt_cards_ = 0;
      break;
    case kOutput:
      spec_.output.clear();
      spec_.output_locs.clear();
      break;
    case kPage:
      spec_.page_group = spec_.page_xyplot = false;
      spec_.page_shade = spec_.page_contour = spec_.page_merge = spec_.page_ntab = false;
      spec_.page_width = spec_.page_height = 0;
      spec_.page_xy_names.clear();
      spec_.page_xy_loc = SourceLoc{};
      break;
    case kRange:
      spec_.range.clear();
      break;
    case kLabel:
      spec_.labels.clear();
      break;
    case kKinds:
      break;
  }
}

bool OutputCards::Reset(const std::string& what) {
  Kind k = what == "PRTPLT"   ? kPrtplt
           : what == "OUTPUT" ? kOutput
           : what == "PAGE"   ? kPage
           : what == "RANGE"  ? kRange
           : what == "LABEL"  ? kLabel
                              : kKinds;
  if (k == kKinds) return false;
  bool was = replaced_[k];
  replaced_[k] = false;
  Replace(k);
  replaced_[k] = was;
  return true;
}

SymbolId OutputCards::Known(const char* card, const std::string& name, SourceLoc loc) {
  SymbolId id = ctx_.Lookup(name);
  if (id != kNoSymbol && ctx_.model.symbols[id].kind != SymbolKind::kUnset) return id;
  if (ctx_.OnBadCard(name) || ctx_.NotAVariable(name, loc)) return kNoSymbol;
  Diagnostic& d = ctx_.diag.Error(loc, fmt::format("{} names unknown variable '{}'", card, name));
  if (!ctx_.NoteRenamed(d, name)) Context::SuggestName(d, loc, name, ctx_.KnownNames());
  return kNoSymbol;
}

bool OutputCards::Card(const ast::Statement& st) {
  const auto& body = st.body.get();
  if (const auto* t = boost::get<ast::TextStatement>(&body)) {
    if (t->keyword != Keyword::kLabel) return false;
    const int errors = ctx_.diag.error_count();
    Label(*t, st.loc);
    if (!label_card_.valid() && ctx_.diag.error_count() == errors) label_card_ = st.loc;
    return true;
  }
  if (const auto* o = boost::get<ast::OptionStatement>(&body)) {
    if (o->keyword != Keyword::kPage) return false;
    const int errors = ctx_.diag.error_count();
    Page(*o, st.loc);
    if (!page_card_.valid() && ctx_.diag.error_count() == errors) page_card_ = st.loc;
    return true;
  }
  const auto* l = boost::get<ast::ListStatement>(&body);
  if (l == nullptr) return false;
  const char* card = ast::KeywordSpelling(l->keyword);
  if (l->keyword == Keyword::kPrtPlt) {
    Replace(kPrtplt);
    if (++prtplt_cards_ > kMaxPrtpltCards) {
      if (prtplt_cards_ == kMaxPrtpltCards + 1)
        ctx_.diag.Warning(st.loc, "more than 10 PRTPLT cards: only the first 10 are used");
      return true;
    }
    for (const ast::ListItem& item : l->items)
      PrintPlotItem(item, item.loc.valid() ? item.loc : st.loc);
    return true;
  }
  if (l->keyword != Keyword::kOutput && l->keyword != Keyword::kRange) return false;
  std::vector<SymbolId> ids;
  std::size_t listed = 0;
  for (const ast::ListItem& item : l->items) {
    SourceLoc loc = item.loc.valid() ? item.loc : st.loc;
    if (l->keyword == Keyword::kOutput && listed++ == kMaxOutputNames) {
      ctx_.diag.Error(loc, "an OUTPUT card lists at most 55 variables");
      break;
    }
    if (!item.args.empty() || ctx_.FindArray(item.name.name) != nullptr) {
      for (SymbolId e : ctx_.ListElements(item.name.name, item.args, loc)) AddOnce(ids, e);
      continue;
    }
    if (SymbolId id = Known(card, item.name.name, loc); id != kNoSymbol) {
      AddOnce(ids, id);  // TIME stays: with PAGE XYPLOT it can be the axis across the page
    }
  }
  if (l->keyword == Keyword::kRange) {
    Replace(kRange);
    for (SymbolId id : ids) AddOnce(spec_.range, id);
  } else {
    Replace(kOutput);
    if (!ids.empty()) {
      spec_.output.push_back(std::move(ids));
      spec_.output_locs.push_back(st.loc);
    }
  }
  return true;
}

/// X(lower, upper, Y1, ...): up to two leading limits (numbers, or empty for a
/// missing one), then the names printed beside the plot.
void OutputCards::PrintPlotItem(const ast::ListItem& item, SourceLoc loc) {
  PrintPlot p;
  p.loc = loc;
  // An array's first parenthesised value is its subscript, C(3) or C(3, 0.0, 1.0, Y):
  // the plot's own arguments follow it.
  const bool array = ctx_.FindArray(item.name.name) != nullptr;
  const long skip = array && !item.args.empty() ? 1 : 0;
  const std::vector<ast::Expression> args(item.args.begin() + skip, item.args.end());
  if (array) {
    p.variable = Element(item.name.name, item.args, loc);
  } else {
    p.variable = Known("PRTPLT", item.name.name, item.name.loc.valid() ? item.name.loc : loc);
  }
  bool ok = p.variable != kNoSymbol;
  if (ok && p.variable == kTimeSymbol) {
    ctx_.diag.Error(
        loc, fmt::format("PRTPLT cannot plot {0}: the plots are against {0}", item.name.name));
    ok = false;
  }
  size_t limits = 0;
  for (const ast::Expression& e : args) {
    SourceLoc aloc = e.loc.valid() ? e.loc : loc;
    Argument a = Classify(e);
    bool is_limit = a.kind == Argument::Kind::kEmpty || a.kind == Argument::Kind::kNumber;
    if (is_limit && (limits == 2 || !p.printed.empty())) {
      ctx_.diag.Error(aloc, fmt::format("bad PRTPLT scale for '{}': at most two limits "
                                        "(lower, upper), before the printed names",
                                        item.name.name));
      ok = false;
    } else if (is_limit) {
      if (a.kind == Argument::Kind::kNumber) (limits == 0 ? p.lower : p.upper) = a.number;
      ++limits;
    } else if (const ast::Call* c = SoleCall(e);
               c != nullptr && ctx_.FindArray(c->function.name) != nullptr) {
      SymbolId id = Element(c->function.name, c->args, aloc);
      if (id == kNoSymbol) ok = false;
      if (id != kNoSymbol) AddOnce(p.printed, id);
    } else if (a.kind == Argument::Kind::kName) {
      SymbolId id = Known("PRTPLT", a.name->name, a.name->loc.valid() ? a.name->loc : aloc);
      if (id == kNoSymbol) ok = false;
      if (id != kNoSymbol && id != kTimeSymbol) AddOnce(p.printed, id);
    } else {
      ctx_.diag.Error(aloc, fmt::format("bad PRTPLT argument for '{}': a scale limit must be a "
                                        "number, a printed variable a name",
                                        item.name.name));
      ok = false;
    }
  }
  if (p.lower && p.upper && !(*p.lower < *p.upper)) {
    ctx_.diag.Error(loc, fmt::format("bad PRTPLT scale for '{}': the lower limit {} is not below "
                                     "the upper limit {}",
                                     item.name.name, *p.lower, *p.upper));
    ok = false;
  }
  if (ok) spec_.prtplt.push_back(std::move(p));
}

/// One element A(i) of a PRTPLT card (a constant subscript); kNoSymbol after an error.
SymbolId OutputCards::Element(const std::string& name, const std::vector<ast::Expression>& args,
                              SourceLoc loc) {
  if (args.empty()) {
    ctx_.diag.Error(loc, fmt::format("PRTPLT plots one element of the array '{}': name it, as in "
                                     "{}(1)",
                                     name, name));
    return kNoSymbol;
  }
  std::vector<SymbolId> ids = ctx_.ListElements(name, {args.front()}, loc);
  if (ids.size() > 1) {
    ctx_.diag.Error(loc,
                    fmt::format("PRTPLT plots one element of the array '{}', not a range", name));
    return kNoSymbol;
  }
  return ids.empty() ? kNoSymbol : ids.front();
}

/// LABEL text: a heading line of the plot pages; at most 5 in force.
void OutputCards::Label(const ast::TextStatement& t, SourceLoc loc) {
  Replace(kLabel);
  std::string text = t.text;
  size_t b = text.find_first_not_of(' ');
  text = b == std::string::npos ? "" : text.substr(b, text.find_last_not_of(' ') - b + 1);
  if (spec_.labels.size() == kMaxLabels) {
    ctx_.diag.Error(loc, "more than 5 LABEL cards: a run has at most 5 heading lines");
    return;
  }
  if (text.size() > kMaxLabelLength) {
    ctx_.diag.Error(loc, fmt::format("LABEL text has {} characters; at most 120", text.size()));
    return;
  }
  spec_.labels.push_back(std::move(text));
}

/// The flag a PAGE option without a value sets; nullptr for another name.
bool* OutputCards::PageFlag(const std::string& name) {
  if (name == "GROUP") return &spec_.page_group;
  if (name == "XYPLOT") return &spec_.page_xyplot;
  if (name == "SHADE") return &spec_.page_shade;
  if (name == "CONTOUR") return &spec_.page_contour;
  if (name == "MERGE") return &spec_.page_merge;
  if (name == "NTAB") return &spec_.page_ntab;
  return nullptr;
}

/// PAGE options (GROUP, XYPLOT, SHADE, CONTOUR, MERGE, NTAB, WIDTH=, HEIGHT=);
/// names of variables after XYPLOT, as in CSMP III decks' PAGE XYPLOT,C,CIN,
/// are one more XY plot, the first name across the page.
void OutputCards::Page(const ast::OptionStatement& o, SourceLoc card) {
  Replace(kPage);
  bool after_xyplot = false, xy_bad = false;
  for (const ast::OptionItem& item : o.items) {
    SourceLoc loc = item.loc.valid() ? item.loc : card;
    const std::string& name = item.name.name;
    if (name == "WIDTH" || name == "HEIGHT") {
      PageSize(item, loc, name == "WIDTH" ? spec_.page_width : spec_.page_height);
    } else if (bool* flag = PageFlag(name)) {
      if (item.value) {
        ctx_.diag.Error(loc, fmt::format("PAGE {} takes no value", name));
      } else {
        *flag = true;
        after_xyplot = after_xyplot || name == "XYPLOT";
      }
    } else if (SymbolId id = ctx_.Lookup(name); after_xyplot && !item.value && id != kNoSymbol &&
                                                ctx_.model.symbols[id].kind != SymbolKind::kUnset) {
      if (spec_.page_xy_names.empty()) spec_.page_xy_loc = loc;
      AddOnce(spec_.page_xy_names, id);
    } else if (after_xyplot && !item.value && !spec_.page_xy_names.empty()) {
      // In the list of variables after XYPLOT: a variable the deck does not have. The
      // list is not drawn (nor warned about as too short).
      if (!ctx_.OnBadCard(name) && !ctx_.NotAVariable(name, loc)) {
        Diagnostic& d =
            ctx_.diag.Error(loc, fmt::format("PAGE XYPLOT names unknown variable '{}'", name));
        Context::SuggestName(d, loc, name, ctx_.KnownNames());
      }
      xy_bad = true;
    } else {
      Diagnostic& d = ctx_.diag.Error(
          loc, fmt::format("unknown PAGE option '{}'; expected GROUP, XYPLOT, SHADE, CONTOUR, "
                           "MERGE, NTAB, WIDTH=w, HEIGHT=h or, after XYPLOT, variable names",
                           name));
      std::vector<std::string> known = {"GROUP", "XYPLOT", "SHADE", "CONTOUR",
                                        "MERGE", "NTAB",   "WIDTH", "HEIGHT"};
      if (after_xyplot) {
        std::vector<std::string> names = ctx_.KnownNames();
        known.insert(known.end(), names.begin(), names.end());
      }
      Context::SuggestName(d, loc, name, known);
    }
  }
  if (xy_bad) spec_.page_xy_names.clear();
}

/// WIDTH= / HEIGHT=: inches when written with a decimal point or as a whole
/// number up to 10 (CSMP III), else a whole number of print positions or lines
/// from 11 to 101 (csmp's own form). Inches outside those limits are drawn at
/// the nearest limit, with a warning.
void OutputCards::PageSize(const ast::OptionItem& item, SourceLoc loc, int& size) {
  const bool width = item.name.name == "WIDTH";
  const char* unit = width ? "print positions" : "lines";
  Argument a = item.value ? Classify(*item.value) : Argument{};
  const bool number = a.kind == Argument::Kind::kNumber && std::isfinite(a.number) && a.number > 0;
  if (number && a.integer && a.number >= kMinPageSize && a.number <= kMaxPageSize) {
    size = static_cast<int>(a.number);
    return;
  }
  if (!number || (a.integer && a.number > kMaxInchesWhole)) {
    ctx_.diag.Error(loc, fmt::format("PAGE {0} needs a size: inches ({0}={1}, {2} {3} to the "
                                     "inch) or a whole number of {3} from {4} to {5}",
                                     item.name.name, width ? "7.0" : "4.0",
                                     width ? kColumnsPerInch : kLinesPerInch, unit, kMinPageSize,
                                     kMaxPageSize));
    return;
  }
  const double per_inch = width ? kColumnsPerInch : kLinesPerInch;
  const double wanted = std::round(a.number * per_inch);
  size = static_cast<int>(std::clamp(wanted, double(kMinPageSize), double(kMaxPageSize)));
  if (wanted != size)
    ctx_.diag.Warning(loc, fmt::format("PAGE {}={} inches is {} {}; the plot is drawn {} {} "
                                       "(the limits are {} to {})",
                                       item.name.name, FormatInches(a.number), wanted, unit, size,
                                       unit, kMinPageSize, kMaxPageSize));
}

/// Checks of the whole block: with XYPLOT an OUTPUT list needs an axis and a
/// variable against it, with CONTOUR three variables; a list that does not
/// fit is drawn in the usual way, with a warning.
void OutputCards::EndBlock() {
  // PAGE and LABEL shape and head plots: a run that draws none does not use them.
  // (An OUTPUT or PRTPLT card of this block that was refused has had its error.)
  const bool plots = !spec_.prtplt.empty() || !spec_.output.empty() ||
                     !spec_.page_xy_names.empty() || replaced_[kOutput] || replaced_[kPrtplt];
  if (!plots && page_card_.valid())
    ctx_.diag.Warning(page_card_,
                      "PAGE sets how the plots are drawn, but this run draws none (no "
                      "OUTPUT or PRTPLT card is in force): it changes nothing");
  if (!plots && label_card_.valid())
    ctx_.diag.Warning(label_card_,
                      "LABEL heads the plot pages, but this run draws no plot (no "
                      "OUTPUT or PRTPLT card is in force): its text is not printed");
  if (!(replaced_[kPage] || replaced_[kOutput])) return;
  std::vector<std::pair<const std::vector<SymbolId>*, SourceLoc>> lists;
  for (std::size_t i = 0; i < spec_.output.size(); ++i)
    lists.emplace_back(&spec_.output[i],
                       i < spec_.output_locs.size() ? spec_.output_locs[i] : SourceLoc{});
  if (!spec_.page_xy_names.empty()) lists.emplace_back(&spec_.page_xy_names, spec_.page_xy_loc);
  for (const auto& [ids, loc] : lists) {
    const std::size_t n = ids->size();
    if (spec_.page_contour && n != 3) {
      ctx_.diag.Warning(loc, fmt::format("PAGE CONTOUR draws the levels of Z over X and Y from a "
                                         "list X, Y, Z; this list of {} variable{} is drawn as "
                                         "without CONTOUR",
                                         n, n == 1 ? "" : "s"));
    } else if (spec_.page_xyplot && !spec_.page_contour && n == 1) {
      ctx_.diag.Warning(loc,
                        "with PAGE XYPLOT the first variable of a list goes across the page and "
                        "the others are plotted against it; a single variable is plotted "
                        "against TIME instead");
    }
  }
}

}  // namespace csmp::sema::detail
