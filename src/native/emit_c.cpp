// C source for a compiled block: one C statement per instruction, in the interpreter's
// order, on the same slot array. Arithmetic and the pure library functions are C code; every
// other instruction (a switch with its locked mode, a memory block, a table, a FORTRAN call)
// is a call back into the interpreter for that one instruction, so it means exactly what it
// means interpreted. Only jumps cannot be handed back one at a time: a block with procedural
// code or an implicit loop stays interpreted as a whole. Runs of repeated statements
// (eval::FindRepeats) become loops that execute the same statements in the same order.
#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "native/native.hpp"

namespace csmp::native {

namespace {

using eval::Instr;
using eval::Opcode;

/// Instructions per C function: GCC's time and memory grow faster than linearly in the size
/// of one function, so a block of a large model is cut into parts called in sequence, kept
/// out of line (inlined back into one function they cost as much as none). On 9000
/// instructions (GCC 12, -O2): one function 14.7 s and 394 MB, parts of 500 8.1 s, of 100
/// 4.2 s and 144 MB.
constexpr size_t kPart = 100;

/// Copies of a run of statements that make a loop (eval::FindRepeats).
constexpr size_t kMinCopies = 4;

const char* Function(Opcode op) {
  switch (op) {
    case Opcode::kPow:
      return "pow";
    case Opcode::kPowI:
      return "csmp_powi";
    case Opcode::kTrunc:
      return "trunc";
    case Opcode::kSqrt:
      return "sqrt";
    case Opcode::kExp:
      return "exp";
    case Opcode::kLog:
      return "log";
    case Opcode::kLog10:
      return "log10";
    case Opcode::kSin:
      return "sin";
    case Opcode::kCos:
      return "cos";
    case Opcode::kTan:
      return "tan";
    case Opcode::kAtan:
      return "atan";
    case Opcode::kAtan2:
      return "atan2";
    case Opcode::kSinh:
      return "sinh";
    case Opcode::kCosh:
      return "cosh";
    case Opcode::kTanh:
      return "tanh";
    default:
      return nullptr;
  }
}

bool Binary(Opcode op) { return op == Opcode::kPow || op == Opcode::kPowI || op == Opcode::kAtan2; }

/// A slot operand: s[base], or in a loop over repeated statements s[base + stride * k], or
/// there the loop's local copy r<base> of a slot no copy moves onto.
struct Slot {
  int base = 0;
  int stride = 0;
  bool local = false;
};

/// The slots the loop of repeated statements keeps in local variables, increasing.
using Locals = std::vector<int32_t>;

}  // namespace
}  // namespace csmp::native

template <>
struct fmt::formatter<csmp::native::Slot> {
  constexpr auto parse(format_parse_context& ctx) { return ctx.begin(); }
  template <typename Context>
  auto format(const csmp::native::Slot& slot, Context& ctx) const {
    if (slot.local) return fmt::format_to(ctx.out(), FMT_COMPILE("r{}"), slot.base);
    if (slot.stride == 0) return fmt::format_to(ctx.out(), FMT_COMPILE("s[{}]"), slot.base);
    return fmt::format_to(ctx.out(), FMT_COMPILE("s[{} + {} * k]"), slot.base, slot.stride);
  }
};

namespace csmp::native {
namespace {

/// Appends the C statement of `in`, its slots moved by `stride` times the loop's k and
/// those in `locals` read and written as the loop's variables when given; false when the
/// instruction is not covered.
bool Statement(const Instr& in, const Instr* stride, const Locals* locals,
               fmt::memory_buffer& out) {
  if (in.m >= 0) return false;  // a switch of DYNAMIC: its mode is the runtime's
  auto at = [&](int base, int moved) {
    const bool local =
        moved == 0 && locals != nullptr && std::binary_search(locals->begin(), locals->end(), base);
    return Slot{base, moved, local};
  };
  const Slot d = at(in.dst, stride ? stride->dst : 0), a = at(in.a, stride ? stride->a : 0),
             b = at(in.b, stride ? stride->b : 0);
  auto arith = [&](char op) {
    fmt::format_to(fmt::appender(out), FMT_COMPILE("  {} = {} {} {};\n"), d, a, op, b);
  };
  switch (in.op) {
    case Opcode::kMov:
      fmt::format_to(fmt::appender(out), FMT_COMPILE("  {} = {};\n"), d, a);
      return true;
    case Opcode::kAdd:
      arith('+');
      return true;
    case Opcode::kSub:
      arith('-');
      return true;
    case Opcode::kMul:
      arith('*');
      return true;
    case Opcode::kDiv:
      arith('/');
      return true;
    case Opcode::kNeg:
      fmt::format_to(fmt::appender(out), "  {} = -{};\n", d, a);
      return true;
    case Opcode::kEq:
    case Opcode::kNe:
      fmt::format_to(fmt::appender(out), "  {} = {} {} {} ? 1.0 : 0.0;\n", d, a,
                     in.op == Opcode::kEq ? "==" : "!=", b);
      return true;
    case Opcode::kAnd:
    case Opcode::kOr:
      fmt::format_to(fmt::appender(out), "  {} = ({} != 0 {} {} != 0) ? 1.0 : 0.0;\n", d, a,
                     in.op == Opcode::kAnd ? "&&" : "||", b);
      return true;
    case Opcode::kNot:
      fmt::format_to(fmt::appender(out), "  {} = {} == 0 ? 1.0 : 0.0;\n", d, a);
      return true;
    case Opcode::kMax:
    case Opcode::kMin: {
      const char* f = in.op == Opcode::kMax ? "fmax" : "fmin";
      fmt::format_to(fmt::appender(out), "  {{ double m = {};", a);
      for (int i = 1; i < in.b; ++i)
        fmt::format_to(fmt::appender(out), " m = {}(m, {});", f, at(a.base + i, a.stride));
      fmt::format_to(fmt::appender(out), " {} = m; }}\n", d);
      return true;
    }
    case Opcode::kDim:
      fmt::format_to(fmt::appender(out),
                     "  {{ const double x = {}, y = {}; {} = x > y ? x - y : 0.0; }}\n", a, b, d);
      return true;
    case Opcode::kMod:
      fmt::format_to(fmt::appender(out),
                     "  {{ const double x = {}, y = {}; {} = x - trunc(x / y) * y; }}\n", a, b, d);
      return true;
    default:
      break;
  }
  const char* f = Function(in.op);
  if (f == nullptr) return false;  // handed back to the interpreter
  if (Binary(in.op))
    fmt::format_to(fmt::appender(out), "  {} = {}({}, {});\n", d, f, a, b);
  else
    fmt::format_to(fmt::appender(out), "  {} = {}({});\n", d, f, a);
  return true;
}

/// The slots instruction `in` of a loop reads or writes, with their strides.
template <typename Fn>
void ForEachSlot(const Instr& in, const Instr& stride, Fn&& fn) {
  const std::string_view kind = eval::OpcodeOperands(in.op);
  fn(in.dst, stride.dst);
  if (kind == "V") {
    for (int i = 0; i < in.b; ++i) fn(in.a + i, stride.a);
    return;
  }
  fn(in.a, stride.a);
  if (kind == "AB") fn(in.b, stride.b);
}

/// The slots of run `r` (from `pc`) that no copy moves onto: the same slot in every copy (a
/// temporary, a parameter) that no moving operand ever reaches. Kept in locals, the C
/// compiler holds them in registers, which it may not do for s[] itself (a store to
/// s[12 + k] might be a store to s[7] for all it knows).
Locals Fixed(const eval::Block& block, size_t pc, const eval::Repeat& r) {
  Locals fixed;
  std::vector<std::pair<int, int>> moving;  // (first slot, stride)
  for (size_t j = 0; j < r.length; ++j)
    ForEachSlot(block.code[pc + j], r.stride[j], [&](int slot, int stride) {
      if (stride == 0)
        fixed.push_back(slot);
      else
        moving.emplace_back(slot, stride);
    });
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  const auto count = static_cast<long>(r.count);
  auto reached = [&](int slot) {
    for (auto [first, stride] : moving) {
      const long gap = slot - first;
      if (gap % stride == 0 && gap / stride >= 0 && gap / stride < count) return true;
    }
    return false;
  };
  fixed.erase(std::remove_if(fixed.begin(), fixed.end(), reached), fixed.end());
  return fixed;
}

/// Run `r` of repeated statements from `pc` as one C loop: copy k's slots are the first's
/// moved by k strides; the fixed slots are read into locals before it and written back
/// after it (the same values in the slots as the statements written out leave).
void Loop(const eval::Block& block, size_t pc, const eval::Repeat& r, fmt::memory_buffer& out) {
  Locals locals = Fixed(block, pc, r);
  fmt::memory_buffer body;
  bool covered = true;
  for (size_t j = 0; j < r.length && covered; ++j)
    covered = Statement(block.code[pc + j], &r.stride[j], &locals, body);
  if (!covered) {  // the interpreter's step reads and writes s[] itself: no locals then
    locals.clear();
    body.clear();
    for (size_t j = 0; j < r.length; ++j)
      if (!Statement(block.code[pc + j], &r.stride[j], nullptr, body))
        fmt::format_to(fmt::appender(body), "  step(b, {} + {} * k, s, rt);\n", pc + j, r.length);
  }
  std::vector<uint8_t> written(locals.size(), 0);
  for (size_t j = 0; j < r.length; ++j) {
    const auto w = std::lower_bound(locals.begin(), locals.end(), block.code[pc + j].dst);
    if (r.stride[j].dst == 0 && w != locals.end() && *w == block.code[pc + j].dst)
      written[static_cast<size_t>(w - locals.begin())] = 1;
  }
  out.append(std::string_view("  {\n"));
  for (int32_t slot : locals)
    fmt::format_to(fmt::appender(out), "  double r{} = s[{}];\n", slot, slot);
  fmt::format_to(fmt::appender(out), "  for (long k = 0; k < {}; ++k) {{\n", r.count);
  out.append(std::string_view(body.data(), body.size()));
  out.append(std::string_view("  }\n"));
  for (size_t i = 0; i < locals.size(); ++i)
    if (written[i] != 0)
      fmt::format_to(fmt::appender(out), "  s[{}] = r{};\n", locals[i], locals[i]);
  out.append(std::string_view("  }\n"));
}

// The interpreter's PowInt (eval/execute_impl.hpp) for IEEE arithmetic, operation for
// operation: x**n by squaring, 1/x**|n| for a negative n.
constexpr const char* kPrologue = R"(#include <math.h>
#include <stddef.h>
typedef void (*csmp_step)(const void* block, size_t pc, double* s, void* rt);
static double csmp_powi(double x, double n_real) {
  long n = (long)n_real;
  int negative = n < 0;
  unsigned long k = (unsigned long)(negative ? -n : n);
  double result = 1.0;
  while (k) {
    if (k & 1) result = result * x;
    x = x * x;
    k >>= 1;
  }
  return negative ? 1.0 / result : result;
}
)";

/// What the deck wrote that an instruction comes from, for the note that says why a
/// block stays interpreted.
std::string Describe(const Instr& in) {
  switch (in.op) {
    case Opcode::kCallUser:
      return "a FORTRAN function";
    case Opcode::kImplStart:
    case Opcode::kImplTest:
      return "an implicit loop (IMPL)";
    case Opcode::kLoad:
    case Opcode::kStore:
      return "an array element with a computed subscript";
    case Opcode::kDelayPast:
    case Opcode::kDelayRecord:
      return "DELAY";
    case Opcode::kIDiv:
      return "an INTEGER division";
    case Opcode::kLt:
    case Opcode::kLe:
    case Opcode::kGt:
    case Opcode::kGe:
      return "a comparison (a switch of DYNAMIC)";
    case Opcode::kBAnd:
      return "AND";
    case Opcode::kBIor:
      return "IOR";
    case Opcode::kBNand:
      return "NAND";
    case Opcode::kBNor:
      return "NOR";
    case Opcode::kBEor:
      return "EOR";
    case Opcode::kBNot:
      return "NOT";
    case Opcode::kBEquiv:
      return "EQUIV";
    case Opcode::kMax:
      return "AMAX1";
    case Opcode::kMin:
      return "AMIN1";
    default:
      break;
  }
  std::string name = eval::OpcodeName(in.op);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

}  // namespace

std::optional<std::string> GenerateC(const eval::Block& block, std::string& why) {
  if (!block.jump_units.empty()) {
    why = "it has procedural code (a PROCEDURE or NOSORT section)";
    return std::nullopt;
  }
  // Into a memory buffer through fmt::appender: a large model whose statements do not repeat
  // makes megabytes of C on every run (the source is what the cache key hashes).
  fmt::memory_buffer out;
  fmt::format_to(fmt::appender(out), "/* csmp: native code of a block of {} instructions */\n",
                 block.code.size());
  out.append(std::string_view(kPrologue));
  constexpr const char* kParams = "double* s, const void* b, void* rt, csmp_step step";
  const std::vector<eval::Repeat> repeats = eval::FindRepeats(block, kMinCopies);
  auto next_repeat = repeats.begin();
  size_t parts = 0, in_part = kPart;
  for (size_t pc = 0; pc < block.code.size();) {
    const Instr& in = block.code[pc];
    if (in.op == Opcode::kImplStart || in.op == Opcode::kImplTest) {
      auto mark = eval::MarksEndingFrom(block, pc + 1);  // the statement that holds pc
      why = "it uses " + Describe(in);
      if (mark != block.marks.end())
        why += fmt::format(" (in {}, line {})", mark->what, mark->loc.line);
      return std::nullopt;
    }
    const bool repeat = next_repeat != repeats.end() && next_repeat->start == pc;
    if (in_part >= kPart || (repeat && in_part + next_repeat->length > kPart && in_part > 0)) {
      if (parts > 0) out.append(std::string_view("}\n"));
      fmt::format_to(fmt::appender(out),
                     "__attribute__((noinline)) static void csmp_part{}({}) {{\n", parts++,
                     kParams);
      in_part = 0;
    }
    if (repeat) {  // the copies as one loop: copy k's slots are the first's moved by k strides
      const eval::Repeat& r = *next_repeat++;
      Loop(block, pc, r, out);
      in_part += r.length;
      pc += r.length * r.count;
      continue;
    }
    if (!Statement(in, nullptr, nullptr, out))
      fmt::format_to(fmt::appender(out), FMT_COMPILE("  step(b, {}, s, rt);\n"), pc);
    ++in_part;
    ++pc;
  }
  if (parts > 0) out.append(std::string_view("}\n"));
  fmt::format_to(fmt::appender(out), "void csmp_block({}) {{\n", kParams);
  for (size_t i = 0; i < parts; ++i)
    fmt::format_to(fmt::appender(out), "  csmp_part{}(s, b, rt, step);\n", i);
  out.append(std::string_view("}\n"));
  return fmt::to_string(out);
}

}  // namespace csmp::native
