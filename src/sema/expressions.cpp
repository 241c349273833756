// ast::Expression (one precedence level per node) -> sema::Expr (a binary tree):
// folds each level (left to right, '**' right to left), resolves names to
// symbols, checks builtin calls and marks the nodes FORTRAN computes in INTEGER.
#include <fmt/format.h>

#include <algorithm>
#include <boost/variant/get.hpp>

#include "sema/builtin_table.hpp"
#include "sema/context.hpp"

namespace csmp::sema::detail {

namespace {

Op ToOp(ast::OpCode c) {
  switch (c) {
    case ast::OpCode::kOr:
      return Op::kOr;
    case ast::OpCode::kAnd:
      return Op::kAnd;
    case ast::OpCode::kEq:
      return Op::kEq;
    case ast::OpCode::kNe:
      return Op::kNe;
    case ast::OpCode::kLt:
      return Op::kLt;
    case ast::OpCode::kLe:
      return Op::kLe;
    case ast::OpCode::kGt:
      return Op::kGt;
    case ast::OpCode::kGe:
      return Op::kGe;
    case ast::OpCode::kAdd:
      return Op::kAdd;
    case ast::OpCode::kSub:
      return Op::kSub;
    case ast::OpCode::kMul:
      return Op::kMul;
    case ast::OpCode::kDiv:
      return Op::kDiv;
    case ast::OpCode::kPow:
      return Op::kPow;
    case ast::OpCode::kNeg:
      return Op::kNeg;
    case ast::OpCode::kNot:
      return Op::kNot;
    case ast::OpCode::kPlus:
      break;  // dropped by the caller
  }
  return Op::kAdd;
}

bool IsArithmetic(Op op) {
  return op == Op::kAdd || op == Op::kSub || op == Op::kMul || op == Op::kDiv || op == Op::kPow ||
         op == Op::kNeg;
}

/// Whether FORTRAN gives a builtin's result as INTEGER for these arguments:
/// the I-functions always, the generic ones (ABS, MAX, MIN, MOD, SIGN) when
/// every argument is integer.
bool CallIsInteger(Builtin b, const std::vector<Expr>& args) {
  bool all_int = !args.empty();
  for (const Expr& a : args) all_int = all_int && a.integer;
  switch (b) {
    case Builtin::kIabs:
    case Builtin::kIdim:
    case Builtin::kMax0:
    case Builtin::kMin0:
    case Builtin::kIfix:
    case Builtin::kInt:
      return true;
    case Builtin::kAbs:
    case Builtin::kMax:
    case Builtin::kMin:
    case Builtin::kMod:
    case Builtin::kSign:
      return all_int;
    default:
      return false;
  }
}

std::string ArityText(const BuiltinInfo& b) {
  auto plural = [](int n) { return n == 1 ? "argument" : "arguments"; };
  if (b.max_args < 0) return fmt::format("at least {} {}", b.min_args, plural(b.min_args));
  if (b.min_args == b.max_args) return fmt::format("{} {}", b.min_args, plural(b.min_args));
  return fmt::format("{} to {} arguments", b.min_args, b.max_args);
}

class Converter {
 public:
  Converter(Context& ctx, std::vector<Use>& uses) : ctx_(ctx), uses_(uses) {}

  std::optional<Expr> Expression(const ast::Expression& e) {
    bool all_pow = !e.rest.empty();
    for (const ast::Operation& o : e.rest) all_pow = all_pow && o.op == ast::OpCode::kPow;
    if (!all_pow) {
      // Left to right, folded as it goes; every operand is converted even after one
      // failed, so that each reports its own errors.
      std::optional<Expr> acc = Operand(e.first, e.loc);
      for (const ast::Operation& o : e.rest) {
        std::optional<Expr> rhs = Operand(o.operand, o.loc);
        if (acc && rhs) {
          acc = Binary(ToOp(o.op), std::move(*acc), std::move(*rhs), o.loc);
        } else {
          acc.reset();
        }
      }
      return acc;
    }
    std::vector<std::optional<Expr>> items;
    items.reserve(e.rest.size() + 1);
    items.push_back(Operand(e.first, e.loc));
    for (const ast::Operation& o : e.rest) items.push_back(Operand(o.operand, o.loc));
    for (const auto& it : items) {
      if (!it) return std::nullopt;
    }
    // A**B**C = A**(B**C)
    Expr acc = std::move(*items.back());
    for (size_t i = e.rest.size(); i-- > 0;) {
      acc = Binary(Op::kPow, std::move(*items[i]), std::move(acc), e.rest[i].loc);
    }
    return acc;
  }

  std::optional<Expr> Operand(const ast::Operand& o, SourceLoc where) {
    const auto& v = o.get();
    if (const auto* n = boost::get<ast::Number>(&v)) {
      Expr x;
      x.kind = ExprKind::kNumber;
      x.number = n->value;
      x.integer = n->integer;
      x.loc = n->loc;
      return x;
    }
    if (const auto* id = boost::get<ast::Identifier>(&v)) return Name(*id);
    if (const auto* u = boost::get<ast::x3::forward_ast<ast::Unary>>(&v)) return Unary(u->get());
    if (const auto* c = boost::get<ast::x3::forward_ast<ast::Call>>(&v)) return Call(c->get());
    if (const auto* e = boost::get<ast::x3::forward_ast<ast::Expression>>(&v)) {
      return Expression(e->get());
    }
    ctx_.diag.Error(where, "expected expression");
    return std::nullopt;
  }

 private:
  static Expr Binary(Op op, Expr lhs, Expr rhs, SourceLoc loc) {
    Expr x;
    x.kind = ExprKind::kBinary;
    x.op = op;
    x.integer = IsArithmetic(op) && lhs.integer && rhs.integer;
    x.loc = loc.valid() ? loc : lhs.loc;
    x.args.reserve(2);
    x.args.push_back(std::move(lhs));
    x.args.push_back(std::move(rhs));
    return x;
  }

  std::optional<Expr> Name(const ast::Identifier& id) {
    if (!allow_arrays_ && ctx_.FindArray(id.name) != nullptr) {
      ctx_.diag.Error(
          id.loc, fmt::format("'{}' is an array: name one element, as in {}(1)", id.name, id.name));
      return std::nullopt;
    }
    Expr x;
    x.kind = ExprKind::kSymbol;
    x.symbol = ctx_.Intern(id.name);
    x.integer = ctx_.model.symbols[x.symbol].fixed;
    x.loc = id.loc;
    uses_.push_back({x.symbol, id.loc});
    return x;
  }

  std::optional<Expr> Unary(const ast::Unary& u) {
    std::optional<Expr> operand = Operand(u.operand, u.loc);
    if (!operand || u.op == ast::OpCode::kPlus) return operand;
    Expr x;
    x.kind = ExprKind::kUnary;
    x.op = ToOp(u.op);
    x.integer = x.op == Op::kNeg && operand->integer;
    x.loc = u.loc;
    x.args.push_back(std::move(*operand));
    return x;
  }

  /// DELAY(N, P, X) with a constant P below zero would read X in the future.
  bool NegativeDelay(const ast::Call& c, const std::vector<Expr>& args) {
    if (args.size() != 3) return true;
    const Expr& p = args[1];
    double v = 1;
    if (p.kind == ExprKind::kNumber) v = p.number;
    if (p.kind == ExprKind::kUnary && p.op == Op::kNeg && p.args.size() == 1 &&
        p.args[0].kind == ExprKind::kNumber)
      v = -p.args[0].number;
    if (!(v < 0)) return true;
    SourceLoc at = c.args.size() == 3 && c.args[1].loc.valid() ? c.args[1].loc : c.loc;
    ctx_.diag.Error(at, fmt::format("the delay P of DELAY(N, P, X) must not be negative, not {}: "
                                    "X(TIME - P) would lie in the future",
                                    v));
    return false;
  }

  std::optional<Expr> Call(const ast::Call& c) {
    const std::string& name = c.function.name;
    SourceLoc loc = c.function.loc.valid() ? c.function.loc : c.loc;
    if (const ArrayInfo* a = ctx_.FindArray(name)) return Element(c, *a, loc);
    if (name == "IMPL") {
      ctx_.diag.Error(loc,
                      "IMPL must be the whole right-hand side of its statement, as in "
                      "Y = IMPL(1.0, 1.0E-6, F)");
      return std::nullopt;
    }
    const BuiltinInfo* b = FindBuiltin(name);
    const UserSubprogram* user = b == nullptr ? FindSubprogram(name) : nullptr;
    std::optional<std::vector<Expr>> args;
    std::vector<size_t> starts;
    if (b == nullptr || b->kind != BuiltinKind::Table)
      args = Arguments(c, user != nullptr, &starts);
    if (b != nullptr && b->id == Builtin::kDelay && starts.size() == 3) {
      // DELAY(N, P, X) at TIME t needs X only at t - P: a loop through X is no loop.
      for (size_t i = starts[2]; i < uses_.size(); ++i) uses_[i].past = true;
    }
    if (b == nullptr) {
      if (user != nullptr) return UserCall(c, *user, std::move(args), loc);
      if (ctx_.options.subprograms_failed) return std::nullopt;  // reported with the FORTRAN
      if (ctx_.Lookup(name) != kNoSymbol) {  // a variable of the deck, read with a subscript
        ctx_.diag.Error(loc,
                        fmt::format("'{}' is not an array: no STORAGE card declares it", name));
        return std::nullopt;
      }
      Diagnostic& d = ctx_.diag.Error(loc, fmt::format("unknown function '{}'", name));
      std::vector<std::string> known = BuiltinNames();
      if (ctx_.options.subprograms)
        for (const UserSubprogram& u : *ctx_.options.subprograms) known.push_back(u.name);
      Context::SuggestName(d, loc, name, known);
      return std::nullopt;
    }
    if (b->kind == BuiltinKind::Integral && b->id != Builtin::kIntgrl) {
      const char* form = b->id == Builtin::kRealpl   ? "REALPL(IC, P, X)"
                         : b->id == Builtin::kLedlag ? "LEDLAG(P1, P2, X)"
                         : b->id == Builtin::kModint ? "MODINT(IC, X1, X2, X3)"
                                                     : "CMPXPL(IC1, IC2, P1, P2, X)";
      ctx_.diag.Error(loc, fmt::format("{} must be the whole right-hand side of its statement, "
                                       "as in Y = {}",
                                       b->name, form));
      return std::nullopt;
    }
    if (b->kind == BuiltinKind::Integral) {
      ctx_.diag.Error(loc,
                      "INTGRL must be the whole right-hand side of its statement, as in "
                      "Y = INTGRL(IC, RATE)");
      return std::nullopt;
    }
    if (b->kind == BuiltinKind::Outputs2) {
      ctx_.diag.Error(loc, fmt::format("'{}' has two outputs: write it as the whole statement "
                                       "Y1, Y2 = {}(...)",
                                       name, name));
      return std::nullopt;
    }
    int n = static_cast<int>(c.args.size());
    if (n < b->min_args || (b->max_args >= 0 && n > b->max_args)) {
      ctx_.diag.Error(loc, fmt::format("'{}' takes {}, not {}", name, ArityText(*b), n));
      return std::nullopt;
    }
    if (b->kind == BuiltinKind::Table) return TableCall(c, *b, loc);
    if (!args) return std::nullopt;
    if (b->id == Builtin::kDelay && !NegativeDelay(c, *args)) return std::nullopt;
    Expr x;
    x.kind = ExprKind::kCall;
    x.builtin = b->id;
    x.integer = CallIsInteger(b->id, *args);
    x.loc = loc;
    x.args = std::move(*args);
    return x;
  }

  /// AFGEN(F, X) / NLFGEN(F, X): F is the name of a FUNCTION table, not a variable.
  std::optional<Expr> TableCall(const ast::Call& c, const BuiltinInfo& b, SourceLoc loc) {
    const ast::Identifier* table = SoleIdentifier(c.args[0]);
    SourceLoc tloc = c.args[0].loc.valid() ? c.args[0].loc : loc;
    std::optional<Expr> x = Expression(c.args[1]);
    if (table == nullptr) {
      ctx_.diag.Error(tloc, fmt::format("the first argument of '{}' must be the name of a "
                                        "FUNCTION table",
                                        b.name));
      return std::nullopt;
    }
    if (table->loc.valid()) tloc = table->loc;
    auto it = ctx_.table_ids.find(table->name);
    if (it == ctx_.table_ids.end()) {
      if (ctx_.OnBadCard(table->name)) return std::nullopt;
      if (ctx_.Lookup(table->name) != kNoSymbol) {
        ctx_.diag.Error(tloc, fmt::format("'{}' is a variable, not a FUNCTION table: the first "
                                          "argument of {} names a table a FUNCTION card gives",
                                          table->name, b.name));
        return std::nullopt;
      }
      Diagnostic& d =
          ctx_.diag.Error(tloc, fmt::format("no FUNCTION card gives the table '{}'", table->name));
      Context::SuggestName(d, tloc, table->name, ctx_.model.tables);
      return std::nullopt;
    }
    if (!x) return std::nullopt;
    ctx_.table_uses.push_back({it->second, b.id, tloc});
    Expr e;
    e.kind = ExprKind::kCall;
    e.builtin = b.id;
    e.table = it->second;
    e.loc = loc;
    e.args.push_back(std::move(*x));
    return e;
  }

  const UserSubprogram* FindSubprogram(const std::string& name) const {
    if (!ctx_.options.subprograms) return nullptr;
    for (const UserSubprogram& u : *ctx_.options.subprograms)
      if (u.name == name) return &u;
    return nullptr;
  }

  /// A call of a FORTRAN FUNCTION from the deck. A bare name passed to an array
  /// dummy hands over the storage from that name on, so the statement reads all
  /// of it (the sort must see every variable the array covers).
  std::optional<Expr> UserCall(const ast::Call& c, const UserSubprogram& u,
                               std::optional<std::vector<Expr>> args, SourceLoc loc) {
    if (!u.is_function) {
      ctx_.diag.Error(loc, fmt::format("'{}' is a SUBROUTINE: it cannot be used in an "
                                       "expression (CALL it from a NOSORT section)",
                                       u.name));
      return std::nullopt;
    }
    if (c.args.size() != u.array_sizes.size()) {
      Diagnostic& d =
          ctx_.diag.Error(loc, fmt::format("FUNCTION '{}' takes {} argument{}, not {}", u.name,
                                           u.array_sizes.size(),
                                           u.array_sizes.size() == 1 ? "" : "s", c.args.size()));
      DiagnosticSink::AddNote(d, u.loc, fmt::format("'{}' is defined here", u.name));
      return std::nullopt;
    }
    if (!args) return std::nullopt;
    for (size_t i = 0; i < args->size(); ++i) {
      const Expr& a = (*args)[i];
      if (a.kind != ExprKind::kSymbol || u.array_sizes[i] == 0) continue;
      // The Use of the name itself was recorded by Name(); widen it to the array.
      for (auto it = uses_.rbegin(); it != uses_.rend(); ++it) {
        if (it->symbol == a.symbol && it->loc == a.loc) {
          it->extent = u.array_sizes[i];
          break;
        }
      }
    }
    auto& subs = ctx_.model.subprograms;
    auto found = std::find_if(subs.begin(), subs.end(),
                              [&](const Model::Subprogram& s) { return s.name == u.name; });
    if (found == subs.end()) {
      subs.push_back({u.name, u.array_sizes});
      found = subs.end() - 1;
    }
    Expr x;
    x.kind = ExprKind::kUserCall;
    x.subprogram = static_cast<int32_t>(found - subs.begin());
    x.loc = loc;
    x.args = std::move(*args);
    return x;
  }

  /// An array element A(i): a constant subscript is the element's own symbol (bounds
  /// checked here); another must be INTEGER and is looked up at run time, and for the
  /// sort the statement reads the whole array.
  std::optional<Expr> Element(const ast::Call& c, const ArrayInfo& a, SourceLoc loc) {
    const std::string& name = c.function.name;
    if (c.args.size() != 1) {
      ctx_.diag.Error(loc,
                      fmt::format("'{}' takes one subscript: arrays are one-dimensional", name));
      return std::nullopt;
    }
    SourceLoc sloc = c.args[0].loc.valid() ? c.args[0].loc : loc;
    if (std::optional<long> n = IntegerConstant(c.args[0])) {
      SymbolId id = ctx_.ConstantElement(a, name, *n, sloc);
      if (id == kNoSymbol) return std::nullopt;
      Expr x;
      x.kind = ExprKind::kSymbol;
      x.symbol = id;
      x.integer = ctx_.model.symbols[id].fixed;
      x.loc = loc;
      uses_.push_back({id, loc});
      return x;
    }
    bool saved = allow_arrays_;
    allow_arrays_ = false;
    std::optional<Expr> sub = Expression(c.args[0]);
    allow_arrays_ = saved;
    if (!sub) return std::nullopt;
    if (!sub->integer) {
      ctx_.diag.Error(sloc, fmt::format("the subscript of '{}' must be INTEGER: an integer "
                                        "constant, a FIXED name or an expression of them",
                                        name));
      return std::nullopt;
    }
    Expr x;
    x.kind = ExprKind::kElement;
    x.symbol = a.base;
    x.array_size = a.size;
    x.integer = ctx_.model.symbols[a.base].fixed;
    x.loc = loc;
    x.args.push_back(std::move(*sub));
    uses_.push_back({a.base, loc, static_cast<size_t>(a.size)});
    return x;
  }

  /// A bare array name is allowed only as a whole argument of a FORTRAN subprogram
  /// (by reference: the storage from its first element on).
  std::optional<std::vector<Expr>> Arguments(const ast::Call& c, bool by_reference = false,
                                             std::vector<size_t>* starts = nullptr) {
    std::vector<Expr> args;
    bool ok = true;
    for (const ast::Expression& a : c.args) {
      if (starts != nullptr) starts->push_back(uses_.size());
      bool saved = allow_arrays_;
      allow_arrays_ = by_reference && SoleIdentifier(a) != nullptr;
      std::optional<Expr> x = Expression(a);
      allow_arrays_ = saved;
      if (x) {
        args.push_back(std::move(*x));
      } else {
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    return args;
  }

  Context& ctx_;
  std::vector<Use>& uses_;
  bool allow_arrays_ = false;
};

}  // namespace

std::optional<Expr> ConvertExpression(const ast::Expression& e, Context& ctx,
                                      std::vector<Use>& uses) {
  return Converter(ctx, uses).Expression(e);
}

const ast::Identifier* SoleIdentifier(const ast::Expression& e) {
  if (!e.rest.empty()) return nullptr;
  const auto& v = e.first.get();
  if (const auto* id = boost::get<ast::Identifier>(&v)) return id;
  if (const auto* x = boost::get<ast::x3::forward_ast<ast::Expression>>(&v))
    return SoleIdentifier(x->get());
  return nullptr;
}

const ast::Call* SoleCall(const ast::Expression& e) {
  if (!e.rest.empty()) return nullptr;
  const auto& v = e.first.get();
  if (const auto* c = boost::get<ast::x3::forward_ast<ast::Call>>(&v)) return &c->get();
  if (const auto* x = boost::get<ast::x3::forward_ast<ast::Expression>>(&v))
    return SoleCall(x->get());
  return nullptr;
}

}  // namespace csmp::sema::detail
