// Takes: a compiled Program.
// Gives: AnalyseRates, the structural dependence of DYNAMIC's rates on the states (the
// sparsity pattern of METHOD STIFF's exact Jacobian), with the states whose influence
// passes a block that is not differentiated (docs/methods.md, "Jacobian").
//
// A forward data-flow pass over DYNAMIC: per slot, the set of states its value may depend
// on. Straight-line code overwrites a slot's set (temporaries are reused by the next
// statement, so a union would spread every state over the whole model); inside a region
// that may run more than once or skip code (a procedural block's jumps, an implicit loop)
// writes add to the set and the region is repeated until nothing changes, which covers
// every path through it.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "eval/program.hpp"

namespace csmp::eval {

namespace {

using Set = std::vector<int32_t>;  // state indices, increasing

/// What an instruction does to the data flow.
enum class Flow : uint8_t {
  kNone,      ///< writes no slot that matters (jumps, WRITE, DELAY's input record)
  kSmooth,    ///< its writes depend on its reads, and are differentiated
  kConstant,  ///< its value is piecewise constant: derivative 0, depends on no state
  kOpaque,    ///< depends on its reads, but its derivative is not formed
  kExternal,  ///< a FORTRAN FUNCTION: nothing is known
};

struct Effect {
  Flow flow = Flow::kNone;
  std::vector<int32_t> reads;
  std::vector<int32_t> writes;
  bool accumulate = false;  ///< the writes add to a slot's set (an element of an array)
};

void Range(std::vector<int32_t>& v, int32_t first, int32_t count) {
  for (int32_t i = 0; i < count; ++i) v.push_back(first + i);
}

/// The slots whose derivative the instruction's derivative is formed from (a switch's
/// selecting argument is not among them: the branch taken has derivative 0 in it).
Effect EffectOf(const Instr& in) {
  Effect e;
  e.writes = {in.dst};
  switch (in.op) {
    case Opcode::kMov:
    case Opcode::kNeg:
    case Opcode::kAbs:
    case Opcode::kSqrt:
    case Opcode::kExp:
    case Opcode::kLog:
    case Opcode::kLog10:
    case Opcode::kSin:
    case Opcode::kCos:
    case Opcode::kTan:
    case Opcode::kAtan:
    case Opcode::kSinh:
    case Opcode::kCosh:
    case Opcode::kTanh:
    case Opcode::kPowI:  // the integer exponent has derivative 0
    case Opcode::kSign:  // |a|, signed by b
    case Opcode::kRamp:  // TIME - p
    case Opcode::kAfgen:
    case Opcode::kNlfgen:
      e.flow = Flow::kSmooth;
      e.reads = {in.a};
      return e;
    case Opcode::kAdd:
    case Opcode::kSub:
    case Opcode::kMul:
    case Opcode::kDiv:
    case Opcode::kPow:
    case Opcode::kAtan2:
    case Opcode::kQntzr:  // k*p (k piecewise constant in x), or x itself for p = 0
    case Opcode::kDim:
    case Opcode::kMod:
      e.flow = Flow::kSmooth;
      e.reads = {in.a, in.b};
      return e;
    case Opcode::kMax:
    case Opcode::kMin:
      e.flow = Flow::kSmooth;
      Range(e.reads, in.a, in.b);
      return e;
    case Opcode::kLimit:
    case Opcode::kDeadsp:
    case Opcode::kSine:  // p1 (in TIME - p1), p2, p3
      e.flow = Flow::kSmooth;
      Range(e.reads, in.a, 3);
      return e;
    case Opcode::kFcnsw:
      e.flow = Flow::kSmooth;
      Range(e.reads, in.a + 1, 3);
      return e;
    case Opcode::kInsw:
      e.flow = Flow::kSmooth;
      Range(e.reads, in.a + 1, 2);
      return e;
    case Opcode::kModint:  // the rate X3 or 0
      e.flow = Flow::kSmooth;
      e.reads = {in.a + 3};
      return e;
    case Opcode::kLoad:
      e.flow = Flow::kSmooth;
      Range(e.reads, in.a, in.c);
      return e;
    case Opcode::kStore:
      e.flow = Flow::kSmooth;
      e.reads = {in.a};
      e.writes.clear();
      Range(e.writes, in.dst, in.c);
      e.accumulate = true;  // one element of the array changes
      return e;
    case Opcode::kDoStep:  // the DO variable moves by its increment
      e.flow = Flow::kSmooth;
      e.reads = {in.dst, in.a + 1};
      return e;
    case Opcode::kTripCount:
      e.flow = Flow::kConstant;
      e.writes = {in.dst, in.dst + 1};
      return e;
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
    case Opcode::kPulse:   // 0 or 1
    case Opcode::kImpuls:  // 0 or 1
    case Opcode::kRst:     // 0 or 1
      e.flow = Flow::kConstant;
      return e;
    case Opcode::kDelay:   // (n, p, x)
    case Opcode::kGauss:   // (seed, mean, sigma)
    case Opcode::kHstrss:  // (ic, p1, p2, x)
      e.flow = Flow::kOpaque;
      Range(e.reads, in.a, in.op == Opcode::kHstrss ? 4 : 3);
      return e;
    case Opcode::kZhold:  // (x1, x2)
    case Opcode::kDeriv:  // (ic, x)
      e.flow = Flow::kOpaque;
      Range(e.reads, in.a, 2);
      return e;
    case Opcode::kRndgen:
      e.flow = Flow::kOpaque;
      e.reads = {in.a};
      return e;
    case Opcode::kDelayPast:  // the accepted history at TIME - p: p only
      e.flow = Flow::kOpaque;
      e.reads = {in.a + 1};
      return e;
    case Opcode::kImplStart:  // Y from the last solution or the guess
      e.flow = Flow::kOpaque;
      e.reads = {in.b, in.dst + 3};
      e.writes = {in.c, in.dst};
      return e;
    case Opcode::kImplTest:  // the next Y from FOFY, Y and the loop's state
      e.flow = Flow::kOpaque;
      e.reads = {in.a, in.b, in.c};
      Range(e.reads, in.dst, 4);
      e.writes = {in.c};
      Range(e.writes, in.dst, 4);
      return e;
    case Opcode::kCallUser:
      e.flow = Flow::kExternal;
      return e;
    case Opcode::kDelayRecord:
    case Opcode::kJump:
    case Opcode::kJumpIfZero:
    case Opcode::kJumpIfNonZero:
    case Opcode::kJumpIfNegative:
    case Opcode::kJumpIfNotPositive:
    case Opcode::kWriteBegin:
    case Opcode::kWriteItem:
    case Opcode::kWrite:
      e.writes.clear();
      return e;
  }
  return e;
}

bool Unite(Set& into, const Set& from) {
  if (from.empty()) return false;
  Set merged;
  merged.reserve(into.size() + from.size());
  std::set_union(into.begin(), into.end(), from.begin(), from.end(), std::back_inserter(merged));
  if (merged.size() == into.size()) return false;
  into.swap(merged);
  return true;
}

struct FlowState {
  std::vector<Set> deps;    ///< per slot: the states it may depend on
  std::vector<Set> opaque;  ///< per slot: those whose influence passed an opaque block
  size_t slots = 0;
  bool InRange(int32_t s) const { return s >= 0 && static_cast<size_t>(s) < slots; }
};

/// Applies one instruction; `accumulate` (inside a region) adds instead of replacing.
/// Returns whether a set grew (for the region's fixed point).
bool Apply(const Effect& e, FlowState& st, bool accumulate) {
  Set deps, opaque;
  if (e.flow == Flow::kSmooth || e.flow == Flow::kOpaque) {
    for (int32_t r : e.reads) {
      if (!st.InRange(r)) continue;
      Unite(deps, st.deps[static_cast<size_t>(r)]);
      Unite(opaque, st.opaque[static_cast<size_t>(r)]);
    }
    if (e.flow == Flow::kOpaque) Unite(opaque, deps);
  }
  bool grew = false;
  for (int32_t w : e.writes) {
    if (!st.InRange(w)) continue;
    const auto i = static_cast<size_t>(w);
    if (accumulate || e.accumulate) {
      grew = Unite(st.deps[i], deps) || grew;
      grew = Unite(st.opaque[i], opaque) || grew;
    } else {
      st.deps[i] = deps;
      st.opaque[i] = opaque;
    }
  }
  return grew;
}

/// The regions of the block that may run more than once or be skipped: [first, last].
std::vector<std::pair<size_t, size_t>> Regions(const Block& block, const Program& p) {
  std::vector<std::pair<size_t, size_t>> r;
  for (size_t pc = 0; pc < block.code.size(); ++pc) {
    const Instr& in = block.code[pc];
    switch (in.op) {
      case Opcode::kJump:
      case Opcode::kJumpIfZero:
      case Opcode::kJumpIfNonZero:
      case Opcode::kJumpIfNegative:
      case Opcode::kJumpIfNotPositive:
      case Opcode::kDoStep: {
        const auto target = static_cast<size_t>(in.b);
        size_t last = std::max(pc, target);
        // A runaway loop leaves at its unit's end.
        if (in.c >= 0 && static_cast<size_t>(in.c) < block.jump_units.size())
          last = std::max(last, block.jump_units[static_cast<size_t>(in.c)].escape);
        r.emplace_back(std::min(pc, target), last);
        break;
      }
      case Opcode::kImplTest: {
        const double body = p.initial_slots.at(static_cast<size_t>(in.dst) + 5);
        r.emplace_back(std::min(pc, static_cast<size_t>(body)), pc);
        break;
      }
      default:
        break;
    }
  }
  std::sort(r.begin(), r.end());
  std::vector<std::pair<size_t, size_t>> merged;
  for (auto [a, b] : r) {
    if (!merged.empty() && a <= merged.back().second + 1)
      merged.back().second = std::max(merged.back().second, b);
    else
      merged.emplace_back(a, b);
  }
  return merged;
}

}  // namespace

RateDependence AnalyseRates(const Program& p) {
  RateDependence out;
  const Block& block = p.dynamic;
  const size_t n = p.state_slots.size();
  out.states.assign(p.rate_slots.size(), {});
  out.opaque.assign(n, 0);
  for (const Instr& in : block.code) {
    if (in.op == Opcode::kCallUser) {
      out.unavailable =
          "a FORTRAN FUNCTION in DYNAMIC (it may keep values in COMMON from call to call)";
      return out;
    }
  }
  FlowState st;
  st.slots = p.slot_count;
  st.deps.assign(p.slot_count, {});
  st.opaque.assign(p.slot_count, {});
  for (size_t j = 0; j < n; ++j) st.deps[static_cast<size_t>(p.state_slots[j])] = {int32_t(j)};
  std::vector<Effect> effects;
  effects.reserve(block.code.size());
  for (const Instr& in : block.code) effects.push_back(EffectOf(in));
  const auto regions = Regions(block, p);
  size_t next_region = 0;
  for (size_t pc = 0; pc < block.code.size();) {
    if (next_region < regions.size() && regions[next_region].first == pc) {
      const auto [first, last] = regions[next_region++];
      const size_t end = std::min(last + 1, block.code.size());
      bool grew = true;
      while (grew) {
        grew = false;
        for (size_t i = first; i < end; ++i) grew = Apply(effects[i], st, true) || grew;
      }
      pc = end;
      continue;
    }
    Apply(effects[pc], st, false);
    ++pc;
  }
  for (size_t i = 0; i < p.rate_slots.size(); ++i) {
    const auto r = static_cast<size_t>(p.rate_slots[i]);
    out.states[i] = st.deps[r];
    for (int32_t j : st.opaque[r]) out.opaque[static_cast<size_t>(j)] = 1;
  }
  return out;
}

}  // namespace csmp::eval
