// Interpreter loop of the evaluation program (the hot path of every run): the IEEE
// instantiation of execute_impl.hpp, and the program's public helpers.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "eval/execute_impl.hpp"
#include "eval/program.hpp"

namespace csmp::eval {

namespace {

/// Interval index i with x[i] <= v <= x[i+1], for v inside the table's range.
size_t Interval(const std::vector<double>& x, double v) {
  size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  return std::min(i == 0 ? 0 : i - 1, x.size() - 2);
}

}  // namespace

bool IsKinkBlock(Opcode op) {
  return op == Opcode::kAbs || op == Opcode::kLimit || op == Opcode::kDeadsp || op == Opcode::kRamp;
}

namespace {

// Native code hands back the instructions it does not compute (switches, memory blocks,
// tables, FORTRAN calls): one at a time, never a jump.
void NativeStep(const void* block, size_t pc, double* slots, void* rt) {
  Run<IeeeArith>(*static_cast<const Block*>(block), pc, slots, static_cast<Runtime*>(rt));
}

// The fused stream (eval/fuse.cpp): a pair stores its first result before it reads
// the second's operands, which may be that result.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
void ExecuteFused(const Block& block, double* s, Runtime* rt) {
  static void* const kGo[] = {
#define CSMP_FUSED(name) &&f_##name,
#include "eval/fused.def"
  };
  const FusedInstr* in = block.fused.data();
#define CSMP_NEXT() \
  ++in;             \
  goto* kGo[static_cast<uint8_t>(in->op)]
  goto* kGo[static_cast<uint8_t>(in->op)];
f_Mov:
  s[in->d] = s[in->a];
  CSMP_NEXT();
f_Neg:
  s[in->d] = -s[in->a];
  CSMP_NEXT();
#define CSMP_BINARY(name)                                    \
  f_##name : s[in->d] = IeeeArith::name(s[in->a], s[in->b]); \
  CSMP_NEXT();
  CSMP_BINARY(Add)
  CSMP_BINARY(Sub)
  CSMP_BINARY(Mul)
  CSMP_BINARY(Div)
#undef CSMP_BINARY
#define CSMP_FUNCTION(name, f)       \
  f_##name : s[in->d] = f(s[in->a]); \
  CSMP_NEXT();
  CSMP_FUNCTION(Sin, std::sin)
  CSMP_FUNCTION(Cos, std::cos)
  CSMP_FUNCTION(Exp, std::exp)
  CSMP_FUNCTION(Log, std::log)
  CSMP_FUNCTION(Sqrt, std::sqrt)
#undef CSMP_FUNCTION
#define CSMP_PAIR(first, second)                                       \
  f_##first##second : s[in->d] = IeeeArith::first(s[in->a], s[in->b]); \
  s[in->d2] = IeeeArith::second(s[in->c], s[in->e]);                   \
  CSMP_NEXT();
#define CSMP_CHAIN(first, second, name, result)            \
  f_##first##second##name : {                              \
    const double t = IeeeArith::first(s[in->a], s[in->b]); \
    s[in->d] = t;                                          \
    s[in->d2] = result;                                    \
    CSMP_NEXT();                                           \
  }                                                        \
  f_##first##second##name##Dead : {                        \
    const double t = IeeeArith::first(s[in->a], s[in->b]); \
    s[in->d2] = result;                                    \
    CSMP_NEXT();                                           \
  }
#define CSMP_FUSED_PAIR(first, second) CSMP_PAIR(first, second)
#define CSMP_FUSED_CHAIN(first, second, side) \
  CSMP_CHAIN(first, second, side, CSMP_SIDE_##side(second))
#define CSMP_SIDE_L(second) IeeeArith::second(t, s[in->e])
#define CSMP_SIDE_R(second) IeeeArith::second(s[in->e], t)
#define CSMP_FUSED(name)
#include "eval/fused.def"
#undef CSMP_PAIR
#undef CSMP_CHAIN
#undef CSMP_SIDE_L
#undef CSMP_SIDE_R
f_Run:
  Run<IeeeArith>(block, static_cast<size_t>(in->a), s, rt);
  CSMP_NEXT();
f_End:
  return;
#undef CSMP_NEXT
}
#pragma GCC diagnostic pop

}  // namespace

void Execute(const Block& block, double* slots, Runtime* rt) {
  // One test per block, not per instruction: the S/360 arithmetic is a separate
  // instantiation of the loop in its own translation unit (docs/compat.md).
  if (rt != nullptr && rt->s360) [[unlikely]]
    return ExecuteS360(block, slots, rt);
  if (block.native != nullptr) return block.native(slots, &block, rt, NativeStep);
  if (!block.fused.empty()) return ExecuteFused(block, slots, rt);
  ExecuteWith<IeeeArith>(block, slots, rt);
}

const StatementMark* FindBadStatement(const Block& block, double* slots, Runtime* rt) {
  if (rt != nullptr && rt->s360) return FindBadStatementS360(block, slots, rt);
  return FindBadWith<IeeeArith>(block, slots, rt);
}

std::string DescribeFault(const RuntimeFault& f, const sema::Model& model) {
  auto array_name = [&](int32_t slot) {
    std::string name = model.symbols.at(static_cast<size_t>(slot)).name;
    return name.substr(0, name.find('('));
  };
  switch (f.kind) {
    case RuntimeFault::Kind::kNone:
      return "";
    case RuntimeFault::Kind::kSubscript:
      return fmt::format("subscript {} of '{}' is outside its bounds, 1 to {}", f.value,
                         array_name(f.where), f.bound);
    case RuntimeFault::Kind::kIntegerDivide:
      return fmt::format("INTEGER division by zero ({:.10g}/0)", f.value);
    case RuntimeFault::Kind::kImplicit: {
      const sema::ImplicitLoop& loop = model.implicit_loops.at(static_cast<size_t>(f.where));
      std::string names = model.symbols[loop.output].name;
      for (const sema::Equation& eq : loop.body) names += ", " + model.symbols[eq.target].name;
      return fmt::format(
          "the implicit loop of '{}' (IMPL at line {}: {}) did not converge "
          "to the error bound {:.6g} in {} iterations",
          model.symbols[loop.output].name, loop.loc.line, names, f.bound, kImplicitIterations);
    }
  }
  return "";
}

const SourceLoc* TableCallAt(const Program& p, const Instr* at) {
  for (const Block* b : {&p.initial, &p.ics, &p.breakpoints, &p.dynamic, &p.terminal, &p.finish}) {
    if (b->code.empty() || at < b->code.data() || at >= b->code.data() + b->code.size()) continue;
    const auto pc = static_cast<int32_t>(at - b->code.data());
    for (const auto& [call_pc, loc] : b->table_calls)
      if (call_pc == pc) return &loc;
  }
  return nullptr;
}

double InterpolateLinear(const TableRuntime& t, double x) {
  if (x <= t.x.front()) return t.y.front();
  if (x >= t.x.back()) return t.y.back();
  size_t i = Interval(t.x, x);
  double w = (x - t.x[i]) / (t.x[i + 1] - t.x[i]);
  return t.y[i] + w * (t.y[i + 1] - t.y[i]);
}

double InterpolateQuadratic(const TableRuntime& t, double x) {
  if (t.x.size() < 3) return InterpolateLinear(t, x);
  if (x <= t.x.front()) return t.y.front();
  if (x >= t.x.back()) return t.y.back();
  size_t i = Interval(t.x, x);
  size_t k = i == 0 ? 0 : i - 1;  // the parabola through points k, k+1, k+2
  const double x0 = t.x[k], x1 = t.x[k + 1], x2 = t.x[k + 2];
  const double l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
  const double l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
  const double l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
  return l0 * t.y[k] + l1 * t.y[k + 1] + l2 * t.y[k + 2];
}

double InterpolationSlope(const TableRuntime& t, double x, bool quadratic) {
  if (!(x > t.x.front()) || !(x < t.x.back())) return 0.0;
  const size_t i = Interval(t.x, x);
  if (!quadratic || t.x.size() < 3) return (t.y[i + 1] - t.y[i]) / (t.x[i + 1] - t.x[i]);
  const size_t k = i == 0 ? 0 : i - 1;  // the parabola InterpolateQuadratic uses
  const double x0 = t.x[k], x1 = t.x[k + 1], x2 = t.x[k + 2];
  const double d0 = ((x - x1) + (x - x2)) / ((x0 - x1) * (x0 - x2));
  const double d1 = ((x - x0) + (x - x2)) / ((x1 - x0) * (x1 - x2));
  const double d2 = ((x - x0) + (x - x1)) / ((x2 - x0) * (x2 - x1));
  return d0 * t.y[k] + d1 * t.y[k + 1] + d2 * t.y[k + 2];
}

const char* OpcodeName(Opcode op) {
  switch (op) {
#define CSMP_OP(name, operands) \
  case Opcode::k##name:         \
    return #name;
#include "eval/ops.def"
  }
  return "?";
}

const char* OpcodeOperands(Opcode op) {
  switch (op) {
#define CSMP_OP(name, operands) \
  case Opcode::k##name:         \
    return #operands;
#include "eval/ops.def"
  }
  return "?";
}

}  // namespace csmp::eval
