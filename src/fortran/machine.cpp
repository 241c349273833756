// Machine: compiled units + actual arguments -> results, stores into the
// caller's storage and WRITE records. Checks at run time what FORTRAN IV
// compilers left undefined: subscripts, integer range, division by zero, DO
// increments of zero, recursion.
#include "fortran/machine.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/s360_float.hpp"
#include "fortran/intrinsics.hpp"

namespace csmp::fortran {

using prog::Node;
using prog::NodeOp;

namespace {

constexpr double kIntMax = 2147483647.0;
constexpr double kIntMin = -2147483648.0;

std::string Num(double v) {
  if (v == std::trunc(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return std::to_string(v);
}

}  // namespace

void Machine::Error(const prog::Unit& u, SourceLoc loc, std::string message) const {
  Trap t;
  t.status.code = RunStatus::Code::kError;
  t.status.message = std::move(message);
  t.status.unit = u.info.name;
  t.status.loc = loc;
  throw t;
}

int64_t Machine::ToInt(const prog::Unit& u, double v, SourceLoc loc) const {
  if (!(v >= kIntMin && v <= kIntMax)) Error(u, loc, "INTEGER value out of range: " + Num(v));
  return static_cast<int64_t>(v);
}

double* Machine::Address(prog::Unit& u, const Node& n, size_t* remaining) {
  const prog::Array& a = u.arrays[n.a];
  bool dummy = a.base.dummy;
  size_t extent = dummy ? u.bound[a.base.index].extent : a.size;
  int64_t offset = 0, stride = 1;
  for (uint32_t k = 0; k < n.n; ++k) {
    int64_t sub = ToInt(u, Eval(u, u.lists[n.b + k]), n.loc);
    int64_t bound = u.dim_values[a.first_dim + k];
    bool last_of_dummy = dummy && k + 1 == n.n;
    if (sub < 1 || (!last_of_dummy && sub > bound))
      Error(u, n.loc,
            "array subscript out of bounds: subscript " + std::to_string(k + 1) + " of " + a.name +
                " is " + std::to_string(sub) + ", the bounds are 1:" + std::to_string(bound));
    offset += (sub - 1) * stride;
    stride *= bound;
  }
  if (static_cast<size_t>(offset) >= extent)
    Error(u, n.loc,
          "array subscript out of bounds: element " + std::to_string(offset + 1) + " of " + a.name +
              ", but " + std::to_string(extent) +
              (dummy ? " element(s) were passed" : " element(s) are declared"));
  if (remaining) *remaining = extent - static_cast<size_t>(offset);
  double* base = dummy ? u.bound[a.base.index].base : &u.frame[a.base.index];
  return base + offset;
}

double Machine::Real(const Node& n, double v) const {
  return s360_ && n.type == prog::VType::kReal ? s360::Chop(v) : v;
}

double Machine::Eval(prog::Unit& u, uint32_t index) {
  const Node& n = u.nodes[index];
  switch (n.op) {
    case NodeOp::kConst:
      return Real(n, n.value);
    case NodeOp::kScalar:
      return *Slot(u, n.var);
    case NodeOp::kElement:
      return *Address(u, n, nullptr);
    case NodeOp::kNeg:
      return -Eval(u, n.a);
    case NodeOp::kNot:
      return Eval(u, n.a) != 0 ? 0.0 : 1.0;
    case NodeOp::kAnd:
      return Eval(u, n.a) != 0 && Eval(u, n.b) != 0 ? 1.0 : 0.0;
    case NodeOp::kOr:
      return Eval(u, n.a) != 0 || Eval(u, n.b) != 0 ? 1.0 : 0.0;
    case NodeOp::kIntrinsic: {
      double args[kMaxIntrinsicArgs];
      for (uint32_t k = 0; k < n.n; ++k) args[k] = Eval(u, u.lists[n.b + k]);
      double out = 0;
      std::string error;
      if (!EvalIntrinsic(n.a, args, static_cast<int>(n.n), out, &error)) Error(u, n.loc, error);
      return Real(n, out);
    }
    case NodeOp::kFunction:
      return CallFunction(u, n.a);
    default:
      return Arith(u, n);
  }
}

double Machine::Arith(prog::Unit& u, const Node& n) {
  double a = Eval(u, n.a);
  double b = Eval(u, n.b);
  if (s360_ && n.type == prog::VType::kReal) {
    switch (n.op) {
      case NodeOp::kAdd:
        return s360::Add(a, b);
      case NodeOp::kSub:
        return s360::Sub(a, b);
      case NodeOp::kMul:
        return s360::Mul(a, b);
      case NodeOp::kDiv:
        return s360::Div(a, b);
      default:
        break;
    }
  }
  switch (n.op) {
    case NodeOp::kAdd:
      return a + b;
    case NodeOp::kSub:
      return a - b;
    case NodeOp::kMul:
      return a * b;
    case NodeOp::kDiv:
      return a / b;
    case NodeOp::kIDiv: {
      int64_t d = ToInt(u, b, n.loc);
      if (d == 0) Error(u, n.loc, "INTEGER division by zero");
      return static_cast<double>(ToInt(u, a, n.loc) / d);
    }
    case NodeOp::kIPow: {
      int64_t base = ToInt(u, a, n.loc), e = ToInt(u, b, n.loc);
      if (e < 0) {
        if (base == 0) Error(u, n.loc, "0 raised to a negative power");
        return base == 1 ? 1.0 : (base == -1 ? (e % 2 ? -1.0 : 1.0) : 0.0);
      }
      double r = 1;
      for (int64_t k = 0; k < e && std::fabs(r) <= kIntMax; ++k) r *= static_cast<double>(base);
      return r;
    }
    case NodeOp::kPow:
      if (a < 0 && b != std::trunc(b)) Error(u, n.loc, "a negative number raised to a REAL power");
      if (a == 0 && b < 0) Error(u, n.loc, "0 raised to a negative power");
      return Real(n, std::pow(a, b));
    case NodeOp::kLt:
      return a < b;
    case NodeOp::kLe:
      return a <= b;
    case NodeOp::kEq:
      return a == b;
    case NodeOp::kNe:
      return a != b;
    case NodeOp::kGt:
      return a > b;
    case NodeOp::kGe:
      return a >= b;
    default:
      return 0;
  }
}

void Machine::PassArguments(prog::Unit& u, const prog::CallSite& site) {
  for (uint32_t k = 0; k < site.count; ++k) {
    const prog::Actual& a = u.actuals[site.first + k];
    ArgRef& ref = u.arg_buffer[site.first + k];
    switch (a.kind) {
      case prog::Actual::Kind::kScalar:
        ref = a.var.dummy ? u.bound[a.var.index] : ArgRef{&u.frame[a.var.index], 1};
        break;
      case prog::Actual::Kind::kArray: {
        const prog::Array& arr = u.arrays[a.array];
        ref = arr.base.dummy ? u.bound[arr.base.index] : ArgRef{&u.frame[arr.base.index], arr.size};
        break;
      }
      case prog::Actual::Kind::kElement: {
        size_t remaining = 0;
        double* p = Address(u, u.nodes[a.node], &remaining);
        ref = {p, remaining};
        break;
      }
      case prog::Actual::Kind::kValue:
        u.frame[a.temp] = Eval(u, a.node);
        ref = {&u.frame[a.temp], 1};
        break;
    }
  }
}

double Machine::CallFunction(prog::Unit& u, uint32_t index) {
  const prog::CallSite& site = u.calls[index];
  PassArguments(u, site);
  Run(site.callee, &u.arg_buffer[site.first]);
  prog::Unit& callee = units_[site.callee];
  return callee.frame[callee.result];
}

void Machine::Enter(prog::Unit& u, const ArgRef* args) {
  if (u.active)
    Error(u, u.info.loc,
          u.info.name +
              " is called while it is running (FORTRAN IV subprograms "
              "are not reentrant)");
  for (size_t k = 0; k < u.info.dummies.size(); ++k) u.bound[k] = args[k];
  for (uint32_t k : u.integer_dummies) {
    double v = *u.bound[k].base;
    if (v != std::trunc(v) || !(v >= kIntMin && v <= kIntMax))
      Error(u, u.info.loc,
            "argument " + std::to_string(k + 1) + " (" + u.info.dummies[k].name + ", INTEGER) is " +
                Num(v) + ", not a whole number");
  }
  for (size_t k = 0; k < u.dims.size(); ++k) {
    const prog::Dim& d = u.dims[k];
    u.dim_values[k] = d.constant;
    if (d.dummy == prog::kNone) continue;
    u.dim_values[k] = static_cast<int64_t>(*u.bound[d.dummy].base);
    if (u.dim_values[k] < 1)
      Error(u, u.info.loc,
            "adjustable bound " + u.info.dummies[d.dummy].name + " is " +
                std::to_string(u.dim_values[k]) + "; it must be at least 1");
  }
}

bool Machine::DoInit(prog::Unit& u, const prog::Loop& loop, SourceLoc loc) {
  int64_t start = ToInt(u, Eval(u, loop.start), loc);
  int64_t end = ToInt(u, Eval(u, loop.end), loc);
  int64_t step = loop.step == prog::kNone ? 1 : ToInt(u, Eval(u, loop.step), loc);
  if (step == 0) Error(u, loc, "DO increment is zero");
  int64_t trips = (end - start + step) / step;
  *Slot(u, loop.var) = static_cast<double>(start);
  u.frame[loop.trips] = static_cast<double>(trips > 0 ? trips : 0);
  u.frame[loop.incr] = static_cast<double>(step);
  return trips > 0;
}

bool Machine::DoNext(prog::Unit& u, const prog::Loop& loop) {
  *Slot(u, loop.var) += u.frame[loop.incr];
  u.frame[loop.trips] -= 1;
  return u.frame[loop.trips] > 0;
}

// Every jump goes through here: one that goes back counts against the call's budget.
size_t Machine::JumpTo(const prog::Unit& u, size_t from, size_t to, SourceLoc loc) {
  if (to <= from && ++back_jumps_ > kJumpLimit)
    Error(u, loc,
          "stopped: more than " + std::to_string(kJumpLimit) +
              " jumps back in one call (a loop that never ends?)");
  return to;
}

void Machine::Run(uint32_t id, const ArgRef* args) {
  prog::Unit& u = units_[id];
  Enter(u, args);
  u.active = true;
  for (size_t pc = 0;;) {
    const prog::Instr& in = u.code[pc];
    switch (in.op) {
      case prog::InstrOp::kStore: {
        const Node& t = u.nodes[in.a];
        double v = Eval(u, in.b);
        if (in.to_integer) v = static_cast<double>(ToInt(u, std::trunc(v), in.loc));
        double* p = t.op == NodeOp::kScalar ? Slot(u, t.var) : Address(u, t, nullptr);
        *p = v;
        ++pc;
        break;
      }
      case prog::InstrOp::kGoto:
        pc = JumpTo(u, pc, u.targets[in.b], in.loc);
        break;
      case prog::InstrOp::kComputedGoto: {
        int64_t k = ToInt(u, Eval(u, in.a), in.loc);
        pc = k >= 1 && k <= in.c
                 ? JumpTo(u, pc, u.targets[in.b + static_cast<uint32_t>(k) - 1], in.loc)
                 : pc + 1;
        break;
      }
      case prog::InstrOp::kArithIf: {
        double v = Eval(u, in.a);
        pc = JumpTo(u, pc, u.targets[in.b + (v < 0 ? 0 : (v == 0 ? 1 : 2))], in.loc);
        break;
      }
      case prog::InstrOp::kIfFalse:
        pc = Eval(u, in.a) != 0 ? pc + 1 : in.target;
        break;
      case prog::InstrOp::kDoInit:
        pc = DoInit(u, u.loops[in.a], in.loc) ? pc + 1 : in.target;
        break;
      case prog::InstrOp::kDoNext:
        pc = DoNext(u, u.loops[in.a]) ? JumpTo(u, pc, in.target, in.loc) : pc + 1;
        break;
      case prog::InstrOp::kCall: {
        const prog::CallSite& site = u.calls[in.a];
        PassArguments(u, site);
        Run(site.callee, &u.arg_buffer[site.first]);
        ++pc;
        break;
      }
      case prog::InstrOp::kWrite:
        WriteStmt(u, u.writes[in.a]);
        ++pc;
        break;
      case prog::InstrOp::kStop: {
        Trap t;
        t.status.code = RunStatus::Code::kStop;
        t.status.unit = u.info.name;
        t.status.loc = in.loc;
        throw t;
      }
      case prog::InstrOp::kReturn:
        u.active = false;
        return;
    }
  }
}

void Machine::Collect(prog::Unit& u, const std::vector<prog::WriteItem>& items, SourceLoc loc) {
  for (const auto& item : items) {
    switch (item.kind) {
      case prog::WriteItem::Kind::kValue:
        u.io_buffer.push_back({Eval(u, item.node), item.is_integer});
        break;
      case prog::WriteItem::Kind::kArray: {
        const prog::Array& a = u.arrays[item.array];
        const ArgRef ref =
            a.base.dummy ? u.bound[a.base.index] : ArgRef{&u.frame[a.base.index], a.size};
        size_t n = a.size && a.size < ref.extent ? a.size : ref.extent;
        for (size_t k = 0; k < n; ++k) u.io_buffer.push_back({ref.base[k], item.is_integer});
        break;
      }
      case prog::WriteItem::Kind::kDo: {
        const prog::Loop& loop = u.loops[item.loop];
        if (!DoInit(u, loop, loc)) break;
        do Collect(u, item.items, loc);
        while (DoNext(u, loop));
        break;
      }
    }
  }
}

void Machine::WriteStmt(prog::Unit& u, const prog::Write& w) {
  int unit = static_cast<int>(ToInt(u, Eval(u, w.unit_node), w.loc));
  u.io_buffer.clear();
  Collect(u, w.items, w.loc);
  std::vector<std::string> records;
  if (long k = FirstTypeMismatch(u.formats[w.format], u.io_buffer); k >= 0) {
    const bool integer = u.io_buffer[static_cast<size_t>(k)].is_integer;
    Error(u, w.loc,
          fmt::format("FORMAT {} edits value {} of this WRITE, {}", w.format_label, k + 1,
                      integer ? "an INTEGER, with an F or E descriptor (they are for REAL "
                                "values; use I)"
                              : "a REAL, with an I descriptor (it is for INTEGER values; use F "
                                "or E)"));
  }
  if (!FormatRecords(u.formats[w.format], u.io_buffer, records))
    Error(u, w.loc,
          "FORMAT " + std::to_string(w.format_label) +
              " has no I, F or E edit for the values of this WRITE");
  if (sink_)
    for (const auto& r : records) sink_(unit, r);
}

}  // namespace csmp::fortran
