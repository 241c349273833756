// The semantic model: what sema gives the evaluation compiler.
//
// Names are resolved to SymbolIds, statements are sorted into execution order,
// INTGRL blocks are turned into states, and the deck's END blocks become one
// RunSpec each (a multi-valued PARAM list gives one RunSpec per value).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/flat_map.hpp"
#include "base/source.hpp"
#include "fortran/format.hpp"

namespace csmp::sema {

using SymbolId = int32_t;
constexpr SymbolId kNoSymbol = -1;

/// The system variables, the first symbols of every model sema makes, in this
/// order. RENAME (`RENAME TIME=DISP`) changes their Symbol::name, never their ids.
enum class SystemVariable : SymbolId { kTime, kDelt, kDelmin, kFintim, kPrdel, kOutdel, kDelmax };
constexpr int kSystemVariableCount = 7;
/// The name CSMP gives the variable ("TIME", "DELT", ...), whatever RENAME made of it.
const char* SystemVariableName(SystemVariable v);

enum class SymbolKind {
  kData,      ///< PARAM / CONST / INCON value, never assigned by the model
  kState,     ///< output of INTGRL
  kComputed,  ///< assigned by a statement (INITIAL, DYNAMIC or TERMINAL)
  kSystem,    ///< TIME, DELT, DELMIN, FINTIM, PRDEL, OUTDEL, DELMAX
  kUnset,     ///< used but never given a value: zero, with a warning (CSMP's rule)
};

enum class DataClass { kNone, kParam, kConst, kIncon };

struct Symbol {
  std::string name;
  SymbolKind kind = SymbolKind::kUnset;
  DataClass data_class = DataClass::kNone;  ///< how a data value was first given, if at all
  bool fixed = false;                       ///< declared FIXED (integer)
  SourceLoc defined_at;                     ///< first definition (statement or data card)
  /// A state sema made for a block (the inner state of LEDLAG, CMPXPL's Y'): its
  /// name cannot be written in a deck, and it is not printed by default.
  bool hidden = false;
  /// An element of a one-dimensional array (STORAGE, or the arrays an array INTGRL
  /// makes): the elements are the consecutive symbols array_base ... array_base +
  /// array_size - 1, named "A(1)", "A(2)", ...; kNoSymbol for a scalar. A storage
  /// reordering must keep them together and in order.
  SymbolId array_base = kNoSymbol;
  int32_t array_size = 0;
};

enum class Builtin {
#define CSMP_BUILTIN(id, name, min_args, max_args, kind) id,
#include "sema/builtins.def"
};
const char* BuiltinName(Builtin b);

/// kElement: an array element whose subscript is known only at run time (a FIXED
/// name): symbol = the array's first element, args[0] = the subscript, array_size.
/// A constant subscript is resolved by sema to the element's own kSymbol.
enum class ExprKind { kNumber, kSymbol, kUnary, kBinary, kCall, kUserCall, kElement };

/// Operators after sema: FORTRAN's, with relational and logical ones giving 1 or 0.
enum class Op {
  kAdd,
  kSub,
  kMul,
  kDiv,
  kPow,
  kNeg,
  kEq,
  kNe,
  kLt,
  kLe,
  kGt,
  kGe,
  kAnd,
  kOr,
  kNot,
};

/// A resolved expression tree. Integer arithmetic (FIXED names, integer
/// literals) is marked per node: `integer` is true when FORTRAN would compute
/// the node in INTEGER (then '/' truncates and '**' is integer power).
struct Expr {
  ExprKind kind = ExprKind::kNumber;
  double number = 0;                ///< kNumber
  SymbolId symbol = kNoSymbol;      ///< kSymbol
  Op op = Op::kAdd;                 ///< kUnary, kBinary
  Builtin builtin = Builtin::kAbs;  ///< kCall
  std::vector<Expr> args;           ///< operands (kUnary: 1, kBinary: 2) or call arguments
  /// kUserCall: index into Model::subprograms. An argument that is a bare name
  /// is passed by reference with the storage that follows it (CSMP's storage
  /// association); any other argument is passed as a temporary.
  int32_t subprogram = -1;
  int table = -1;          ///< AFGEN/NLFGEN: index into Model::tables (args[0] is X)
  int32_t array_size = 0;  ///< kElement: the number of elements (subscripts 1..array_size)
  /// DELAY placed by the sort before its input X is computed (the delay closes a
  /// loop): X is taken from the accepted past only, recorded at the end of DYNAMIC.
  bool past_only = false;
  bool integer = false;
  SourceLoc loc;
};

/// target = value, one statement of a segment.
struct Equation {
  SymbolId target = kNoSymbol;
  Expr value;
  SourceLoc loc;
  /// >= 0: the statement is the implicit loop Model::implicit_loops[implicit]
  /// (target is its output; value is unused).
  int32_t implicit = -1;
  /// >= 0: this entry is not an assignment but the procedural block
  /// Model::procedures[procedure] (a NOSORT section or a PROCEDURE), executed
  /// as a whole at this place; target and value are then unused.
  int32_t procedure = -1;
};

/// One statement of procedural code (NOSORT sections, PROCEDURE bodies), in
/// deck order, with FORTRAN's control statements resolved to statement
/// indices of its block (docs/semantics.md, "Procedural code").
struct ProcStatement {
  enum class Kind {
    kAssign,        ///< target = value
    kGoTo,          ///< to jumps[0]
    kComputedGoTo,  ///< to jumps[value - 1]; falls through when value is out of range
    kArithmeticIf,  ///< to jumps[0], jumps[1], jumps[2] as value < 0, = 0, > 0
    kIfFalse,       ///< logical IF: to jumps[0] (past its statement) when value is 0
    kDo,            ///< target = args[0]; runs to args[1] by args[2]; jumps[0] is its kDoEnd
    kDoEnd,     ///< steps the kDo at jumps[0], back to the statement after it while trips remain
    kContinue,  ///< nothing
    kCall,      ///< CALL of the user SUBROUTINE `subprogram` with args (by reference)
    // WRITE(6, n) list (docs/semantics.md, "WRITE and FORMAT"): kWriteBegin, one
    // kWriteItem per value (an implied DO is a kDo/kDoEnd around its items), kWrite.
    kWriteBegin,  ///< the WRITE's list starts empty
    kWriteItem,   ///< value goes on the list (INTEGER when value.integer)
    kWrite,       ///< the list under Model::formats[format] -> lines of the listing
  };
  Kind kind = Kind::kContinue;
  SymbolId target = kNoSymbol;
  Expr value;
  std::vector<Expr> args;
  std::vector<int> jumps;   ///< statement indices within the block
  int32_t subprogram = -1;  ///< kCall: index into Model::subprograms
  SourceLoc loc;
  int32_t format = -1;  ///< kWrite: index into Model::formats
  /// kAssign to A(I) with I known only at run time: target is the array's first
  /// element, `index` the INTEGER subscript, array_size the number of elements
  /// (a bounds-checked store). 0: target is the symbol assigned.
  int32_t array_size = 0;
  Expr index{};
};

/// A NOSORT section or a PROCEDURE: statements executed in deck order.
struct ProceduralBlock {
  bool procedure = false;         ///< PROCEDURE (sorted as one unit) or NOSORT section
  std::string name;               ///< the PROCEDURE's name ("" for NOSORT)
  std::vector<SymbolId> outputs;  ///< every name the block assigns, header outputs first
  std::vector<ProcStatement> statements;
  SourceLoc loc;  ///< the NOSORT or PROCEDURE card
};

/// Y = IMPL(GUESS, ERROR, FOFY) and the statements after it up to the one that
/// computes FOFY: Y is found by iterating them until |FOFY - Y| <= ERROR*|Y|
/// (docs/semantics.md, "Implicit loops").
struct ImplicitLoop {
  SymbolId output = kNoSymbol;
  Expr guess;  ///< the first guess, evaluated once per run (then the last solution)
  Expr error;  ///< the relative error bound
  SymbolId fofy = kNoSymbol;
  std::vector<Equation> body;  ///< in deck order, the last computes fofy
  SourceLoc loc;               ///< the IMPL statement
};

/// state = INTGRL(ic, rate).
struct Integrator {
  SymbolId state = kNoSymbol;
  Expr ic;    ///< evaluated once per run, after INITIAL
  Expr rate;  ///< evaluated after the sorted DYNAMIC equations
  SourceLoc loc;
};

enum class Method { kRks, kRksdp, kMilne, kStiff, kRksfx, kRect, kTrapz, kSimp, kAdams };
const char* MethodName(Method m);  ///< "RKS", "TRAPZ", ...

/// TIMER values as given in the deck (absent ones are defaulted by the driver).
struct Timer {
  std::optional<double> fintim, delt, prdel, outdel, delmin, delmax;
  /// Where each given value was set, by CSMP's name ("DELMIN"): a TIMER item, or no
  /// position for a --set value. Errors about a combination point at its values.
  std::map<std::string, SourceLoc> locs;
};

/// FINISH X=value: the run stops where X - value changes sign (a root of the solver).
/// FINISH X.GT.value (.GE., >, >=): where X - value becomes >= 0 from below, or at TIME 0
/// if the relation holds there; .LT./.LE. likewise from above (docs/blocks.md).
struct FinishCondition {
  SymbolId variable = kNoSymbol;
  Expr value;        ///< evaluated with DYNAMIC's values at the same point
  std::string text;  ///< "X=0.0", as the run's closing line shows it
  SourceLoc loc;
  int direction = 0;    ///< +1: only a rising X - value counts, -1: only a falling one
  bool strict = false;  ///< .GT./.LT.: the relation at TIME 0 excludes equality
};

/// The points of a FUNCTION table in one run: x increasing strictly.
struct TableData {
  std::vector<double> x, y;  ///< empty when no FUNCTION card has given the table yet
  SourceLoc loc;             ///< the FUNCTION card in force
};

/// PRTPLT X(lower, upper, Y1, Y2): a printer plot of X against TIME with Y1, Y2
/// printed beside it; an absent limit is found from X's values (docs/output.md).
struct PrintPlot {
  SymbolId variable = kNoSymbol;
  std::optional<double> lower, upper;
  std::vector<SymbolId> printed;
  SourceLoc loc;
};

/// The printed output besides PRINT (PRTPLT, OUTPUT, PAGE, RANGE, LABEL) in
/// force for a run; like PRINT it stays in force across reruns until RESET.
struct OutputSpec {
  std::vector<PrintPlot> prtplt;
  std::vector<std::vector<SymbolId>> output;  ///< one list per CSMP III OUTPUT card
  bool page_group = false;                    ///< PAGE GROUP: one scale per OUTPUT card
  bool page_xyplot = false;   ///< PAGE XYPLOT: each OUTPUT card against its first variable
  int page_width = 0;         ///< PAGE WIDTH: print positions of a plot (0: the default)
  int page_height = 0;        ///< PAGE HEIGHT: lines of an XY plot (0: the default)
  bool page_shade = false;    ///< PAGE SHADE: fill between the zero line and each point
  bool page_contour = false;  ///< PAGE CONTOUR: a card X, Y, Z gives Z's level at (X, Y)
  bool page_merge = false;    ///< PAGE MERGE: OUTPUT cards that fit share one plot
  bool page_ntab = false;     ///< PAGE NTAB: no values printed beside a plot against TIME
  /// PAGE XYPLOT, X, Y...: the names after XYPLOT, one more XY plot (docs/output.md §2a).
  std::vector<SymbolId> page_xy_names;
  SourceLoc page_xy_loc;               ///< the first of those names
  std::vector<SourceLoc> output_locs;  ///< the card of each list in `output`
  std::vector<SymbolId> range;
  std::vector<std::string> labels;  ///< LABEL texts, the heading of the plot pages
  /// PREPARE: written with TIME every OUTDEL to the PREPARE file (docs/output.md §5).
  std::vector<SymbolId> prepare;
};

/// CALL DEBUG(N, T): the values of every variable at the start of the run (if
/// T is not after it) and at the accepted integration steps from TIME T on,
/// N times in all (docs/output.md §2c).
struct DebugCall {
  int count = 1;
  double time = 0;
  SourceLoc loc;
};

/// One run: everything that can change between END blocks.
struct RunSpec {
  int index = 1;  ///< 1-based, in deck order
  /// Value of every data symbol in this run (data given in earlier runs stays in force).
  std::vector<std::pair<SymbolId, double>> data;
  /// The data that make this run differ from the deck's first run, or the value
  /// taken from a multi-valued PARAM list; shown in run headers and CSV/JSON.
  std::vector<std::pair<SymbolId, double>> varied;
  Timer timer;
  Method method = Method::kRks;
  FlatMap<SymbolId, double> relerr;  ///< per integrator state (normalized)
  FlatMap<SymbolId, double> abserr;
  /// The RELERR or ABSERR item that last set a state's bound (for errors about the pair).
  FlatMap<SymbolId, SourceLoc> bound_locs;
  std::vector<SymbolId> print;  ///< PRINT list, in order (TIME not included)
  std::string title;            ///< TITLE in force
  SourceLoc end_loc;            ///< the END (or CONTINUE) card that starts this run
  /// The index of the run this one continues (a CONTINUE card ends its cards), or 0.
  /// A continued run starts where that run stopped: TIME, the states and every
  /// other value carry over, INITIAL and the initial conditions are not executed.
  int continues = 0;
  /// Position of each data and control statement that belongs to this run (in
  /// deck order; for runs after the first, the cards after the previous END).
  /// The driver echoes these cards in the run header, as CSMP did.
  std::vector<SourceLoc> card_locs;
  std::vector<TableData> tables;  ///< indexed like Model::tables (FUNCTION cards in force)
  std::vector<int> finish;        ///< indices into Model::finish in force (FINISH, RESET FINISH)
  OutputSpec output;              ///< PRTPLT, OUTPUT, PAGE, RANGE, LABEL in force
};

struct Model {
  std::vector<Symbol> symbols;    ///< indexed by SymbolId
  std::vector<Equation> initial;  ///< sorted
  std::vector<Equation> dynamic;  ///< sorted; INTGRL statements are in `integrators`
  std::vector<Integrator> integrators;
  std::vector<Equation> terminal;           ///< in deck order (procedural)
  std::vector<ProceduralBlock> procedures;  ///< referenced by Equation::procedure
  std::vector<RunSpec> runs;                ///< at least one when analysis succeeded
  /// FORTRAN subprograms called by the model: name, and per dummy 0 (scalar) or
  /// the array size (SIZE_MAX: adjustable), as given in Options::subprograms.
  struct Subprogram {
    std::string name;
    std::vector<size_t> array_sizes;
  };
  std::vector<Subprogram> subprograms;
  std::vector<std::string> tables;               ///< FUNCTION table names; their points are per run
  std::vector<FinishCondition> finish;           ///< every FINISH condition of the deck
  std::vector<DebugCall> debug;                  ///< CALL DEBUG statements, in deck order
  std::vector<ImplicitLoop> implicit_loops;      ///< indexed by Equation::implicit
  SymbolId Find(const std::string& name) const;  ///< kNoSymbol if absent

  /// The FORMAT statements of the model's procedural code, read by src/fortran's FORMAT
  /// parser; indexed by ProcStatement::format.
  std::vector<fortran::Format> formats;
  /// A system variable's symbol under whatever name RENAME gave it (a model built
  /// by hand, without the system symbols first, is searched by CSMP's name).
  SymbolId System(SystemVariable v) const;
  /// The names an equation of a segment computes: its target, or every output of its
  /// NOSORT section or PROCEDURE (Equation::procedure).
  std::span<const SymbolId> Computes(const Equation& eq) const {
    if (eq.procedure < 0) return {&eq.target, 1};
    return procedures[static_cast<size_t>(eq.procedure)].outputs;
  }
};

}  // namespace csmp::sema
