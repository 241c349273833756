// Compiler: sema::Model (sorted resolved equations) -> eval::Program (flat code).
//
// Each expression is emitted bottom-up into the slot array; a statement's
// temporaries are reused by the next statement. Symbols and constants are
// read in place, so `X = Y*Z` is a single instruction writing X's slot.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>

#include "eval/program.hpp"

namespace csmp::eval {

namespace {

using sema::Builtin;
using sema::Expr;
using sema::ExprKind;
using sema::Op;

class Compiler {
 public:
  explicit Compiler(const sema::Model& model) : model_(model) {
    next_slot_ = static_cast<int32_t>(model.symbols.size());
    prog_.time_slot = model.System(sema::SystemVariable::kTime);  // under its RENAME name too
    if (prog_.time_slot < 0) prog_.time_slot = next_slot_++;
    prog_.interval_end_slot = next_slot_++;
    auto targets = [&](const std::vector<sema::Equation>& eqs, std::set<sema::SymbolId>& out) {
      for (const auto& eq : eqs) {
        std::span<const sema::SymbolId> outs = model.Computes(eq);
        out.insert(outs.begin(), outs.end());
      }
    };
    targets(model.initial, initial_targets_);
    targets(model.dynamic, dynamic_targets_);
    // An implicit loop's statements are computed in DYNAMIC too (Model::Computes names only
    // the loop's output): none of them is a run constant.
    for (const sema::ImplicitLoop& loop : model.implicit_loops) {
      dynamic_targets_.insert(loop.output);
      targets(loop.body, dynamic_targets_);
    }
  }

  Program Run();

 private:
  int32_t Constant(double v);
  int32_t Temp() { return temp_base_ + temps_used_++; }
  /// Emits e; writes into `dst` if given (>= 0), else into a fresh temporary
  /// (or returns the symbol/constant slot directly). Returns the result slot.
  int32_t Emit(const Expr& e, int32_t dst);
  int32_t EmitCall(const Expr& e, int32_t dst);
  int32_t EmitUserCall(const Expr& e, int32_t dst);
  void EmitStatement(Block& block, const Expr& value, int32_t target, bool fixed, SourceLoc loc,
                     std::string what);
  void EmitSegment(Block& block, const std::vector<sema::Equation>& eqs);
  void EmitProcedure(Block& block, const sema::ProceduralBlock& pb);
  void EmitProcedureCode(Block& block, const sema::ProceduralBlock& pb);
  void EmitJump(Opcode op, int32_t tested, int target_statement);
  void EmitDo(const sema::ProcStatement& st, size_t index);
  void EmitCallStatement(const sema::ProcStatement& st);
  void EmitStore(const sema::ProcStatement& st);
  bool IsRunConstant(const Expr& e) const;
  /// A name that keeps its value through a run: not a state, not TIME, not computed in DYNAMIC.
  bool IsRunConstantName(sema::SymbolId id) const;
  /// A switch index for an instruction of DYNAMIC (Instr::m), -1 elsewhere.
  int32_t SwitchIndex(Opcode op, SourceLoc loc);
  /// A sorted equation: an ordinary statement, or an implicit loop.
  void EmitEquation(Block& block, const sema::Equation& eq);
  void EmitImplicit(Block& block, const sema::Equation& eq);
  void EmitLoop(Block& block, const sema::Equation& eq);
  /// The input of every DELAY that closes a loop, recorded at the end of DYNAMIC.
  void EmitDelayRecords();

  // --- pure calls computed once (docs/performance.md, "Common pure calls")
  /// The key of a shareable expression (a pure call, or x**y through pow) whose operands
  /// are names, numbers and arithmetic; false for anything else. `reads` gets its names.
  bool ShareKey(const Expr& e, std::string& key, std::vector<sema::SymbolId>* reads) const;
  void CountShared(const Expr& e);
  int32_t EmitShared(const Expr& e, int32_t dst);
  void Forget(std::span<const sema::SymbolId> written);
  void ForgetAll();
  // --- run constants computed once per run (docs/performance.md, "Run constants")
  /// Arithmetic and pure calls, not a bare name or number, whose names are all run constants.
  bool Hoistable(const Expr& e, std::string& key) const;
  int32_t EmitHoisted(const Expr& e, int32_t dst, const std::string& key);

  const sema::Model& model_;
  Program prog_;
  Block* block_ = nullptr;
  int32_t next_slot_ = 0;
  std::map<uint64_t, int32_t> constants_;  // bit pattern -> slot
  std::vector<std::pair<int32_t, double>> constant_values_;
  int32_t temp_base_ = 0;
  int32_t temps_used_ = 0;
  int32_t max_temps_ = 0;
  std::set<sema::SymbolId> initial_targets_, dynamic_targets_;
  std::vector<const Expr*> switch_args_;  // STEP/RAMP arguments met in DYNAMIC
  int32_t rate_state_ = -1;               // the integrator whose rate is being emitted
  struct DelayRecord {
    const Expr* call;
    int32_t memory;
  };
  std::vector<DelayRecord> delay_records_;                // DELAYs read from the past only
  std::vector<std::pair<int32_t, double>> preset_slots_;  // implicit-loop state constants
  std::vector<const Expr*> impulse_args_;  // IMPULS calls of DYNAMIC on run constants
  // The procedural block being emitted: its unit, and the jumps to patch with
  // the pc of their target statement once every statement has its start.
  int32_t unit_ = -1;
  std::vector<std::pair<size_t, int>> patches_;  // instruction, statement index
  std::vector<int32_t> do_counts_;               // per statement: a kDo's trip-count slot
  // Shared pure calls of DYNAMIC: how often each key occurs there, the slot holding the
  // value of those computed so far in this evaluation, and per name the keys reading it.
  bool sharing_ = false;
  std::unordered_map<std::string, int> share_count_;
  std::unordered_map<std::string, int32_t> shared_;
  std::unordered_map<sema::SymbolId, std::vector<std::string>> shared_readers_;
  // Run-constant subexpressions of DYNAMIC: key -> the slot the breakpoints block fills.
  bool hoisting_ = false;
  std::unordered_map<std::string, int32_t> hoisted_;
};

int32_t Compiler::SwitchIndex(Opcode op, SourceLoc loc) {
  if (block_ != &prog_.dynamic) return -1;
  prog_.switches.push_back({op, loc, op == Opcode::kModint ? rate_state_ : -1});
  return static_cast<int32_t>(prog_.switches.size() - 1);
}

int32_t Compiler::Constant(double v) {
  uint64_t bits;
  static_assert(sizeof bits == sizeof v);
  __builtin_memcpy(&bits, &v, sizeof v);
  auto it = constants_.find(bits);
  if (it != constants_.end()) return it->second;
  // Constants get slots below the temporaries; temporaries are placed after
  // all constants once compilation is done (see Run), so offsets are fixed up there.
  int32_t slot = -static_cast<int32_t>(constant_values_.size()) - 2;  // provisional, negative
  constants_.emplace(bits, slot);
  constant_values_.push_back({slot, v});
  return slot;
}

Opcode UnaryOpcode(Builtin b) {
  switch (b) {
    case Builtin::kAbs:
    case Builtin::kIabs:
      return Opcode::kAbs;
    case Builtin::kSqrt:
      return Opcode::kSqrt;
    case Builtin::kExp:
      return Opcode::kExp;
    case Builtin::kAlog:
      return Opcode::kLog;
    case Builtin::kAlog10:
      return Opcode::kLog10;
    case Builtin::kSin:
      return Opcode::kSin;
    case Builtin::kCos:
      return Opcode::kCos;
    case Builtin::kTan:
      return Opcode::kTan;
    case Builtin::kAtan:
      return Opcode::kAtan;
    case Builtin::kSinh:
      return Opcode::kSinh;
    case Builtin::kCosh:
      return Opcode::kCosh;
    case Builtin::kTanh:
      return Opcode::kTanh;
    case Builtin::kIfix:
    case Builtin::kInt:
    case Builtin::kAint:
      return Opcode::kTrunc;
    case Builtin::kNotBlock:
      return Opcode::kBNot;
    case Builtin::kFloat:
      return Opcode::kMov;
    case Builtin::kStep:
      return Opcode::kStep;
    case Builtin::kRamp:
      return Opcode::kRamp;
    default:
      return Opcode::kMov;
  }
}

Opcode BlockOpcode(Builtin b) {
  switch (b) {
    case Builtin::kLimit:
      return Opcode::kLimit;
    case Builtin::kDeadsp:
      return Opcode::kDeadsp;
    case Builtin::kFcnsw:
      return Opcode::kFcnsw;
    case Builtin::kInsw:
      return Opcode::kInsw;
    case Builtin::kSine:
      return Opcode::kSine;
    case Builtin::kQntzr:
      return Opcode::kQntzr;
    case Builtin::kCompar:
      return Opcode::kCompar;
    case Builtin::kAndBlock:
      return Opcode::kBAnd;
    case Builtin::kIor:
      return Opcode::kBIor;
    case Builtin::kNand:
      return Opcode::kBNand;
    case Builtin::kNor:
      return Opcode::kBNor;
    case Builtin::kEor:
      return Opcode::kBEor;
    case Builtin::kEquiv:
      return Opcode::kBEquiv;
    default:
      return Opcode::kMov;
  }
}

Opcode MemoryOpcode(Builtin b) {
  switch (b) {
    case Builtin::kDelay:
      return Opcode::kDelay;
    case Builtin::kZhold:
      return Opcode::kZhold;
    case Builtin::kDeriv:
      return Opcode::kDeriv;
    case Builtin::kGauss:
      return Opcode::kGauss;
    case Builtin::kPulse:
      return Opcode::kPulse;
    case Builtin::kImpuls:
      return Opcode::kImpuls;
    case Builtin::kHstrss:
      return Opcode::kHstrss;
    case Builtin::kRst:
      return Opcode::kRst;
    default:
      return Opcode::kRndgen;
  }
}

bool IsJump(Opcode op) {
  return op == Opcode::kJump || op == Opcode::kJumpIfZero || op == Opcode::kJumpIfNonZero ||
         op == Opcode::kJumpIfNegative || op == Opcode::kJumpIfNotPositive || op == Opcode::kDoStep;
}

bool IsMemoryOpcode(Opcode op) {
  return op == Opcode::kDelay || op == Opcode::kDelayPast || op == Opcode::kDelayRecord ||
         op == Opcode::kZhold || op == Opcode::kDeriv || op == Opcode::kGauss ||
         op == Opcode::kRndgen || op == Opcode::kPulse || op == Opcode::kImpuls ||
         op == Opcode::kHstrss || op == Opcode::kRst;
}

int32_t Compiler::EmitCall(const Expr& e, int32_t dst) {
  switch (e.builtin) {
    case Builtin::kAmax1:
    case Builtin::kAmin1:
    case Builtin::kMax:
    case Builtin::kMin:
    case Builtin::kMax0:
    case Builtin::kMin0: {
      // Variadic: the arguments go to consecutive temporaries.
      int32_t first = temp_base_ + temps_used_;
      temps_used_ += static_cast<int32_t>(e.args.size());
      for (size_t i = 0; i < e.args.size(); ++i) Emit(e.args[i], first + static_cast<int32_t>(i));
      bool is_max =
          e.builtin == Builtin::kAmax1 || e.builtin == Builtin::kMax || e.builtin == Builtin::kMax0;
      if (dst < 0) dst = Temp();
      block_->code.push_back(
          {is_max ? Opcode::kMax : Opcode::kMin, dst, first, static_cast<int32_t>(e.args.size())});
      return dst;
    }
    case Builtin::kAtan2:
    case Builtin::kAmod:
    case Builtin::kMod:
    case Builtin::kDim:
    case Builtin::kIdim:
    case Builtin::kSign: {
      int32_t a = Emit(e.args[0], -1);
      int32_t b = Emit(e.args[1], -1);
      const bool dim = e.builtin == Builtin::kDim || e.builtin == Builtin::kIdim;
      Opcode op = e.builtin == Builtin::kAtan2  ? Opcode::kAtan2
                  : e.builtin == Builtin::kSign ? Opcode::kSign
                  : dim                         ? Opcode::kDim
                                                : Opcode::kMod;
      if (dst < 0) dst = Temp();
      const int32_t m = op == Opcode::kSign ? SwitchIndex(op, e.loc) : -1;
      block_->code.push_back({op, dst, a, b, 0, m});
      return dst;
    }
    case Builtin::kLimit:
    case Builtin::kDeadsp:
    case Builtin::kFcnsw:
    case Builtin::kInsw:
    case Builtin::kSine: {
      // A fixed number of arguments in consecutive temporaries.
      int32_t first = temp_base_ + temps_used_;
      temps_used_ += static_cast<int32_t>(e.args.size());
      for (size_t i = 0; i < e.args.size(); ++i) Emit(e.args[i], first + static_cast<int32_t>(i));
      const bool sine = e.builtin == Builtin::kSine;
      if (sine) switch_args_.push_back(&e.args[0]);
      if (dst < 0) dst = Temp();
      const Opcode op = BlockOpcode(e.builtin);
      // A SINE on a run-constant start is a breakpoint instead (the interval decides it).
      const int32_t m = !sine || !IsRunConstant(e.args[0]) ? SwitchIndex(op, e.loc) : -1;
      block_->code.push_back({op, dst, first, prog_.time_slot, prog_.interval_end_slot, m});
      return dst;
    }
    case Builtin::kQntzr:
    case Builtin::kCompar:
    case Builtin::kAndBlock:
    case Builtin::kIor:
    case Builtin::kNand:
    case Builtin::kNor:
    case Builtin::kEor:
    case Builtin::kEquiv: {
      int32_t a = Emit(e.args[0], -1);
      int32_t b = Emit(e.args[1], -1);
      if (dst < 0) dst = Temp();
      const Opcode op = BlockOpcode(e.builtin);
      block_->code.push_back({op, dst, a, b, 0, SwitchIndex(op, e.loc)});
      return dst;
    }
    case Builtin::kDelay:
    case Builtin::kZhold:
    case Builtin::kDeriv:
    case Builtin::kGauss:
    case Builtin::kRndgen:
    case Builtin::kPulse:
    case Builtin::kImpuls:
    case Builtin::kHstrss:
    case Builtin::kRst: {
      // Consecutive argument temporaries and a memory cell of its own per call.
      int32_t first = temp_base_ + temps_used_;
      temps_used_ += static_cast<int32_t>(e.args.size());
      for (size_t i = 0; i < e.args.size(); ++i) Emit(e.args[i], first + static_cast<int32_t>(i));
      if (dst < 0) dst = Temp();
      const auto memory = static_cast<int32_t>(prog_.memory_count++);
      Opcode op = MemoryOpcode(e.builtin);
      if (e.past_only) {
        op = Opcode::kDelayPast;
        delay_records_.push_back({&e, memory});
      }
      // IMPULS on run constants: its firing times are breakpoints. PULSE: the end of a
      // pulse is a switching function (its time is known once the pulse has started).
      if (e.builtin == Builtin::kImpuls && block_ == &prog_.dynamic && IsRunConstant(e.args[0]) &&
          IsRunConstant(e.args[1]))
        impulse_args_.push_back(&e);
      const int32_t m = e.builtin == Builtin::kPulse ? SwitchIndex(Opcode::kPulse, e.loc) : -1;
      block_->code.push_back({op, dst, first, memory, prog_.time_slot, m});
      return dst;
    }
    case Builtin::kAfgen:
    case Builtin::kNlfgen: {
      int32_t a = Emit(e.args[0], -1);
      if (dst < 0) dst = Temp();
      block_->table_calls.emplace_back(static_cast<int32_t>(block_->code.size()), e.loc);
      block_->code.push_back({e.builtin == Builtin::kAfgen ? Opcode::kAfgen : Opcode::kNlfgen, dst,
                              a, e.table, prog_.time_slot});
      return dst;
    }
    case Builtin::kModint: {
      // The rate of a MODINT state: ic, x1, x2, x3 in consecutive temporaries.
      int32_t first = temp_base_ + temps_used_;
      temps_used_ += static_cast<int32_t>(e.args.size());
      for (size_t i = 0; i < e.args.size(); ++i) Emit(e.args[i], first + static_cast<int32_t>(i));
      if (dst < 0) dst = Temp();
      block_->code.push_back(
          {Opcode::kModint, dst, first, 0, 0, SwitchIndex(Opcode::kModint, e.loc)});
      return dst;
    }
    case Builtin::kStep:
    case Builtin::kRamp:
      switch_args_.push_back(&e.args[0]);
      [[fallthrough]];
    default: {
      int32_t a = Emit(e.args[0], -1);
      if (dst < 0) dst = Temp();
      const Opcode op = UnaryOpcode(e.builtin);
      // STEP and RAMP on a run-constant time are breakpoints instead.
      const bool timed = op == Opcode::kStep || op == Opcode::kRamp;
      const bool lockable = op == Opcode::kAbs || op == Opcode::kBNot || timed;
      const int32_t m =
          lockable && !(timed && IsRunConstant(e.args[0])) ? SwitchIndex(op, e.loc) : -1;
      block_->code.push_back({op, dst, a, prog_.time_slot, prog_.interval_end_slot, m});
      return dst;
    }
  }
}

// --- pure calls computed once
//
// A model often calls the same function on the same arguments in several statements (a
// ship's SIN(PSI) and COS(PSI) in both position rates). Within DYNAMIC such a call is
// computed once per evaluation into a slot of its own and read from there afterwards, as
// long as none of its names has been assigned since: the value is the same double, so
// results do not change. Procedural code, implicit loops and FORTRAN calls (which may
// assign anything, or run more than once) end every sharing.

bool IsPureBuiltin(Builtin b) {
  switch (b) {
    case Builtin::kSqrt:
    case Builtin::kExp:
    case Builtin::kAlog:
    case Builtin::kAlog10:
    case Builtin::kSin:
    case Builtin::kCos:
    case Builtin::kTan:
    case Builtin::kAtan:
    case Builtin::kSinh:
    case Builtin::kCosh:
    case Builtin::kTanh:
    case Builtin::kAtan2:
      return true;
    default:
      return false;
  }
}

/// x**y computed by pow (not the repeated multiplication of a small integer power).
bool IsPowCall(const Expr& e) {
  if (e.kind != ExprKind::kBinary || e.op != Op::kPow) return false;
  const Expr& n = e.args[1];
  return !(n.kind == ExprKind::kNumber && n.number == std::floor(n.number) &&
           std::fabs(n.number) <= 64);
}

bool Shareable(const Expr& e) {
  return (e.kind == ExprKind::kCall && IsPureBuiltin(e.builtin)) || IsPowCall(e);
}

bool Compiler::ShareKey(const Expr& e, std::string& key, std::vector<sema::SymbolId>* reads) const {
  switch (e.kind) {
    case ExprKind::kNumber: {
      uint64_t bits;
      __builtin_memcpy(&bits, &e.number, sizeof bits);
      key += '#';
      key += std::to_string(bits);
      return true;
    }
    case ExprKind::kSymbol:
      key += '$';
      key += std::to_string(e.symbol);
      if (reads) reads->push_back(e.symbol);
      return true;
    case ExprKind::kUnary:
      if (e.op != Op::kNeg) return false;
      key += '-';
      return ShareKey(e.args[0], key, reads);
    case ExprKind::kBinary:
      // Arithmetic only: a comparison is a switch of its own, an INTEGER division can fault.
      if (e.op != Op::kAdd && e.op != Op::kSub && e.op != Op::kMul && e.op != Op::kPow &&
          !(e.op == Op::kDiv && !e.integer))
        return false;
      key += '(';
      key += std::to_string(static_cast<int>(e.op));
      if (!ShareKey(e.args[0], key, reads)) return false;
      key += ',';
      if (!ShareKey(e.args[1], key, reads)) return false;
      key += ')';
      return true;
    case ExprKind::kCall:
      if (!IsPureBuiltin(e.builtin)) return false;
      key += 'f';
      key += std::to_string(static_cast<int>(e.builtin));
      key += '(';
      for (const Expr& a : e.args) {
        if (!ShareKey(a, key, reads)) return false;
        key += ',';
      }
      key += ')';
      return true;
    default:
      return false;
  }
}

void Compiler::CountShared(const Expr& e) {
  if (Shareable(e)) {
    std::string key;
    if (ShareKey(e, key, nullptr)) ++share_count_[key];
  }
  for (const Expr& a : e.args) CountShared(a);
}

int32_t Compiler::EmitShared(const Expr& e, int32_t dst) {
  std::string key;
  std::vector<sema::SymbolId> reads;
  if (!ShareKey(e, key, &reads)) return -1;
  auto count = share_count_.find(key);
  if (count == share_count_.end() || count->second < 2) return -1;
  int32_t slot;
  if (auto it = shared_.find(key); it != shared_.end()) {
    slot = it->second;
  } else {
    slot = next_slot_++;
    if (e.kind == ExprKind::kCall) {
      EmitCall(e, slot);
    } else {
      const int32_t a = Emit(e.args[0], -1);
      const int32_t b = Emit(e.args[1], -1);
      block_->code.push_back({Opcode::kPow, slot, a, b});
    }
    shared_.emplace(key, slot);
    for (sema::SymbolId r : reads) shared_readers_[r].push_back(key);
  }
  if (dst < 0) return slot;
  block_->code.push_back({Opcode::kMov, dst, slot, 0});
  return dst;
}

void Compiler::Forget(std::span<const sema::SymbolId> written) {
  for (sema::SymbolId w : written) {
    auto it = shared_readers_.find(w);
    if (it == shared_readers_.end()) continue;
    for (const std::string& key : it->second) shared_.erase(key);
    shared_readers_.erase(it);
  }
}

void Compiler::ForgetAll() {
  shared_.clear();
  shared_readers_.clear();
}

// --- run constants computed once per run
//
// A subexpression of DYNAMIC whose names are all run constants (data, INITIAL's results:
// Compiler::IsRunConstant) has the same value at every evaluation of a run: `(YR - M)*U*R`
// computes YR - M each time. Such a subexpression (arithmetic and the pure calls only, the
// largest one that qualifies) is computed once per run, into a slot of its own, by the block
// that also computes the switching times (run after INITIAL and after a CONTINUE's new data,
// driver.cpp), and DYNAMIC reads the slot. The operations and their order are the same, so
// the value is the same double. Identical subexpressions share one slot. Not done in a deck
// with FORTRAN subprograms: a FUNCTION or SUBROUTINE may assign a data name through its
// arguments or COMMON while DYNAMIC runs.

bool Compiler::Hoistable(const Expr& e, std::string& key) const {
  std::vector<sema::SymbolId> reads;
  if (!ShareKey(e, key, &reads)) return false;
  return std::all_of(reads.begin(), reads.end(),
                     [&](sema::SymbolId r) { return IsRunConstantName(r); });
}

int32_t Compiler::EmitHoisted(const Expr& e, int32_t dst, const std::string& key) {
  int32_t slot;
  if (auto it = hoisted_.find(key); it != hoisted_.end()) {
    slot = it->second;
  } else {
    slot = next_slot_++;
    // Emitted into the other block in the middle of a DYNAMIC statement: its temporaries
    // and the state of DYNAMIC's emission are put back afterwards.
    Block* const block = block_;
    const int32_t used = temps_used_;
    const bool sharing = std::exchange(sharing_, false);
    hoisting_ = false;
    EmitStatement(prog_.breakpoints, e, slot, false, e.loc, "run constant");
    block_ = block;
    temps_used_ = used;
    sharing_ = sharing;
    hoisting_ = true;
    hoisted_.emplace(key, slot);
  }
  if (dst < 0) return slot;
  block_->code.push_back({Opcode::kMov, dst, slot, 0});
  return dst;
}

int32_t Compiler::EmitUserCall(const Expr& e, int32_t dst) {
  const auto& sizes = model_.subprograms[e.subprogram].array_sizes;
  const auto symbols = static_cast<size_t>(model_.symbols.size());
  UserCall call;
  call.subprogram = e.subprogram;
  for (size_t i = 0; i < e.args.size(); ++i) {
    const Expr& a = e.args[i];
    if (a.kind == ExprKind::kSymbol) {
      // By reference: the name, and for an array dummy the storage after it.
      size_t slot = static_cast<size_t>(a.symbol);
      size_t extent = sizes[i] == 0 ? 1 : std::min(sizes[i], symbols - slot);
      call.args.push_back({a.symbol, extent});
    } else {
      // A constant or an expression goes through a temporary, so that a store
      // through the dummy cannot change the program's constants.
      int32_t t = Temp();
      Emit(a, t);
      call.args.push_back({t, 1});
    }
  }
  block_->calls.push_back(std::move(call));
  if (dst < 0) dst = Temp();
  block_->code.push_back(
      {Opcode::kCallUser, dst, static_cast<int32_t>(block_->calls.size() - 1), 0});
  ForgetAll();  // it may assign its arguments and COMMON
  return dst;
}

Opcode BinaryOpcode(Op op, bool integer) {
  switch (op) {
    case Op::kAdd:
      return Opcode::kAdd;
    case Op::kSub:
      return Opcode::kSub;
    case Op::kMul:
      return Opcode::kMul;
    case Op::kDiv:
      return integer ? Opcode::kIDiv : Opcode::kDiv;
    case Op::kPow:
      return Opcode::kPow;
    case Op::kEq:
      return Opcode::kEq;
    case Op::kNe:
      return Opcode::kNe;
    case Op::kLt:
      return Opcode::kLt;
    case Op::kLe:
      return Opcode::kLe;
    case Op::kGt:
      return Opcode::kGt;
    case Op::kGe:
      return Opcode::kGe;
    case Op::kAnd:
      return Opcode::kAnd;
    case Op::kOr:
      return Opcode::kOr;
    default:
      return Opcode::kAdd;
  }
}

int32_t Compiler::Emit(const Expr& e, int32_t dst) {
  auto place = [&](Opcode op, int32_t a, int32_t b) {
    if (dst < 0) dst = Temp();
    block_->code.push_back({op, dst, a, b});
    return dst;
  };
  if (hoisting_ &&
      (e.kind == ExprKind::kUnary || e.kind == ExprKind::kBinary || e.kind == ExprKind::kCall)) {
    std::string key;
    if (Hoistable(e, key)) return EmitHoisted(e, dst, key);
  }
  if (sharing_ && Shareable(e)) {
    if (int32_t shared = EmitShared(e, dst); shared >= 0) return shared;
  }
  switch (e.kind) {
    case ExprKind::kNumber: {
      int32_t c = Constant(e.number);
      return dst < 0 ? c : place(Opcode::kMov, c, 0);
    }
    case ExprKind::kSymbol:
      return dst < 0 ? e.symbol : place(Opcode::kMov, e.symbol, 0);
    case ExprKind::kUnary: {
      // -1.0 is a constant (the sign of a double flips exactly in either arithmetic).
      if (e.op == Op::kNeg && e.args[0].kind == ExprKind::kNumber) {
        const int32_t c = Constant(-e.args[0].number);
        return dst < 0 ? c : place(Opcode::kMov, c, 0);
      }
      int32_t a = Emit(e.args[0], -1);
      if (e.op == Op::kNot) return place(Opcode::kNot, a, 0);
      return place(Opcode::kNeg, a, 0);
    }
    case ExprKind::kBinary: {
      const Expr& rhs = e.args[1];
      // x**n with a small integer constant n: repeated multiplication, exact and fast.
      if (e.op == Op::kPow && rhs.kind == ExprKind::kNumber &&
          rhs.number == std::floor(rhs.number) && std::fabs(rhs.number) <= 64) {
        int32_t a = Emit(e.args[0], -1);
        return place(Opcode::kPowI, a, Constant(rhs.number));
      }
      int32_t a = Emit(e.args[0], -1);
      int32_t b = Emit(rhs, -1);
      const Opcode op = BinaryOpcode(e.op, e.integer);
      if (op == Opcode::kLt || op == Opcode::kLe || op == Opcode::kGt || op == Opcode::kGe) {
        if (dst < 0) dst = Temp();
        block_->code.push_back({op, dst, a, b, 0, SwitchIndex(op, e.loc)});
        return dst;
      }
      return place(op, a, b);
    }
    case ExprKind::kCall:
      return EmitCall(e, dst);
    case ExprKind::kUserCall:
      return EmitUserCall(e, dst);
    case ExprKind::kElement: {
      int32_t index = Emit(e.args[0], -1);
      if (dst < 0) dst = Temp();
      block_->code.push_back({Opcode::kLoad, dst, e.symbol, index, e.array_size});
      return dst;
    }
  }
  return dst;
}

void Compiler::EmitEquation(Block& block, const sema::Equation& eq) {
  if (eq.implicit >= 0) return EmitImplicit(block, eq);
  EmitStatement(block, eq.value, eq.target, model_.symbols[eq.target].fixed, eq.loc,
                "'" + model_.symbols[eq.target].name + "'");
}

// Y = IMPL(GUESS, ERROR, FOFY): Y from the last solution (the guess in a run's first
// pass), the loop's statements, then the test, which either accepts Y or sets the next
// one and jumps back to the first statement. The state slots follow the temporaries'
// rule of fixed slots: [count, last y, last g, solution, loop index, body pc].
void Compiler::EmitImplicit(Block& block, const sema::Equation& eq) {
  // The loop's statements run again with each new Y: nothing is shared into or out of it.
  const bool sharing = std::exchange(sharing_, false);
  ForgetAll();
  EmitLoop(block, eq);
  ForgetAll();
  sharing_ = sharing;
}

void Compiler::EmitLoop(Block& block, const sema::Equation& eq) {
  const sema::ImplicitLoop& loop = model_.implicit_loops[static_cast<size_t>(eq.implicit)];
  const std::string name = "'" + model_.symbols[loop.output].name + "'";
  const int32_t state = next_slot_;
  next_slot_ += 6;
  const int32_t guess = next_slot_++;
  const int32_t error = next_slot_++;
  EmitStatement(block, loop.guess, guess, false, loop.loc, "first guess of " + name);
  block.code.push_back({Opcode::kImplStart, state, 0, guess, loop.output});
  block.marks.push_back({block.code.size(), loop.output, loop.loc, name});
  const auto body = static_cast<double>(block.code.size());
  for (const sema::Equation& member : loop.body) EmitEquation(block, member);
  EmitStatement(block, loop.error, error, false, loop.loc, "error bound of IMPL " + name);
  block.code.push_back({Opcode::kImplTest, state, loop.fofy, error, loop.output});
  block.marks.push_back({block.code.size(), loop.output, loop.loc, "implicit loop of " + name});
  preset_slots_.push_back({state + 3, std::numeric_limits<double>::quiet_NaN()});
  preset_slots_.push_back({state + 4, static_cast<double>(eq.implicit)});
  preset_slots_.push_back({state + 5, body});
}

void Compiler::EmitDelayRecords() {
  for (const DelayRecord& r : delay_records_) {
    block_ = &prog_.dynamic;
    temps_used_ = 0;
    int32_t first = Temp();
    Temp();
    Emit(r.call->args[1], first);
    Emit(r.call->args[2], first + 1);
    block_->code.push_back({Opcode::kDelayRecord, first, first, r.memory, prog_.time_slot});
    max_temps_ = std::max(max_temps_, temps_used_);
    block_->marks.push_back({block_->code.size(), first + 1, r.call->loc, "input of DELAY"});
  }
}

void Compiler::EmitStatement(Block& block, const Expr& value, int32_t target, bool fixed,
                             SourceLoc loc, std::string what) {
  block_ = &block;
  temps_used_ = 0;
  int32_t result = Emit(value, fixed ? -1 : target);
  if (fixed) {
    block.code.push_back({Opcode::kTrunc, target, result, 0});
  } else if (result != target) {
    block.code.push_back({Opcode::kMov, target, result, 0});
  }
  max_temps_ = std::max(max_temps_, temps_used_);
  block.marks.push_back({block.code.size(), target, loc, std::move(what)});
  Forget(std::span(&target, 1));
}

void Compiler::EmitSegment(Block& block, const std::vector<sema::Equation>& eqs) {
  for (const auto& eq : eqs) {
    if (eq.procedure >= 0) {
      EmitProcedure(block, model_.procedures[static_cast<size_t>(eq.procedure)]);
    } else {
      EmitEquation(block, eq);
    }
  }
}

void Compiler::EmitJump(Opcode op, int32_t tested, int target_statement) {
  patches_.push_back({block_->code.size(), target_statement});
  int32_t flag = block_->jump_units[static_cast<size_t>(unit_)].flag;
  block_->code.push_back({op, flag, tested, 0, unit_});
}

// DO: m1, m2, m3 into consecutive temporaries, the trip count and increment into
// the DO's two slots, the variable set to m1, and no trip at all when the count is 0.
void Compiler::EmitDo(const sema::ProcStatement& st, size_t index) {
  int32_t count = next_slot_;
  next_slot_ += 2;
  do_counts_[index] = count;
  temps_used_ = 0;
  int32_t first = temp_base_ + temps_used_;
  temps_used_ += 3;
  for (int32_t i = 0; i < 3; ++i) Emit(st.args[static_cast<size_t>(i)], first + i);
  block_->code.push_back({Opcode::kTripCount, count, first, 0, 0});
  block_->marks.push_back({block_->code.size(), count, st.loc, "trip count of the DO"});
  block_->code.push_back({Opcode::kTrunc, st.target, first, 0});
  max_temps_ = std::max(max_temps_, temps_used_);
  EmitJump(Opcode::kJumpIfNotPositive, count, st.jumps[0] + 1);
}

// CALL: by reference like a FUNCTION's arguments. The call's value (0, or NaN
// when the subroutine failed) goes into the block's flag, so a failure makes its
// outputs NaN and the run stops there.
void Compiler::EmitCallStatement(const sema::ProcStatement& st) {
  temps_used_ = 0;
  Expr call;
  call.kind = ExprKind::kUserCall;
  call.subprogram = st.subprogram;
  call.args = st.args;
  call.loc = st.loc;
  int32_t result = next_slot_++;
  EmitUserCall(call, result);
  block_->marks.push_back({block_->code.size(), result, st.loc,
                           "CALL " + model_.subprograms[static_cast<size_t>(st.subprogram)].name});
  int32_t flag = block_->jump_units[static_cast<size_t>(unit_)].flag;
  block_->code.push_back({Opcode::kAdd, flag, flag, result});
  max_temps_ = std::max(max_temps_, temps_used_);
}

// A(I) = value: the value (truncated for a FIXED array) into a temporary of its
// own, which a subscript out of bounds makes NaN, then the bounds-checked store.
void Compiler::EmitStore(const sema::ProcStatement& st) {
  temps_used_ = 0;
  const int32_t value = Temp();
  Emit(st.value, value);
  if (model_.symbols[st.target].fixed) block_->code.push_back({Opcode::kTrunc, value, value, 0});
  const int32_t index = Emit(st.index, -1);
  block_->code.push_back({Opcode::kStore, st.target, value, index, st.array_size});
  max_temps_ = std::max(max_temps_, temps_used_);
  std::string array = model_.symbols[st.target].name;
  array = array.substr(0, array.find('('));
  const std::string subscript =
      st.index.kind == ExprKind::kSymbol ? model_.symbols[st.index.symbol].name : "...";
  block_->marks.push_back(
      {block_->code.size(), value, st.loc, "'" + array + "(" + subscript + ")'"});
}

void Compiler::EmitProcedure(Block& block, const sema::ProceduralBlock& pb) {
  // Procedural code may assign a name several times and jump: nothing is shared with it.
  const bool sharing = std::exchange(sharing_, false);
  ForgetAll();
  EmitProcedureCode(block, pb);
  ForgetAll();
  sharing_ = sharing;
}

void Compiler::EmitProcedureCode(Block& block, const sema::ProceduralBlock& pb) {
  using Kind = sema::ProcStatement::Kind;
  block_ = &block;
  unit_ = static_cast<int32_t>(block.jump_units.size());
  int32_t flag = next_slot_++;
  block.jump_units.push_back({flag, 0});
  block.code.push_back({Opcode::kMov, flag, Constant(0.0), 0});
  patches_.clear();
  do_counts_.assign(pb.statements.size(), -1);
  std::vector<size_t> start(pb.statements.size() + 1);
  for (size_t i = 0; i < pb.statements.size(); ++i) {
    const sema::ProcStatement& st = pb.statements[i];
    start[i] = block.code.size();
    block_ = &block;
    temps_used_ = 0;
    switch (st.kind) {
      case Kind::kAssign:
        if (st.array_size > 0) {
          EmitStore(st);
          break;
        }
        EmitStatement(block, st.value, st.target, model_.symbols[st.target].fixed, st.loc,
                      "'" + model_.symbols[st.target].name + "'");
        break;
      case Kind::kContinue:
        break;
      case Kind::kGoTo:
        EmitJump(Opcode::kJump, flag, st.jumps[0]);
        break;
      case Kind::kIfFalse:
        EmitJump(Opcode::kJumpIfZero, Emit(st.value, -1), st.jumps[0]);
        break;
      case Kind::kArithmeticIf: {
        int32_t v = Emit(st.value, -1);
        EmitJump(Opcode::kJumpIfNegative, v, st.jumps[0]);
        EmitJump(Opcode::kJumpIfZero, v, st.jumps[1]);
        EmitJump(Opcode::kJump, flag, st.jumps[2]);
        break;
      }
      case Kind::kComputedGoTo: {
        int32_t k = Temp();
        block.code.push_back({Opcode::kTrunc, k, Emit(st.value, -1), 0});
        for (size_t n = 0; n < st.jumps.size(); ++n) {
          int32_t hit = Temp();
          block.code.push_back({Opcode::kEq, hit, k, Constant(static_cast<double>(n + 1)), 0});
          EmitJump(Opcode::kJumpIfNonZero, hit, st.jumps[n]);
        }
        break;
      }
      case Kind::kDo:
        EmitDo(st, i);
        break;
      case Kind::kDoEnd: {
        const sema::ProcStatement& d = pb.statements[static_cast<size_t>(st.jumps[0])];
        patches_.push_back({block.code.size(), st.jumps[0] + 1});
        block.code.push_back(
            {Opcode::kDoStep, d.target, do_counts_[static_cast<size_t>(st.jumps[0])], 0, unit_});
        break;
      }
      case Kind::kCall:
        EmitCallStatement(st);
        break;
      case Kind::kWriteBegin:
        block.code.push_back({Opcode::kWriteBegin, 0, 0, 0});
        break;
      case Kind::kWriteItem: {
        int32_t v = Emit(st.value, -1);
        block.code.push_back({Opcode::kWriteItem, 0, v, st.value.integer ? 1 : 0});
        break;
      }
      case Kind::kWrite:
        block.code.push_back({Opcode::kWrite, 0, st.format, 0});
        break;
    }
    max_temps_ = std::max(max_temps_, temps_used_);
  }
  size_t end = block.code.size();
  start.back() = end;
  for (auto [instr, statement] : patches_)
    block.code[instr].b = static_cast<int32_t>(start[static_cast<size_t>(statement)]);
  block.jump_units[static_cast<size_t>(unit_)].escape = end;
  std::string what = pb.procedure ? "PROCEDURE " + pb.name : "the NOSORT section";
  StatementMark runaway{end, flag, pb.loc,
                        what + " stopped: more than " + std::to_string(kJumpLimit) +
                            " jumps back in one pass (a loop that never ends?)",
                        true};
  block.marks.push_back(std::move(runaway));
  // Its outputs become NaN after a runaway or a failed CALL (flag + 0 otherwise).
  for (sema::SymbolId out : pb.outputs) block.code.push_back({Opcode::kAdd, out, out, flag});
}

bool Compiler::IsRunConstantName(sema::SymbolId id) const {
  return model_.symbols[id].kind != sema::SymbolKind::kState && id != prog_.time_slot &&
         !dynamic_targets_.count(id);
}

bool Compiler::IsRunConstant(const Expr& e) const {
  if (e.kind == ExprKind::kElement) return false;  // any element of the array may be computed
  if (e.kind == ExprKind::kSymbol) return IsRunConstantName(e.symbol);
  if (e.kind == ExprKind::kCall &&
      (e.builtin == Builtin::kStep || e.builtin == Builtin::kRamp || e.builtin == Builtin::kSine ||
       e.builtin == Builtin::kDelay || e.builtin == Builtin::kZhold ||
       e.builtin == Builtin::kDeriv || e.builtin == Builtin::kGauss ||
       e.builtin == Builtin::kRndgen || e.builtin == Builtin::kPulse ||
       e.builtin == Builtin::kImpuls || e.builtin == Builtin::kHstrss ||
       e.builtin == Builtin::kRst || e.builtin == Builtin::kModint))
    return false;
  for (const Expr& a : e.args)
    if (!IsRunConstant(a)) return false;
  return true;
}

Program Compiler::Run() {
  // Temporaries are numbered from a provisional base and rebased at the end.
  temp_base_ = 1 << 28;
  auto quoted = [&](sema::SymbolId s) { return "'" + model_.symbols[s].name + "'"; };
  EmitSegment(prog_.initial, model_.initial);
  for (const auto& in : model_.integrators) {
    EmitStatement(prog_.ics, in.ic, in.state, false, in.loc,
                  "initial condition of " + quoted(in.state));
    prog_.state_slots.push_back(in.state);
  }
  for (const auto& eq : model_.dynamic)
    if (eq.procedure < 0 && eq.implicit < 0) CountShared(eq.value);
  for (const auto& in : model_.integrators) CountShared(in.rate);
  sharing_ = true;
  hoisting_ = model_.subprograms.empty();
  EmitSegment(prog_.dynamic, model_.dynamic);
  for (const auto& in : model_.integrators) {
    // A rate that is a name is read from the name's own slot when DYNAMIC has run: a
    // copy into a slot of its own would be the same double (nothing after the rates
    // assigns a name), and on a chain of masses the copies were a fifth of DYNAMIC.
    if (in.rate.kind == ExprKind::kSymbol) {
      prog_.rate_slots.push_back(in.rate.symbol);
      continue;
    }
    int32_t rate = next_slot_++;
    rate_state_ = static_cast<int32_t>(prog_.rate_slots.size());
    prog_.rate_slots.push_back(rate);
    EmitStatement(prog_.dynamic, in.rate, rate, false, in.loc, "rate of " + quoted(in.state));
  }
  rate_state_ = -1;
  EmitDelayRecords();
  sharing_ = false;
  hoisting_ = false;
  ForgetAll();
  // Switching times that are run constants become breakpoints, computed once per run.
  std::vector<const Expr*> args = switch_args_;
  for (const Expr* arg : args) {
    if (!IsRunConstant(*arg)) {
      prog_.moving_switches.push_back(arg->loc);
      continue;
    }
    int32_t slot = next_slot_++;
    EmitStatement(prog_.breakpoints, *arg, slot, false, arg->loc, "switching time");
    prog_.breakpoint_slots.push_back({slot, arg->loc});
  }
  for (const Expr* call : impulse_args_) {
    int32_t first = next_slot_++;
    int32_t period = next_slot_++;
    EmitStatement(prog_.breakpoints, call->args[0], first, false, call->loc, "impulse time");
    EmitStatement(prog_.breakpoints, call->args[1], period, false, call->loc, "impulse period");
    prog_.impulse_trains.push_back({first, period, call->loc});
  }
  EmitSegment(prog_.terminal, model_.terminal);

  for (const auto& f : model_.finish) {
    Expr g;
    g.kind = ExprKind::kBinary;
    g.op = Op::kSub;
    g.loc = f.loc;
    Expr x;
    x.kind = ExprKind::kSymbol;
    x.symbol = f.variable;
    g.args = {x, f.value};
    int32_t slot = next_slot_++;
    EmitStatement(prog_.finish, g, slot, false, f.loc, "FINISH " + f.text);
    prog_.finish_slots.push_back(slot);
  }

  // Final layout: [symbols | time | interval end | rates, switch times | constants | temporaries].
  int32_t const_base = next_slot_;
  int32_t temp_base = const_base + static_cast<int32_t>(constant_values_.size());
  auto fix = [&](int32_t& s) {
    if (s <= -2)
      s = const_base + (-s - 2);
    else if (s >= (1 << 28))
      s = temp_base + (s - (1 << 28));
  };
  for (Block* b : {&prog_.initial, &prog_.ics, &prog_.breakpoints, &prog_.dynamic, &prog_.terminal,
                   &prog_.finish}) {
    for (UserCall& call : b->calls)
      for (auto& arg : call.args) fix(arg.first);
    for (Instr& in : b->code) {
      fix(in.dst);
      if (in.op == Opcode::kCallUser) continue;  // a is an index, not a slot
      if (IsJump(in.op)) {                       // b is a pc, c a jump unit
        fix(in.a);
        continue;
      }
      fix(in.a);
      if (in.op != Opcode::kMax && in.op != Opcode::kMin && in.op != Opcode::kAfgen &&
          in.op != Opcode::kNlfgen && !IsMemoryOpcode(in.op))
        fix(in.b);
      fix(in.c);
    }
    for (StatementMark& m : b->marks) fix(m.slot);
    for (JumpUnit& u : b->jump_units) fix(u.flag);
  }
  prog_.slot_count = static_cast<size_t>(temp_base + max_temps_);
  prog_.initial_slots.assign(prog_.slot_count, 0.0);
  for (auto [slot, v] : constant_values_) prog_.initial_slots[const_base + (-slot - 2)] = v;
  prog_.initial_slots[prog_.interval_end_slot] = std::numeric_limits<double>::infinity();
  for (auto [slot, v] : preset_slots_) prog_.initial_slots[static_cast<size_t>(slot)] = v;
  for (Block* b : {&prog_.initial, &prog_.ics, &prog_.breakpoints, &prog_.dynamic, &prog_.terminal,
                   &prog_.finish})
    Fuse(*b);
  return std::move(prog_);
}

}  // namespace

Program Compile(const sema::Model& model) { return Compiler(model).Run(); }

void BindExternal(Program& program, ExternalCaller* caller) {
  for (Block* b :
       {&program.initial, &program.ics, &program.breakpoints, &program.dynamic, &program.terminal})
    for (UserCall& call : b->calls) call.caller = caller;
}

}  // namespace csmp::eval
