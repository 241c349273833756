// Internal to sema: collects procedural code, one block at a time (a NOSORT
// section, or PROCEDURE ... ENDPRO). statements.cpp hands it each statement of
// the open block; it gives back PendingUnits (Context::units) with FORTRAN's
// control statements resolved to statement indices, plus the PendingEquations
// the symbol pass checks (definitions and reads).
#pragma once

#include <map>
#include <set>
#include <vector>

#include "sema/context.hpp"

namespace csmp::sema::detail {

class ProceduralBuilder {
 public:
  explicit ProceduralBuilder(Context& ctx) : ctx_(ctx) {}

  bool open() const { return unit_ >= 0; }
  bool in_procedure() const { return open() && Unit().block.procedure; }
  SourceLoc open_loc() const { return open() ? Unit().block.loc : SourceLoc{}; }
  int unit() const { return unit_; }

  void OpenNosort(Segment segment, int section, SourceLoc loc);
  void OpenProcedure(const ast::HeaderStatement& h, Segment segment, int section, SourceLoc loc);
  /// One statement of the open block: an assignment, CONTINUE, CALL or FORTRAN
  /// statement, with its statement number if it has one.
  void Add(const ast::Statement& st);
  /// Ends the open block: a DO left open and a jump to a statement number the
  /// block lacks are errors.
  void Close();

 private:
  /// A statement number used by a jump, resolved when the block closes.
  struct LabelRef {
    size_t statement;  ///< index of the jumping statement
    size_t slot;       ///< index in its jumps
    int label;
    SourceLoc loc;
  };
  struct OpenDo {
    int label;
    size_t statement;
    SourceLoc loc;
  };

  PendingUnit& Unit() { return ctx_.units[static_cast<size_t>(unit_)]; }
  const PendingUnit& Unit() const { return ctx_.units[static_cast<size_t>(unit_)]; }
  std::string BlockName() const;
  void Open(Segment segment, int section, SourceLoc loc, bool procedure);
  /// The statement without its number.
  void Body(const ast::Statement& st, SourceLoc loc);
  void Assignment(const ast::Assignment& a, SourceLoc loc);
  /// The ProcStatement target of an array element on the left; false after an error.
  bool ElementTarget(const ast::Target& t, SourceLoc tloc, SourceLoc loc, std::vector<Use>& uses,
                     ProcStatement& ps);
  void Fortran(const ast::FortranStatement& f, SourceLoc loc);
  void If(const ast::FortranStatement& f, SourceLoc loc);
  void GoTo(const ast::FortranStatement& f, SourceLoc loc);
  void Do(const ast::FortranStatement& f, SourceLoc loc);
  void Call(const ast::CallStatement& c, SourceLoc loc);
  // FORTRAN's WRITE, FORMAT, RETURN and DIMENSION (procedural_io.cpp).
  void Write(const ast::FortranStatement& f, SourceLoc loc);
  /// An implied DO or a value of a WRITE list, in [begin, end) of the text.
  bool WriteItems(const ast::FortranStatement& f, size_t begin, size_t end);
  void ImpliedDo(const ast::FortranStatement& f, size_t open, size_t close);
  void FormatStatement(const ast::FortranStatement& f, SourceLoc loc, int label);
  void Return(const ast::FortranStatement& f, SourceLoc loc);
  void Dimension(const ast::FortranStatement& f, SourceLoc loc);
  /// Resolves the WRITEs' FORMAT numbers and the RETURNs when the block closes.
  void CloseIo();
  void DefineLabel(int label, SourceLoc loc, size_t statement);
  void CloseDos(int label, SourceLoc loc, size_t first);
  size_t Emit(ProcStatement ps);
  /// Records what a statement defines and reads for the symbol pass.
  void Note(SymbolId target, SourceLoc target_loc, SourceLoc loc, const std::vector<Use>& uses);
  /// `computed`: a statement of the body gives it a value (a header output is not, yet).
  void AddOutput(SymbolId id, bool computed = true);
  void CheckHeaderOutputs();
  void CheckEditTypes(size_t write, int label, const fortran::Format& format);

  Context& ctx_;
  int unit_ = -1;
  std::map<int, std::pair<size_t, SourceLoc>> labels_;  ///< statement number -> index, where
  std::vector<LabelRef> refs_;
  std::vector<OpenDo> dos_;
  std::set<SymbolId> assigned_;
  /// FORMAT statement number -> index into Model::formats (-1: a FORMAT in error), and
  /// the WRITEs using them.
  std::map<int, int32_t> formats_;
  std::vector<LabelRef> format_refs_;  ///< slot unused
  bool unnumbered_format_ = false;     ///< a FORMAT without its number (its WRITE's, maybe)
  std::vector<size_t> returns_;        ///< RETURN statements: jumps to the block's end
  int label_ = 0;                      ///< the statement number of the statement being added
  std::set<SymbolId> outputs_;         ///< the open block's outputs, for AddOutput
  std::set<SymbolId> computed_;        ///< the names its statements give a value
  /// A PROCEDURE's header outputs and the name's card, each checked at ENDPRO.
  std::vector<std::pair<const ast::Identifier*, SourceLoc>> header_outputs_;
};

}  // namespace csmp::sema::detail
