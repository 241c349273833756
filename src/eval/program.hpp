// The compiled evaluation program: what the driver executes while integrating.
//
// A model becomes flat three-address code over one array of double slots:
// symbols first (slot == SymbolId), then two hidden time slots, then constants,
// then per-statement temporaries. Executing a block is a loop over a vector of
// instructions with a switch: no name look-ups, no allocation, no virtual calls.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "base/source.hpp"
#include "sema/model.hpp"

namespace csmp::eval {

enum class Opcode : uint8_t {
#define CSMP_OP(name, operands) k##name,
#include "eval/ops.def"
};
const char* OpcodeName(Opcode op);
/// What the opcode's a and b are (eval/ops.def): "A" a slot, "AB" two slots, "V" b slots
/// from a (b a count), and the other letters that file lists.
const char* OpcodeOperands(Opcode op);

struct Instr {
  Opcode op;
  int32_t dst;
  int32_t a;
  int32_t b = 0;
  int32_t c = 0;  ///< third operand (STEP: the interval-end slot)
  /// A switch of DYNAMIC (Program::switches index): under an adaptive method its mode is
  /// frozen between switching events (Runtime::switch_policy); -1: evaluated as it stands.
  int32_t m = -1;
};

/// An instruction of a block's fused stream (eval/fused.def): one dispatch for what is
/// one or two instructions of `Block::code`.
enum class FusedOp : uint8_t {
#define CSMP_FUSED(name) k##name,
#include "eval/fused.def"
};

struct FusedInstr {
  FusedOp op = FusedOp::kEnd;
  int32_t d = 0, a = 0, b = 0;   ///< the first instruction's slots (Run: a is its pc in `code`)
  int32_t d2 = 0, c = 0, e = 0;  ///< a pair's second instruction: s[d2] = s[c] OP s[e]
};

/// Where a statement's code ends inside a block, for locating a bad value.
struct StatementMark {
  size_t end;    ///< one past its last instruction
  int32_t slot;  ///< the slot it writes
  SourceLoc loc;
  std::string what;  ///< "'X'" or "rate of 'Y'"
  /// The runaway flag of a procedural block: NaN when its jumps went on past
  /// kJumpLimit; `what` then says so in full.
  bool runaway = false;
};

/// Jumps back that one execution of a block may take before the procedural
/// block running them is stopped (a GO TO loop that never ends).
constexpr long kJumpLimit = 1000000;

/// A procedural block's jumps: where a runaway loop leaves it, and the flag
/// (0, or NaN after a runaway) that the block's outputs are given.
struct JumpUnit {
  int32_t flag = 0;
  size_t escape = 0;  ///< pc just past the block's statements
};

class ExternalCaller;

/// A call of a user FORTRAN FUNCTION: by-reference arguments into the slots.
struct UserCall {
  int32_t subprogram = -1;  ///< index into sema::Model::subprograms
  /// Per argument: the first slot and how many slots from there the callee may
  /// use (storage association: a name passed to an array dummy brings the
  /// names that follow it).
  std::vector<std::pair<int32_t, size_t>> args;
  ExternalCaller* caller = nullptr;  ///< set by BindExternal before running
};

/// Runs user subprograms for the program (the driver implements it on the
/// FORTRAN library). Returns the FUNCTION's value; NaN when the call failed
/// (the implementation keeps the error to report).
class ExternalCaller {
 public:
  virtual ~ExternalCaller() = default;
  virtual double Call(const UserCall& call, double* slots) = 0;
};

/// Takes the WRITE statements of the model's procedural code (the driver: lines of
/// the listing). Called only while Runtime::writing is set.
class WriteSink {
 public:
  virtual ~WriteSink() = default;
  /// WRITE(6, n): `values` under sema::Model::formats[format].
  virtual void Write(int32_t format, std::span<const fortran::IoValue> values) = 0;
};

/// Runs the instruction at `pc` of `block` (a `const Block*`) as the interpreter does, with
/// `rt` (a `Runtime*`, or null): what native code calls for what it does not compute itself.
using NativeStepFn = void (*)(const void* block, size_t pc, double* slots, void* rt);
/// A block compiled to machine code (native/native.hpp): the same writes to the slots.
using NativeFn = void (*)(double* slots, const void* block, void* rt, NativeStepFn step);

struct Block {
  std::vector<Instr> code;
  /// When set, Execute runs this instead of `code` (IEEE arithmetic only; everything else,
  /// locating a bad value and the tangents, still interprets `code`).
  NativeFn native = nullptr;
  /// When not empty, Execute runs this instead of `code` under IEEE arithmetic: the same
  /// operations in the same order, consecutive arithmetic instructions paired, leaving the
  /// slots as `code` leaves them (Fuse; Compile makes it for every block it can). Everything
  /// else (S/360 arithmetic, locating a bad value, the tangents, the disassembly) reads `code`.
  std::vector<FusedInstr> fused;
  std::vector<StatementMark> marks;
  std::vector<UserCall> calls;       ///< operands of kCallUser
  std::vector<JumpUnit> jump_units;  ///< procedural blocks; empty: straight-line code
  /// The AFGEN/NLFGEN calls: the pc of each and where the deck calls it (a clamp's warning).
  std::vector<std::pair<int32_t, SourceLoc>> table_calls;
};

/// The statements of `block` whose code ends at instruction offset `end` or later, in order:
/// the first holds instruction end - 1 (marks are sorted by their end).
inline std::vector<StatementMark>::const_iterator MarksEndingFrom(const Block& block, size_t end) {
  return std::lower_bound(block.marks.begin(), block.marks.end(), end,
                          [](const StatementMark& m, size_t v) { return m.end < v; });
}

/// A switch of DYNAMIC whose mode the adaptive methods lock between switching events:
/// INSW, FCNSW, LIMIT, COMPAR, DEADSP, QNTZR, the logic blocks, ABS, SIGN, the relational
/// operators, STEP/RAMP/SINE on a state-dependent time, and MODINT (docs/methods.md §5).
/// Switch m owns the switching functions 2m and 2m + 1 (Runtime::switch_g).
struct Switch {
  Opcode op;
  SourceLoc loc;
  int32_t state = -1;  ///< MODINT: index into Program::state_slots of its output
};

/// A STEP or RAMP switching time: its value is known once INITIAL has run.
struct Breakpoint {
  int32_t slot;  ///< slot holding the time after `Program::breakpoints` has run
  SourceLoc loc;
};

struct Program {
  size_t slot_count = 0;
  std::vector<double> initial_slots;  ///< constants filled in, everything else zero
  int32_t time_slot = -1;             ///< TIME
  int32_t interval_end_slot = -1;     ///< end of the integration interval (hidden)
  Block initial;                      ///< INITIAL segment, sorted
  Block ics;                          ///< integrator initial conditions -> state slots
  /// Once per run, after INITIAL and after a CONTINUE's new data: the run-constant
  /// subexpressions of DYNAMIC, and the STEP/RAMP/IMPULS times whose arguments are run constants.
  Block breakpoints;
  Block dynamic;   ///< DYNAMIC, sorted, then every integrator's rate -> rate slots
  Block terminal;  ///< TERMINAL, deck order
  /// g_i = X - value of every FINISH condition (sema::Model::finish order) -> finish_slots;
  /// run after DYNAMIC at the same point.
  Block finish;
  std::vector<int32_t> finish_slots;
  std::vector<int32_t> state_slots;  ///< one per integrator, model order
  std::vector<int32_t> rate_slots;
  size_t memory_count = 0;  ///< memory-block calls: the size of Runtime::memory
  std::vector<Breakpoint> breakpoint_slots;
  /// STEP/RAMP calls whose time depends on the state: not breakpoints; the driver warns.
  std::vector<SourceLoc> moving_switches;
  std::vector<Switch> switches;  ///< the switches of DYNAMIC (Instr::m)
  /// IMPULS(P1, P2) on run constants: the breakpoints P1 + k*P2 (slots after `breakpoints`).
  struct ImpulseTrain {
    int32_t first, period;
    SourceLoc loc;
  };
  std::vector<ImpulseTrain> impulse_trains;
};

/// A FUNCTION table during one run, with the first input outside its range.
struct TableRuntime {
  std::vector<double> x, y;  ///< x increasing strictly, at least 2 points
  bool clamped = false;      ///< an input fell outside [x.front(), x.back()]
  bool above = false;        ///< the first such input was above the range
  double clamp_time = 0;     ///< TIME of the first such evaluation
  double clamp_input = 0;
  const Instr* clamp_at = nullptr;  ///< the call of that evaluation (Block::table_calls)
};

/// The memory of one memory-block call (DELAY, ZHOLD, DERIV, GAUSS, RNDGEN, PULSE, IMPULS,
/// HSTRSS, RST) in one run.
struct MemoryCell {
  long accepted = 0;      ///< accepted points seen (the first is TIME 0)
  double value = 0;       ///< the output held (ZHOLD, GAUSS, RNDGEN, HSTRSS, RST), DERIV's at t1
  double t1 = 0, x1 = 0;  ///< DERIV, RST: the last accepted point; PULSE: trigger; IMPULS: next
  double t2 = 0, x2 = 0;  ///< DERIV: the one before; IMPULS: last fired; RST: output before
  bool seeded = false;    ///< GAUSS, RNDGEN: seeded; PULSE: a pulse is on; IMPULS: t1 set
  uint64_t rng = 0;       ///< generator state
  /// DELAY: accepted (TIME, X) points from `first` on (older ones are dropped).
  std::vector<std::pair<double, double>> history;
  size_t first = 0;
};

/// A run-time error inside the program: a variable subscript out of bounds, or an
/// implicit loop that did not converge. The first one of a run is kept.
struct RuntimeFault {
  enum class Kind { kNone, kSubscript, kImplicit, kIntegerDivide } kind = Kind::kNone;
  int32_t where = -1;  ///< kSubscript: the array's first element slot; kImplicit: loop index
  double value = 0;    ///< the subscript; for a loop, Y at the last iteration; the dividend
  double bound = 0;    ///< kSubscript: the size; kImplicit: the error bound ERROR
};

/// Iterations of an implicit loop before it fails (S/360 CSMP: "EXCEEDED MAXIMUM
/// ITERATIONS ON IMPLICIT LOOP" after one hundred).
constexpr int kImplicitIterations = 100;

/// What the program reads besides the slot array: the tables in force in this run,
/// and the memory blocks' memory (reset at the start of each run).
struct Runtime {
  std::vector<TableRuntime> tables;  ///< indexed like sema::Model::tables
  std::vector<MemoryCell> memory;    ///< Program::memory_count cells
  /// True while the driver evaluates the model at an accepted step: only then do the
  /// memory blocks update their memory.
  bool accepting = false;

  // --- switches (Program::switches), docs/methods.md §5
  /// kFree: every evaluation decides a switch from its argument (fixed-step methods, and
  /// INITIAL/TERMINAL); kUpdate: it decides, and records the mode; kLocked: the recorded
  /// mode of a discontinuous switch is used whatever the argument, so that the model is
  /// smooth between events (a continuous block with a kink, IsKinkBlock, is evaluated as
  /// defined even then); kSample: every block as defined at this point, nothing recorded
  /// (the values printed at an output point, docs/methods.md §5).
  enum class SwitchPolicy : uint8_t { kFree, kUpdate, kLocked, kSample };
  SwitchPolicy switch_policy = SwitchPolicy::kFree;
  /// The end of the interval being integrated: an IMPULS due exactly there is the left
  /// limit (0) until the next interval starts.
  double interval_end = std::numeric_limits<double>::infinity();
  /// Adaptive methods: IMPULS is 1 only at accepted points and printed rows (its firing
  /// times are breakpoints), never in the solver's trial evaluations (`trial`).
  bool impulse_points_only = false;
  bool trial = false;
  std::vector<int64_t> modes;        ///< per switch
  std::vector<double> switch_g;      ///< two switching functions per switch (1 when unused)
  std::vector<int8_t> crossed;       ///< per switching function: +1/-1 the crossing just found
  std::vector<uint8_t> unlocked;     ///< per switch: chattering, evaluated freely from now on
  std::vector<double> switch_value;  ///< MODINT: its IC at the last evaluation
  /// Per switch: the mode its definition gives exactly at its last switching event (the
  /// branch that includes the equality), and, in kSample, whether the point sampled is
  /// that event's time.
  std::vector<int64_t> equality_mode;
  std::vector<uint8_t> at_equality;
  /// Sizes the switch state for `count` switches, all unlocked modes 0.
  void ResetSwitches(size_t count) {
    switch_policy = SwitchPolicy::kFree;
    modes.assign(count, 0);
    switch_g.assign(2 * count, 1.0);
    crossed.assign(2 * count, 0);
    unlocked.assign(count, 0);
    switch_value.assign(count, 0.0);
    equality_mode.assign(count, 0);
    at_equality.assign(count, 0);
  }
  RuntimeFault fault;  ///< the first run-time error of the run (cleared with the memory)
  /// IBM System/360 short hexadecimal arithmetic (`--compat 360`, docs/compat.md): every
  /// result is truncated to 6 hex digits, + - * / as the hardware did them. The slots
  /// must hold short floats already (s360::Chop).
  bool s360 = false;

  // --- WRITE statements (docs/semantics.md, "WRITE and FORMAT")
  /// Set by the driver around the evaluations whose WRITEs print: INITIAL, TERMINAL and
  /// the evaluation at each output point; never in the solver's trial evaluations.
  bool writing = false;
  WriteSink* writes = nullptr;       ///< where they go (none: they are not executed)
  std::vector<fortran::IoValue> io;  ///< the list of the WRITE being executed
};

/// The fault in words: "subscript 12 of 'A' is outside 1 to 10", "the implicit loop of
/// 'Y' (...) did not converge in 100 iterations ...".
std::string DescribeFault(const RuntimeFault& f, const sema::Model& model);

/// Where the deck calls the AFGEN/NLFGEN instruction `at` of `p` (TableRuntime::clamp_at),
/// or nullptr when it is none of p's.
const SourceLoc* TableCallAt(const Program& p, const Instr* at);

/// AFGEN: linear interpolation, clamped to the end values outside the range.
double InterpolateLinear(const TableRuntime& t, double x);
/// NLFGEN: the parabola through x(i-1), x(i), x(i+1) on [x(i), x(i+1)] (the first
/// three points in the first interval), clamped like AFGEN. Two-point tables are linear.
double InterpolateQuadratic(const TableRuntime& t, double x);

/// A switch whose value is continuous in its arguments, with a kink (ABS, LIMIT, DEADSP,
/// RAMP): always evaluated as defined, trial evaluations included, so that it never
/// leaves its range; its kinks are still located as roots. The other switches are
/// discontinuous and keep their mode locked between events (docs/methods.md §5).
bool IsKinkBlock(Opcode op);

/// AFGEN / NLFGEN: the slope of the interpolant used at x (0 outside the range and at
/// its ends, where the end value is held): the derivative of the piece taken there.
double InterpolationSlope(const TableRuntime& t, double x, bool quadratic);

/// How DYNAMIC's rates depend on the states, from the program's data flow (every path of
/// procedural code and implicit loops taken): the sparsity pattern of METHOD STIFF's
/// Jacobian and the columns that cannot be differentiated (docs/methods.md, "Jacobian").
struct RateDependence {
  /// Per rate (Program::rate_slots order): the states (indices into state_slots) whose
  /// value may reach it, increasing.
  std::vector<std::vector<int32_t>> states;
  /// Per state: 1 when it reaches a rate through a block whose derivative is not formed
  /// (DELAY, ZHOLD, DERIV, HSTRSS, GAUSS, RNDGEN on state inputs; an implicit loop):
  /// its Jacobian column is formed by difference quotients.
  std::vector<uint8_t> opaque;
  /// Non-empty: no exact Jacobian at all, and why (a FORTRAN FUNCTION in DYNAMIC may keep
  /// COMMON values between calls, so even the pattern is not known).
  std::string unavailable;
};
RateDependence AnalyseRates(const Program& program);

/// Forward-mode differentiation: runs `block` over `slots` exactly as Execute does and,
/// alongside, `lanes` tangents in `dot` (slot_count * lanes values, dot[slot * lanes + k]),
/// each instruction's tangent taken from its operands before it executes: the derivative
/// of the branch each switch takes at this point (the locked mode under an adaptive
/// method). The caller seeds the tangents (the states') and zeroes the rest; blocks whose
/// derivative is not formed (RateDependence::opaque) give 0.
void ExecuteTangent(const Block& block, double* slots, Runtime* rt, double* dot, size_t lanes);

/// Compiles a checked model. Never fails: sema has rejected what cannot run.
Program Compile(const sema::Model& model);

/// Makes `block.fused` from `block.code`: empty for a block with jumps (procedural code,
/// implicit loops), which runs `code` itself. Compile calls it for every block; a block
/// built by hand runs `code` until it is called, and one whose `code` changes after it
/// must be fused again (Execute would run the old stream).
void Fuse(Block& block);

/// `count` consecutive copies of the `length` instructions of a block from `start` on, copy k
/// being the first with its dst, a and b moved by k times `stride[j]` (instruction j; `b`'s
/// stride is 0 where it is a count): pure arithmetic only, no switch, no table, no memory.
struct Repeat {
  size_t start = 0, length = 0, count = 0;
  std::vector<Instr> stride;
};
/// The runs of at least `min_count` copies in `block`, in order and disjoint; a copy starts
/// where a statement starts and spans at most four statements. None in a block with jumps.
std::vector<Repeat> FindRepeats(const Block& block, size_t min_count);

/// Points every user-subprogram call of the program at `caller`.
void BindExternal(Program& program, ExternalCaller* caller);

/// Runs a block over the slot array (the hot path).
/// `rt` holds the FUNCTION tables; it may be null for a program without AFGEN/NLFGEN.
void Execute(const Block& block, double* slots, Runtime* rt = nullptr);

/// Runs a block and returns the first statement whose result is NaN or
/// infinite (nullptr if none): used after a failure to say what went wrong.
const StatementMark* FindBadStatement(const Block& block, double* slots, Runtime* rt = nullptr);

/// Human-readable listing of a program (csmp's --dump-program).
std::string Disassemble(const Program& program, const sema::Model& model);

}  // namespace csmp::eval
