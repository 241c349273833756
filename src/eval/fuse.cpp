// The fused stream of a block (Block::fused): consecutive arithmetic instructions of
// `code` as one instruction of two operations, and the common functions run directly.
//
// The evaluation loop spends about as many machine instructions choosing an
// instruction as doing it; a model's DYNAMIC is mostly + - * / in a row (a chain of
// masses: all but one instruction), so one dispatch for two halves that part of its
// cost. Each fused instruction does the operations it stands for, in their order; a
// result is stored where `code` stores it unless the block writes that slot again before
// anything reads it. The slots after a block are the same bits either way.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "eval/program.hpp"

namespace csmp::eval {

namespace {

// The binary arithmetic of `code` that pairs (index into the pair table), -1 otherwise.
int ArithIndex(const Instr& in) {
  switch (in.op) {
    case Opcode::kAdd:
      return 0;
    case Opcode::kSub:
      return 1;
    case Opcode::kMul:
      return 2;
    case Opcode::kDiv:
      return 3;
    default:
      return -1;
  }
}

// fused.def lists the pairs first-major in the order of ArithIndex.
constexpr std::array<FusedOp, 16> kPairs = {
    FusedOp::kAddAdd, FusedOp::kAddSub, FusedOp::kAddMul, FusedOp::kAddDiv,
    FusedOp::kSubAdd, FusedOp::kSubSub, FusedOp::kSubMul, FusedOp::kSubDiv,
    FusedOp::kMulAdd, FusedOp::kMulSub, FusedOp::kMulMul, FusedOp::kMulDiv,
    FusedOp::kDivAdd, FusedOp::kDivSub, FusedOp::kDivMul, FusedOp::kDivDiv};
// The chains follow, first-major, two each (stored, Dead) for AddL SubL SubR MulL DivL DivR.
static_assert(static_cast<int>(FusedOp::kSubMulLDead) ==
              static_cast<int>(FusedOp::kAddAddL) + 2 * (1 * 6 + 3) + 1);
static_assert(static_cast<int>(FusedOp::kDivDivRDead) ==
              static_cast<int>(FusedOp::kAddAddL) + 2 * (3 * 6 + 5) + 1);

// The fused form of one instruction: its own op where the loop has one, else Run.
// Functions of a switch's mode (m >= 0) are not here: they need the interpreter's step.
FusedInstr Single(const Instr& in, size_t pc) {
  auto op = [&]() {
    switch (in.op) {
      case Opcode::kMov:
        return FusedOp::kMov;
      case Opcode::kAdd:
        return FusedOp::kAdd;
      case Opcode::kSub:
        return FusedOp::kSub;
      case Opcode::kMul:
        return FusedOp::kMul;
      case Opcode::kDiv:
        return FusedOp::kDiv;
      case Opcode::kNeg:
        return FusedOp::kNeg;
      case Opcode::kSin:
        return in.m < 0 ? FusedOp::kSin : FusedOp::kRun;
      case Opcode::kCos:
        return in.m < 0 ? FusedOp::kCos : FusedOp::kRun;
      case Opcode::kExp:
        return in.m < 0 ? FusedOp::kExp : FusedOp::kRun;
      case Opcode::kLog:
        return in.m < 0 ? FusedOp::kLog : FusedOp::kRun;
      case Opcode::kSqrt:
        return in.m < 0 ? FusedOp::kSqrt : FusedOp::kRun;
      default:
        return FusedOp::kRun;
    }
  }();
  if (op == FusedOp::kRun) return {FusedOp::kRun, 0, static_cast<int32_t>(pc)};
  return {op, in.dst, in.a, in.b};
}

// The instructions whose reads the fused stream knows: a (and b for binary ones).
bool Binary(const Instr& in) { return ArithIndex(in) >= 0; }
bool KnownReads(const Instr& in) {
  const FusedOp op = Single(in, 0).op;
  return op != FusedOp::kRun;
}

// The value instruction pc writes, read by pc + 1, is read by nothing after: what the
// block does next with its slot is to write it (pc + 1 itself, or a later instruction of
// known reads before any instruction whose reads are not known here). Such a value need
// not be stored. One pass from the end: next_read/next_write say where a slot is next
// read and written, next_unknown where the next instruction of unknown reads is.
std::vector<uint8_t> DeadAfterNext(const std::vector<Instr>& code) {
  constexpr size_t kNever = std::numeric_limits<size_t>::max();
  int32_t top = 0;
  for (const Instr& in : code)
    if (KnownReads(in)) top = std::max({top, in.dst, in.a, Binary(in) ? in.b : 0});
  std::vector<size_t> next_read(static_cast<size_t>(top) + 1, kNever);
  std::vector<size_t> next_write(next_read.size(), kNever);
  size_t next_unknown = kNever;
  std::vector<uint8_t> dead(code.size(), 0);
  for (size_t pc = code.size(); pc-- > 0;) {
    const Instr& y = code[pc];
    if (pc > 0 && KnownReads(code[pc - 1]) && KnownReads(y)) {
      const auto d = static_cast<size_t>(code[pc - 1].dst);
      const size_t w = next_write[d];
      dead[pc - 1] = y.dst == code[pc - 1].dst || (w < next_read[d] && w < next_unknown);
    }
    if (!KnownReads(y)) {
      next_unknown = pc;
      continue;
    }
    next_write[static_cast<size_t>(y.dst)] = pc;
    next_read[static_cast<size_t>(y.a)] = pc;
    if (Binary(y)) next_read[static_cast<size_t>(y.b)] = pc;
  }
  return dead;
}

// x then y, both binary arithmetic, y reading x's result t: the chain form. Its second
// operation, in fused.def's order: t + e, t - e, e - t, t * e, t / e, e / t.
FusedInstr Chain(const Instr& x, const Instr& y, int first, bool dead) {
  const bool left = y.a == x.dst;  // t is y's first operand
  const int32_t e = left ? y.b : y.a;
  int second = 0;
  switch (y.op) {
    case Opcode::kAdd:
      second = 0;
      break;
    case Opcode::kSub:
      second = left ? 1 : 2;
      break;
    case Opcode::kMul:
      second = 3;
      break;
    default:
      second = left ? 4 : 5;
      break;
  }
  // t OP t: the other operand is x's result too, read from its slot, so it is stored.
  if (e == x.dst) dead = false;
  const auto op = static_cast<FusedOp>(static_cast<int>(FusedOp::kAddAddL) +
                                       2 * (first * 6 + second) + (dead ? 1 : 0));
  return {op, x.dst, x.a, x.b, y.dst, 0, e};
}

}  // namespace

void Fuse(Block& block) {
  block.fused.clear();
  if (!block.jump_units.empty() || block.code.empty()) return;
  const std::vector<Instr>& code = block.code;
  for (const Instr& in : code)
    if (in.op == Opcode::kImplTest) return;  // an implicit loop jumps back
  const std::vector<uint8_t> dead = DeadAfterNext(code);
  std::vector<FusedInstr> out;
  out.reserve(code.size() + 1);
  for (size_t pc = 0; pc < code.size();) {
    const int first = ArithIndex(code[pc]);
    const int second = pc + 1 < code.size() ? ArithIndex(code[pc + 1]) : -1;
    if (first >= 0 && second >= 0) {
      const Instr& x = code[pc];
      const Instr& y = code[pc + 1];
      if (y.a == x.dst || y.b == x.dst)
        out.push_back(Chain(x, y, first, dead[pc] != 0));
      else
        out.push_back(
            {kPairs[static_cast<size_t>(first * 4 + second)], x.dst, x.a, x.b, y.dst, y.a, y.b});
      pc += 2;
      continue;
    }
    out.push_back(Single(code[pc], pc));
    ++pc;
  }
  out.push_back({FusedOp::kEnd});
  block.fused = std::move(out);
}

}  // namespace csmp::eval
