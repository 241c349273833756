// Internal to src/eval: the interpreter of the evaluation program as templates over its
// arithmetic (IeeeArith, HexArith), included by execute.cpp (the IEEE path, the hot path
// of every run) and execute_s360.cpp (--compat 360, docs/compat.md). One instantiation per
// translation unit keeps the compiler's inlining of the IEEE path what it was without
// the other arithmetic.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "base/s360_float.hpp"
#include "eval/program.hpp"

namespace csmp::eval {

/// The S/360 instantiations (execute_s360.cpp), called when Runtime::s360 is set.
void ExecuteS360(const Block& block, double* slots, Runtime* rt);
const StatementMark* FindBadStatementS360(const Block& block, double* slots, Runtime* rt);

namespace {

// The arithmetic of an execution (Runtime::s360): a template parameter, so that the
// default IEEE path compiles to the plain operators and pays nothing for the other.
struct IeeeArith {
  static constexpr bool kHex = false;
  static double Add(double a, double b) { return a + b; }
  static double Sub(double a, double b) { return a - b; }
  static double Mul(double a, double b) { return a * b; }
  static double Div(double a, double b) { return a / b; }
  static double Cut(double x) { return x; }
};
// IBM System/360 short hexadecimal arithmetic (base/s360_float.hpp, docs/compat.md):
// + - * / as the hardware did them; every other result (library functions, blocks) is
// computed in double and truncated to 6 hex digits.
struct HexArith {
  static constexpr bool kHex = true;
  static double Add(double a, double b) { return s360::Add(a, b); }
  static double Sub(double a, double b) { return s360::Sub(a, b); }
  static double Mul(double a, double b) { return s360::Mul(a, b); }
  static double Div(double a, double b) { return s360::Div(a, b); }
  static double Cut(double x) { return s360::Chop(x); }
};

template <class A>
inline double PowInt(double x, double n_real) {
  long n = static_cast<long>(n_real);
  bool negative = n < 0;
  unsigned long k = static_cast<unsigned long>(negative ? -n : n);
  double result = 1.0;
  while (k) {
    if (k & 1) result = A::Mul(result, x);
    x = A::Mul(x, x);
    k >>= 1;
  }
  return negative ? A::Div(1.0, result) : result;
}

/// FORTRAN INTEGER division truncates toward zero. An INTEGER has no infinity: division by
/// zero gives NaN (so that the driver finds the statement) and records the fault.
inline double IntegerDivide(double a, double b, Runtime* rt) {
  if (b != 0) return std::trunc(a / b);
  if (rt != nullptr && rt->fault.kind == RuntimeFault::Kind::kNone)
    rt->fault = {RuntimeFault::Kind::kIntegerDivide, -1, a, 0};
  return std::numeric_limits<double>::quiet_NaN();
}

inline double Truth(bool b) { return b ? 1.0 : 0.0; }

/// QNTZR: the multiple k*p of p with (k - 1/2)p < x <= (k + 1/2)p.
inline double Quantize(double p, double x) {
  if (p == 0) return x;
  return p * std::ceil(x / p - 0.5) + 0.0;  // + 0.0: no negative zero
}

inline double DeadSpace(double p1, double p2, double x) {
  if (x > p2) return x - p2;
  if (x < p1) return x - p1;
  return 0.0;
}

/// The value of a switch at TIME t that turns on at p: on from p, but the left
/// limit (off) when t == p ends the integration interval (as STEP).
inline bool SwitchedOn(double t, double p, double interval_end) {
  return t > p || (t == p && p < interval_end);
}

/// Records the first input outside the range and returns the end value, or false.
bool Clamp(TableRuntime& t, const Instr& in, double v, double time, double& out) {
  bool below = v < t.x.front();
  if (!below && !(v > t.x.back())) return false;
  if (!t.clamped) {
    t.clamped = true;
    t.above = !below;
    t.clamp_time = time;
    t.clamp_input = v;
    t.clamp_at = &in;
  }
  out = below ? t.y.front() : t.y.back();
  return true;
}

double TableValue(const Instr& in, const double* s, Runtime* rt) {
  TableRuntime& t = rt->tables[static_cast<size_t>(in.b)];
  const double v = s[in.a];
  double out;
  if (std::isnan(v)) return v;
  if (Clamp(t, in, v, s[in.c], out)) return out;
  return in.op == Opcode::kAfgen ? InterpolateLinear(t, v) : InterpolateQuadratic(t, v);
}

// --- memory blocks (docs/blocks.md): the output from the inputs and the memory; the
// memory changes only while rt->accepting (the driver's evaluation at an accepted step).

/// A fixed 64-bit generator (splitmix64), the same sequence on every machine.
inline uint64_t NextRandom(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1): the top 53 bits.
inline double Uniform(uint64_t& state) {
  return static_cast<double>(NextRandom(state) >> 11) * 0x1.0p-53;
}

/// Normal by Box-Muller from two uniforms (1 - u is in (0, 1], so the log is finite).
inline double Normal(uint64_t& state) {
  const double u1 = 1.0 - Uniform(state), u2 = Uniform(state);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// GAUSS and RNDGEN: the first number is drawn from the seed at the first evaluation;
/// each accepted step after TIME 0 draws the next, held until the following one.
double Random(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const bool gauss = in.op == Opcode::kGauss;
  auto draw = [&] { return gauss ? s[in.a + 1] + s[in.a + 2] * Normal(m.rng) : Uniform(m.rng); };
  if (!m.seeded) {
    m.seeded = true;
    m.rng = static_cast<uint64_t>(static_cast<int64_t>(std::trunc(s[in.a])));
    m.value = draw();
  }
  if (rt->accepting && m.accepted++ > 0) m.value = draw();
  return m.value;
}

/// ZHOLD(x1, x2): x2 while x1 > 0, else the value held (0 at first).
double Hold(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double out = s[in.a] > 0 ? s[in.a + 1] : m.value;
  if (rt->accepting) m.value = out;
  return out;
}

/// DERIV(ic, x): the slope at TIME of the parabola through the current point and
/// the last two accepted ones (the line through the last one after the first step);
/// ic before any step. At an accepted point itself, the value computed there.
double Derivative(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double t = s[in.c], x = s[in.a + 1];
  // A point within roundoff of the last accepted one (an output time computed as
  // k*PRDEL next to a step that ended at the same time) takes the value there: a
  // divided difference over 1E-16 would be noise.
  const double span = m.accepted >= 2 ? m.t1 - m.t2 : std::fmax(std::fabs(m.t1), 1.0);
  const bool fresh = t - m.t1 > 1e-9 * span;
  double out;
  if (m.accepted == 0) {
    out = s[in.a];
  } else if (!fresh) {
    out = m.value;
  } else if (m.accepted == 1) {
    out = (x - m.x1) / (t - m.t1);
  } else {
    out = (x - m.x1) / (t - m.t1) + (x - m.x2) / (t - m.t2) - (m.x1 - m.x2) / (m.t1 - m.t2);
  }
  if (rt->accepting && (m.accepted == 0 || fresh)) {
    m.value = out;
    m.t2 = m.t1;
    m.x2 = m.x1;
    m.t1 = t;
    m.x1 = x;
    ++m.accepted;
  }
  return out;
}

/// DELAY(n, p, x): x(TIME - p) interpolated linearly in the accepted history (and the
/// current point after the last accepted one); 0 while TIME - p is before TIME 0.
double Delayed(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double t = s[in.c], p = s[in.a + 1], x = s[in.a + 2];
  const double td = t - p;
  const auto& h = m.history;
  double out = 0;
  if (m.first < h.size() && td >= h[m.first].first) {
    auto it =
        std::upper_bound(h.begin() + static_cast<long>(m.first), h.end(), td,
                         [](double v, const std::pair<double, double>& e) { return v < e.first; });
    const auto& lo = *(it - 1);
    const std::pair<double, double> hi = it != h.end() ? *it : std::make_pair(t, x);
    out = hi.first > lo.first
              ? lo.second + (hi.second - lo.second) * (td - lo.first) / (hi.first - lo.first)
              : lo.second;
  } else if (m.first >= h.size() && p <= 0) {
    out = x;  // no delay: the current value
  }
  if (rt->accepting && (h.empty() || t > h.back().first)) {
    m.history.emplace_back(t, x);
    // Drop the points no later evaluation can need (keep one at or before TIME - p).
    while (m.first + 1 < m.history.size() && m.history[m.first + 1].first <= td) ++m.first;
    if (m.first > 1024 && m.first * 2 > m.history.size()) {
      m.history.erase(m.history.begin(), m.history.begin() + static_cast<long>(m.first));
      m.first = 0;
    }
  }
  return out;
}

/// DELAY closing a loop: X(TIME - p) from the accepted points only (its input is
/// computed after it). Past the last accepted point the last accepted X is held, so a
/// loop through a delay needs P at least one step long to be exact (docs/blocks.md).
double DelayedPast(const Instr& in, const double* s, Runtime* rt) {
  const MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double td = s[in.c] - s[in.a + 1];
  const auto& h = m.history;
  if (m.first >= h.size() || td < h[m.first].first) return 0.0;
  if (td >= h.back().first) return h.back().second;
  auto it =
      std::upper_bound(h.begin() + static_cast<long>(m.first), h.end(), td,
                       [](double v, const std::pair<double, double>& e) { return v < e.first; });
  const auto& lo = *(it - 1);
  const auto& hi = *it;
  return lo.second + (hi.second - lo.second) * (td - lo.first) / (hi.first - lo.first);
}

/// The input of a DelayPast at an accepted step, once DYNAMIC has computed it: a = (p, x).
void RecordDelayInput(const Instr& in, const double* s, Runtime* rt) {
  if (!rt->accepting) return;
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double t = s[in.c], td = t - s[in.a];
  if (!m.history.empty() && !(t > m.history.back().first)) return;
  m.history.emplace_back(t, s[in.a + 1]);
  while (m.first + 1 < m.history.size() && m.history[m.first + 1].first <= td) ++m.first;
  if (m.first > 1024 && m.first * 2 > m.history.size()) {
    m.history.erase(m.history.begin(), m.history.begin() + static_cast<long>(m.first));
    m.first = 0;
  }
}

/// A(I) with I known at run time: the element, or NaN and a fault outside 1..size.
double LoadElement(const Instr& in, const double* s, Runtime* rt) {
  const double i = s[in.b];
  if (i >= 1 && i <= in.c) return s[in.a + static_cast<int32_t>(i) - 1];
  if (rt != nullptr && rt->fault.kind == RuntimeFault::Kind::kNone)
    rt->fault = {RuntimeFault::Kind::kSubscript, in.a, i, static_cast<double>(in.c)};
  return std::numeric_limits<double>::quiet_NaN();
}

void StoreElement(const Instr& in, double* s, Runtime* rt) {
  const double i = s[in.b];
  if (i >= 1 && i <= in.c) {
    s[in.dst + static_cast<int32_t>(i) - 1] = s[in.a];
  } else {
    s[in.a] = std::numeric_limits<double>::quiet_NaN();  // the statement's own value slot
    if (rt != nullptr && rt->fault.kind == RuntimeFault::Kind::kNone)
      rt->fault = {RuntimeFault::Kind::kSubscript, in.dst, i, static_cast<double>(in.c)};
  }
}

/// The state slots of an implicit loop (Instr::dst of ImplStart and ImplTest).
enum ImplicitState { kCount, kLastY, kLastG, kSolution, kLoopIndex, kBodyPc };

/// ImplTest: true with the next Y in slots[c] to run the loop again; false when Y
/// converged (|FOFY - Y| <= ERROR*|Y|, or <= ERROR at Y = 0) or failed (Y = NaN, fault).
/// The first correction is FOFY itself, the later ones the secant step on
/// g(Y) = FOFY - Y, which also converges where plain substitution diverges.
bool ImplicitStep(const Instr& in, double* s, Runtime* rt) {
  double* w = s + in.dst;
  const double y = s[in.c], f = s[in.a], bound = s[in.b] * std::fabs(y);
  const double g = f - y;
  if (std::fabs(g) <= (y == 0 ? s[in.b] : bound)) {
    w[kSolution] = y;
    return false;
  }
  const double n = ++w[kCount];
  if (n >= kImplicitIterations || !std::isfinite(f)) {
    if (rt != nullptr && rt->fault.kind == RuntimeFault::Kind::kNone)
      rt->fault = {RuntimeFault::Kind::kImplicit, static_cast<int32_t>(w[kLoopIndex]), y, s[in.b]};
    s[in.c] = std::numeric_limits<double>::quiet_NaN();
    w[kSolution] = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
  double next = f;
  const double dg = g - w[kLastG];
  if (n > 1 && dg != 0) {
    const double secant = y - g * (y - w[kLastY]) / dg;
    if (std::isfinite(secant)) next = secant;
  }
  w[kLastY] = y;
  w[kLastG] = g;
  s[in.c] = next;
  return true;
}

/// A time reached: TIME at or after `when` up to roundoff, since a fixed-step method's
/// grid t0 + n*DELT may miss an exact multiple (60 * 0.1 > 6) by an ulp either way.
inline bool Reached(double t, double when) {
  return t >= when - 1e-9 * std::fmax(1.0, std::fabs(when));
}

/// PULSE(p, x): off, a trigger x > 0 starts a pulse at that TIME (m.t1); on, the output
/// stays 1 until TIME passes m.t1 + p and after that while x > 0. m.seeded: a pulse is on.
double Pulse(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double t = s[in.c], p = s[in.a], x = s[in.a + 1];
  const auto k = static_cast<size_t>(in.m);
  if (in.m >= 0 && 2 * k < rt->switch_g.size() &&
      rt->switch_policy != Runtime::SwitchPolicy::kFree) {
    // Adaptive methods: the pulse is locked on or off between events; the end of the
    // minimum width (g0) and the trigger X (g1) are switching functions.
    if (rt->switch_policy == Runtime::SwitchPolicy::kUpdate) {
      const int8_t cx = rt->crossed[2 * k + 1];
      const bool trigger = cx != 0 ? cx > 0 : x > 0;
      if (m.seeded && !trigger && Reached(t, m.t1 + p)) m.seeded = false;
      if (!m.seeded && trigger) {
        m.seeded = true;
        m.t1 = t;
      }
    }
    rt->switch_g[2 * k] = m.seeded && t <= m.t1 + p ? m.t1 + p - t : -1.0;
    rt->switch_g[2 * k + 1] = x;
    return m.seeded ? 1.0 : 0.0;
  }
  const bool on = m.seeded ? (x > 0 || Reached(m.t1 + p, t)) : x > 0;
  if (rt->accepting) {
    if (!m.seeded && on) m.t1 = t;
    m.seeded = on;
  }
  return on ? 1.0 : 0.0;
}

/// The same time up to roundoff (an evaluation at the accepted step just taken).
inline bool SameTime(double t, double when) {
  return std::fabs(t - when) <= 1e-9 * std::fmax(1.0, std::fabs(when));
}

/// IMPULS(p1, p2): 1 from the next impulse time (m.t1, first p1) on; the accepted step
/// that reaches it fires it (m.t2, m.accepted > 0) and moves m.t1 on by p2 past that
/// step (p2 <= 0: no more). The evaluations at the firing step itself still see 1, so
/// the step that starts there integrates it.
double Impulse(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double t = s[in.c], p1 = s[in.a], p2 = s[in.a + 1];
  if (!m.seeded) {
    m.seeded = true;
    m.t1 = p1;
  }
  // An impulse due exactly at the end of the interval being integrated (a breakpoint) is
  // the left limit there: it fires at the start of the next interval.
  const bool at_end = SameTime(m.t1, rt->interval_end) && Reached(t, rt->interval_end);
  const bool reached = Reached(t, m.t1) && !at_end;
  const bool due = reached || (m.accepted > 0 && SameTime(t, m.t2));
  if (rt->impulse_points_only && rt->trial) return 0.0;  // adaptive: only at points
  if (rt->accepting && reached) {
    m.t2 = t;
    ++m.accepted;
    if (p2 > 0) {
      while (Reached(t, m.t1)) m.t1 += p2;
    } else {
      m.t1 = std::numeric_limits<double>::infinity();
    }
  }
  return due ? 1.0 : 0.0;
}

/// HSTRSS(ic, p1, p2, x): the output of the last accepted step (ic at first) moved just
/// enough to lie in the band [x - p2, x - p1] (the bounds in either order).
double Hysteresis(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double x = s[in.a + 3];
  const double lo = x - std::fmax(s[in.a + 1], s[in.a + 2]);
  const double hi = x - std::fmin(s[in.a + 1], s[in.a + 2]);
  const double out = m.accepted == 0 ? s[in.a] : std::clamp(m.value, lo, hi);
  if (rt->accepting) {
    m.value = out;
    ++m.accepted;
  }
  return out;
}

/// RST(x1, x2, x3): 0 while x1 > 0, else 1 while x2 > 0, else the output of the last
/// accepted step (0 at first), inverted when x3 > 0. An evaluation at the accepted step
/// just taken (m.t1) reads the output of the one before (m.x2), so that the toggle is
/// not applied twice at one step.
double FlipFlop(const Instr& in, const double* s, Runtime* rt) {
  MemoryCell& m = rt->memory[static_cast<size_t>(in.b)];
  const double t = s[in.c];
  const bool fresh = m.accepted == 0 || !SameTime(t, m.t1);
  const double held = fresh ? m.value : m.x2;
  double out;
  if (s[in.a] > 0) {
    out = 0;
  } else if (s[in.a + 1] > 0) {
    out = 1;
  } else {
    out = s[in.a + 2] > 0 ? 1.0 - held : held;
  }
  if (rt->accepting) {
    if (fresh) {
      m.x2 = m.value;
      m.t1 = t;
      ++m.accepted;
    }
    m.value = out;
  }
  return out;
}

// --- switches under an adaptive method (docs/methods.md §5). A switch's mode is what its
// arguments select (the free rule, identical to the plain evaluation), or, while locked,
// the mode recorded at the last event; its switching functions say where that changes.

/// The mode the arguments select: the same comparisons as the plain evaluation.
int64_t FreeMode(const Instr& in, const double* s) {
  const double a = s[in.a];
  switch (in.op) {
    case Opcode::kInsw:
      return a < 0 ? 0 : 1;
    case Opcode::kFcnsw:
      return a < 0 ? 0 : (a == 0 ? 1 : 2);
    case Opcode::kLimit:
      return s[in.a + 2] < a ? 0 : (s[in.a + 2] > s[in.a + 1] ? 2 : 1);
    case Opcode::kDeadsp:
      return s[in.a + 2] > s[in.a + 1] ? 2 : (s[in.a + 2] < a ? 0 : 1);
    case Opcode::kQntzr:
      return static_cast<int64_t>(std::ceil(s[in.b] / a - 0.5));
    case Opcode::kCompar:
      return a >= s[in.b] ? 1 : 0;
    case Opcode::kLt:
      return a < s[in.b] ? 1 : 0;
    case Opcode::kLe:
      return a <= s[in.b] ? 1 : 0;
    case Opcode::kGt:
      return a > s[in.b] ? 1 : 0;
    case Opcode::kGe:
      return a >= s[in.b] ? 1 : 0;
    case Opcode::kAbs:
      return a >= 0 ? 1 : 0;
    case Opcode::kSign:
      return s[in.b] >= 0 ? 1 : 0;
    case Opcode::kStep:
    case Opcode::kSine:
      return s[in.b] >= a ? 1 : 0;
    case Opcode::kRamp:
      return s[in.b] > a ? 1 : 0;
    case Opcode::kBNot:
      return a > 0 ? 1 : 0;
    case Opcode::kModint:
      return (s[in.a + 1] > 0 ? 1 : 0) | (s[in.a + 2] > 0 ? 2 : 0);
    default:  // the two-input logic blocks: bit j is "argument j > 0"
      return (a > 0 ? 1 : 0) | (s[in.b] > 0 ? 2 : 0);
  }
}

}  // namespace

namespace {

bool IsBitMode(Opcode op) {
  return op == Opcode::kBAnd || op == Opcode::kBIor || op == Opcode::kBNand ||
         op == Opcode::kBNor || op == Opcode::kBEor || op == Opcode::kBEquiv ||
         op == Opcode::kBNot || op == Opcode::kModint;
}

/// The mode after switching function j of the switch crossed zero in direction dir
/// (+1 rising): decided by the crossing, not by the sign at the root, which is zero up to
/// the root finder's tolerance.
int64_t ModeAfterCrossing(const Instr& in, int64_t mode, int j, int dir) {
  const bool up = dir > 0;
  if (IsBitMode(in.op)) return up ? (mode | (int64_t{1} << j)) : (mode & ~(int64_t{1} << j));
  switch (in.op) {
    case Opcode::kFcnsw:
      return up ? 2 : 0;
    case Opcode::kLimit:
    case Opcode::kDeadsp:
      return j == 0 ? (up ? 1 : 0) : (up ? 2 : 1);
    case Opcode::kQntzr:  // g0 is the level's upper bound, g1 its lower one
      if (j == 0 && up) return mode + 1;
      if (j == 1 && !up) return mode - 1;
      return mode;  // moving into the level from its bound
    case Opcode::kLt:
    case Opcode::kLe:
      return up ? 0 : 1;
    default:
      return up ? 1 : 0;
  }
}

/// The mode that holds exactly where switching function j is zero, for a switch that
/// was in `before` and crossed it in direction dir: the branch of the definition that
/// includes the equality (INSW's X1 = 0 gives X3, FCNSW's X3, .GT. false, .GE. true).
/// Only for the discontinuous switches: a kink block is always evaluated as defined.
int64_t ModeAtEquality(const Instr& in, int64_t before, int j, int dir) {
  if (IsBitMode(in.op)) return before & ~(int64_t{1} << j);  // an argument of 0 is false
  switch (in.op) {
    case Opcode::kFcnsw:
      return 1;
    case Opcode::kQntzr:  // (k - 1/2)P < X <= (k + 1/2)P: a bound belongs to the level below
      return j == 1 && dir < 0 ? before - 1 : before;
    case Opcode::kLt:
    case Opcode::kGt:
      return 0;
    default:  // INSW, COMPAR, .LE., .GE., SIGN, STEP, SINE: on from the switching point
      return 1;
  }
}

/// The side of switching function j that `mode` stands for: +1 for g >= 0 (or g > 0),
/// -1 for the other side.
double Side(Opcode op, int64_t mode, int j) {
  if (IsBitMode(op)) return ((mode >> j) & 1) != 0 ? 1.0 : -1.0;
  switch (op) {
    case Opcode::kFcnsw:
      return mode == 0 ? -1.0 : 1.0;
    case Opcode::kLimit:
    case Opcode::kDeadsp:
      return j == 0 ? (mode == 0 ? -1.0 : 1.0) : (mode == 2 ? 1.0 : -1.0);
    case Opcode::kQntzr:  // the level k is (k - 1/2)p < x <= (k + 1/2)p
      return j == 0 ? -1.0 : 1.0;
    case Opcode::kLt:
    case Opcode::kLe:
      return mode != 0 ? -1.0 : 1.0;
    default:
      return mode != 0 ? 1.0 : -1.0;
  }
}

/// QNTZR locks only a positive level width with a level that fits an integer.
bool QntzrLockable(const Instr& in, const double* s) {
  const double p = s[in.a], k = s[in.b] / p;
  return p > 0 && std::fabs(k) < 1e15;
}

double TwoInputLogic(Opcode op, int64_t bits) {
  const bool x = (bits & 1) != 0, y = (bits & 2) != 0;
  switch (op) {
    case Opcode::kBAnd:
      return Truth(x && y);
    case Opcode::kBIor:
      return Truth(x || y);
    case Opcode::kBNand:
      return Truth(!(x && y));
    case Opcode::kBNor:
      return Truth(!(x || y));
    case Opcode::kBEor:
      return Truth(x != y);
    default:  // kBEquiv
      return Truth(x == y);
  }
}

/// The switch's output in `mode`, and its switching functions into g[0], g[1].
double SwitchValue(const Instr& in, const double* s, int64_t mode, double* g) {
  const double a = s[in.a];
  switch (in.op) {
    case Opcode::kInsw:
      g[0] = a;
      return mode == 0 ? s[in.a + 1] : s[in.a + 2];
    case Opcode::kFcnsw:
      g[0] = a;
      return s[in.a + 1 + std::clamp<int64_t>(mode, 0, 2)];
    case Opcode::kLimit: {
      const double x = s[in.a + 2];
      g[0] = x - a;
      g[1] = x - s[in.a + 1];
      return mode == 0 ? a : (mode == 2 ? s[in.a + 1] : x);
    }
    case Opcode::kDeadsp: {
      const double x = s[in.a + 2];
      g[0] = x - a;
      g[1] = x - s[in.a + 1];
      return mode == 0 ? x - a : (mode == 2 ? x - s[in.a + 1] : 0.0);
    }
    case Opcode::kQntzr: {
      const double k = static_cast<double>(mode), x = s[in.b];
      g[0] = x - (k + 0.5) * a;
      g[1] = x - (k - 0.5) * a;
      return a * k + 0.0;
    }
    case Opcode::kCompar:
    case Opcode::kLt:
    case Opcode::kLe:
    case Opcode::kGt:
    case Opcode::kGe:
      g[0] = a - s[in.b];
      return Truth(mode != 0);
    case Opcode::kAbs:
      g[0] = a;
      return mode != 0 ? a + 0.0 : -a;
    case Opcode::kSign:
      g[0] = s[in.b];
      return mode != 0 ? std::fabs(a) : -std::fabs(a);
    case Opcode::kStep:
      g[0] = s[in.b] - a;
      return Truth(mode != 0);
    case Opcode::kRamp:
      g[0] = s[in.b] - a;
      return mode != 0 ? s[in.b] - a : 0.0;
    case Opcode::kSine: {
      const double t = s[in.b];
      g[0] = t - a;
      return mode != 0 ? std::sin(s[in.a + 1] * (t - a) + s[in.a + 2]) : 0.0;
    }
    case Opcode::kBNot:
      g[0] = a;
      return Truth((mode & 1) == 0);
    case Opcode::kModint:
      g[0] = s[in.a + 1];
      g[1] = s[in.a + 2];
      return (mode & 1) != 0 ? s[in.a + 3] : 0.0;  // integrate, else hold or reset
    default:
      g[0] = a;
      g[1] = s[in.b];
      return TwoInputLogic(in.op, mode);
  }
}

double Switched(const Instr& in, const double* s, Runtime* rt) {
  const auto m = static_cast<size_t>(in.m);
  double* g = &rt->switch_g[2 * m];
  g[0] = g[1] = 1.0;
  if (in.op == Opcode::kModint) rt->switch_value[m] = s[in.a];
  if (in.op == Opcode::kQntzr && !QntzrLockable(in, s)) return Quantize(s[in.a], s[in.b]);
  int64_t& mode = rt->modes[m];
  const Runtime::SwitchPolicy policy = rt->switch_policy;
  if (rt->unlocked[m] != 0) {  // chattering: decided at every evaluation, no more events
    const int64_t now = FreeMode(in, s);
    if (policy != Runtime::SwitchPolicy::kSample) mode = now;
    const double out = SwitchValue(in, s, now, g);
    g[0] = g[1] = 1.0;
    return out;
  }
  int64_t used = mode;
  const bool kink = IsKinkBlock(in.op);
  if (policy == Runtime::SwitchPolicy::kSample || kink) {
    // As defined at this point, whatever the recorded mode: an output point, or a block
    // whose value is continuous (its kinks are still roots, for accuracy).
    used = FreeMode(in, s);
    if (policy == Runtime::SwitchPolicy::kFree || policy == Runtime::SwitchPolicy::kUpdate)
      mode = used;
    // At its own switching event the argument is at the switching point, up to the
    // root finder's tolerance: the definition's value there is the equality's branch.
    if (policy == Runtime::SwitchPolicy::kSample && rt->at_equality[m] != 0 && !kink)
      used = rt->equality_mode[m];
  } else if (policy != Runtime::SwitchPolicy::kLocked) {
    const int8_t c0 = rt->crossed[2 * m], c1 = rt->crossed[2 * m + 1];
    if (policy == Runtime::SwitchPolicy::kUpdate && (c0 != 0 || c1 != 0)) {
      const int j = c1 != 0 ? 1 : 0;
      rt->equality_mode[m] = ModeAtEquality(in, mode, j, j == 1 ? c1 : c0);
      if (c0 != 0) mode = ModeAfterCrossing(in, mode, 0, c0);
      if (c1 != 0) mode = ModeAfterCrossing(in, mode, 1, c1);
    } else {
      mode = FreeMode(in, s);
    }
    used = mode;
  }
  const double out = SwitchValue(in, s, used, g);
  // A switching function exactly zero (ABS(V) with V(0) = 0, a root found exactly) is
  // moved off zero to the side its mode stands for, so that the root finder sees it
  // leave to the other side; the shift is far below any value a model computes.
  constexpr double kOffZero = 1e-300;
  g[0] += Side(in.op, used, 0) * kOffZero;
  g[1] += Side(in.op, used, 1) * kOffZero;
  return out;
}

/// The instructions whose result is slots[dst] (truncated to a short float in the S/360
/// arithmetic); the others write elsewhere or nothing.
constexpr bool WritesResult(Opcode op) {
  switch (op) {
    case Opcode::kCallUser:
    case Opcode::kJump:
    case Opcode::kJumpIfZero:
    case Opcode::kJumpIfNonZero:
    case Opcode::kJumpIfNegative:
    case Opcode::kJumpIfNotPositive:
    case Opcode::kDoStep:
    case Opcode::kTripCount:
    case Opcode::kDelayRecord:
    case Opcode::kStore:
    case Opcode::kImplStart:
    case Opcode::kImplTest:
    case Opcode::kWriteBegin:
    case Opcode::kWriteItem:
    case Opcode::kWrite:
      return false;
    default:
      return true;
  }
}

// Every opcode. Kept out of line: inlined into Execute's loop, its many cases with
// library calls make the compiler save and restore registers around every instruction.
template <class A>
[[gnu::noinline]] void StepWith(const Instr& in, double* s, Runtime* rt) {
  const double a = s[in.a];
  if (in.m >= 0 && rt != nullptr && static_cast<size_t>(in.m) < rt->modes.size() &&
      in.op != Opcode::kPulse) {
    s[in.dst] = A::Cut(Switched(in, s, rt));
    return;
  }
  switch (in.op) {
    case Opcode::kCallUser:
    case Opcode::kJump:
    case Opcode::kJumpIfZero:
    case Opcode::kJumpIfNonZero:
    case Opcode::kJumpIfNegative:
    case Opcode::kJumpIfNotPositive:
    case Opcode::kDoStep:
      break;  // need the block: see CallUser and Run
    case Opcode::kTripCount: {
      const double m1 = a, m2 = s[in.a + 1], m3 = s[in.a + 2];
      s[in.dst] = m3 == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : std::fmax(0.0, std::trunc((m2 - m1 + m3) / m3));
      s[in.dst + 1] = m3;
      break;
    }
    case Opcode::kMov:
      s[in.dst] = a;
      break;
    case Opcode::kAdd:
      s[in.dst] = A::Add(a, s[in.b]);
      break;
    case Opcode::kSub:
      s[in.dst] = A::Sub(a, s[in.b]);
      break;
    case Opcode::kMul:
      s[in.dst] = A::Mul(a, s[in.b]);
      break;
    case Opcode::kDiv:
      s[in.dst] = A::Div(a, s[in.b]);
      break;
    case Opcode::kIDiv:
      s[in.dst] = IntegerDivide(a, s[in.b], rt);
      break;
    case Opcode::kPow:
      s[in.dst] = std::pow(a, s[in.b]);
      break;
    case Opcode::kPowI:
      s[in.dst] = PowInt<A>(a, s[in.b]);
      break;
    case Opcode::kNeg:
      s[in.dst] = -a;
      break;
    case Opcode::kTrunc:
      s[in.dst] = std::trunc(a);
      break;
    case Opcode::kEq:
      s[in.dst] = Truth(a == s[in.b]);
      break;
    case Opcode::kNe:
      s[in.dst] = Truth(a != s[in.b]);
      break;
    case Opcode::kLt:
      s[in.dst] = Truth(a < s[in.b]);
      break;
    case Opcode::kLe:
      s[in.dst] = Truth(a <= s[in.b]);
      break;
    case Opcode::kGt:
      s[in.dst] = Truth(a > s[in.b]);
      break;
    case Opcode::kGe:
      s[in.dst] = Truth(a >= s[in.b]);
      break;
    case Opcode::kAnd:
      s[in.dst] = Truth(a != 0 && s[in.b] != 0);
      break;
    case Opcode::kOr:
      s[in.dst] = Truth(a != 0 || s[in.b] != 0);
      break;
    case Opcode::kNot:
      s[in.dst] = Truth(a == 0);
      break;
    case Opcode::kAbs:
      s[in.dst] = std::fabs(a);
      break;
    case Opcode::kSqrt:
      s[in.dst] = std::sqrt(a);
      break;
    case Opcode::kExp:
      s[in.dst] = std::exp(a);
      break;
    case Opcode::kLog:
      s[in.dst] = std::log(a);
      break;
    case Opcode::kLog10:
      s[in.dst] = std::log10(a);
      break;
    case Opcode::kSin:
      s[in.dst] = std::sin(a);
      break;
    case Opcode::kCos:
      s[in.dst] = std::cos(a);
      break;
    case Opcode::kTan:
      s[in.dst] = std::tan(a);
      break;
    case Opcode::kAtan:
      s[in.dst] = std::atan(a);
      break;
    case Opcode::kAtan2:
      s[in.dst] = std::atan2(a, s[in.b]);
      break;
    case Opcode::kSinh:
      s[in.dst] = std::sinh(a);
      break;
    case Opcode::kCosh:
      s[in.dst] = std::cosh(a);
      break;
    case Opcode::kTanh:
      s[in.dst] = std::tanh(a);
      break;
    case Opcode::kMax: {
      double m = a;
      for (int32_t i = 1; i < in.b; ++i) m = std::fmax(m, s[in.a + i]);
      s[in.dst] = m;
      break;
    }
    case Opcode::kMin: {
      double m = a;
      for (int32_t i = 1; i < in.b; ++i) m = std::fmin(m, s[in.a + i]);
      s[in.dst] = m;
      break;
    }
    case Opcode::kDim: {  // as defined (a - b for a > b, else 0): continuous, never negative
      const double b = s[in.b];
      s[in.dst] = a > b ? A::Sub(a, b) : 0.0;
      break;
    }
    case Opcode::kMod: {
      const double b = s[in.b];
      s[in.dst] = A::Sub(a, A::Mul(std::trunc(A::Div(a, b)), b));
      break;
    }
    case Opcode::kSign:
      s[in.dst] = s[in.b] >= 0 ? std::fabs(a) : -std::fabs(a);
      break;
    case Opcode::kStep: {
      // TIME == p at the end of an integration interval is the left limit (0): the
      // interval ending at a breakpoint never sees the value after the switch.
      const double t = s[in.b];
      const double end = s[in.c];
      s[in.dst] = Truth(SwitchedOn(t, a, end));
      break;
    }
    case Opcode::kLimit: {
      const double p1 = a, p2 = s[in.a + 1], x = s[in.a + 2];
      s[in.dst] = x < p1 ? p1 : (x > p2 ? p2 : x);
      break;
    }
    case Opcode::kQntzr:
      s[in.dst] = Quantize(a, s[in.b]);
      break;
    case Opcode::kDeadsp:
      s[in.dst] = DeadSpace(a, s[in.a + 1], s[in.a + 2]);
      break;
    case Opcode::kFcnsw:
      s[in.dst] = a < 0 ? s[in.a + 1] : (a == 0 ? s[in.a + 2] : s[in.a + 3]);
      break;
    case Opcode::kInsw:
      s[in.dst] = a < 0 ? s[in.a + 1] : s[in.a + 2];
      break;
    case Opcode::kCompar:
      s[in.dst] = Truth(a >= s[in.b]);
      break;
    case Opcode::kBAnd:
      s[in.dst] = Truth(a > 0 && s[in.b] > 0);
      break;
    case Opcode::kBIor:
      s[in.dst] = Truth(a > 0 || s[in.b] > 0);
      break;
    case Opcode::kBNand:
      s[in.dst] = Truth(!(a > 0 && s[in.b] > 0));
      break;
    case Opcode::kBNor:
      s[in.dst] = Truth(!(a > 0 || s[in.b] > 0));
      break;
    case Opcode::kBEor:
      s[in.dst] = Truth((a > 0) != (s[in.b] > 0));
      break;
    case Opcode::kBNot:
      s[in.dst] = Truth(!(a > 0));
      break;
    case Opcode::kBEquiv:
      s[in.dst] = Truth((a > 0) == (s[in.b] > 0));
      break;
    case Opcode::kSine: {
      const double t = s[in.b];
      s[in.dst] = SwitchedOn(t, a, s[in.c]) ? std::sin(s[in.a + 1] * (t - a) + s[in.a + 2]) : 0.0;
      break;
    }
    case Opcode::kAfgen:
    case Opcode::kNlfgen:
      s[in.dst] = TableValue(in, s, rt);
      break;
    case Opcode::kDelay:
      s[in.dst] = Delayed(in, s, rt);
      break;
    case Opcode::kZhold:
      s[in.dst] = Hold(in, s, rt);
      break;
    case Opcode::kDeriv:
      s[in.dst] = Derivative(in, s, rt);
      break;
    case Opcode::kGauss:
    case Opcode::kRndgen:
      s[in.dst] = Random(in, s, rt);
      break;
    case Opcode::kPulse:
      s[in.dst] = Pulse(in, s, rt);
      break;
    case Opcode::kImpuls:
      s[in.dst] = Impulse(in, s, rt);
      break;
    case Opcode::kHstrss:
      s[in.dst] = Hysteresis(in, s, rt);
      break;
    case Opcode::kRst:
      s[in.dst] = FlipFlop(in, s, rt);
      break;
    case Opcode::kRamp: {
      const double t = s[in.b];
      s[in.dst] = t > a ? A::Sub(t, a) : 0.0;
      break;
    }
    case Opcode::kModint:  // without a runtime: the free rule
      s[in.dst] = s[in.a + 1] > 0 ? s[in.a + 3] : 0.0;
      break;
    case Opcode::kDelayPast:
      s[in.dst] = DelayedPast(in, s, rt);
      break;
    case Opcode::kDelayRecord:
      RecordDelayInput(in, s, rt);
      break;
    case Opcode::kLoad:
      s[in.dst] = LoadElement(in, s, rt);
      break;
    case Opcode::kStore:
      StoreElement(in, s, rt);
      break;
    case Opcode::kImplStart: {
      double* w = s + in.dst;
      s[in.c] = std::isnan(w[kSolution]) ? s[in.b] : w[kSolution];
      w[kCount] = 0;
      break;
    }
    case Opcode::kImplTest:
      break;  // needs the program counter: see Execute
    case Opcode::kWriteBegin:
      if (rt != nullptr && rt->writing) rt->io.clear();
      break;
    case Opcode::kWriteItem:
      if (rt != nullptr && rt->writing) rt->io.push_back({a, in.b != 0});
      break;
    case Opcode::kWrite:
      if (rt != nullptr && rt->writing && rt->writes != nullptr) rt->writes->Write(in.a, rt->io);
      break;
  }
  if constexpr (A::kHex) {
    if (WritesResult(in.op)) s[in.dst] = A::Cut(s[in.dst]);
    if (in.op == Opcode::kImplStart) s[in.c] = A::Cut(s[in.c]);
  }
}

}  // namespace

namespace {

// A user FORTRAN FUNCTION: the caller passes the argument slots by reference.
inline void CallUser(const Instr& in, const Block& block, double* slots) {
  const UserCall& call = block.calls[static_cast<size_t>(in.a)];
  slots[in.dst] =
      call.caller ? call.caller->Call(call, slots) : std::numeric_limits<double>::quiet_NaN();
}

/// Runs the instruction at pc and returns the next pc (ImplTest may jump back).
template <class A>
inline size_t Run(const Block& block, size_t pc, double* slots, Runtime* rt) {
  const Instr& in = block.code[pc];
  if (in.op == Opcode::kCallUser) {
    CallUser(in, block, slots);
  } else if (in.op == Opcode::kImplTest) {
    if (ImplicitStep(in, slots, rt)) {
      if constexpr (A::kHex) slots[in.c] = A::Cut(slots[in.c]);
      return static_cast<size_t>(slots[in.dst + kBodyPc]);
    }
  } else {
    StepWith<A>(in, slots, rt);
  }
  return pc + 1;
}

/// Runs a block with procedural jumps. `arrive(pc)` is called each time execution
/// reaches pc; it returns false to stop there. A procedural block that jumps back
/// more than kJumpLimit times is left at its end with its flag set to NaN. `before(pc)`
/// is called before each instruction runs (the tangents of ExecuteTangent).
struct NothingBefore {
  void operator()(size_t) const {}
};
template <class A, typename Arrive, typename Before = NothingBefore>
void RunJumps(const Block& block, double* s, Runtime* rt, Arrive arrive, Before before = {}) {
  long back = 0;
  const size_t n = block.code.size();
  size_t pc = 0;
  while (pc < n) {
    const Instr& in = block.code[pc];
    before(pc);
    size_t next = pc + 1;
    bool jump = true;
    switch (in.op) {
      case Opcode::kJump:
        next = static_cast<size_t>(in.b);
        break;
      case Opcode::kJumpIfZero:
        if (s[in.a] == 0) next = static_cast<size_t>(in.b);
        break;
      case Opcode::kJumpIfNonZero:
        if (s[in.a] != 0) next = static_cast<size_t>(in.b);
        break;
      case Opcode::kJumpIfNegative:
        if (s[in.a] < 0) next = static_cast<size_t>(in.b);
        break;
      case Opcode::kJumpIfNotPositive:
        if (!(s[in.a] > 0)) next = static_cast<size_t>(in.b);
        break;
      case Opcode::kDoStep:
        s[in.dst] = A::Add(s[in.dst], s[in.a + 1]);
        s[in.a] -= 1;
        if (s[in.a] > 0) next = static_cast<size_t>(in.b);
        break;
      default:
        jump = false;
        next = Run<A>(block, pc, s, rt);
    }
    if (jump && next <= pc && ++back > kJumpLimit) {
      const JumpUnit& u = block.jump_units[static_cast<size_t>(in.c)];
      s[u.flag] = std::numeric_limits<double>::quiet_NaN();
      next = u.escape;
      back = 0;
    }
    if (!arrive(next)) return;
    pc = next;
  }
}

// The arithmetic that makes up most of a model runs in the loop itself; everything else
// goes through Run and the out-of-line Step. This halves the machine instructions per
// opcode on arithmetic-heavy models (docs/performance.md).
//
// With GCC and Clang the loop is threaded: each handler ends in a jump through a table
// of labels (labels as values, a GNU extension), which saves the switch's range test,
// the jump back to the loop's head and the recomputation of the instruction's address:
// 13 machine instructions an arithmetic opcode instead of 19 (GCC 12 -O2; it merges the
// handlers' dispatch into one block). The project builds with GCC and Clang only (its
// warning flags are theirs), so there is no second, switch-based copy of the loop.
#if !defined(__GNUC__)
#error "the evaluation loop needs labels as values (GCC or Clang)"
#endif

// The handler of each opcode in ExecuteWith's label table: 0 is Run, the rest the arithmetic.
constexpr uint8_t ThreadedHandler(Opcode op) {
  switch (op) {
    case Opcode::kMov:
      return 1;
    case Opcode::kAdd:
      return 2;
    case Opcode::kSub:
      return 3;
    case Opcode::kMul:
      return 4;
    case Opcode::kDiv:
      return 5;
    case Opcode::kNeg:
      return 6;
    default:
      return 0;
  }
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
template <class A>
void ExecuteWith(const Block& block, double* slots, Runtime* rt) {
  if (!block.jump_units.empty()) return RunJumps<A>(block, slots, rt, [](size_t) { return true; });
  const size_t n = block.code.size();
  if (n == 0) return;
  // The handler of every opcode, in opcode order: one load a dispatch.
  static void* const kGo[] = {
#define CSMP_OP(name, operands)                    \
  (ThreadedHandler(Opcode::k##name) == 1   ? &&mov \
   : ThreadedHandler(Opcode::k##name) == 2 ? &&add \
   : ThreadedHandler(Opcode::k##name) == 3 ? &&sub \
   : ThreadedHandler(Opcode::k##name) == 4 ? &&mul \
   : ThreadedHandler(Opcode::k##name) == 5 ? &&div \
   : ThreadedHandler(Opcode::k##name) == 6 ? &&neg \
                                           : &&run),
#include "eval/ops.def"
  };
  double* const s = slots;
  const Instr* const code = block.code.data();
  const Instr* const end = code + n;
  const Instr* in = code;
#define CSMP_DISPATCH() goto* kGo[static_cast<uint8_t>(in->op)]
#define CSMP_NEXT()        \
  if (++in == end) return; \
  CSMP_DISPATCH()
  CSMP_DISPATCH();
mov:
  s[in->dst] = s[in->a];
  CSMP_NEXT();
add:
  s[in->dst] = A::Add(s[in->a], s[in->b]);
  CSMP_NEXT();
sub:
  s[in->dst] = A::Sub(s[in->a], s[in->b]);
  CSMP_NEXT();
mul:
  s[in->dst] = A::Mul(s[in->a], s[in->b]);
  CSMP_NEXT();
div:
  s[in->dst] = A::Div(s[in->a], s[in->b]);
  CSMP_NEXT();
neg:
  s[in->dst] = -s[in->a];
  CSMP_NEXT();
run : {
  const size_t pc = Run<A>(block, static_cast<size_t>(in - code), s, rt);
  if (pc >= n) return;
  in = code + pc;
  CSMP_DISPATCH();
}
#undef CSMP_NEXT
#undef CSMP_DISPATCH
}
#pragma GCC diagnostic pop

}  // namespace

namespace {

template <class A>
const StatementMark* FindBadWith(const Block& block, double* slots, Runtime* rt) {
  if (!block.jump_units.empty()) {
    // Procedural code keeps values from one evaluation to the next, so a NaN
    // left by a runaway loop shows first in the statements of the loop itself:
    // the block runs to its end, and a runaway is the answer when there is one.
    const StatementMark* bad = nullptr;
    const StatementMark* runaway = nullptr;
    RunJumps<A>(block, slots, rt, [&](size_t pc) {
      for (auto it = MarksEndingFrom(block, pc); it != block.marks.end() && it->end == pc; ++it) {
        bool fault = rt != nullptr && rt->fault.kind != RuntimeFault::Kind::kNone;
        if (!fault && std::isfinite(slots[it->slot])) continue;
        // A fault (a subscript out of bounds) is named by the statement that met it.
        if (it->runaway && fault && std::isfinite(slots[it->slot])) continue;
        if (it->runaway) {
          runaway = &*it;
          return false;
        }
        if (bad == nullptr) bad = &*it;
      }
      return true;
    });
    return runaway != nullptr ? runaway : bad;
  }
  size_t mark = 0;
  for (size_t pc = 0; pc < block.code.size();) {
    size_t next = Run<A>(block, pc, slots, rt);
    if (next <= pc) {  // back into an implicit loop: its statements are checked again
      mark = 0;
      while (mark < block.marks.size() && block.marks[mark].end <= next) ++mark;
    }
    for (; mark < block.marks.size() && block.marks[mark].end <= next && next > pc; ++mark) {
      const StatementMark& m = block.marks[mark];
      bool fault = rt != nullptr && rt->fault.kind != RuntimeFault::Kind::kNone;
      if (fault || !std::isfinite(slots[m.slot])) return &m;
    }
    pc = next;
  }
  return nullptr;
}

}  // namespace

}  // namespace csmp::eval
