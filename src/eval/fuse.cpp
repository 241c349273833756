// The fused stream of a block (Block::fused): consecutive arithmetic instructions of
// `code` as one instruction of two operations, and the common functions run directly.
//
// The evaluation loop spends about as many machine instructions choosing an
// instruction as doing it; a model's DYNAMIC is mostly + - * / in a row (chain-100: 8 of
// every 9 instructions), so one dispatch for two halves that part of its cost. Each fused
// instruction does the operations it stands for, in their order, storing every result
// where `code` stores it: the slots after a block are the same bits either way.
#include <array>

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

}  // namespace

void Fuse(Block& block) {
  block.fused.clear();
  if (!block.jump_units.empty() || block.code.empty()) return;
  const std::vector<Instr>& code = block.code;
  for (const Instr& in : code)
    if (in.op == Opcode::kImplTest) return;  // an implicit loop jumps back
  std::vector<FusedInstr> out;
  out.reserve(code.size() + 1);
  for (size_t pc = 0; pc < code.size();) {
    const int first = ArithIndex(code[pc]);
    const int second = pc + 1 < code.size() ? ArithIndex(code[pc + 1]) : -1;
    if (first >= 0 && second >= 0) {
      const Instr& x = code[pc];
      const Instr& y = code[pc + 1];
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
