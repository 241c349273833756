// Internal to sema: the state shared by the analysis passes (statements ->
// symbols -> sort -> runs). Not part of the stage's public interface.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/diagnostics.hpp"
#include "grammar/ast.hpp"
#include "sema/analyze.hpp"
#include "sema/model.hpp"

namespace csmp::sema::detail {

enum class Segment { kInitial, kDynamic, kTerminal };
const char* SegmentName(Segment s);

/// A name read by an expression, where it is read.
struct Use {
  SymbolId symbol = kNoSymbol;
  SourceLoc loc;
  /// Symbols read from `symbol` on, in storage order: more than 1 when the name
  /// is passed to a FORTRAN array dummy (storage association); SIZE_MAX = to the end.
  size_t extent = 1;
  /// Read only through a block's stored past (DELAY's X): the sort may place the
  /// statement before the name is computed when that breaks a loop.
  bool past = false;
};

/// One model statement before sorting: target = value, or target = INTGRL(ic, rate).
struct PendingEquation {
  Segment segment = Segment::kDynamic;
  SymbolId target = kNoSymbol;
  SourceLoc target_loc;
  SourceLoc loc;  ///< the statement
  Expr value;     ///< the right-hand side, or the rate of an integrator
  std::vector<Use> uses;
  bool integrator = false;
  Expr ic;
  std::vector<Use> ic_uses;
  bool dropped = false;  ///< a second definition: reported, left out of the model
  /// Y = IMPL(GUESS, ERROR, FOFY): ic is the guess (its uses are in `uses`), impl_error
  /// the error bound; members are the ctx.equations indices of the loop's statements.
  bool implicit = false;
  Expr impl_error;
  SymbolId fofy = kNoSymbol;
  std::vector<size_t> members;
  int loop = -1;  ///< a member of the implicit loop of ctx.equations[loop]
  /// The sorted section of its segment: a NOSORT section ends one and starts the next.
  int section = 0;
  /// >= 0: the statement is procedural code of Context::units[unit] (not a sort node).
  int unit = -1;
  /// Reads only, defines nothing (a control statement, or a name assigned again
  /// in the same procedural block); target is kNoSymbol.
  bool control = false;
  /// A name passed to a CALLed SUBROUTINE: computed by the call only if nothing
  /// else gives it a value (the subroutine may write any argument).
  bool weak = false;
};

/// A NOSORT section or a PROCEDURE while sema collects it (procedural.cpp).
struct PendingUnit {
  ProceduralBlock block;  ///< statements with their jumps resolved once it is closed
  Segment segment = Segment::kDynamic;
  int section = 0;  ///< PROCEDURE: the sorted section it is a node of; NOSORT: the one it follows
  std::vector<Use> uses;  ///< every name the block reads (header inputs included)
  SourceLoc name_loc;     ///< the PROCEDURE's name, or the NOSORT card
};

/// A one-dimensional array: the symbols base ... base + size - 1 (Symbol::array_base).
struct ArrayInfo {
  SymbolId base = kNoSymbol;
  int32_t size = 0;
  SourceLoc loc;  ///< where it was declared
};

/// The data and control cards of one END block (run 1: every such card up to
/// the first END, wherever it stands among the model statements).
struct RunBlock {
  std::vector<const ast::Statement*> cards;
  std::optional<SourceLoc> end;  ///< the END (or CONTINUE) card, if the block has one
  bool continues = false;        ///< ended by CONTINUE: the run continues the one before
};

/// How a data symbol was first given a value.
struct DataDef {
  SourceLoc loc;
  ast::Keyword keyword = ast::Keyword::kParam;
  size_t block = 0;  ///< RunBlock index of that card
};

struct Context {
  Context(DiagnosticSink& sink, const Options& opts);

  /// The symbol of a name, created (kind kUnset) on first sight.
  SymbolId Intern(const std::string& name);
  SymbolId Lookup(const std::string& name) const;
  const std::string& Name(SymbolId id) const { return model.symbols[id].name; }
  bool IsSystem(SymbolId id) const { return model.symbols[id].kind == SymbolKind::kSystem; }
  /// RENAME: the system variable is known by `name` from now on, and its CSMP name
  /// becomes an ordinary name of the deck.
  void RenameSystem(SystemVariable v, const std::string& name, SourceLoc loc);
  /// The RENAME item of each renamed system variable (for the notes of later errors).
  std::map<SystemVariable, SourceLoc> renamed;
  /// Names that have a value (data, states, computed, system), for "did you mean".
  std::vector<std::string> KnownNames() const;
  /// A name that a card reads as a variable but that names a FUNCTION table or a
  /// built-in function: reports it (`card` reads it, as in "PRINT") and returns true.
  bool NotAVariable(const std::string& name, SourceLoc loc);
  /// When name is the CSMP name of a system variable RENAME renamed, adds a note at the
  /// RENAME item ("RENAME calls TIME 'T' here") and returns true.
  bool NoteRenamed(Diagnostic& d, const std::string& name) const;
  /// Adds "did you mean 'X'?" to d when a candidate is close to name.
  static void SuggestName(Diagnostic& d, SourceLoc loc, const std::string& name,
                          const std::vector<std::string>& candidates);

  Model model;
  DiagnosticSink& diag;
  const Options& options;
  std::unordered_map<std::string, SymbolId> ids;
  std::set<std::string> fixed_names;
  std::map<std::string, SourceLoc> fixed_locs;  ///< the FIXED item of each name in fixed_names
  std::vector<PendingEquation> equations;       ///< deck order
  std::vector<PendingUnit> units;               ///< procedural blocks, deck order
  std::vector<RunBlock> blocks;
  std::map<SymbolId, DataDef> data_defs;
  std::map<std::string, int> table_ids;         ///< FUNCTION names -> Model::tables index
  std::map<std::string, SourceLoc> table_locs;  ///< the first FUNCTION card of each table
  /// Every AFGEN/NLFGEN call: table, builtin, where (checked against each run's tables).
  struct TableUse {
    int table;
    Builtin builtin;
    SourceLoc loc;
  };
  std::vector<TableUse> table_uses;
  bool deck_incomplete = false;  ///< some statements did not parse (ast::Deck::unparsed)
  /// Names those statements appear to define (ast::Deck::unparsed_names), and names that
  /// a card sema refused would have defined (MarkBad): a read of one is not an unknown
  /// name, its card has its error already. An array's name covers its elements.
  std::set<std::string> unparsed_names;
  void MarkBad(const std::string& name) { unparsed_names.insert(name); }
  bool OnBadCard(const std::string& name) const {
    if (unparsed_names.count(name) > 0) return true;
    size_t paren = name.find('(');
    return paren != std::string::npos && unparsed_names.count(name.substr(0, paren)) > 0;
  }
  SourceLoc open_data;  ///< an S/360 DATA card no ENDDATA has closed yet

  std::map<std::string, ArrayInfo> arrays;  ///< STORAGE and array-INTGRL arrays
  /// The elements each TABLE item fills, in order (resolved once, by the statement pass).
  std::map<const ast::TableItem*, std::vector<SymbolId>> table_elements;
  const ArrayInfo* FindArray(const std::string& name) const;
  /// Makes NAME(1) ... NAME(size) consecutive symbols; the bare name stands for NAME(1).
  const ArrayInfo& DeclareArray(const std::string& name, int32_t size, SourceLoc loc);
  /// The elements an output list or TABLE card names with NAME(args): one constant
  /// subscript or a range `i-j`; the whole array for a bare array name. Empty after
  /// an error (reported at loc).
  std::vector<SymbolId> ListElements(const std::string& name,
                                     const std::vector<ast::Expression>& args, SourceLoc loc);
  /// The array an assignment target NAME(s) names, with its one subscript's position in
  /// `sloc`; nullptr after a located error (no STORAGE card declares NAME, or more than
  /// one subscript). The target has subscripts.
  const ArrayInfo* TargetArray(const ast::Target& t, SourceLoc tloc, SourceLoc& sloc);
  /// The element symbol of a constant subscript, checked against the bounds; kNoSymbol
  /// after an error (reported).
  SymbolId ConstantElement(const ArrayInfo& a, const std::string& name, long subscript,
                           SourceLoc loc);
};

/// The elements a TABLE item fills, one per value (recorded in ctx.table_elements):
/// A(i-j) takes j-i+1 values, A(i) with k values fills A(i) ... A(i+k-1), a bare array
/// name all of it. Empty after an error (reported).
std::vector<SymbolId> TableElements(Context& ctx, const ast::TableItem& item, SourceLoc loc);

/// The value of an integer constant expression (integer literals, + - * /, signs,
/// parentheses), if e is one.
std::optional<long> IntegerConstant(const ast::Expression& e);

// --- the passes, in the order Analyze runs them

/// MACRO definitions out, their uses expanded (macros.cpp): the deck the other
/// passes read. `deck` itself when it has no MACRO card, else `storage`, filled.
const ast::Deck& ExpandMacros(const ast::Deck& deck, Context& ctx, ast::Deck& storage);

/// RENAME cards (rename.cpp): new names for the system variables, before any name is read.
void DeclareRenames(const ast::Deck& deck, Context& ctx);
/// FIXED cards (a declaration, read before any expression is typed).
void DeclareFixed(const ast::Deck& deck, Context& ctx);
/// STORAGE arrays and the arrays of INTGRL(IC, RATE, N), declared before any name is
/// read so that each array's elements are consecutive (storage association).
void DeclareArrays(const ast::Deck& deck, Context& ctx);
/// FUNCTION names anywhere in the deck (a table may be given after the statements that use it).
void DeclareTables(const ast::Deck& deck, Context& ctx);
/// Creates the symbols of the names the deck defines, in the order it defines them
/// (data cards and left sides, docs/semantics.md "Storage order"), so that
/// SymbolIds, and with them the storage FORTRAN arrays rely on, follow definitions.
void DeclareStorageOrder(const ast::Deck& deck, Context& ctx);
/// Segments, model statements, END blocks; reports out-of-sequence and unsupported statements.
/// `owned`, when not null, is `deck` itself, given up by the caller: each assignment's
/// tree is freed as soon as it has been converted.
void CollectStatements(const ast::Deck& deck, Context& ctx, ast::Deck* owned = nullptr);
/// Symbol kinds; double definitions, system assignments, undefined names, segment reads.
void ClassifySymbols(Context& ctx);
/// Sorted INITIAL and DYNAMIC, procedural TERMINAL, integrators; algebraic loops.
void SortSegments(Context& ctx);
/// RunSpecs from the END blocks and a multi-valued PARAM.
void BuildRuns(Context& ctx);
/// The S/360 CSMP cards csmp reads but does not run (s360_cards.cpp): DECK (a
/// warning: no effect), OVERLAY, MEMORY, HISTORY, COMMON, DATA ... ENDDATA (errors
/// saying why). False for any other keyword.
bool S360Card(ast::Keyword k, SourceLoc loc, Context& ctx);
/// CALL DEBUG(N, T) in `segment` (from the statement pass): into Model::debug.
void ReadDebugCall(const ast::CallStatement& call, SourceLoc loc, Segment segment, Context& ctx);

/// ast::Expression -> Expr, appending every name read to uses. nullopt after an
/// error (reported). INTGRL is refused here: only a whole right-hand side may be one.
std::optional<Expr> ConvertExpression(const ast::Expression& e, Context& ctx,
                                      std::vector<Use>& uses);
/// The call that is the whole of e (through redundant nesting and parentheses), if any.
const ast::Call* SoleCall(const ast::Expression& e);
/// The name an expression consists of (in parentheses or not), or nullptr.
const ast::Identifier* SoleIdentifier(const ast::Expression& e);

}  // namespace csmp::sema::detail
