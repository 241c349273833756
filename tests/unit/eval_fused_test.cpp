// The fused stream of a block (eval/fuse.cpp): Execute runs it, and it leaves every slot
// with the bits the instructions of `code` give, one by one, as this file's own reference
// evaluation computes them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "eval/program.hpp"

namespace csmp::eval {
namespace {

// The reference: each instruction of `code` in turn, written out with the C++ operators
// and functions the opcodes' definitions name (docs/blocks.md).
void Reference(const std::vector<Instr>& code, std::vector<double>& s) {
  for (const Instr& in : code) {
    const double a = s[static_cast<size_t>(in.a)], b = s[static_cast<size_t>(in.b)];
    double& d = s[static_cast<size_t>(in.dst)];
    switch (in.op) {
      case Opcode::kMov:
        d = a;
        break;
      case Opcode::kNeg:
        d = -a;
        break;
      case Opcode::kAdd:
        d = a + b;
        break;
      case Opcode::kSub:
        d = a - b;
        break;
      case Opcode::kMul:
        d = a * b;
        break;
      case Opcode::kDiv:
        d = a / b;
        break;
      case Opcode::kSin:
        d = std::sin(a);
        break;
      case Opcode::kCos:
        d = std::cos(a);
        break;
      case Opcode::kExp:
        d = std::exp(a);
        break;
      case Opcode::kLog:
        d = std::log(a);
        break;
      case Opcode::kSqrt:
        d = std::sqrt(a);
        break;
      case Opcode::kAbs:
        d = std::fabs(a);
        break;
      case Opcode::kAtan2:
        d = std::atan2(a, b);
        break;
      default:
        FAIL() << "the reference has no " << OpcodeName(in.op);
    }
  }
}

bool SameBits(double x, double y) {
  if (std::isnan(x) && std::isnan(y)) return true;
  uint64_t bx, by;
  std::memcpy(&bx, &x, sizeof x);
  std::memcpy(&by, &y, sizeof y);
  return bx == by;
}

size_t Pairs(const Block& b) {
  size_t n = 0;
  for (const FusedInstr& f : b.fused)
    n += f.op >= FusedOp::kAddAdd && f.op <= FusedOp::kDivDivRDead;
  return n;
}

// A chain that does not store its first result (fused.def's Dead forms).
bool Unstored(FusedOp op) {
  const int k = static_cast<int>(op) - static_cast<int>(FusedOp::kAddAddL);
  return op >= FusedOp::kAddAddL && op <= FusedOp::kDivDivRDead && k % 2 == 1;
}

TEST(EvalFused, PairsAgreeWithTheirInstructionsWorkedByHand) {
  // s0 = 2, s1 = 3, s2 = 5, s3 = 7; then, in order:
  //   s4 = s0 + s1 = 5;  s5 = s4 * s2 = 25   (the second reads the first's result)
  //   s6 = s3 - s4 = 2;  s6 = s6 / s6 = 1    (both operands, and the result, the same slot)
  //   s0 = s0 * s1 = 6;  s7 = s0 - s1 = 3    (the first writes over its own operand)
  //   s7 = -s7 = -3;     s8 = ABS(s7) = 3    (Neg alone; ABS through the interpreter's step)
  //   s9 = s2 / s1 = 5/3; s9 = s9 + s9 = 10/3 (the pair's two results in one slot)
  Block b;
  b.code = {{Opcode::kAdd, 4, 0, 1}, {Opcode::kMul, 5, 4, 2}, {Opcode::kSub, 6, 3, 4},
            {Opcode::kDiv, 6, 6, 6}, {Opcode::kMul, 0, 0, 1}, {Opcode::kSub, 7, 0, 1},
            {Opcode::kNeg, 7, 7, 0}, {Opcode::kAbs, 8, 7, 0}, {Opcode::kDiv, 9, 2, 1},
            {Opcode::kAdd, 9, 9, 9}};
  Fuse(b);
  EXPECT_EQ(Pairs(b), 4u);
  std::vector<double> s = {2, 3, 5, 7, 0, 0, 0, 0, 0, 0};
  Execute(b, s.data());
  EXPECT_EQ(s[4], 5);
  EXPECT_EQ(s[5], 25);
  EXPECT_EQ(s[6], 1);
  EXPECT_EQ(s[0], 6);
  EXPECT_EQ(s[7], -3);
  EXPECT_EQ(s[8], 3);
  EXPECT_EQ(s[9], 5.0 / 3.0 + 5.0 / 3.0);
}

TEST(EvalFused, AChainStoresItsFirstResultUnlessTheBlockWritesItsSlotBeforeReadingIt) {
  // s0 = 2, s1 = 3, s2 = 5, s3 = 7. Each case: s4 = s0 + s1 = 5; s5 = s4 * s2 = 25, then:
  //   read:    s6 = s4 - s3 = -2, s4 = s0 * s0 = 4   (s4 read again: stored)
  //   written: s4 = s3 + s3 = 14                      (written first: not stored)
  //   barrier: s7 = ABS(s4) = 5, s4 = s3 + s3 = 14    (an instruction of unknown reads)
  //   end:     nothing                                (read after the block, perhaps)
  const std::vector<Instr> chain = {{Opcode::kAdd, 4, 0, 1}, {Opcode::kMul, 5, 4, 2}};
  struct Case {
    std::vector<Instr> then;
    bool stored;
    double s4, s6, s7;
  };
  const Case cases[] = {
      {{{Opcode::kSub, 6, 4, 3}, {Opcode::kMul, 4, 0, 0}}, true, 4, -2, 0},
      {{{Opcode::kAdd, 4, 3, 3}}, false, 14, 0, 0},
      {{{Opcode::kAbs, 7, 4, 0}, {Opcode::kAdd, 4, 3, 3}}, true, 14, 0, 5},
      {{}, true, 5, 0, 0},
  };
  for (const Case& c : cases) {
    Block b;
    b.code = chain;
    b.code.insert(b.code.end(), c.then.begin(), c.then.end());
    Fuse(b);
    ASSERT_FALSE(b.fused.empty());
    EXPECT_EQ(Unstored(b.fused[0].op), !c.stored) << b.code.size() << " instructions";
    std::vector<double> s = {2, 3, 5, 7, 0, 0, 0, 0};
    Execute(b, s.data());
    EXPECT_EQ(s[4], c.s4);
    EXPECT_EQ(s[5], 25);
    EXPECT_EQ(s[6], c.s6);
    EXPECT_EQ(s[7], c.s7);
  }
}

TEST(EvalFused, ExecuteRunsTheFusedStreamWhenThereIsOne) {
  // The stream stands in for `code` once made: changing `code` afterwards changes nothing
  // until Fuse is called again (so the tests above do test the stream).
  Block b;
  b.code = {{Opcode::kAdd, 2, 0, 1}, {Opcode::kMul, 3, 2, 2}};
  Fuse(b);
  b.code[0].op = Opcode::kSub;
  std::vector<double> s = {4, 1, 0, 0};
  Execute(b, s.data());
  EXPECT_EQ(s[3], 25);  // (4 + 1)^2
  Fuse(b);
  Execute(b, s.data());
  EXPECT_EQ(s[3], 9);  // (4 - 1)^2
  b.fused.clear();     // and without a stream, `code` itself runs
  b.code[0].op = Opcode::kMul;
  Execute(b, s.data());
  EXPECT_EQ(s[3], 16);
}

TEST(EvalFused, RandomStraightLineCodeGivesTheReferenceBits) {
  const Opcode ops[] = {Opcode::kAdd, Opcode::kSub,  Opcode::kMul, Opcode::kDiv, Opcode::kAdd,
                        Opcode::kSub, Opcode::kMul,  Opcode::kDiv, Opcode::kMov, Opcode::kNeg,
                        Opcode::kSin, Opcode::kCos,  Opcode::kExp, Opcode::kLog, Opcode::kSqrt,
                        Opcode::kAbs, Opcode::kAtan2};
  std::mt19937 rng(12345);
  size_t pairs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int slots = 3 + static_cast<int>(rng() % 10);  // few slots: operands alias often
    std::uniform_int_distribution<int> slot(0, slots - 1);
    Block b;
    const size_t length = 1 + rng() % 40;
    for (size_t i = 0; i < length; ++i)
      b.code.push_back({ops[rng() % std::size(ops)], slot(rng), slot(rng), slot(rng)});
    Fuse(b);
    pairs += Pairs(b);
    std::vector<double> start(static_cast<size_t>(slots));
    std::uniform_real_distribution<double> value(-3, 3);
    for (double& v : start) v = value(rng);
    std::vector<double> want = start, got = start;
    Reference(b.code, want);
    Execute(b, got.data());
    for (size_t k = 0; k < start.size(); ++k)
      ASSERT_TRUE(SameBits(got[k], want[k]))
          << "trial " << trial << ", slot " << k << ": " << got[k] << " against " << want[k];
  }
  EXPECT_GT(pairs, 500u);  // the pairs were there to be tested
}

TEST(EvalFused, BlocksThatJumpRunTheirCode) {
  Block jumps;
  jumps.code = {{Opcode::kAdd, 2, 0, 1}, {Opcode::kMul, 3, 2, 2}};
  jumps.jump_units.push_back({});
  Fuse(jumps);
  EXPECT_TRUE(jumps.fused.empty());
  Block loop;
  loop.code = {{Opcode::kAdd, 2, 0, 1}, {Opcode::kImplTest, 3, 2, 2}};
  Fuse(loop);
  EXPECT_TRUE(loop.fused.empty());
  Block empty;
  Fuse(empty);
  EXPECT_TRUE(empty.fused.empty());
}

TEST(EvalFused, ASwitchedFunctionIsLeftToTheInterpreter) {
  // A function with a switch's mode (m >= 0) keeps the interpreter's own step.
  Block b;
  b.code = {{Opcode::kSin, 1, 0, 0, 0, 0}, {Opcode::kSqrt, 2, 0, 0, 0, -1}};
  Fuse(b);
  ASSERT_EQ(b.fused.size(), 3u);
  EXPECT_EQ(b.fused[0].op, FusedOp::kRun);
  EXPECT_EQ(b.fused[0].a, 0);  // its pc in `code`
  EXPECT_EQ(b.fused[1].op, FusedOp::kSqrt);
  EXPECT_EQ(b.fused[2].op, FusedOp::kEnd);
}

}  // namespace
}  // namespace csmp::eval
