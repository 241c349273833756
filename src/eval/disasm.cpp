// Program listing for --dump-program: one line per instruction, slots named.
#include <fmt/format.h>

#include "eval/program.hpp"

namespace csmp::eval {

namespace {

std::string SlotName(int32_t slot, const Program& p, const sema::Model& m) {
  if (slot >= 0 && static_cast<size_t>(slot) < m.symbols.size()) return m.symbols[slot].name;
  if (slot == p.time_slot) return "TIME";
  if (slot == p.interval_end_slot) return "<interval end>";
  for (size_t i = 0; i < p.rate_slots.size(); ++i)
    if (p.rate_slots[i] == slot) return fmt::format("<rate {}>", m.symbols[p.state_slots[i]].name);
  if (slot >= 0 && static_cast<size_t>(slot) < p.initial_slots.size() && p.initial_slots[slot] != 0)
    return fmt::format("{}", p.initial_slots[slot]);
  return fmt::format("s{}", slot);
}

void ListBlock(const char* title, const Block& b, const Program& p, const sema::Model& m,
               std::string& out) {
  out += fmt::format("{}: {} instructions\n", title, b.code.size());
  size_t mark = 0;
  for (size_t pc = 0; pc < b.code.size(); ++pc) {
    const Instr& in = b.code[pc];
    std::string args;
    if (in.op == Opcode::kCallUser) {
      const UserCall& call = b.calls[static_cast<size_t>(in.a)];
      args = m.subprograms[call.subprogram].name + "(";
      for (size_t i = 0; i < call.args.size(); ++i)
        args += (i ? ", " : "") + SlotName(call.args[i].first, p, m) +
                (call.args[i].second > 1 ? fmt::format("[{}]", call.args[i].second) : "");
      args += ")";
    } else if (in.op == Opcode::kJump || in.op == Opcode::kJumpIfZero ||
               in.op == Opcode::kJumpIfNonZero || in.op == Opcode::kJumpIfNegative ||
               in.op == Opcode::kJumpIfNotPositive || in.op == Opcode::kDoStep) {
      args = fmt::format("{}, to {}", SlotName(in.a, p, m), in.b);
    } else if (in.op == Opcode::kMax || in.op == Opcode::kMin) {
      for (int32_t i = 0; i < in.b; ++i) args += (i ? ", " : "") + SlotName(in.a + i, p, m);
    } else if (in.op == Opcode::kDelay || in.op == Opcode::kZhold || in.op == Opcode::kDeriv ||
               in.op == Opcode::kGauss || in.op == Opcode::kRndgen || in.op == Opcode::kPulse ||
               in.op == Opcode::kImpuls || in.op == Opcode::kHstrss || in.op == Opcode::kRst ||
               in.op == Opcode::kDelayPast || in.op == Opcode::kDelayRecord) {
      args = fmt::format("{}..., memory {}", SlotName(in.a, p, m), in.b);
    } else if (in.op == Opcode::kWriteBegin || in.op == Opcode::kWrite) {
      args = in.op == Opcode::kWrite ? fmt::format("FORMAT {}", in.a) : "";
    } else if (in.op == Opcode::kWriteItem) {
      args = SlotName(in.a, p, m) + (in.b ? " (INTEGER)" : "");
    } else if (in.op == Opcode::kAfgen || in.op == Opcode::kNlfgen) {
      args = m.tables.at(static_cast<size_t>(in.b)) + ", " + SlotName(in.a, p, m);
    } else {
      args = SlotName(in.a, p, m) + ", " + SlotName(in.b, p, m);
    }
    out += fmt::format("  {:4}  {:<6} {} <- {}\n", pc, OpcodeName(in.op), SlotName(in.dst, p, m),
                       args);
    while (mark < b.marks.size() && b.marks[mark].end == pc + 1) {
      out += fmt::format("        ; {} (line {})\n", b.marks[mark].what, b.marks[mark].loc.line);
      ++mark;
    }
  }
}

}  // namespace

std::string Disassemble(const Program& p, const sema::Model& m) {
  std::string out = fmt::format("slots: {}\n", p.slot_count);
  ListBlock("INITIAL", p.initial, p, m, out);
  ListBlock("INITIAL CONDITIONS", p.ics, p, m, out);
  ListBlock("RUN CONSTANTS AND SWITCHING TIMES", p.breakpoints, p, m, out);
  ListBlock("DYNAMIC", p.dynamic, p, m, out);
  ListBlock("TERMINAL", p.terminal, p, m, out);
  return out;
}

}  // namespace csmp::eval
