// Arrays: takes the STORAGE cards and the array integrators Y = INTGRL(IC, RATE, N)
// of the deck and gives each array its consecutive element symbols A(1) ... A(n);
// resolves constant subscripts and the ranges `A(1-5)` of output lists and TABLE
// cards to those symbols, with the bounds checked where the subscript stands.
#include <fmt/format.h>

#include <boost/variant/get.hpp>
#include <tuple>

#include "sema/context.hpp"

namespace csmp::sema::detail {

namespace {

/// A larger array is surely a mistake (and would only exhaust memory).
constexpr long kMaxArraySize = 100000;

/// An integer literal used as a subscript, a size or a range's end: exact below 2^53;
/// beyond it, where a double no longer holds every integer and a long may not hold the
/// value at all (converting it would be undefined), the nearest of +-2^53, which every
/// bounds check refuses.
long IndexValue(double v) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (!(v > -kExact)) return -static_cast<long>(kExact);
  if (v > kExact) return static_cast<long>(kExact);
  return static_cast<long>(v);
}

std::optional<long> OperandConstant(const ast::Operand& o) {
  const auto& v = o.get();
  if (const auto* n = boost::get<ast::Number>(&v)) {
    if (!n->integer) return std::nullopt;
    return IndexValue(n->value);
  }
  if (const auto* u = boost::get<ast::x3::forward_ast<ast::Unary>>(&v)) {
    std::optional<long> x = OperandConstant(u->get().operand);
    if (!x) return std::nullopt;
    if (u->get().op == ast::OpCode::kNeg) return -*x;
    if (u->get().op == ast::OpCode::kPlus) return x;
    return std::nullopt;
  }
  if (const auto* e = boost::get<ast::x3::forward_ast<ast::Expression>>(&v)) {
    return IntegerConstant(e->get());
  }
  return std::nullopt;
}

/// `i-j` written with two integer literals: a range in a list or on a TABLE card.
std::optional<std::pair<long, long>> Range(const ast::Expression& e) {
  if (e.rest.size() != 1 || e.rest[0].op != ast::OpCode::kSub) return std::nullopt;
  const auto* a = boost::get<ast::Number>(&e.first.get());
  const auto* b = boost::get<ast::Number>(&e.rest[0].operand.get());
  if (a == nullptr || b == nullptr || !a->integer || !b->integer) return std::nullopt;
  return std::make_pair(IndexValue(a->value), IndexValue(b->value));
}

class ArrayDeclarer {
 public:
  explicit ArrayDeclarer(Context& ctx) : ctx_(ctx) {}

  void Run(const ast::Deck& deck) {
    for (const ast::Statement& st : deck.statements) {
      const auto* l = boost::get<ast::ListStatement>(&st.body.get());
      if (l != nullptr && l->keyword == ast::Keyword::kStorage) Storage(*l, st.loc);
    }
    for (const ast::Statement& st : deck.statements) {
      const auto* a = boost::get<ast::Assignment>(&st.body.get());
      if (a != nullptr && a->targets.size() == 1) ArrayIntegrator(*a, st.loc);
    }
  }

 private:
  void Storage(const ast::ListStatement& l, SourceLoc card) {
    for (const ast::ListItem& item : l.items) {
      SourceLoc loc = item.loc.valid() ? item.loc : card;
      const std::string& name = item.name.name;
      std::optional<long> n =
          item.args.size() == 1 ? IntegerConstant(item.args[0]) : std::optional<long>();
      if (!n || *n < 1 || *n > kMaxArraySize) {
        ctx_.diag.Error(loc, fmt::format("STORAGE {}: give the number of elements as a positive "
                                         "integer constant of at most {}, as in {}(10)",
                                         name, kMaxArraySize, name));
        continue;
      }
      if (Refused(name, loc)) continue;
      if (const ArrayInfo* a = ctx_.FindArray(name)) {
        Diagnostic& d = ctx_.diag.Error(loc, fmt::format("array '{}' is declared twice", name));
        DiagnosticSink::AddNote(d, a->loc, "first declared here");
        continue;
      }
      ctx_.DeclareArray(name, static_cast<int32_t>(*n), loc);
    }
  }

  bool Refused(const std::string& name, SourceLoc loc) {
    SymbolId id = ctx_.Lookup(name);
    if (id != kNoSymbol && ctx_.IsSystem(id)) {
      ctx_.diag.Error(loc, fmt::format("'{}' is a system variable and cannot be an array", name));
      return true;
    }
    return false;
  }

  /// Y = INTGRL(IC, RATE, N) "automatically creates arrays" Y, IC and RATE (S1 ex.5).
  void ArrayIntegrator(const ast::Assignment& a, SourceLoc loc) {
    const ast::Call* call = SoleCall(a.value);
    if (call == nullptr || call->function.name != "INTGRL" || call->args.size() != 3) return;
    std::optional<long> n = IntegerConstant(call->args[2]);
    if (!n || *n < 1 || *n > kMaxArraySize) return;  // reported with the statement
    const ast::Identifier* ic = SoleIdentifier(call->args[0]);
    const ast::Identifier* rate = SoleIdentifier(call->args[1]);
    if (ic == nullptr || rate == nullptr || !a.targets[0].subscripts.empty()) return;
    const std::pair<const std::string*, SourceLoc> names[] = {
        {&a.targets[0].name.name, a.targets[0].name.loc.valid() ? a.targets[0].name.loc : loc},
        {&ic->name, ic->loc},
        {&rate->name, rate->loc}};
    for (const auto& [name, where] : names) {
      if (Refused(*name, where)) continue;
      const ArrayInfo* have = ctx_.FindArray(*name);
      if (have == nullptr) {
        ctx_.DeclareArray(*name, static_cast<int32_t>(*n), where);
      } else if (have->size < *n) {
        Diagnostic& d = ctx_.diag.Error(
            where, fmt::format("'{}' has {} elements, but this INTGRL integrates {}", *name,
                               have->size, *n));
        DiagnosticSink::AddNote(d, have->loc, fmt::format("'{}' is declared here", *name));
      }
    }
  }

  Context& ctx_;
};

}  // namespace

std::optional<long> IntegerConstant(const ast::Expression& e) {
  std::optional<long> acc = OperandConstant(e.first);
  for (const ast::Operation& o : e.rest) {
    std::optional<long> x = OperandConstant(o.operand);
    if (!acc || !x) return std::nullopt;
    // Subscripts are small: keep the arithmetic far from overflow.
    if (*acc > kMaxArraySize * 10 || *acc < -kMaxArraySize * 10 || *x > kMaxArraySize * 10 ||
        *x < -kMaxArraySize * 10)
      return std::nullopt;
    switch (o.op) {
      case ast::OpCode::kAdd:
        *acc += *x;
        break;
      case ast::OpCode::kSub:
        *acc -= *x;
        break;
      case ast::OpCode::kMul:
        *acc *= *x;
        break;
      case ast::OpCode::kDiv:
        if (*x == 0) return std::nullopt;
        *acc /= *x;  // FORTRAN INTEGER division truncates toward zero, as C++'s
        break;
      default:
        return std::nullopt;
    }
  }
  return acc;
}

const ArrayInfo* Context::FindArray(const std::string& name) const {
  auto it = arrays.find(name);
  return it == arrays.end() ? nullptr : &it->second;
}

const ArrayInfo& Context::DeclareArray(const std::string& name, int32_t size, SourceLoc loc) {
  ArrayInfo info;
  info.size = size;
  info.loc = loc;
  bool fixed = fixed_names.count(name) > 0;
  for (int32_t i = 1; i <= size; ++i) {
    SymbolId id = Intern(fmt::format("{}({})", name, i));
    if (i == 1) info.base = id;
    Symbol& s = model.symbols[id];
    s.array_base = info.base;
    s.array_size = size;
    s.fixed = s.fixed || fixed;
  }
  ids[name] = info.base;  // the bare name is the storage from the first element on
  return arrays.emplace(name, info).first->second;
}

SymbolId Context::ConstantElement(const ArrayInfo& a, const std::string& name, long subscript,
                                  SourceLoc loc) {
  if (subscript < 1 || subscript > a.size) {
    Diagnostic& d =
        diag.Error(loc, fmt::format("subscript {} is outside the bounds of '{}', 1 to {}",
                                    subscript, name, a.size));
    DiagnosticSink::AddNote(d, a.loc, fmt::format("'{}' is declared here", name));
    return kNoSymbol;
  }
  return a.base + static_cast<SymbolId>(subscript - 1);
}

const ArrayInfo* Context::TargetArray(const ast::Target& t, SourceLoc tloc, SourceLoc& sloc) {
  const std::string& name = t.name.name;
  const ArrayInfo* a = FindArray(name);
  if (a == nullptr) {
    diag.Error(tloc, fmt::format("'{}' is not an array: no STORAGE card declares it", name));
    return nullptr;
  }
  sloc = t.subscripts[0].loc.valid() ? t.subscripts[0].loc : tloc;
  if (t.subscripts.size() != 1) {
    diag.Error(sloc, fmt::format("'{}' takes one subscript: arrays are one-dimensional", name));
    return nullptr;
  }
  return a;
}

std::vector<SymbolId> Context::ListElements(const std::string& name,
                                            const std::vector<ast::Expression>& args,
                                            SourceLoc loc) {
  const ArrayInfo* a = FindArray(name);
  if (a == nullptr) {
    diag.Error(loc, fmt::format("'{}' is not an array: no STORAGE card declares it", name));
    return {};
  }
  std::vector<SymbolId> out;
  if (args.empty()) {
    for (int32_t i = 0; i < a->size; ++i) out.push_back(a->base + i);
    return out;
  }
  SourceLoc sloc = args[0].loc.valid() ? args[0].loc : loc;
  if (args.size() != 1) {
    diag.Error(sloc, fmt::format("'{}' takes one subscript: arrays are one-dimensional", name));
    return {};
  }
  long first = 0, last = 0;
  if (auto r = Range(args[0])) {
    std::tie(first, last) = *r;
  } else if (auto n = IntegerConstant(args[0])) {
    first = last = *n;
  } else {
    diag.Error(sloc, fmt::format("the subscript of '{}' here must be an integer constant or a "
                                 "range such as {}(1-5)",
                                 name, name));
    return {};
  }
  if (last < first) {
    diag.Error(sloc, fmt::format("the range {}-{} of '{}' is empty", first, last, name));
    return {};
  }
  for (long i : {first, last}) {
    if (ConstantElement(*a, name, i, sloc) == kNoSymbol) return {};
  }
  for (long i = first; i <= last; ++i) out.push_back(a->base + static_cast<SymbolId>(i - 1));
  return out;
}

namespace {

std::vector<SymbolId> TableItemElements(Context& ctx, const ast::TableItem& item, SourceLoc loc) {
  const std::string& name = item.name.name;
  size_t count = 0;
  for (const ast::DataValue& v : item.values) {
    if (v.repeat && *v.repeat == 0) {
      ctx.diag.Error(v.loc.valid() ? v.loc : loc, "a repeat count must be at least 1");
      return {};
    }
    count += v.repeat.value_or(1);
  }
  std::vector<SymbolId> out = ctx.ListElements(name, item.subscripts, loc);
  if (out.empty()) return {};
  const ArrayInfo& a = *ctx.FindArray(name);
  bool range = !item.subscripts.empty() && Range(item.subscripts[0]).has_value();
  if (out.size() == 1 && !range && count > 1) {
    const long first = out[0] - a.base + 1;
    SourceLoc sloc = item.subscripts[0].loc.valid() ? item.subscripts[0].loc : loc;
    if (count > static_cast<size_t>(a.size - first + 1)) {
      Diagnostic& d = ctx.diag.Error(
          sloc,
          fmt::format("TABLE gives {} values from {}({}); '{}' has {} element{}{}", count, name,
                      first, name, a.size, a.size == 1 ? "" : "s",
                      first > 1 ? fmt::format(", {} from there on", a.size - first + 1) : ""));
      DiagnosticSink::AddNote(d, a.loc, fmt::format("'{}' is declared here", name));
      return {};
    }
    for (size_t i = 1; i < count; ++i) out.push_back(out[0] + static_cast<SymbolId>(i));
  }
  if (out.size() != count) {
    ctx.diag.Error(loc, fmt::format("TABLE gives {} value{} for the {} element{} of '{}' named "
                                    "here",
                                    count, count == 1 ? "" : "s", out.size(),
                                    out.size() == 1 ? "" : "s", name));
    return {};
  }
  ctx.table_elements[&item] = out;
  return out;
}

}  // namespace

std::vector<SymbolId> TableElements(Context& ctx, const ast::TableItem& item, SourceLoc loc) {
  std::vector<SymbolId> out = TableItemElements(ctx, item, loc);
  if (out.empty()) ctx.MarkBad(item.name.name);  // its reads are not undefined names too
  return out;
}

void DeclareArrays(const ast::Deck& deck, Context& ctx) { ArrayDeclarer(ctx).Run(deck); }

}  // namespace csmp::sema::detail
