// Output cards of a run (PRTPLT, OUTPUT, PAGE, RANGE, LABEL): read into the
// OutputSpec in force, for runs.cpp. Like PRINT, the first card of a kind in
// an END block replaces what was in force, later ones in the block add to it.
#pragma once

#include <array>

#include "grammar/ast.hpp"
#include "sema/context.hpp"

namespace csmp::sema::detail {

class OutputCards {
 public:
  OutputCards(Context& ctx, OutputSpec& spec) : ctx_(ctx), spec_(spec) {}

  /// Starts an END block: the next card of each kind replaces the list in force.
  void NewBlock() {
    replaced_.fill(false);
    page_card_ = label_card_ = {};
  }
  /// After the block's last card: checks that need the whole block (XYPLOT, CONTOUR).
  void EndBlock();
  /// Reads the card if it is an output card; returns false if it is not one.
  bool Card(const ast::Statement& st);
  /// RESET PRTPLT / OUTPUT / PAGE / RANGE / LABEL; false for another name.
  bool Reset(const std::string& what);

 private:
  enum Kind { kPrtplt, kOutput, kPage, kRange, kLabel, kKinds };
  void Replace(Kind k);
  void PrintPlotItem(const ast::ListItem& item, SourceLoc loc);
  SymbolId Known(const char* card, const std::string& name, SourceLoc loc);
  SymbolId Element(const std::string& name, const std::vector<ast::Expression>& args,
                   SourceLoc loc);
  void Page(const ast::OptionStatement& o, SourceLoc card);
  bool* PageFlag(const std::string& name);
  void PageSize(const ast::OptionItem& item, SourceLoc loc, int& size);
  void Label(const ast::TextStatement& t, SourceLoc loc);

  Context& ctx_;
  OutputSpec& spec_;
  std::array<bool, kKinds> replaced_{};
  int prtplt_cards_ = 0;              ///< PRTPLT cards in force (S/360 uses the first 10)
  SourceLoc page_card_, label_card_;  ///< this block's first PAGE and LABEL cards, if any
};

}  // namespace csmp::sema::detail
