// Procedural code: the statements of a NOSORT section or a PROCEDURE -> one
// ProceduralBlock of ProcStatements (assignments, GO TO, computed GO TO,
// arithmetic and logical IF, DO with CONTINUE and shared terminals, CALL of a
// user SUBROUTINE), with statement numbers resolved inside the block. The
// FORTRAN statement text the grammar keeps (IF, GO TO, DO) is read here; its
// expressions and a logical IF's statement go back through the CSMP parser,
// so they mean exactly what they mean elsewhere in the deck. WRITE, FORMAT,
// RETURN and DIMENSION are read in procedural_io.cpp.
#include "sema/procedural.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/variant/get.hpp>

#include "parse/parse_deck.hpp"
#include "sema/builtin_table.hpp"
#include "sema/fortran_text.hpp"

namespace csmp::sema::detail {

namespace {

using Kind = ProcStatement::Kind;

const char* KindName(Kind k) {
  switch (k) {
    case Kind::kGoTo:
      return "GO TO";
    case Kind::kComputedGoTo:
      return "computed GO TO";
    case Kind::kArithmeticIf:
      return "arithmetic IF";
    case Kind::kDo:
      return "DO";
    default:
      return "statement";
  }
}

Expr IntegerOne(SourceLoc loc) {
  Expr e;
  e.number = 1;
  e.integer = true;
  e.loc = loc;
  return e;
}

}  // namespace

std::string ProceduralBuilder::BlockName() const {
  const ProceduralBlock& b = Unit().block;
  if (b.procedure) return "PROCEDURE " + b.name;
  return Unit().segment == Segment::kTerminal ? "TERMINAL segment" : "NOSORT section";
}

void ProceduralBuilder::Open(Segment segment, int section, SourceLoc loc, bool procedure) {
  PendingUnit u;
  u.segment = segment;
  u.section = section;
  u.block.procedure = procedure;
  u.block.loc = loc;
  u.name_loc = loc;
  unit_ = static_cast<int>(ctx_.units.size());
  ctx_.units.push_back(std::move(u));
  labels_.clear();
  refs_.clear();
  dos_.clear();
  assigned_.clear();
  formats_.clear();
  format_refs_.clear();
  unnumbered_format_ = false;
  returns_.clear();
  outputs_.clear();
  computed_.clear();
  header_outputs_.clear();
}

void ProceduralBuilder::OpenNosort(Segment segment, int section, SourceLoc loc) {
  Open(segment, section, loc, false);
}

void ProceduralBuilder::OpenProcedure(const ast::HeaderStatement& h, Segment segment, int section,
                                      SourceLoc loc) {
  Open(segment, section, loc, true);
  PendingUnit& u = Unit();
  u.block.name = h.name.name;
  u.name_loc = h.name.loc.valid() ? h.name.loc : loc;
  for (const ast::Identifier& in : h.inputs) {
    u.uses.push_back({ctx_.Intern(in.name), in.loc.valid() ? in.loc : loc});
  }
  for (const ast::Identifier& out : h.outputs) {
    AddOutput(ctx_.Intern(out.name), false);
    header_outputs_.emplace_back(&out, out.loc.valid() ? out.loc : loc);
  }
  // The header's inputs are read by the block: the symbol pass checks them.
  Note(kNoSymbol, loc, loc, u.uses);
}

void ProceduralBuilder::AddOutput(SymbolId id, bool computed) {
  if (computed) computed_.insert(id);
  if (outputs_.insert(id).second) Unit().block.outputs.push_back(id);
}

/// A header output no statement computes would keep 0 for ever without a word (a MACRO's
/// is an error too). An array output counts as computed when any element is.
void ProceduralBuilder::CheckHeaderOutputs() {
  for (const auto& [id, loc] : header_outputs_) {
    bool computed = computed_.count(ctx_.Intern(id->name)) != 0;
    if (const ArrayInfo* arr = ctx_.FindArray(id->name); arr != nullptr && !computed) {
      for (SymbolId e = arr->base; e < arr->base + arr->size && !computed; ++e)
        computed = computed_.count(e) != 0;
    }
    if (computed) continue;
    ctx_.diag.Error(loc, fmt::format("output '{}' of PROCEDURE '{}' is not computed in its body",
                                     id->name, Unit().block.name));
  }
}

size_t ProceduralBuilder::Emit(ProcStatement ps) {
  auto& sts = Unit().block.statements;
  sts.push_back(std::move(ps));
  return sts.size() - 1;
}

void ProceduralBuilder::Note(SymbolId target, SourceLoc target_loc, SourceLoc loc,
                             const std::vector<Use>& uses) {
  PendingEquation eq;
  eq.segment = Unit().segment;
  eq.section = Unit().section;
  eq.unit = unit_;
  eq.loc = loc;
  eq.uses = uses;
  if (target != kNoSymbol && assigned_.insert(target).second) {
    eq.target = target;
    eq.target_loc = target_loc;
  } else {
    eq.control = true;
  }
  if (target != kNoSymbol) AddOutput(target);
  auto& all = Unit().uses;
  if (&uses != &all) all.insert(all.end(), uses.begin(), uses.end());
  ctx_.equations.push_back(std::move(eq));
}

void ProceduralBuilder::Add(const ast::Statement& st) {
  size_t first = Unit().block.statements.size();
  label_ = st.label ? static_cast<int>(*st.label) : 0;
  Body(st, st.loc);
  label_ = 0;
  if (!st.label) return;
  int label = static_cast<int>(*st.label);
  if (first == Unit().block.statements.size()) {
    Emit({Kind::kContinue, kNoSymbol, {}, {}, {}, -1, st.loc});  // keep the number a target
  }
  DefineLabel(label, st.loc, first);
  CloseDos(label, st.loc, first);
}

void ProceduralBuilder::DefineLabel(int label, SourceLoc loc, size_t statement) {
  auto [it, inserted] = labels_.emplace(label, std::make_pair(statement, loc));
  if (inserted) return;
  Diagnostic& d = ctx_.diag.Error(loc, fmt::format("statement number {} is defined twice", label));
  DiagnosticSink::AddNote(d, it->second.second, "first defined here");
}

/// The DO loops that end on statement `label`, innermost first.
void ProceduralBuilder::CloseDos(int label, SourceLoc loc, size_t first) {
  auto& sts = Unit().block.statements;
  bool ends_some = !dos_.empty() && dos_.back().label == label;
  if (ends_some) {
    Kind last = sts[first].kind;
    if (last == Kind::kGoTo || last == Kind::kComputedGoTo || last == Kind::kArithmeticIf ||
        last == Kind::kDo) {
      bool ret = std::find(returns_.begin(), returns_.end(), first) != returns_.end();
      ctx_.diag.Error(loc, fmt::format("a DO loop cannot end on a {} (end it on a CONTINUE)",
                                       ret ? "RETURN" : KindName(last)));
    } else if (formats_.count(label) != 0) {
      ctx_.diag.Error(loc, "a DO loop cannot end on a FORMAT (end it on a CONTINUE)");
    }
  }
  while (!dos_.empty() && dos_.back().label == label) {
    size_t end =
        Emit({Kind::kDoEnd, kNoSymbol, {}, {}, {static_cast<int>(dos_.back().statement)}, -1, loc});
    sts[dos_.back().statement].jumps = {static_cast<int>(end)};
    dos_.pop_back();
  }
  for (const OpenDo& d : dos_) {
    if (d.label != label) continue;
    Diagnostic& e = ctx_.diag.Error(
        loc, fmt::format("statement {} ends a DO loop inside the range of a DO loop that ends "
                         "later: DO loops must nest",
                         label));
    DiagnosticSink::AddNote(e, d.loc, fmt::format("the DO that ends at {} is here", label));
  }
  std::erase_if(dos_, [&](const OpenDo& d) { return d.label == label; });
}

void ProceduralBuilder::Body(const ast::Statement& st, SourceLoc loc) {
  const auto& body = st.body.get();
  if (const auto* a = boost::get<ast::Assignment>(&body)) return Assignment(*a, loc);
  if (const auto* f = boost::get<ast::FortranStatement>(&body)) return Fortran(*f, loc);
  if (const auto* c = boost::get<ast::CallStatement>(&body)) return Call(*c, loc);
  const auto* b = boost::get<ast::BareStatement>(&body);
  if (b != nullptr && b->keyword == ast::Keyword::kContinue) {
    Emit({Kind::kContinue, kNoSymbol, {}, {}, {}, -1, loc});
    return;
  }
  ctx_.diag.Error(loc, fmt::format("this statement cannot stand in a {}", BlockName()));
}

void ProceduralBuilder::Assignment(const ast::Assignment& a, SourceLoc loc) {
  if (a.targets.size() != 1) {
    ctx_.diag.Error(loc, "not supported yet: several assignment targets in procedural code");
    return;
  }
  const ast::Target& t = a.targets.front();
  SourceLoc tloc = t.name.loc.valid() ? t.name.loc : loc;
  std::vector<Use> uses;
  std::optional<Expr> v = ConvertExpression(a.value, ctx_, uses);
  ProcStatement ps;
  ps.kind = Kind::kAssign;
  ps.loc = loc;
  if (t.subscripts.empty()) {
    if (ctx_.FindArray(t.name.name) != nullptr) {
      ctx_.diag.Error(tloc, fmt::format("'{}' is an array: assign one element, as in {}(1) = ...",
                                        t.name.name, t.name.name));
      return;
    }
    ps.target = ctx_.Intern(t.name.name);
    Note(ps.target, tloc, loc, uses);
  } else if (!ElementTarget(t, tloc, loc, uses, ps)) {
    return;
  }
  if (!v) return;
  ps.value = std::move(*v);
  Emit(std::move(ps));
}

/// A(3) = ... assigns the element; A(I) = ... with I known at run time is a
/// bounds-checked store that may write any element, so for the symbol pass and
/// the sort it defines them all.
bool ProceduralBuilder::ElementTarget(const ast::Target& t, SourceLoc tloc, SourceLoc loc,
                                      std::vector<Use>& uses, ProcStatement& ps) {
  const std::string& name = t.name.name;
  SourceLoc sloc;
  const ArrayInfo* arr = ctx_.TargetArray(t, tloc, sloc);
  if (arr == nullptr) return false;
  if (std::optional<long> n = IntegerConstant(t.subscripts[0])) {
    ps.target = ctx_.ConstantElement(*arr, name, *n, sloc);
    if (ps.target == kNoSymbol) return false;
    Note(ps.target, tloc, loc, uses);
    return true;
  }
  std::optional<Expr> index = ConvertExpression(t.subscripts[0], ctx_, uses);
  if (!index) return false;
  if (!index->integer) {
    ctx_.diag.Error(sloc, fmt::format("the subscript of '{}' must be INTEGER: an integer "
                                      "constant, a FIXED name or an expression of them",
                                      name));
    return false;
  }
  Note(kNoSymbol, loc, loc, uses);
  for (SymbolId e = arr->base; e < arr->base + arr->size; ++e) {
    if (!assigned_.count(e)) Note(e, tloc, loc, {});
  }
  ps.target = arr->base;
  ps.array_size = arr->size;
  ps.index = std::move(*index);
  return true;
}

void ProceduralBuilder::Fortran(const ast::FortranStatement& f, SourceLoc loc) {
  switch (f.keyword) {
    case ast::Keyword::kIf:
      return If(f, loc);
    case ast::Keyword::kGoTo:
    case ast::Keyword::kGoTo2:
      return GoTo(f, loc);
    case ast::Keyword::kDo:
      return Do(f, loc);
    case ast::Keyword::kWrite:
      return Write(f, loc);
    case ast::Keyword::kFormat:
      return FormatStatement(f, loc, label_);
    case ast::Keyword::kReturn:
      return Return(f, loc);
    case ast::Keyword::kDimension:
      return Dimension(f, loc);
    default:
      ctx_.diag.Error(loc, fmt::format("not supported yet: FORTRAN statement {} in procedural "
                                       "code",
                                       ast::KeywordSpelling(f.keyword)));
  }
}

void ProceduralBuilder::If(const ast::FortranStatement& f, SourceLoc loc) {
  Text t{f.text, f.text_locs, f.loc};
  Reader r(ctx_, t);
  auto parens = LeadingParens(t, ctx_.diag, "expected '(' after IF");
  if (!parens) return;
  auto [open, close] = *parens;
  std::vector<Use> uses;
  std::optional<Expr> cond = r.Expression(open + 1, close, uses);
  Note(kNoSymbol, loc, loc, uses);
  if (!cond) return;
  size_t i = t.Skip(close + 1);
  if (t.IsDigit(i)) {  // arithmetic IF (e) n1, n2, n3
    ProcStatement ps;
    ps.kind = Kind::kArithmeticIf;
    ps.value = std::move(*cond);
    ps.loc = loc;
    ps.jumps.assign(3, -1);
    size_t at = Emit(std::move(ps));
    for (size_t k = 0; k < 3; ++k) {
      int label;
      SourceLoc lloc;
      if ((k > 0 && !r.Expect(i, ',', "','")) || !r.Label(i, label, lloc)) return;
      refs_.push_back({at, k, label, lloc});
    }
    r.ExpectEnd(i);
    return;
  }
  if (i >= t.s.size()) {
    ctx_.diag.Error(t.At(i), "expected a statement after IF (...)");
    return;
  }
  deck::LogicalStatement ls = Piece(t, i, t.s.size(), "");
  std::optional<ast::Statement> inner = parse::ParseStatement(ls, ctx_.diag);
  if (!inner) return;
  const auto* fi = boost::get<ast::FortranStatement>(&inner->body.get());
  if (inner->label ||
      (fi != nullptr && (fi->keyword == ast::Keyword::kIf || fi->keyword == ast::Keyword::kDo))) {
    ctx_.diag.Error(t.At(i), "the statement of a logical IF cannot be a DO, an IF or numbered");
    return;
  }
  if (fi != nullptr && fi->keyword == ast::Keyword::kFormat) {
    ctx_.diag.Error(t.At(i), "a FORMAT cannot be the statement of a logical IF");
    return;
  }
  ProcStatement test;
  test.kind = Kind::kIfFalse;
  test.value = std::move(*cond);
  test.loc = loc;
  size_t at = Emit(std::move(test));
  Body(*inner, inner->loc);
  auto& sts = Unit().block.statements;
  sts[at].jumps = {static_cast<int>(sts.size())};
}

void ProceduralBuilder::GoTo(const ast::FortranStatement& f, SourceLoc loc) {
  Text t{f.text, f.text_locs, f.loc};
  Reader r(ctx_, t);
  size_t i = t.Skip(0);
  ProcStatement ps;
  ps.loc = loc;
  std::vector<std::pair<int, SourceLoc>> targets;
  if (i < t.s.size() && t.s[i] == '(') {  // computed GO TO (n1, n2, ...), e
    ++i;
    do {
      int label;
      SourceLoc lloc;
      if (!r.Label(i, label, lloc)) return;
      targets.push_back({label, lloc});
      i = t.Skip(i);
    } while (i < t.s.size() && t.s[i] == ',' && ++i);
    if (!r.Expect(i, ')', "')'")) return;
    i = t.Skip(i);
    if (i < t.s.size() && t.s[i] == ',') ++i;
    std::vector<Use> uses;
    std::optional<Expr> index = r.Expression(i, t.s.size(), uses);
    Note(kNoSymbol, loc, loc, uses);
    if (!index) return;
    if (!index->integer) {  // FORTRAN IV: the index is an INTEGER variable
      ctx_.diag.Error(t.At(t.Skip(i)), "the index of a computed GO TO must be INTEGER (a FIXED "
                                       "name or an integer expression)");
      return;
    }
    ps.kind = Kind::kComputedGoTo;
    ps.value = std::move(*index);
  } else {
    int label;
    SourceLoc lloc;
    if (!r.Label(i, label, lloc) || !r.ExpectEnd(i)) return;
    targets.push_back({label, lloc});
    ps.kind = Kind::kGoTo;
  }
  ps.jumps.assign(targets.size(), -1);
  size_t at = Emit(std::move(ps));
  for (size_t k = 0; k < targets.size(); ++k)
    refs_.push_back({at, k, targets[k].first, targets[k].second});
}

void ProceduralBuilder::Do(const ast::FortranStatement& f, SourceLoc loc) {
  Text t{f.text, f.text_locs, f.loc};
  Reader r(ctx_, t);
  size_t i = 0;
  int label;
  SourceLoc lloc;
  if (!r.Label(i, label, lloc)) return;
  i = t.Skip(i);
  size_t name_begin = i;
  while (i < t.s.size() && std::isalnum(static_cast<unsigned char>(t.s[i]))) ++i;
  if (name_begin == i || !std::isalpha(static_cast<unsigned char>(t.s[name_begin]))) {
    ctx_.diag.Error(t.At(name_begin), "expected the DO variable");
    return;
  }
  std::string name = t.s.substr(name_begin, i - name_begin);
  SourceLoc vloc = t.At(name_begin);
  if (!r.Expect(i, '=', "'=' after the DO variable")) return;
  std::vector<size_t> commas = TopCommas(t.s, i, t.s.size());
  if (commas.empty() || commas.size() > 2) {
    ctx_.diag.Error(t.At(i), "expected DO parameters m1, m2 [, m3]");
    return;
  }
  std::vector<Use> uses;
  std::vector<Expr> params;
  size_t begin = i;
  commas.push_back(t.s.size());
  bool ok = true;
  for (size_t c : commas) {
    std::optional<Expr> p = r.Expression(begin, c, uses);
    if (p && !p->integer) {
      ctx_.diag.Error(t.At(t.Skip(begin)),
                      "a DO parameter must be INTEGER (a FIXED name or an integer constant)");
      p.reset();
    }
    ok = ok && p.has_value();
    if (p) params.push_back(std::move(*p));
    begin = c + 1;
  }
  SymbolId var = ctx_.Intern(name);
  Note(var, vloc, loc, uses);
  if (!ctx_.model.symbols[var].fixed) {
    ctx_.diag.Error(vloc, fmt::format("the DO variable '{}' must be FIXED (INTEGER)", name));
    ok = false;
  }
  if (labels_.count(label)) {
    ctx_.diag.Error(lloc, fmt::format("the terminal statement {} of a DO must follow it", label));
    ok = false;
  }
  if (!ok) return;
  if (params.size() == 2) params.push_back(IntegerOne(loc));
  ProcStatement ps;
  ps.kind = Kind::kDo;
  ps.target = var;
  ps.args = std::move(params);
  ps.jumps = {-1};
  ps.loc = loc;
  size_t at = Emit(std::move(ps));
  dos_.push_back({label, at, loc});
}

void ProceduralBuilder::Call(const ast::CallStatement& c, SourceLoc loc) {
  const std::string& name = c.name.name;
  SourceLoc nloc = c.name.loc.valid() ? c.name.loc : loc;
  if (name == "DEBUG") {
    // CALL DEBUG(N, T) is CSMP's own, not a user subprogram: a dump request of
    // the run, wherever it stands (debug_call.cpp).
    ReadDebugCall(c, loc, Unit().segment, ctx_);
    return;
  }
  const UserSubprogram* u = nullptr;
  if (ctx_.options.subprograms) {
    for (const UserSubprogram& s : *ctx_.options.subprograms)
      if (s.name == name) u = &s;
  }
  if (u == nullptr && name == "RERUN") {
    // S/360 CSMP's own (a TERMINAL that starts another run), unless the deck has one.
    ctx_.diag.Error(nloc, Unit().segment == Segment::kTerminal
                              ? "not supported yet: CALL RERUN (a TERMINAL that starts another run)"
                              : "CALL RERUN can only be used in TERMINAL");
    return;
  }
  if (u == nullptr) {
    if (ctx_.options.subprograms_failed) return;  // reported with the FORTRAN
    ctx_.diag.Error(nloc,
                    fmt::format("CALL of '{}': no SUBROUTINE of that name follows STOP", name));
    return;
  }
  if (u->is_function) {
    Diagnostic& d = ctx_.diag.Error(
        nloc, fmt::format("'{}' is a FUNCTION: use it in an expression, not in CALL", name));
    DiagnosticSink::AddNote(d, u->loc, fmt::format("'{}' is defined here", name));
    return;
  }
  if (c.args.size() != u->array_sizes.size()) {
    Diagnostic& d =
        ctx_.diag.Error(nloc, fmt::format("SUBROUTINE '{}' takes {} argument{}, not {}", name,
                                          u->array_sizes.size(),
                                          u->array_sizes.size() == 1 ? "" : "s", c.args.size()));
    DiagnosticSink::AddNote(d, u->loc, fmt::format("'{}' is defined here", name));
    return;
  }
  std::vector<Use> uses;
  std::vector<Expr> args;
  bool ok = true;
  for (size_t i = 0; i < c.args.size(); ++i) {
    std::optional<Expr> a = ConvertExpression(c.args[i], ctx_, uses);
    ok = ok && a.has_value();
    if (!a) continue;
    if (a->kind == ExprKind::kSymbol && u->array_sizes[i] != 0) {
      for (Use& use : uses)
        if (use.symbol == a->symbol && use.loc == a->loc) use.extent = u->array_sizes[i];
    }
    args.push_back(std::move(*a));
  }
  Note(kNoSymbol, loc, loc, uses);
  if (!ok) return;
  // Every name passed may be written: it is an output of the call unless
  // something else computes it.
  for (const Expr& a : args) {
    if (a.kind != ExprKind::kSymbol) continue;
    PendingEquation eq;
    eq.segment = Unit().segment;
    eq.section = Unit().section;
    eq.unit = unit_;
    eq.target = a.symbol;
    eq.target_loc = a.loc;
    eq.loc = loc;
    eq.weak = true;
    ctx_.equations.push_back(std::move(eq));
    AddOutput(a.symbol);
  }
  auto& subs = ctx_.model.subprograms;
  auto found = std::find_if(subs.begin(), subs.end(),
                            [&](const Model::Subprogram& s) { return s.name == name; });
  if (found == subs.end()) {
    subs.push_back({name, u->array_sizes});
    found = subs.end() - 1;
  }
  ProcStatement ps;
  ps.kind = Kind::kCall;
  ps.subprogram = static_cast<int32_t>(found - subs.begin());
  ps.args = std::move(args);
  ps.loc = loc;
  Emit(std::move(ps));
}

void ProceduralBuilder::Close() {
  if (!open()) return;
  for (const OpenDo& d : dos_) {
    ctx_.diag.Error(d.loc, fmt::format("DO loop not closed: statement number {} is not in this {}",
                                       d.label, BlockName()));
  }
  auto& sts = Unit().block.statements;
  for (const LabelRef& ref : refs_) {
    auto it = labels_.find(ref.label);
    if (it == labels_.end()) {
      ctx_.diag.Error(ref.loc, fmt::format("statement number {} is not defined in this {}: a "
                                           "jump cannot leave its block",
                                           ref.label, BlockName()));
      continue;
    }
    sts[ref.statement].jumps[ref.slot] = static_cast<int>(it->second.first);
  }
  CloseIo();
  CheckHeaderOutputs();
  unit_ = -1;
}

}  // namespace csmp::sema::detail
