// Statement pass: walks the deck in order and sorts each statement into its
// place: segment cards, model statements (-> PendingEquation), data and control
// cards (-> the RunBlock of their END), END/STOP/ENDJOB. Statements that the
// grammar knows but sema does not implement yet get "not supported yet".
#include <fmt/format.h>

#include <boost/variant/get.hpp>

#include "sema/builtin_table.hpp"
#include "sema/context.hpp"
#include "sema/procedural.hpp"

namespace csmp::sema::detail {

namespace {

using ast::Keyword;

bool IsDataKeyword(Keyword k) {
  return k == Keyword::kParam || k == Keyword::kParameter || k == Keyword::kConst ||
         k == Keyword::kConstant || k == Keyword::kIncon;
}

std::string FeatureName(Keyword k) {
  if (k == Keyword::kGoTo || k == Keyword::kGoTo2) return "GO TO";
  return ast::KeywordSpelling(k);
}

class Collector {
 public:
  explicit Collector(Context& ctx) : ctx_(ctx) { ctx_.blocks.emplace_back(); }

  void Run(const ast::Deck& deck, ast::Deck* owned) {
    // Most statements make one equation: one allocation instead of a doubling
    // vector's slack (an equation is several hundred bytes).
    ctx_.equations.reserve(deck.statements.size());
    for (size_t i = 0; i < deck.statements.size(); ++i) {
      Statement(deck.statements[i]);
      // An assignment is done with once converted (the run blocks keep pointers to data
      // and control cards only): its tree goes now, so that the deck's trees and the
      // equations' are never both whole in memory.
      if (owned == nullptr) continue;
      if (auto* a = boost::get<ast::Assignment>(&owned->statements[i].body.get()))
        *a = ast::Assignment{};
    }
    UnclosedLoop();
    if (proc_.open()) CloseBlock(proc_.open_loc());
    AddHiddenStates();
    if (!deck.fortran.empty() && !ctx_.options.subprograms) {
      ctx_.diag.Error(deck.fortran.front().loc,
                      "not supported yet: FORTRAN subprograms after STOP");
    }
    CloseBlocks();
  }

 private:
  void Statement(const ast::Statement& st) {
    if (ended_job_) {
      if (!warned_after_endjob_) ctx_.diag.Warning(st.loc, "statements after ENDJOB are ignored");
      warned_after_endjob_ = true;
      return;
    }
    const auto* bare = boost::get<ast::BareStatement>(&st.body.get());
    if (stopped_) {
      if (bare != nullptr && bare->keyword == Keyword::kEndJob) {
        ended_job_ = true;
      } else {
        ctx_.diag.Error(st.loc, "statement after STOP; only ENDJOB may follow");
      }
      return;
    }
    const auto& body = st.body.get();
    if (IsProcedural(st)) return Procedural(st);
    if (bare != nullptr) return Bare(*bare, st.loc);
    if (const auto* a = boost::get<ast::Assignment>(&body)) return ModelStatement(*a, st.loc);
    if (const auto* d = boost::get<ast::DataStatement>(&body)) return Data(*d, st);
    if (const auto* l = boost::get<ast::ListStatement>(&body)) return List(*l, st);
    if (const auto* t = boost::get<ast::TextStatement>(&body)) {
      if (t->keyword == Keyword::kTitle || t->keyword == Keyword::kLabel) return Card(st);
      return Unsupported(st.loc, FeatureName(t->keyword));
    }
    if (boost::get<ast::MethodStatement>(&body)) return Card(st);
    if (const auto* o = boost::get<ast::OptionStatement>(&body)) {
      if (o->keyword == Keyword::kPage) return Card(st);  // read in runs.cpp (output_cards)
      return Unsupported(st.loc, FeatureName(o->keyword));
    }
    if (const auto* h = boost::get<ast::HeaderStatement>(&body)) {
      if (h->keyword == Keyword::kProcedure) return ProcedureHeader(*h, st.loc);
      return Unsupported(st.loc, FeatureName(h->keyword));
    }
    if (boost::get<ast::FinishStatement>(&body)) return Card(st);
    if (const auto* t = boost::get<ast::TableStatement>(&body)) return Table(*t, st);
    if (boost::get<ast::FunctionStatement>(&body)) return Card(st);
    if (boost::get<ast::RenameStatement>(&body)) return;  // read first (rename.cpp)
    if (const auto* c = boost::get<ast::CallStatement>(&body)) {
      // CALL DEBUG (any other CALL is procedural code, above).
      if (StructureAllowed(st.loc))
        ReadDebugCall(*c, st.loc, segment_.value_or(Segment::kDynamic), ctx_);
      return;
    }
    Unsupported(st.loc, "this statement");
  }

  /// Statements that only procedural code may hold, and every statement of an
  /// open NOSORT section or PROCEDURE but the integrator blocks (a state is
  /// integrated wherever its statement stands) and data and control cards.
  bool IsProcedural(const ast::Statement& st) const {
    const auto& body = st.body.get();
    if (st.label || boost::get<ast::FortranStatement>(&body)) return true;
    // CALL DEBUG outside procedural code is a card of its own (debug_call.cpp).
    if (const auto* c = boost::get<ast::CallStatement>(&body))
      return c->name.name != "DEBUG" || proc_.open();
    const auto* bare = boost::get<ast::BareStatement>(&body);
    if (bare != nullptr) return bare->keyword == Keyword::kContinue && !IsRunContinuation(st);
    const auto* a = boost::get<ast::Assignment>(&body);
    // TERMINAL runs in deck order: A(I) = ... there opens a procedural section.
    if (a != nullptr && !proc_.open() && segment_ == Segment::kTerminal)
      return a->targets.size() == 1 && a->targets[0].subscripts.size() == 1 &&
             !IntegerConstant(a->targets[0].subscripts[0]);
    if (a == nullptr || !proc_.open()) return false;
    const ast::Call* call = SoleCall(a->value);
    const BuiltinInfo* b = call != nullptr ? FindBuiltin(call->function.name) : nullptr;
    return b == nullptr || (b->kind != BuiltinKind::Integral && b->kind != BuiltinKind::Outputs2);
  }

  /// An unnumbered CONTINUE outside procedural code after the first END is CSMP's
  /// run-continuation card; anywhere else CONTINUE is FORTRAN's no-op statement.
  bool IsRunContinuation(const ast::Statement& st) const {
    return seen_end_ && !st.label && !proc_.open();
  }

  void Procedural(const ast::Statement& st) {
    if (!StructureAllowed(st.loc)) return;
    if (!proc_.open()) {
      // TERMINAL is procedural: its FORTRAN needs no NOSORT card.
      if (segment_ != Segment::kTerminal) {
        const auto* bare = boost::get<ast::BareStatement>(&st.body.get());
        if (bare != nullptr && !st.label) {
          ctx_.diag.Error(st.loc,
                          "a CONTINUE card continues the run before it, so it may only follow "
                          "END; in the model, FORTRAN's CONTINUE belongs in a NOSORT section, a "
                          "PROCEDURE or TERMINAL");
          return;
        }
        ctx_.diag.Error(st.loc,
                        "FORTRAN statements, statement numbers, CONTINUE and CALL are allowed "
                        "only in NOSORT sections, PROCEDUREs and TERMINAL");
        return;
      }
      proc_.OpenNosort(Segment::kTerminal, section_++, st.loc);
    }
    if (!segment_ && !first_implicit_.valid()) first_implicit_ = st.loc;
    proc_.Add(st);
  }

  void ProcedureHeader(const ast::HeaderStatement& h, SourceLoc loc) {
    if (!StructureAllowed(loc)) return;
    // A card that did not parse (h has no name) or is refused here has its error: the
    // next ENDPRO is its own, not one without a PROCEDURE.
    if (h.name.name.empty()) {
      ++refused_procedures_;
      return;
    }
    if (proc_.open()) {
      Diagnostic& d = ctx_.diag.Error(
          loc, proc_.in_procedure() ? "a PROCEDURE cannot stand inside a PROCEDURE"
                                    : "a PROCEDURE cannot stand inside a NOSORT section, "
                                      "which is procedural already");
      DiagnosticSink::AddNote(d, proc_.open_loc(), "the open block begins here");
      ++refused_procedures_;
      return;
    }
    if (!segment_ && !first_implicit_.valid()) first_implicit_ = loc;
    proc_.OpenProcedure(h, segment_.value_or(Segment::kDynamic), section_, loc);
  }

  /// NOSORT, SORT, ENDPRO.
  void BlockCard(Keyword k, SourceLoc loc) {
    if (!StructureAllowed(loc)) return;
    bool procedure = proc_.in_procedure();
    if (k == Keyword::kEndPro || k == Keyword::kEndProcedure) {
      if (refused_procedures_ > 0) {
        --refused_procedures_;
        return;
      }
      if (procedure) return proc_.Close();
      ctx_.diag.Error(loc, fmt::format("{} without PROCEDURE", ast::KeywordSpelling(k)));
      return;
    }
    if (procedure) {
      Diagnostic& d = ctx_.diag.Error(
          loc, fmt::format("{} inside a PROCEDURE (ENDPRO ends it)", ast::KeywordSpelling(k)));
      DiagnosticSink::AddNote(d, proc_.open_loc(), "the PROCEDURE begins here");
      return;
    }
    if (k == Keyword::kSort) return proc_.Close();
    if (proc_.open()) return;  // NOSORT in a NOSORT section: it goes on
    if (!segment_ && !first_implicit_.valid()) first_implicit_ = loc;
    proc_.OpenNosort(segment_.value_or(Segment::kDynamic), section_++, loc);
  }

  /// A segment card, END or the end of the deck closes the open block.
  void CloseBlock(SourceLoc loc) {
    if (!proc_.open()) return;
    if (proc_.in_procedure()) {
      Diagnostic& d = ctx_.diag.Error(loc, "PROCEDURE without ENDPRO before this statement");
      DiagnosticSink::AddNote(d, proc_.open_loc(), "the PROCEDURE begins here");
    }
    proc_.Close();
  }

  void Unsupported(SourceLoc loc, const std::string& what) {
    ctx_.diag.Error(loc, "not supported yet: " + what);
  }

  /// Segment cards, model statements and FIXED change the structure, which a rerun cannot.
  bool StructureAllowed(SourceLoc loc) {
    if (!seen_end_) return true;
    Diagnostic& d = ctx_.diag.Error(
        loc, "only data and control cards may follow END: a rerun cannot change the model");
    DiagnosticSink::AddNote(d, first_end_, "the first END is here");
    return false;
  }

  void Bare(const ast::BareStatement& b, SourceLoc loc) {
    switch (b.keyword) {
      case Keyword::kInitial:
        return SegmentCard(Segment::kInitial, loc);
      case Keyword::kDynamic:
        return SegmentCard(Segment::kDynamic, loc);
      case Keyword::kTerminal:
        return SegmentCard(Segment::kTerminal, loc);
      case Keyword::kNoSort:
      case Keyword::kSort:
      case Keyword::kEndPro:
      case Keyword::kEndProcedure:
        return BlockCard(b.keyword, loc);
      case Keyword::kEnd:
        CloseBlock(loc);
        if (!seen_end_) first_end_ = loc;
        seen_end_ = true;
        return EndRunBlock(loc, false);
      case Keyword::kContinue:  // only as the run-continuation card (IsRunContinuation)
        return EndRunBlock(loc, true);
      case Keyword::kStop:
        stopped_ = true;
        return;
      case Keyword::kEndJob:
        ended_job_ = true;
        return;
      default:
        if (S360Card(b.keyword, loc, ctx_)) return;
        return Unsupported(loc, FeatureName(b.keyword));
    }
  }

  /// END or CONTINUE: the data and control cards read so far make a run block.
  void EndRunBlock(SourceLoc loc, bool continues) {
    ctx_.blocks.back().end = loc;
    ctx_.blocks.back().continues = continues;
    ctx_.blocks.emplace_back();
  }

  void SegmentCard(Segment s, SourceLoc loc) {
    if (!StructureAllowed(loc)) return;
    UnclosedLoop();
    CloseBlock(loc);
    section_ = 0;
    if (segment_) {
      if (s <= *segment_) {
        Diagnostic& d =
            ctx_.diag.Error(loc, fmt::format("statement out of sequence: {} cannot follow {}",
                                             SegmentName(s), SegmentName(*segment_)));
        DiagnosticSink::AddNote(d, segment_loc_,
                                fmt::format("{} begins here", SegmentName(*segment_)));
      }
    } else if (first_implicit_.valid() && s == Segment::kInitial) {
      Diagnostic& d =
          ctx_.diag.Error(loc, "statement out of sequence: INITIAL cannot follow DYNAMIC");
      DiagnosticSink::AddNote(d, first_implicit_,
                              "DYNAMIC begins here (a model statement before any segment card)");
    }
    segment_ = s;
    segment_loc_ = loc;
  }

  /// The symbol a target names: a scalar, or an array element with a constant
  /// subscript; kNoSymbol after an error (reported).
  SymbolId TargetSymbol(const ast::Target& t, SourceLoc tloc) {
    const std::string& name = t.name.name;
    if (t.subscripts.empty()) {
      if (ctx_.FindArray(name) == nullptr) return ctx_.Intern(name);
      ctx_.diag.Error(
          tloc, fmt::format("'{}' is an array: assign one element, as in {}(1) = ...", name, name));
      return kNoSymbol;
    }
    SourceLoc sloc;
    const ArrayInfo* a = ctx_.TargetArray(t, tloc, sloc);
    if (a == nullptr) return kNoSymbol;
    std::optional<long> n = IntegerConstant(t.subscripts[0]);
    if (!n) {
      // Which element A(I) = ... computes is known only at run time, so the sort
      // cannot place the statement; CSMP's translator wanted such code procedural.
      ctx_.diag.Error(sloc, fmt::format("a variable subscript on the left of a sorted statement: "
                                        "the sort cannot tell which element of '{}' it "
                                        "computes; put the statement in a NOSORT section or a "
                                        "PROCEDURE",
                                        name));
      return kNoSymbol;
    }
    return ctx_.ConstantElement(*a, name, *n, sloc);
  }

  void ModelStatement(const ast::Assignment& a, SourceLoc loc) {
    if (!StructureAllowed(loc)) return;
    if (!segment_ && !first_implicit_.valid()) first_implicit_ = loc;
    if (a.targets.size() != 1) return SeveralOutputs(a, loc);
    const ast::Target& t = a.targets.front();
    SourceLoc tloc = t.name.loc.valid() ? t.name.loc : loc;
    const ast::Call* call = SoleCall(a.value);
    if (call != nullptr && call->function.name == "INTGRL" && call->args.size() == 3) {
      return ArrayIntegrator(*call, t, tloc, loc);
    }
    PendingEquation eq;
    eq.segment = segment_.value_or(Segment::kDynamic);
    eq.section = section_;
    eq.target = TargetSymbol(t, tloc);
    if (eq.target == kNoSymbol) return;
    eq.target_loc = tloc;
    eq.loc = loc;
    if (call != nullptr && call->function.name == "IMPL") {
      Implicit(*call, eq);
    } else if (call != nullptr && call->function.name == "INTGRL") {
      Integrator(*call, eq);
    } else if (call != nullptr && call->function.name == "REALPL") {
      RealPole(*call, eq);
    } else if (call != nullptr && call->function.name == "LEDLAG") {
      LeadLag(*call, eq);
    } else if (call != nullptr && call->function.name == "CMPXPL") {
      ComplexPole(*call, eq);
    } else if (call != nullptr && call->function.name == "MODINT") {
      ModeIntegrator(*call, eq);
    } else {
      eq.uses.reserve(8);  // most statements read a few names: one allocation, not four
      std::optional<Expr> v = ConvertExpression(a.value, ctx_, eq.uses);
      eq.dropped = !v;
      if (v) eq.value = std::move(*v);
    }
    Push(std::move(eq));
  }

  /// Y = INTGRL(IC, RATE, N): N integrators Y(i) = INTGRL(IC(i), RATE(i)); the arrays
  /// were declared (N elements at least) before the statements were read.
  void ArrayIntegrator(const ast::Call& call, const ast::Target& t, SourceLoc tloc, SourceLoc loc) {
    SourceLoc cloc = call.function.loc.valid() ? call.function.loc : loc;
    Segment segment = segment_.value_or(Segment::kDynamic);
    if (segment != Segment::kDynamic) {
      ctx_.diag.Error(
          cloc, fmt::format("INTGRL is allowed only in DYNAMIC, not in {}", SegmentName(segment)));
      return;
    }
    std::optional<long> n = IntegerConstant(call.args[2]);
    const ArrayInfo* y = ctx_.FindArray(t.name.name);
    const ArrayInfo* ic = nullptr;
    const ArrayInfo* rate = nullptr;
    const ast::Identifier* names[2] = {SoleIdentifier(call.args[0]), SoleIdentifier(call.args[1])};
    if (names[0] != nullptr) ic = ctx_.FindArray(names[0]->name);
    if (names[1] != nullptr) rate = ctx_.FindArray(names[1]->name);
    if (!n || *n < 1) {
      SourceLoc nloc = call.args[2].loc.valid() ? call.args[2].loc : cloc;
      ctx_.diag.Error(nloc,
                      "the third argument of INTGRL, the number of elements, must be a "
                      "positive integer constant");
      return;
    }
    if (!t.subscripts.empty() || names[0] == nullptr || names[1] == nullptr) {
      ctx_.diag.Error(cloc,
                      "an array integrator names three arrays, as in Y = INTGRL(IC, "
                      "RATE, 5)");
      return;
    }
    if (y == nullptr || ic == nullptr || rate == nullptr || y->size < *n || ic->size < *n ||
        rate->size < *n)
      return;  // reported when the arrays were declared
    for (int32_t i = 0; i < static_cast<int32_t>(*n); ++i) {
      PendingEquation eq;
      eq.segment = segment;
      eq.target = y->base + i;
      eq.target_loc = tloc;
      eq.loc = loc;
      eq.integrator = true;
      eq.ic = Ref(ic->base + i, names[0]->loc);
      eq.ic_uses.push_back({ic->base + i, names[0]->loc});
      eq.value = Ref(rate->base + i, names[1]->loc);
      eq.uses.push_back({rate->base + i, names[1]->loc});
      Push(std::move(eq));
    }
  }

  /// Y = IMPL(GUESS, ERROR, FOFY): opens the implicit loop that the statements after it
  /// form, up to the one computing FOFY (S11: "the third argument is the output name of
  /// the last statement in the definition").
  void Implicit(const ast::Call& call, PendingEquation& eq) {
    eq.dropped = true;
    SourceLoc cloc = call.function.loc.valid() ? call.function.loc : eq.loc;
    if (eq.segment == Segment::kTerminal) {
      // TERMINAL runs in deck order, once: an implicit loop there would need its own
      // procedural iteration, which CSMP does not describe.
      ctx_.diag.Error(cloc, "IMPL is allowed only in INITIAL and DYNAMIC, not in TERMINAL");
      return;
    }
    if (call.args.size() != 3) {
      ctx_.diag.Error(cloc, fmt::format("'IMPL' takes 3 arguments, not {}", call.args.size()));
      return;
    }
    const ast::Identifier* fofy = SoleIdentifier(call.args[2]);
    if (fofy == nullptr || ctx_.FindArray(fofy->name) != nullptr ||
        fofy->name == ctx_.Name(eq.target)) {
      SourceLoc floc = call.args[2].loc.valid() ? call.args[2].loc : cloc;
      ctx_.diag.Error(floc,
                      "the third argument of IMPL must name what the loop's last "
                      "statement computes, as in Y = IMPL(1.0, 1.0E-6, F)");
      return;
    }
    std::optional<Expr> guess = ConvertExpression(call.args[0], ctx_, eq.uses);
    std::optional<Expr> error = ConvertExpression(call.args[1], ctx_, eq.uses);
    if (!guess || !error) return;
    eq.implicit = true;
    eq.ic = std::move(*guess);
    eq.impl_error = std::move(*error);
    eq.fofy = ctx_.Intern(fofy->name);
    eq.dropped = false;
  }

  /// Appends a statement, as a member of the implicit loop that is open, if any.
  void Push(PendingEquation eq) {
    if (open_loop_ >= 0 && !eq.dropped) {
      PendingEquation& loop = ctx_.equations[static_cast<size_t>(open_loop_)];
      if (eq.integrator || eq.implicit) {
        // An implicit loop holds ordinary statements only: this one ends it unclosed.
        UnclosedLoop(fmt::format(" before the {} at line {}", eq.implicit ? "IMPL" : "integrator",
                                 eq.loc.line));
      } else {
        eq.loop = open_loop_;
        loop.members.push_back(ctx_.equations.size());
      }
    }
    bool opens = eq.implicit && !eq.dropped && open_loop_ < 0;
    bool closes = eq.loop >= 0 && eq.target == ctx_.equations[static_cast<size_t>(eq.loop)].fofy;
    ctx_.equations.push_back(std::move(eq));
    if (opens) open_loop_ = static_cast<int>(ctx_.equations.size() - 1);
    if (closes) CloseLoop();
  }

  /// The loop is complete: it must read its output, and (its statements running in
  /// deck order) no statement may read a name a later one of the loop computes.
  void CloseLoop() {
    const PendingEquation& imp = ctx_.equations[static_cast<size_t>(open_loop_)];
    open_loop_ = -1;
    bool reads_output = false;
    for (size_t k = 0; k < imp.members.size(); ++k) {
      const PendingEquation& m = ctx_.equations[imp.members[k]];
      for (const Use& u : m.uses) {
        reads_output = reads_output || u.symbol == imp.target;
        for (size_t j = k; j < imp.members.size(); ++j) {
          const PendingEquation& later = ctx_.equations[imp.members[j]];
          if (later.target != u.symbol || u.symbol == imp.target) continue;
          Diagnostic& d = ctx_.diag.Error(
              u.loc, fmt::format("'{}' is read here before the implicit loop of '{}' computes "
                                 "it: the statements of an implicit loop run in deck order",
                                 ctx_.Name(u.symbol), ctx_.Name(imp.target)));
          DiagnosticSink::AddNote(d, later.target_loc,
                                  fmt::format("'{}' is computed here", ctx_.Name(u.symbol)));
        }
      }
    }
    if (!reads_output) {
      ctx_.diag.Error(
          imp.target_loc,
          fmt::format("the implicit loop of '{}' never reads '{}': a statement "
                      "between IMPL and '{}' must use it",
                      ctx_.Name(imp.target), ctx_.Name(imp.target), ctx_.Name(imp.fofy)));
    }
  }

  /// An IMPL whose loop no statement of its segment closes (before `where`, if given).
  void UnclosedLoop(const std::string& where = "") {
    if (open_loop_ < 0) return;
    PendingEquation& imp = ctx_.equations[static_cast<size_t>(open_loop_)];
    open_loop_ = -1;
    ctx_.diag.Error(imp.target_loc,
                    fmt::format("no statement after this IMPL computes '{}'{}: the third "
                                "argument of IMPL names the last statement of its loop, and "
                                "the loop holds ordinary statements only",
                                ctx_.Name(imp.fofy), where));
    imp.dropped = true;
    for (size_t m : imp.members) ctx_.equations[m].dropped = true;
  }

  /// Y1, Y2 = OUTSW(X1, X2) becomes Y1 = INSW(X1, X2, 0) and Y2 = INSW(X1, 0, X2): the
  /// same switch rule, and two ordinary equations for the sort.
  void SeveralOutputs(const ast::Assignment& a, SourceLoc loc) {
    const ast::Call* call = SoleCall(a.value);
    if (call == nullptr) {
      ctx_.diag.Error(loc,
                      "several targets need a block with several outputs, as in Y1, Y2 = "
                      "OUTSW(X1, X2) or a MACRO with several outputs: this right-hand side "
                      "has one value");
      return;
    }
    const BuiltinInfo* b = FindBuiltin(call->function.name);
    if (b == nullptr) return Unsupported(loc, "several assignment targets");
    SourceLoc cloc = call->function.loc.valid() ? call->function.loc : loc;
    size_t outputs = b->kind == BuiltinKind::Outputs2 ? 2 : 1;
    if (a.targets.size() != outputs) {
      ctx_.diag.Error(cloc, fmt::format("'{}' has {} output{}, not {}", b->name, outputs,
                                        outputs == 1 ? "" : "s", a.targets.size()));
      return;
    }
    if (call->args.size() != 2) {
      ctx_.diag.Error(cloc,
                      fmt::format("'{}' takes 2 arguments, not {}", b->name, call->args.size()));
      return;
    }
    std::vector<Use> uses;
    std::optional<Expr> x1 = ConvertExpression(call->args[0], ctx_, uses);
    std::optional<Expr> x2 = ConvertExpression(call->args[1], ctx_, uses);
    Expr zero;
    zero.loc = cloc;
    for (size_t i = 0; i < 2; ++i) {
      const ast::Target& t = a.targets[i];
      PendingEquation eq;
      eq.segment = segment_.value_or(Segment::kDynamic);
      eq.section = section_;
      eq.target_loc = t.name.loc.valid() ? t.name.loc : loc;
      eq.target = TargetSymbol(t, eq.target_loc);
      if (eq.target == kNoSymbol) continue;
      eq.loc = loc;
      eq.uses = uses;
      eq.dropped = !x1 || !x2;
      if (!eq.dropped) {
        eq.value.kind = ExprKind::kCall;
        eq.value.builtin = Builtin::kInsw;
        eq.value.loc = cloc;
        eq.value.args = {*x1, i == 0 ? *x2 : zero, i == 0 ? zero : *x2};
      }
      Push(std::move(eq));
    }
  }

  /// Y = REALPL(IC, P, X): the first-order lag P*Y' + Y = X, Y(0) = IC, as the
  /// integrator Y = INTGRL(IC, (X - Y)/P).
  void RealPole(const ast::Call& call, PendingEquation& eq) {
    eq.dropped = true;
    SourceLoc cloc = call.function.loc.valid() ? call.function.loc : eq.loc;
    if (eq.segment != Segment::kDynamic) {
      ctx_.diag.Error(cloc, fmt::format("REALPL is allowed only in DYNAMIC, not in {}",
                                        SegmentName(eq.segment)));
      return;
    }
    if (call.args.size() != 3) {
      ctx_.diag.Error(cloc, fmt::format("'REALPL' takes 3 arguments, not {}", call.args.size()));
      return;
    }
    std::optional<Expr> ic = ConvertExpression(call.args[0], ctx_, eq.ic_uses);
    std::optional<Expr> p = ConvertExpression(call.args[1], ctx_, eq.uses);
    std::optional<Expr> x = ConvertExpression(call.args[2], ctx_, eq.uses);
    if (!ic || !p || !x) return;
    Expr y;
    y.kind = ExprKind::kSymbol;
    y.symbol = eq.target;
    y.loc = eq.target_loc;
    Expr diff;
    diff.kind = ExprKind::kBinary;
    diff.op = Op::kSub;
    diff.loc = cloc;
    diff.args = {std::move(*x), std::move(y)};
    eq.value.kind = ExprKind::kBinary;
    eq.value.op = Op::kDiv;
    eq.value.loc = cloc;
    eq.value.args = {std::move(diff), std::move(*p)};
    eq.ic = std::move(*ic);
    eq.integrator = true;
    eq.dropped = false;
  }

  /// Checks a dynamic block's segment and arity and converts its arguments (into
  /// eq.uses, or eq.ic_uses for the first `ics`). Empty after an error (reported).
  std::vector<Expr> BlockArguments(const ast::Call& call, const PendingEquation& eq, size_t arity,
                                   size_t ics, std::vector<Use>& ic_uses, std::vector<Use>& uses) {
    const std::string& name = call.function.name;
    SourceLoc cloc = call.function.loc.valid() ? call.function.loc : eq.loc;
    if (eq.segment != Segment::kDynamic) {
      ctx_.diag.Error(cloc, fmt::format("{} is allowed only in DYNAMIC, not in {}", name,
                                        SegmentName(eq.segment)));
      return {};
    }
    if (call.args.size() != arity) {
      ctx_.diag.Error(
          cloc, fmt::format("'{}' takes {} arguments, not {}", name, arity, call.args.size()));
      return {};
    }
    std::vector<Expr> out;
    bool ok = true;
    for (size_t i = 0; i < arity; ++i) {
      std::optional<Expr> a = ConvertExpression(call.args[i], ctx_, i < ics ? ic_uses : uses);
      ok = ok && a.has_value();
      if (a) out.push_back(std::move(*a));
    }
    if (!ok) out.clear();
    return out;
  }

  static Expr Number(double v, SourceLoc loc) {
    Expr e;
    e.number = v;
    e.loc = loc;
    return e;
  }
  static Expr Ref(SymbolId id, SourceLoc loc) {
    Expr e;
    e.kind = ExprKind::kSymbol;
    e.symbol = id;
    e.loc = loc;
    return e;
  }
  static Expr Binary(Op op, Expr a, Expr b, SourceLoc loc) {
    Expr e;
    e.kind = ExprKind::kBinary;
    e.op = op;
    e.loc = loc;
    e.args = {std::move(a), std::move(b)};
    return e;
  }

  /// Y = LEDLAG(P1, P2, X): P2*Y' + Y = P1*X' + X without differentiating X, as
  /// Y = (P1/P2)*X + S with the hidden state S' = ((1 - P1/P2)*X - S)/P2, S(0) = 0
  /// (the block at rest before TIME 0). Y itself is an ordinary computed variable:
  /// X reaches it directly, so LEDLAG does not break a loop.
  void LeadLag(const ast::Call& call, PendingEquation& eq) {
    eq.dropped = true;
    std::vector<Use> uses;
    std::vector<Expr> a = BlockArguments(call, eq, 3, 0, uses, uses);
    if (a.empty()) return;
    SourceLoc loc = call.function.loc.valid() ? call.function.loc : eq.loc;
    Expr ratio = Binary(Op::kDiv, a[0], a[1], loc);
    Hidden h;
    h.equation = ctx_.equations.size();
    h.block = "LEDLAG";
    h.loc = loc;
    h.ic = Number(0.0, loc);
    h.uses = uses;
    // The rate, with kNoSymbol standing for S until S has its symbol.
    Expr gain = Binary(Op::kSub, Number(1.0, loc), ratio, loc);
    Expr drive = Binary(Op::kSub, Binary(Op::kMul, gain, a[2], loc), Ref(kNoSymbol, loc), loc);
    h.rate = Binary(Op::kDiv, std::move(drive), a[1], loc);
    eq.value = Binary(Op::kAdd, Binary(Op::kMul, ratio, a[2], loc), Ref(kNoSymbol, loc), loc);
    eq.uses = std::move(uses);
    eq.dropped = false;
    hidden_.push_back(std::move(h));
  }

  /// Y = CMPXPL(IC1, IC2, P1, P2, X): Y'' + 2*P1*P2*Y' + P2**2*Y = P2**2*X with
  /// Y(0) = IC1, Y'(0) = IC2, as Y = INTGRL(IC1, V) and the hidden state
  /// V = INTGRL(IC2, P2**2*(X - Y) - 2*P1*P2*V). Y is a state like REALPL's.
  void ComplexPole(const ast::Call& call, PendingEquation& eq) {
    eq.dropped = true;
    std::vector<Use> ic_uses, uses;
    std::vector<Expr> a = BlockArguments(call, eq, 5, 2, ic_uses, uses);
    if (a.empty()) return;
    SourceLoc loc = call.function.loc.valid() ? call.function.loc : eq.loc;
    Hidden h;
    h.equation = ctx_.equations.size();
    h.block = "CMPXPL";
    h.loc = loc;
    h.ic = a[1];
    h.ic_uses = ic_uses;
    h.uses = uses;
    Expr p2sq = Binary(Op::kMul, a[3], a[3], loc);
    Expr error = Binary(Op::kSub, a[4], Ref(eq.target, eq.target_loc), loc);
    Expr damping = Binary(Op::kMul, Binary(Op::kMul, Number(2.0, loc), a[2], loc), a[3], loc);
    h.rate = Binary(Op::kSub, Binary(Op::kMul, std::move(p2sq), std::move(error), loc),
                    Binary(Op::kMul, std::move(damping), Ref(kNoSymbol, loc), loc), loc);
    eq.ic = a[0];
    eq.ic_uses = std::move(ic_uses);
    eq.value = Ref(kNoSymbol, loc);
    eq.integrator = true;
    eq.dropped = false;
    hidden_.push_back(std::move(h));
  }

  /// Y = MODINT(IC, X1, X2, X3): the integrator state Y, Y(0) = IC, whose rate is the
  /// compiled MODINT block (X3 while X1 > 0, else 0; docs/blocks.md); the driver resets Y
  /// to IC where X1 <= 0 and X2 <= 0. IC is read by the rate too (the reset value).
  void ModeIntegrator(const ast::Call& call, PendingEquation& eq) {
    eq.dropped = true;
    std::vector<Use> ic_uses, uses;
    std::vector<Expr> a = BlockArguments(call, eq, 4, 1, ic_uses, uses);
    if (a.empty()) return;
    SourceLoc loc = call.function.loc.valid() ? call.function.loc : eq.loc;
    uses.insert(uses.end(), ic_uses.begin(), ic_uses.end());
    eq.ic = a[0];
    eq.ic_uses = std::move(ic_uses);
    eq.value.kind = ExprKind::kCall;
    eq.value.builtin = Builtin::kModint;
    eq.value.loc = loc;
    eq.value.args = std::move(a);
    eq.uses = std::move(uses);
    eq.integrator = true;
    eq.dropped = false;
  }

  /// Points every kNoSymbol placeholder of e at id.
  static void Bind(Expr& e, SymbolId id) {
    if (e.kind == ExprKind::kSymbol && e.symbol == kNoSymbol) e.symbol = id;
    for (Expr& a : e.args) Bind(a, id);
  }

  /// The hidden states get their symbols after every deck name, so that they do
  /// not break the storage order FORTRAN arrays rely on (names in the order the
  /// deck defines them, DeclareStorageOrder).
  void AddHiddenStates() {
    for (Hidden& h : hidden_) {
      PendingEquation& owner = ctx_.equations[h.equation];
      SymbolId id = ctx_.Intern(h.block + " state of " + ctx_.Name(owner.target));
      ctx_.model.symbols[id].hidden = true;
      Bind(owner.value, id);
      Bind(h.rate, id);
      PendingEquation eq;
      eq.segment = Segment::kDynamic;
      eq.target = id;
      eq.target_loc = h.loc;
      eq.loc = owner.loc;
      eq.value = std::move(h.rate);
      eq.uses = std::move(h.uses);
      eq.integrator = true;
      eq.ic = std::move(h.ic);
      eq.ic_uses = std::move(h.ic_uses);
      ctx_.equations.push_back(std::move(eq));
    }
    hidden_.clear();
  }

  void Integrator(const ast::Call& call, PendingEquation& eq) {
    eq.integrator = true;
    eq.dropped = true;
    SourceLoc cloc = call.function.loc.valid() ? call.function.loc : eq.loc;
    if (eq.segment != Segment::kDynamic) {
      ctx_.diag.Error(cloc, fmt::format("INTGRL is allowed only in DYNAMIC, not in {}",
                                        SegmentName(eq.segment)));
      eq.integrator = false;  // the name is still computed in that segment
      return;
    }
    if (call.args.size() != 2) {
      // A third argument makes an array integrator (ArrayIntegrator).
      ctx_.diag.Error(cloc, fmt::format("'INTGRL' takes 2 arguments (IC, RATE), or 3 for an "
                                        "array integrator (IC, RATE, N), not {}",
                                        call.args.size()));
      return;
    }
    std::optional<Expr> ic = ConvertExpression(call.args[0], ctx_, eq.ic_uses);
    std::optional<Expr> rate = ConvertExpression(call.args[1], ctx_, eq.uses);
    if (!ic || !rate) return;
    eq.ic = std::move(*ic);
    eq.value = std::move(*rate);
    eq.dropped = false;
  }

  void Card(const ast::Statement& st) { ctx_.blocks.back().cards.push_back(&st); }

  void Data(const ast::DataStatement& d, const ast::Statement& st) {
    Card(st);
    if (!IsDataKeyword(d.keyword)) return;
    for (const ast::DataItem& item : d.items) {
      SourceLoc loc = item.loc.valid() ? item.loc : st.loc;
      if (!item.subscripts.empty() || ctx_.FindArray(item.name.name) != nullptr) {
        const std::string& name = item.name.name;
        ctx_.diag.Error(
            loc, item.subscripts.empty()
                     ? fmt::format("'{}' is a STORAGE array: give its values on a TABLE card, "
                                   "as in TABLE {}(1)=1.0",
                                   name, name)
                     : fmt::format("{} cannot give array elements: give the values of '{}' "
                                   "on a TABLE card, as in TABLE {}(1)=1.0",
                                   ast::KeywordSpelling(d.keyword), name, name));
        ctx_.MarkBad(name);
        continue;
      }
      SymbolId id = ctx_.Intern(item.name.name);
      if (ctx_.IsSystem(id)) {
        ctx_.diag.Error(loc, fmt::format("'{}' is a system variable and cannot be given on {}",
                                         item.name.name, ast::KeywordSpelling(d.keyword)));
        continue;
      }
      ctx_.data_defs.emplace(id, DataDef{loc, d.keyword, ctx_.blocks.size() - 1});
    }
  }

  /// TABLE A(1)=1.0, B(2-4)=3*2.0: data for array elements, like PARAM (read in runs.cpp).
  void Table(const ast::TableStatement& t, const ast::Statement& st) {
    Card(st);
    for (const ast::TableItem& item : t.items) {
      SourceLoc loc = item.loc.valid() ? item.loc : st.loc;
      for (SymbolId id : TableElements(ctx_, item, loc)) {
        ctx_.data_defs.emplace(id, DataDef{loc, Keyword::kTable, ctx_.blocks.size() - 1});
      }
    }
  }

  void List(const ast::ListStatement& l, const ast::Statement& st) {
    // Declared by DeclareArrays; like FIXED, a declaration of the model, not a rerun's.
    if (l.keyword == Keyword::kStorage) {
      StructureAllowed(st.loc);
      return;
    }
    if (l.keyword == Keyword::kPrint || l.keyword == Keyword::kReset ||
        l.keyword == Keyword::kPrtPlt || l.keyword == Keyword::kOutput ||
        l.keyword == Keyword::kRange || l.keyword == Keyword::kPrepare)
      return Card(st);
    if (S360Card(l.keyword, st.loc, ctx_)) return;
    if (l.keyword != Keyword::kFixed) return Unsupported(st.loc, FeatureName(l.keyword));
    if (!StructureAllowed(st.loc)) return;
    for (const ast::ListItem& item : l.items) {
      SourceLoc loc = item.loc.valid() ? item.loc : st.loc;
      if (!item.args.empty()) {
        // An array's elements share one type, as in FORTRAN: the name makes them all INTEGER.
        ctx_.diag.Error(loc, fmt::format("FIXED declares names, not elements: write FIXED {} to "
                                         "make every element of the array '{}' INTEGER",
                                         item.name.name, item.name.name));
      } else if (SymbolId id = ctx_.Lookup(item.name.name); id != kNoSymbol && ctx_.IsSystem(id)) {
        ctx_.diag.Error(
            loc, fmt::format("'{}' is a system variable and cannot be FIXED", item.name.name));
      }
    }
  }

  /// Drops a last block that no END closes (run 1 is kept even without END).
  void CloseBlocks() {
    auto& blocks = ctx_.blocks;
    if (blocks.size() > 1 && !blocks.back().end) {
      if (!blocks.back().cards.empty()) {
        ctx_.diag.Warning(blocks.back().cards.front()->loc,
                          "data and control cards after the last END are ignored: no END "
                          "follows them");
      }
      blocks.pop_back();
    }
  }

  /// A hidden integrator of a block (LEDLAG, CMPXPL), made once the deck is read.
  struct Hidden {
    size_t equation = 0;  ///< index into ctx_.equations of the block's statement
    std::string block;
    SourceLoc loc;
    Expr ic, rate;  ///< kNoSymbol in rate stands for the hidden state itself
    std::vector<Use> ic_uses, uses;
  };

  Context& ctx_;
  ProceduralBuilder proc_{ctx_};
  int section_ = 0;  ///< sorted section of the current segment (NOSORT cards start new ones)
  std::vector<Hidden> hidden_;
  std::optional<Segment> segment_;
  SourceLoc segment_loc_;
  SourceLoc first_implicit_;    ///< first model statement before any segment card
  int refused_procedures_ = 0;  ///< PROCEDURE cards refused whose ENDPRO is still to come
  SourceLoc first_end_;
  int open_loop_ = -1;  ///< ctx_.equations index of an IMPL whose loop is not closed yet
  bool seen_end_ = false;
  bool stopped_ = false;
  bool ended_job_ = false;
  bool warned_after_endjob_ = false;
};

}  // namespace

void DeclareFixed(const ast::Deck& deck, Context& ctx) {
  for (const ast::Statement& st : deck.statements) {
    const auto* l = boost::get<ast::ListStatement>(&st.body.get());
    if (l == nullptr || l->keyword != Keyword::kFixed) continue;
    for (const ast::ListItem& item : l->items) {
      if (!item.args.empty()) continue;
      ctx.fixed_names.insert(item.name.name);
      ctx.fixed_locs.emplace(item.name.name, item.loc.valid() ? item.loc : st.loc);
    }
  }
}

void DeclareTables(const ast::Deck& deck, Context& ctx) {
  for (const ast::Statement& st : deck.statements) {
    const auto* f = boost::get<ast::FunctionStatement>(&st.body.get());
    if (f == nullptr || ctx.table_ids.count(f->name.name)) continue;
    ctx.table_ids.emplace(f->name.name, static_cast<int>(ctx.model.tables.size()));
    ctx.table_locs.emplace(f->name.name, st.loc);
    ctx.model.tables.push_back(f->name.name);
  }
}

void CollectStatements(const ast::Deck& deck, Context& ctx, ast::Deck* owned) {
  Collector(ctx).Run(deck, owned);
}

}  // namespace csmp::sema::detail
