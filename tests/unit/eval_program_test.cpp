// Compiled evaluation program: each opcode and the compiler's layout, on models
// built by hand, against values worked out by hand in the comments.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "eval/program.hpp"
#include "eval_test_support.hpp"

namespace csmp::eval {
namespace {

using namespace csmp::testing;

// Compiles, sets data slots, runs DYNAMIC, returns the slots.
std::vector<double> RunDynamic(const sema::Model& m, const Program& p,
                               std::vector<std::pair<sema::SymbolId, double>> data) {
  std::vector<double> slots = p.initial_slots;
  for (auto [id, v] : data) slots[id] = v;
  Execute(p.breakpoints, slots.data());  // the run constants, as the driver does first
  Execute(p.dynamic, slots.data());
  (void)m;
  return slots;
}

TEST(EvalProgram, ArithmeticFollowsTheTree) {
  ModelBuilder b;
  auto time = b.Add("TIME", sema::SymbolKind::kSystem);
  (void)time;
  auto a = b.Add("A", sema::SymbolKind::kData);
  auto bb = b.Add("B", sema::SymbolKind::kData);
  auto c = b.Add("C", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  // X = (A + 2) * B / 4 - C**2 with A=1, B=3, C=2: 3*3/4 - 4 = 2.25 - 4 = -1.75
  b.Dynamic(
      x, Bin(Op::kSub, Bin(Op::kDiv, Bin(Op::kMul, Bin(Op::kAdd, Sym(a), Num(2)), Sym(bb)), Num(4)),
             Bin(Op::kPow, Sym(c), Num(2))));
  Program p = Compile(b.m);
  auto s = RunDynamic(b.m, p, {{a, 1}, {bb, 3}, {c, 2}});
  EXPECT_DOUBLE_EQ(s[x], -1.75);
}

TEST(EvalProgram, PowersWithIntegerAndRealExponents) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto a = b.Add("A", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  auto y = b.Add("Y", sema::SymbolKind::kComputed);
  auto z = b.Add("Z", sema::SymbolKind::kComputed);
  b.Dynamic(x, Bin(Op::kPow, Sym(a), Num(-2)));      // 2**-2 = 0.25
  b.Dynamic(y, Bin(Op::kPow, Sym(a), Num(0.5)));     // 2**0.5 = 1.41421356...
  b.Dynamic(z, Neg(Bin(Op::kPow, Sym(a), Num(3))));  // -(2**3) = -8
  Program p = Compile(b.m);
  auto s = RunDynamic(b.m, p, {{a, 2}});
  EXPECT_DOUBLE_EQ(s[x], 0.25);
  EXPECT_DOUBLE_EQ(s[y], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s[z], -8.0);
}

size_t CountOps(const Block& block, Opcode op) {
  size_t n = 0;
  for (const Instr& in : block.code) n += in.op == op;
  return n;
}

TEST(EvalProgram, APureCallOnTheSameArgumentsIsComputedOncePerEvaluation) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto psi = b.Add("PSI", sema::SymbolKind::kState);  // states: not run constants
  auto u = b.Add("U", sema::SymbolKind::kState);
  auto xd = b.Add("XDOT", sema::SymbolKind::kComputed);
  auto yd = b.Add("YDOT", sema::SymbolKind::kComputed);
  auto w = b.Add("W", sema::SymbolKind::kComputed);
  auto z = b.Add("Z", sema::SymbolKind::kComputed);
  auto sin2 = [&] { return Call(Builtin::kSin, {Bin(Op::kMul, Num(2), Sym(psi))}); };
  // XDOT = U*COS(2*PSI) - SIN(2*PSI); YDOT = U*SIN(2*PSI) + COS(2*PSI);
  // W = U**1.5; Z = U**1.5 + SIN(2*PSI): with PSI = 0.25, U = 4 (U**1.5 = 8):
  // c = cos(0.5) = 0.8775825618903728, s = sin(0.5) = 0.479425538604203.
  b.Dynamic(xd, Bin(Op::kSub,
                    Bin(Op::kMul, Sym(u), Call(Builtin::kCos, {Bin(Op::kMul, Num(2), Sym(psi))})),
                    sin2()));
  b.Dynamic(yd, Bin(Op::kAdd, Bin(Op::kMul, Sym(u), sin2()),
                    Call(Builtin::kCos, {Bin(Op::kMul, Num(2), Sym(psi))})));
  b.Dynamic(w, Bin(Op::kPow, Sym(u), Num(1.5)));
  b.Dynamic(z, Bin(Op::kAdd, Bin(Op::kPow, Sym(u), Num(1.5)), sin2()));
  Program p = Compile(b.m);
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kSin), 1u);
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kCos), 1u);
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kPow), 1u);
  auto s = RunDynamic(b.m, p, {{psi, 0.25}, {u, 4}});
  EXPECT_DOUBLE_EQ(s[xd], 4 * 0.8775825618903728 - 0.479425538604203);
  EXPECT_DOUBLE_EQ(s[yd], 4 * 0.479425538604203 + 0.8775825618903728);
  EXPECT_DOUBLE_EQ(s[w], 8.0);
  EXPECT_DOUBLE_EQ(s[z], 8.0 + 0.479425538604203);
  // A second evaluation with other data computes the shared values afresh.
  s = RunDynamic(b.m, p, {{psi, 0.0}, {u, 1}});
  EXPECT_DOUBLE_EQ(s[xd], 1.0);
  EXPECT_DOUBLE_EQ(s[z], 1.0);
}

TEST(EvalProgram, APureCallIsNotSharedAcrossAnAssignmentOfItsArgument) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  auto d1 = b.Add("D1", sema::SymbolKind::kComputed);
  auto d2 = b.Add("D2", sema::SymbolKind::kComputed);
  // In deck order (as a NOSORT stretch would be): X = 0.5; D1 = EXP(X); X = 2; D2 = EXP(X).
  b.Dynamic(x, Num(0.5));
  b.Dynamic(d1, Call(Builtin::kExp, {Sym(x)}));
  b.Dynamic(x, Num(2.0));
  b.Dynamic(d2, Call(Builtin::kExp, {Sym(x)}));
  Program p = Compile(b.m);
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kExp), 2u);
  auto s = RunDynamic(b.m, p, {});
  EXPECT_DOUBLE_EQ(s[d1], 1.6487212707001282);  // e**0.5
  EXPECT_DOUBLE_EQ(s[d2], 7.38905609893065);    // e**2
}

TEST(EvalProgram, RunConstantSubexpressionsAreComputedOncePerRun) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto k = b.Add("K", sema::SymbolKind::kData);
  auto m = b.Add("M", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kState);
  auto f = b.Add("F", sema::SymbolKind::kComputed);
  auto g = b.Add("G", sema::SymbolKind::kComputed);
  // F = (K - M)*X + SQRT(K*M); G = X/(K - M): K - M and SQRT(K*M) once per run, shared.
  b.Dynamic(f, Bin(Op::kAdd, Bin(Op::kMul, Bin(Op::kSub, Sym(k), Sym(m)), Sym(x)),
                   Call(Builtin::kSqrt, {Bin(Op::kMul, Sym(k), Sym(m))})));
  b.Dynamic(g, Bin(Op::kDiv, Sym(x), Bin(Op::kSub, Sym(k), Sym(m))));
  Program p = Compile(b.m);
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kSub), 0u);
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kSqrt), 0u);
  EXPECT_EQ(CountOps(p.breakpoints, Opcode::kSub), 1u);
  EXPECT_EQ(CountOps(p.breakpoints, Opcode::kSqrt), 1u);
  // Two runs with other data: the once-per-run block is run first, as the driver does.
  for (auto [kv, mv, xv] : {std::array<double, 3>{9, 4, 2}, std::array<double, 3>{3, 1, 5}}) {
    std::vector<double> s = p.initial_slots;
    s[k] = kv;
    s[m] = mv;
    s[x] = xv;
    Execute(p.breakpoints, s.data());
    Execute(p.dynamic, s.data());
    EXPECT_DOUBLE_EQ(s[f], (kv - mv) * xv + std::sqrt(kv * mv));  // 9,4,2: 5*2 + 6 = 16
    EXPECT_DOUBLE_EQ(s[g], xv / (kv - mv));
  }
}

TEST(EvalProgram, IntegerArithmeticTruncatesTowardZero) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto i = b.Add("I", sema::SymbolKind::kData, true);
  auto n = b.Add("N", sema::SymbolKind::kComputed, true);
  auto m = b.Add("M", sema::SymbolKind::kComputed, true);
  auto k = b.Add("K", sema::SymbolKind::kComputed, true);
  b.Dynamic(n, Bin(Op::kDiv, Sym(i, true), Num(2, true)));       // 7/2 = 3
  b.Dynamic(m, Bin(Op::kDiv, Neg(Sym(i, true)), Num(2, true)));  // -7/2 = -3
  b.Dynamic(k, Bin(Op::kMul, Num(2.6), Num(1)));                 // FIXED K = 2.6 -> 2
  b.m.dynamic[1].value.integer = true;
  b.m.dynamic[1].value.args[0].integer = true;
  Program p = Compile(b.m);
  auto s = RunDynamic(b.m, p, {{i, 7}});
  EXPECT_EQ(s[n], 3);
  EXPECT_EQ(s[m], -3);
  EXPECT_EQ(s[k], 2);
}

TEST(EvalProgram, FortranIntrinsics) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  std::vector<sema::SymbolId> out;
  for (int k = 0; k < 8; ++k)
    out.push_back(b.Add("R" + std::to_string(k), sema::SymbolKind::kComputed));
  b.Dynamic(out[0], Call(Builtin::kMod, {Num(-7), Num(3)}));    // -7 - INT(-7/3)*3 = -7 + 6 = -1
  b.Dynamic(out[1], Call(Builtin::kAmod, {Num(5.5), Num(2)}));  // 5.5 - 2*2 = 1.5
  b.Dynamic(out[2], Call(Builtin::kSign, {Num(3), Num(-2)}));   // -3
  b.Dynamic(out[3], Call(Builtin::kSign, {Num(-3), Num(0)}));   // +3 (b >= 0)
  b.Dynamic(out[4], Call(Builtin::kAmax1, {Num(1), Num(5), Num(3), Num(-2)}));  // 5
  b.Dynamic(out[5], Call(Builtin::kMin, {Num(1), Num(5), Num(3), Num(-2)}));    // -2
  b.Dynamic(out[6], Call(Builtin::kAtan2, {Num(1), Num(-1)}));                  // 3*pi/4
  b.Dynamic(out[7], Call(Builtin::kIfix, {Num(-2.7)}));                         // -2
  Program p = Compile(b.m);
  auto s = RunDynamic(b.m, p, {});
  EXPECT_EQ(s[out[0]], -1);
  EXPECT_DOUBLE_EQ(s[out[1]], 1.5);
  EXPECT_EQ(s[out[2]], -3);
  EXPECT_EQ(s[out[3]], 3);
  EXPECT_EQ(s[out[4]], 5);
  EXPECT_EQ(s[out[5]], -2);
  EXPECT_DOUBLE_EQ(s[out[6]], 3 * std::atan(1.0));
  EXPECT_EQ(s[out[7]], -2);
}

TEST(EvalProgram, RelationalAndLogicalGiveOneOrZero) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto a = b.Add("A", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  auto y = b.Add("Y", sema::SymbolKind::kComputed);
  // X = (A .GT. 1) .AND. (A .LE. 2);  Y = .NOT. (A .EQ. 2) .OR. (A .LT. 0)
  b.Dynamic(x, Bin(Op::kAnd, Bin(Op::kGt, Sym(a), Num(1)), Bin(Op::kLe, Sym(a), Num(2))));
  Expr not_eq_;
  not_eq_.kind = ExprKind::kUnary;
  not_eq_.op = Op::kNot;
  not_eq_.args = {Bin(Op::kEq, Sym(a), Num(2))};
  b.Dynamic(y, Bin(Op::kOr, not_eq_, Bin(Op::kLt, Sym(a), Num(0))));
  Program p = Compile(b.m);
  auto s = RunDynamic(b.m, p, {{a, 2}});
  EXPECT_EQ(s[x], 1);
  EXPECT_EQ(s[y], 0);
  s = RunDynamic(b.m, p, {{a, 3}});
  EXPECT_EQ(s[x], 0);
  EXPECT_EQ(s[y], 1);
}

TEST(EvalProgram, StepTakesTheLeftLimitAtTheEndOfAnInterval) {
  ModelBuilder b;
  auto time = b.Add("TIME", sema::SymbolKind::kSystem);
  auto p0 = b.Add("P", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  auto r = b.Add("R", sema::SymbolKind::kComputed);
  b.Dynamic(x, Call(Builtin::kStep, {Sym(p0)}));
  b.Dynamic(r, Call(Builtin::kRamp, {Sym(p0)}));
  Program p = Compile(b.m);
  ASSERT_EQ(p.breakpoint_slots.size(), 2u);  // P is a run constant
  std::vector<double> s = p.initial_slots;
  s[p0] = 2;
  auto at = [&](double t, double end) {
    s[time] = t;
    s[p.interval_end_slot] = end;
    Execute(p.dynamic, s.data());
  };
  at(1.9, 2.0);
  EXPECT_EQ(s[x], 0);
  at(2.0, 2.0);  // end of the interval before the switch: left limit
  EXPECT_EQ(s[x], 0);
  at(2.0, 5.0);  // start of the interval after it: the switched value
  EXPECT_EQ(s[x], 1);
  at(2.0, std::numeric_limits<double>::infinity());  // fixed step: t >= p
  EXPECT_EQ(s[x], 1);
  at(3.5, 5.0);
  EXPECT_EQ(s[x], 1);
  EXPECT_DOUBLE_EQ(s[r], 1.5);
  at(0.5, 2.0);
  EXPECT_EQ(s[r], 0);
  // The breakpoint program computes the switching times.
  Execute(p.breakpoints, s.data());
  EXPECT_EQ(s[p.breakpoint_slots[0].slot], 2);
}

TEST(EvalProgram, SwitchOnAStateIsNotABreakpoint) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto y = b.Add("Y", sema::SymbolKind::kState);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  b.Dynamic(x, Call(Builtin::kStep, {Sym(y)}));
  b.m.integrators.push_back({y, Num(0), Num(1), {}});
  Program p = Compile(b.m);
  EXPECT_TRUE(p.breakpoint_slots.empty());
  EXPECT_EQ(p.moving_switches.size(), 1u);
}

TEST(EvalProgram, StatesAndRates) {
  ModelBuilder b;
  auto time = b.Add("TIME", sema::SymbolKind::kSystem);
  auto k = b.Add("K", sema::SymbolKind::kData);
  auto y = b.Add("Y", sema::SymbolKind::kState);
  auto rate = b.Add("YDOT", sema::SymbolKind::kComputed);
  // YDOT = -K*Y + TIME ; Y = INTGRL(2*K, YDOT)
  b.Dynamic(rate, Bin(Op::kAdd, Neg(Bin(Op::kMul, Sym(k), Sym(y))), Sym(time)));
  b.m.integrators.push_back({y, Bin(Op::kMul, Num(2), Sym(k)), Sym(rate), {}});
  Program p = Compile(b.m);
  ASSERT_EQ(p.state_slots.size(), 1u);
  std::vector<double> s = p.initial_slots;
  s[k] = 3;
  Execute(p.ics, s.data());
  EXPECT_EQ(s[y], 6);  // IC = 2*K
  s[time] = 0.5;
  Execute(p.dynamic, s.data());
  EXPECT_DOUBLE_EQ(s[p.rate_slots[0]], -18 + 0.5);
}

TEST(EvalProgram, ARateThatIsANameIsReadFromTheNamesSlot) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto k = b.Add("K", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kState);
  auto v = b.Add("V", sema::SymbolKind::kState);
  auto a = b.Add("A", sema::SymbolKind::kComputed);
  auto c = b.Add("C", sema::SymbolKind::kState);
  // In deck order (as a NOSORT stretch would be): A = -K*X; A = A - V (the rate is the
  // last value); X = INTGRL(0, V); V = INTGRL(0, A); C = INTGRL(0, K); and a rate that is
  // an expression, X + 1, keeps a slot of its own.
  b.Dynamic(a, Neg(Bin(Op::kMul, Sym(k), Sym(x))));
  b.Dynamic(a, Bin(Op::kSub, Sym(a), Sym(v)));
  b.m.integrators.push_back({x, Num(0), Sym(v), {}});
  b.m.integrators.push_back({v, Num(0), Sym(a), {}});
  b.m.integrators.push_back({c, Num(0), Sym(k), {}});
  auto e = b.Add("E", sema::SymbolKind::kState);
  b.m.integrators.push_back({e, Num(0), Bin(Op::kAdd, Sym(x), Num(1)), {}});
  Program p = Compile(b.m);
  ASSERT_EQ(p.rate_slots.size(), 4u);
  EXPECT_EQ(p.rate_slots[0], v);
  EXPECT_EQ(p.rate_slots[1], a);
  EXPECT_EQ(p.rate_slots[2], k);
  EXPECT_GT(p.rate_slots[3], e);  // a slot after the names
  EXPECT_EQ(CountOps(p.dynamic, Opcode::kMov), 0u);
  auto s = RunDynamic(b.m, p, {{k, 4}, {x, 0.5}, {v, 3}});
  EXPECT_EQ(s[p.rate_slots[0]], 3);             // X' = V
  EXPECT_EQ(s[p.rate_slots[1]], -4 * 0.5 - 3);  // V' = A as last assigned
  EXPECT_EQ(s[p.rate_slots[2]], 4);             // C' = K
  EXPECT_EQ(s[p.rate_slots[3]], 1.5);           // E' = X + 1
}

TEST(EvalProgram, FindsTheStatementThatWentBad) {
  ModelBuilder b;
  b.Add("TIME", sema::SymbolKind::kSystem);
  auto a = b.Add("A", sema::SymbolKind::kData);
  auto x = b.Add("X", sema::SymbolKind::kComputed);
  auto y = b.Add("Y", sema::SymbolKind::kComputed);
  auto z = b.Add("Z", sema::SymbolKind::kComputed);
  b.Dynamic(x, Bin(Op::kAdd, Sym(a), Num(1)));   // fine
  b.Dynamic(y, Call(Builtin::kAlog, {Sym(a)}));  // ALOG(-2): NaN
  b.Dynamic(z, Bin(Op::kMul, Sym(y), Num(2)));   // NaN as a consequence
  b.m.dynamic[1].loc = {0, 7, 4};
  Program p = Compile(b.m);
  std::vector<double> s = p.initial_slots;
  s[a] = -2;
  Execute(p.breakpoints, s.data());  // ALOG(A) is a run constant: computed once, read by 'Y'
  const StatementMark* bad = FindBadStatement(p.dynamic, s.data());
  ASSERT_NE(bad, nullptr);
  EXPECT_EQ(bad->what, "'Y'");
  EXPECT_EQ(bad->loc.line, 7u);
  s[a] = 2;
  Execute(p.breakpoints, s.data());
  EXPECT_EQ(FindBadStatement(p.dynamic, s.data()), nullptr);
}

}  // namespace
}  // namespace csmp::eval
