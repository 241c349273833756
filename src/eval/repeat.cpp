// Repeated statements of a block (FindRepeats): a model written out element by element (a
// chain of masses, a discretised line, the cells of a crop model) compiles to the same few
// instructions again and again, each copy on slots a fixed distance further on. Found
// here, native code runs such a run as one loop instead of tens of thousands of lines: the
// same instructions in the same order, so the same results to the bit, from a fraction of
// the machine code (which on a large model no longer fits the processor's caches).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "eval/program.hpp"

namespace csmp::eval {

namespace {

/// Statements a copy may span: a mass of a chain written as its acceleration and its two
/// rates is three.
constexpr size_t kMaxStatements = 4;

// Pure arithmetic whose operands dst, a and b are slots: a copy of it on other slots is the
// same computation there. Max and Min read b consecutive slots from a (b is a count).
bool Repeatable(const Instr& in) {
  if (in.m >= 0) return false;  // a switch of DYNAMIC: its mode is its own
  switch (in.op) {
    case Opcode::kMov:
    case Opcode::kAdd:
    case Opcode::kSub:
    case Opcode::kMul:
    case Opcode::kDiv:
    case Opcode::kPow:
    case Opcode::kPowI:
    case Opcode::kNeg:
    case Opcode::kTrunc:
    case Opcode::kEq:
    case Opcode::kNe:
    case Opcode::kAnd:
    case Opcode::kOr:
    case Opcode::kNot:
    case Opcode::kSqrt:
    case Opcode::kExp:
    case Opcode::kLog:
    case Opcode::kLog10:
    case Opcode::kSin:
    case Opcode::kCos:
    case Opcode::kTan:
    case Opcode::kAtan:
    case Opcode::kAtan2:
    case Opcode::kSinh:
    case Opcode::kCosh:
    case Opcode::kTanh:
    case Opcode::kMax:
    case Opcode::kMin:
    case Opcode::kDim:
    case Opcode::kMod:
      return true;
    default:
      return false;
  }
}

bool Counted(Opcode op) { return std::string_view(OpcodeOperands(op)) == "V"; }

// `next` is `prev` moved by `stride` (dst, a and b; c and the rest equal).
bool Moved(const Instr& prev, const Instr& next, const Instr& stride) {
  return next.op == prev.op && next.m == prev.m && next.c == prev.c &&
         next.dst - prev.dst == stride.dst && next.a - prev.a == stride.a &&
         next.b - prev.b == stride.b;
}

// The copies of code[start, start + length) that follow it, each moved by the same
// strides as the first; 1 when there is none. `stride` receives the strides.
size_t Copies(const std::vector<Instr>& code, size_t start, size_t length,
              std::vector<Instr>& stride) {
  if (length == 0 || start + 2 * length > code.size()) return 1;
  stride.assign(length, Instr{});
  for (size_t j = 0; j < length; ++j) {
    const Instr& x = code[start + j];
    const Instr& y = code[start + length + j];
    if (!Repeatable(x) || y.op != x.op) return 1;
    stride[j] = {x.op, y.dst - x.dst, y.a - x.a, Counted(x.op) ? 0 : y.b - x.b, 0, -1};
  }
  size_t count = 1;
  for (size_t at = start + length; at + length <= code.size(); at += length, ++count)
    for (size_t j = 0; j < length; ++j)
      if (!Moved(code[at - length + j], code[at + j], stride[j])) return count;
  return count;
}

}  // namespace

std::vector<Repeat> FindRepeats(const Block& block, size_t min_count) {
  std::vector<Repeat> found;
  // A jump may land inside a copy.
  if (!block.jump_units.empty() || block.code.empty() || min_count < 2) return found;
  // Copies start where statements start.
  std::vector<size_t> starts{0};
  for (const StatementMark& m : block.marks)
    if (m.end > starts.back() && m.end < block.code.size()) starts.push_back(m.end);
  std::vector<Instr> stride;
  for (size_t s = 0; s < starts.size();) {
    const size_t start = starts[s];
    bool taken = false;
    for (size_t n = 1; n <= kMaxStatements && s + n <= starts.size() && !taken; ++n) {
      const size_t end = s + n < starts.size() ? starts[s + n] : block.code.size();
      const size_t count = Copies(block.code, start, end - start, stride);
      if (count < min_count) continue;
      found.push_back({start, end - start, count, stride});
      taken = true;
    }
    if (!taken) {
      ++s;
      continue;
    }
    const Repeat& r = found.back();
    const size_t after = r.start + r.length * r.count;
    while (s < starts.size() && starts[s] < after) ++s;
  }
  return found;
}

}  // namespace csmp::eval
