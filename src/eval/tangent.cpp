// Takes: a block, its slots and runtime, seeded tangents.
// Gives: ExecuteTangent, forward-mode differentiation of the evaluation program: each
// instruction's derivative by the chain rule, taken from its operands just before it runs
// (so that temporaries reused by later statements and procedural loops are followed
// exactly), in `lanes` directions at once (METHOD STIFF's Jacobian, docs/methods.md).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "eval/execute_impl.hpp"
#include "eval/program.hpp"

namespace csmp::eval {

namespace {

/// The mode a switch is evaluated in at this point, as Switched decides it under the
/// policies the solver evaluates a Jacobian with (kFree, kLocked); a free evaluation
/// (no switch index, no runtime) decides it from its arguments.
int64_t ModeUsed(const Instr& in, const double* s, const Runtime* rt) {
  if (in.m < 0 || rt == nullptr || static_cast<size_t>(in.m) >= rt->modes.size())
    return FreeMode(in, s);
  const auto m = static_cast<size_t>(in.m);
  if (rt->unlocked[m] != 0 || IsKinkBlock(in.op)) return FreeMode(in, s);
  if (rt->switch_policy == Runtime::SwitchPolicy::kLocked) return rt->modes[m];
  return FreeMode(in, s);
}

bool Switchable(const Instr& in, const Runtime* rt) {
  return in.m >= 0 && rt != nullptr && static_cast<size_t>(in.m) < rt->modes.size();
}

class Tangents {
 public:
  Tangents(double* s, Runtime* rt, double* dot, size_t lanes)
      : s_(s), rt_(rt), dot_(dot), lanes_(lanes), tmp_(lanes) {}

  void Step(const Instr& in);

 private:
  double* D(int32_t slot) const { return dot_ + static_cast<size_t>(slot) * lanes_; }
  void Zero(int32_t dst) const {
    double* d = D(dst);
    for (size_t k = 0; k < lanes_; ++k) d[k] = 0.0;
  }
  /// dst' = ca * a' (+ cb * b'), through the scratch lanes: dst may be an operand.
  void Lin(int32_t dst, double ca, int32_t a) {
    const double* da = D(a);
    for (size_t k = 0; k < lanes_; ++k) tmp_[k] = ca * da[k];
    Store(dst);
  }
  void Lin(int32_t dst, double ca, int32_t a, double cb, int32_t b) {
    const double *da = D(a), *db = D(b);
    for (size_t k = 0; k < lanes_; ++k) tmp_[k] = ca * da[k] + cb * db[k];
    Store(dst);
  }
  void Store(int32_t dst) {
    double* d = D(dst);
    for (size_t k = 0; k < lanes_; ++k) d[k] = tmp_[k];
  }
  void Power(const Instr& in);
  void Pick(const Instr& in, bool max);
  void Switch(const Instr& in);
  void Table(const Instr& in);

  double* s_;
  Runtime* rt_;
  double* dot_;
  size_t lanes_;
  std::vector<double> tmp_;
};

// x ** y: y x^(y-1) x' + x^y ln(x) y', each term only where its tangent is nonzero (a
// constant exponent of a negative base has no logarithm, and needs none).
void Tangents::Power(const Instr& in) {
  const double x = s_[in.a], y = s_[in.b];
  const double *dx = D(in.a), *dy = D(in.b);
  const double dbase = y * std::pow(x, y - 1), dexp = std::pow(x, y) * std::log(x);
  for (size_t k = 0; k < lanes_; ++k) {
    double v = 0;
    if (dx[k] != 0) v += dbase * dx[k];
    if (dy[k] != 0) v += dexp * dy[k];
    tmp_[k] = v;
  }
  Store(in.dst);
}

// MAX/MIN: the derivative of the argument chosen (the first of equal ones), as fmax and
// fmin choose it (a NaN argument is passed over).
void Tangents::Pick(const Instr& in, bool max) {
  double m = s_[in.a];
  int32_t chosen = in.a;
  for (int32_t i = 1; i < in.b; ++i) {
    const double v = s_[in.a + i];
    if ((max ? v > m : v < m) || std::isnan(m)) {
      m = v;
      chosen = in.a + i;
    }
  }
  Lin(in.dst, 1.0, chosen);
}

void Tangents::Table(const Instr& in) {
  const double x = s_[in.a];
  if (rt_ == nullptr || std::isnan(x)) return Zero(in.dst);
  const TableRuntime& t = rt_->tables[static_cast<size_t>(in.b)];
  Lin(in.dst, InterpolationSlope(t, x, in.op == Opcode::kNlfgen), in.a);
}

// The switches and the blocks with a kink: the derivative of the branch in force.
void Tangents::Switch(const Instr& in) {
  const double a = s_[in.a];
  switch (in.op) {
    case Opcode::kAbs:
      return Lin(in.dst, ModeUsed(in, s_, rt_) != 0 ? 1.0 : -1.0, in.a);
    case Opcode::kSign: {
      const double abs_slope = a >= 0 ? 1.0 : -1.0;
      return Lin(in.dst, ModeUsed(in, s_, rt_) != 0 ? abs_slope : -abs_slope, in.a);
    }
    case Opcode::kLimit: {
      const int64_t mode = ModeUsed(in, s_, rt_);
      return Lin(in.dst, 1.0, mode == 0 ? in.a : (mode == 2 ? in.a + 1 : in.a + 2));
    }
    case Opcode::kDeadsp: {
      const int64_t mode = ModeUsed(in, s_, rt_);
      if (mode == 1) return Zero(in.dst);
      return Lin(in.dst, 1.0, in.a + 2, -1.0, mode == 0 ? in.a : in.a + 1);
    }
    case Opcode::kFcnsw:
      return Lin(in.dst, 1.0,
                 in.a + 1 + static_cast<int32_t>(std::clamp<int64_t>(ModeUsed(in, s_, rt_), 0, 2)));
    case Opcode::kInsw:
      return Lin(in.dst, 1.0, ModeUsed(in, s_, rt_) == 0 ? in.a + 1 : in.a + 2);
    case Opcode::kQntzr: {
      // k*p, k the level (piecewise constant in x); no quantization for p = 0.
      if (a == 0) return Lin(in.dst, 1.0, in.b);
      const bool locked = Switchable(in, rt_) && QntzrLockable(in, s_);
      const double k =
          locked ? static_cast<double>(ModeUsed(in, s_, rt_)) : std::ceil(s_[in.b] / a - 0.5);
      return Lin(in.dst, k, in.a);
    }
    case Opcode::kRamp: {
      const bool on = Switchable(in, rt_) ? ModeUsed(in, s_, rt_) != 0 : s_[in.b] > a;
      if (!on) return Zero(in.dst);
      return Lin(in.dst, 1.0, in.b, -1.0, in.a);
    }
    case Opcode::kSine: {
      const double t = s_[in.b];
      const bool on = Switchable(in, rt_) ? ModeUsed(in, s_, rt_) != 0 : SwitchedOn(t, a, s_[in.c]);
      if (!on) return Zero(in.dst);
      // sin(p2 (t - p1) + p3): cos(.) (p2' (t - p1) + p2 (t' - p1') + p3')
      const double p2 = s_[in.a + 1], c = std::cos(p2 * (t - a) + s_[in.a + 2]);
      const double *dp1 = D(in.a), *dp2 = D(in.a + 1), *dp3 = D(in.a + 2), *dt = D(in.b);
      for (size_t k = 0; k < lanes_; ++k)
        tmp_[k] = c * (dp2[k] * (t - a) + p2 * (dt[k] - dp1[k]) + dp3[k]);
      return Store(in.dst);
    }
    case Opcode::kModint: {
      const bool integrate =
          Switchable(in, rt_) ? (ModeUsed(in, s_, rt_) & 1) != 0 : s_[in.a + 1] > 0;
      if (!integrate) return Zero(in.dst);
      return Lin(in.dst, 1.0, in.a + 3);
    }
    default:
      return Zero(in.dst);
  }
}

void Tangents::Step(const Instr& in) {
  const double a = s_[in.a];
  switch (in.op) {
    case Opcode::kMov:
      return Lin(in.dst, 1.0, in.a);
    case Opcode::kAdd:
      return Lin(in.dst, 1.0, in.a, 1.0, in.b);
    case Opcode::kSub:
      return Lin(in.dst, 1.0, in.a, -1.0, in.b);
    case Opcode::kMul:
      return Lin(in.dst, s_[in.b], in.a, a, in.b);
    case Opcode::kDiv: {
      const double b = s_[in.b];
      return Lin(in.dst, 1.0 / b, in.a, -a / (b * b), in.b);
    }
    case Opcode::kPow:
      return Power(in);
    case Opcode::kPowI: {
      const double n = std::trunc(s_[in.b]);
      if (n == 0) return Zero(in.dst);
      return Lin(in.dst, n * PowInt<IeeeArith>(a, n - 1), in.a);
    }
    case Opcode::kNeg:
      return Lin(in.dst, -1.0, in.a);
    case Opcode::kSqrt:
      return Lin(in.dst, 0.5 / std::sqrt(a), in.a);
    case Opcode::kExp:
      return Lin(in.dst, std::exp(a), in.a);
    case Opcode::kLog:
      return Lin(in.dst, 1.0 / a, in.a);
    case Opcode::kLog10:
      return Lin(in.dst, 1.0 / (a * std::numbers::ln10), in.a);
    case Opcode::kSin:
      return Lin(in.dst, std::cos(a), in.a);
    case Opcode::kCos:
      return Lin(in.dst, -std::sin(a), in.a);
    case Opcode::kTan: {
      const double c = std::cos(a);
      return Lin(in.dst, 1.0 / (c * c), in.a);
    }
    case Opcode::kAtan:
      return Lin(in.dst, 1.0 / (1.0 + a * a), in.a);
    case Opcode::kAtan2: {
      const double b = s_[in.b], r = a * a + b * b;
      return Lin(in.dst, b / r, in.a, -a / r, in.b);
    }
    case Opcode::kSinh:
      return Lin(in.dst, std::cosh(a), in.a);
    case Opcode::kCosh:
      return Lin(in.dst, std::sinh(a), in.a);
    case Opcode::kTanh: {
      const double t = std::tanh(a);
      return Lin(in.dst, 1.0 - t * t, in.a);
    }
    case Opcode::kMax:
    case Opcode::kMin:
      return Pick(in, in.op == Opcode::kMax);
    case Opcode::kDim:
      if (!(a > s_[in.b])) return Zero(in.dst);
      return Lin(in.dst, 1.0, in.a, -1.0, in.b);
    case Opcode::kMod:  // a - INT(a/b) b
      return Lin(in.dst, 1.0, in.a, -std::trunc(a / s_[in.b]), in.b);
    case Opcode::kAbs:
    case Opcode::kSign:
    case Opcode::kLimit:
    case Opcode::kDeadsp:
    case Opcode::kFcnsw:
    case Opcode::kInsw:
    case Opcode::kQntzr:
    case Opcode::kRamp:
    case Opcode::kSine:
    case Opcode::kModint:
      return Switch(in);
    case Opcode::kAfgen:
    case Opcode::kNlfgen:
      return Table(in);
    case Opcode::kLoad: {
      const double i = s_[in.b];
      if (i >= 1 && i <= in.c) return Lin(in.dst, 1.0, in.a + static_cast<int32_t>(i) - 1);
      return Zero(in.dst);  // the run fails with the subscript fault
    }
    case Opcode::kStore: {
      const double i = s_[in.b];
      if (i >= 1 && i <= in.c) Lin(in.dst + static_cast<int32_t>(i) - 1, 1.0, in.a);
      return;
    }
    case Opcode::kDoStep:
      return Lin(in.dst, 1.0, in.dst, 1.0, in.a + 1);
    case Opcode::kTripCount:
      Zero(in.dst + 1);
      return Zero(in.dst);
    case Opcode::kImplStart:  // not differentiated (RateDependence::opaque)
      Zero(in.dst);
      return Zero(in.c);
    case Opcode::kImplTest:
      for (int32_t i = 0; i < 4; ++i) Zero(in.dst + i);
      return Zero(in.c);
    case Opcode::kIDiv:
    case Opcode::kTrunc:
    case Opcode::kEq:
    case Opcode::kNe:
    case Opcode::kLt:
    case Opcode::kLe:
    case Opcode::kGt:
    case Opcode::kGe:
    case Opcode::kAnd:
    case Opcode::kOr:
    case Opcode::kNot:
    case Opcode::kStep:
    case Opcode::kCompar:
    case Opcode::kBAnd:
    case Opcode::kBIor:
    case Opcode::kBNand:
    case Opcode::kBNor:
    case Opcode::kBEor:
    case Opcode::kBNot:
    case Opcode::kBEquiv:
    case Opcode::kPulse:
    case Opcode::kImpuls:
    case Opcode::kRst:
    // Not differentiated (RateDependence::opaque); a FORTRAN FUNCTION makes the whole
    // Jacobian unavailable (RateDependence::unavailable).
    case Opcode::kDelay:
    case Opcode::kZhold:
    case Opcode::kDeriv:
    case Opcode::kGauss:
    case Opcode::kRndgen:
    case Opcode::kHstrss:
    case Opcode::kDelayPast:
    case Opcode::kCallUser:
      return Zero(in.dst);
    case Opcode::kDelayRecord:
    case Opcode::kJump:
    case Opcode::kJumpIfZero:
    case Opcode::kJumpIfNonZero:
    case Opcode::kJumpIfNegative:
    case Opcode::kJumpIfNotPositive:
    case Opcode::kWriteBegin:
    case Opcode::kWriteItem:
    case Opcode::kWrite:
      return;
  }
}

}  // namespace

void ExecuteTangent(const Block& block, double* slots, Runtime* rt, double* dot, size_t lanes) {
  Tangents t(slots, rt, dot, lanes);
  RunJumps<IeeeArith>(
      block, slots, rt, [](size_t) { return true; }, [&](size_t pc) { t.Step(block.code[pc]); });
}

}  // namespace csmp::eval
