// Output cards in sema: PRTPLT items (limits, printed names), OUTPUT, PAGE
// GROUP, RANGE, LABEL in the RunSpec; kept across reruns until RESET or a new
// card of the same kind; the errors are located, with did-you-mean.
#include "sema_fixture.hpp"

namespace csmp::sema::testing {
namespace {

using OutputTest = SemaTest;
using Lines = std::vector<std::string>;

constexpr const char* kModel =
    "X = INTGRL(0.0, 1.0)\nY1 = X\nY2 = 2.0*X\nY3 = 3.0*X\nZ = X\nW = X\nTIMER FINTIM=1.0\n";

TEST_F(OutputTest, PrtpltItemsWithLimitsAndPrintedNames) {
  Analyze(std::string(kModel) + "PRTPLT X(Y1,Y2), Z(3.0,4.0,Y3), W, Y1(,4.0), Y2(-1.0)\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  const auto& p = model_->runs[0].output.prtplt;
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].variable, model_->Find("X"));
  EXPECT_EQ(p[0].printed, (std::vector<SymbolId>{model_->Find("Y1"), model_->Find("Y2")}));
  EXPECT_FALSE(p[0].lower);
  EXPECT_FALSE(p[0].upper);
  EXPECT_EQ(*p[1].lower, 3.0);
  EXPECT_EQ(*p[1].upper, 4.0);
  EXPECT_EQ(p[1].printed, std::vector<SymbolId>{model_->Find("Y3")});
  EXPECT_EQ(p[2].variable, model_->Find("W"));
  EXPECT_TRUE(p[2].printed.empty());
  EXPECT_FALSE(p[3].lower);  // the missing limit is shown by its comma
  EXPECT_EQ(*p[3].upper, 4.0);
  EXPECT_EQ(*p[4].lower, -1.0);
  EXPECT_FALSE(p[4].upper);
}

TEST_F(OutputTest, OutputPageRangeLabel) {
  Analyze(std::string(kModel) +
          "OUTPUT X, Y1\nOUTPUT Z\nPAGE GROUP\nRANGE X, W, X\nLABEL  FIRST PAGE  \nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  const OutputSpec& o = model_->runs[0].output;
  ASSERT_EQ(o.output.size(), 2u);
  EXPECT_EQ(o.output[0], (std::vector<SymbolId>{model_->Find("X"), model_->Find("Y1")}));
  EXPECT_EQ(o.output[1], std::vector<SymbolId>{model_->Find("Z")});
  EXPECT_TRUE(o.page_group);
  EXPECT_EQ(o.range, (std::vector<SymbolId>{model_->Find("X"), model_->Find("W")}));
  EXPECT_EQ(o.labels, Lines{"FIRST PAGE"});
}

TEST_F(OutputTest, StaysInForceUntilReplacedOrReset) {
  Analyze(std::string(kModel) +
          "PARAM P=0.0\nPRTPLT X\nRANGE X\nLABEL ONE\nEND\n"  // run 1
          "PARAM P=1.0\nEND\n"                                // run 2: all still in force
          "PRTPLT Z\nPRTPLT W\nEND\n"                         // run 3: PRTPLT Z, W replace X
          "RESET PRTPLT, RANGE, LABEL\nEND\n");               // run 4: nothing
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 4u);
  auto plotted = [&](int r) {
    std::vector<SymbolId> v;
    for (const PrintPlot& p : model_->runs[r].output.prtplt) v.push_back(p.variable);
    return v;
  };
  EXPECT_EQ(plotted(0), std::vector<SymbolId>{model_->Find("X")});
  EXPECT_EQ(plotted(1), std::vector<SymbolId>{model_->Find("X")});
  EXPECT_EQ(model_->runs[1].output.range, std::vector<SymbolId>{model_->Find("X")});
  EXPECT_EQ(model_->runs[1].output.labels, Lines{"ONE"});
  EXPECT_EQ(plotted(2), (std::vector<SymbolId>{model_->Find("Z"), model_->Find("W")}));
  EXPECT_EQ(model_->runs[2].output.range, std::vector<SymbolId>{model_->Find("X")});
  EXPECT_TRUE(plotted(3).empty());
  EXPECT_TRUE(model_->runs[3].output.range.empty());
  EXPECT_TRUE(model_->runs[3].output.labels.empty());
}

TEST_F(OutputTest, UnknownNamesAndBadScales) {
  Analyze(std::string(kModel) +
          "PRTPLT XX, X(Y4), Z(4.0,3.0), W(1.0,2.0,3.0), Y1(Y2,1.0), Y2(X+1.0)\n"
          "RANGE Y33\nOUTPUT ZZ\nPAGE XYPLOT, SHADE, ZZ\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:8:8: error: PRTPLT names unknown variable 'XX'",
                   "deck.csmp:8:14: error: PRTPLT names unknown variable 'Y4'",
                   "deck.csmp:8:19: error: bad PRTPLT scale for 'Z': the lower limit 4 is not "
                   "below the upper limit 3",
                   "deck.csmp:8:41: error: bad PRTPLT scale for 'W': at most two limits (lower, "
                   "upper), before the printed names",
                   "deck.csmp:8:53: error: bad PRTPLT scale for 'Y1': at most two limits (lower, "
                   "upper), before the printed names",
                   "deck.csmp:8:62: error: bad PRTPLT argument for 'Y2': a scale limit must be a "
                   "number, a printed variable a name",
                   "deck.csmp:9:7: error: RANGE names unknown variable 'Y33'",
                   "deck.csmp:10:8: error: OUTPUT names unknown variable 'ZZ'",
                   "deck.csmp:11:21: error: unknown PAGE option 'ZZ'; expected GROUP, XYPLOT, "
                   "SHADE, CONTOUR, MERGE, NTAB, WIDTH=w, HEIGHT=h or, after XYPLOT, variable "
                   "names"}));
  const std::string all = Diagnostics();
  for (const char* note :
       {"deck.csmp:8:8: note: did you mean 'X'?", "deck.csmp:8:14: note: did you mean 'Y1'?",
        "deck.csmp:9:7: note: did you mean 'Y3'?", "deck.csmp:10:8: note: did you mean 'Z'?",
        "deck.csmp:11:21: note: did you mean 'Z'?"})
    EXPECT_NE(all.find(note), std::string::npos) << note << "\n" << all;
}

TEST_F(OutputTest, PageOptionsXyplotWidthHeightGroup) {
  Analyze(std::string(kModel) +
          "OUTPUT X, Y1, Y2\nOUTPUT Z, W\nPAGE XYPLOT, WIDTH=61, HEIGHT=31, GROUP\nEND\n"
          "PAGE GROUP\nEND\n");  // run 2: a new PAGE card replaces every option
  ASSERT_TRUE(model_) << Diagnostics();
  const OutputSpec& o = model_->runs[0].output;
  EXPECT_TRUE(o.page_xyplot);
  EXPECT_TRUE(o.page_group);
  EXPECT_EQ(o.page_width, 61);
  EXPECT_EQ(o.page_height, 31);
  ASSERT_EQ(o.output_locs.size(), 2u);
  EXPECT_EQ(o.output_locs[1].line, 9u);
  const OutputSpec& o2 = model_->runs[1].output;
  EXPECT_FALSE(o2.page_xyplot);
  EXPECT_TRUE(o2.page_group);
  EXPECT_EQ(o2.page_width, 0);
  EXPECT_EQ(o2.output.size(), 2u);  // the OUTPUT cards stay in force
}

TEST_F(OutputTest, BadPageOptions) {
  Analyze(std::string(kModel) + "PAGE WIDTH=0, HEIGHT, XYPLOT=1, CONTUR, X, WIDTH=400\n" + "END\n");
  EXPECT_FALSE(model_);
  const std::string width_size =
      "PAGE WIDTH needs a size: inches (WIDTH=7.0, 10 print positions to the inch) or a whole "
      "number of print positions from 11 to 101";
  const std::string unknown =
      "'; expected GROUP, XYPLOT, SHADE, CONTOUR, MERGE, NTAB, WIDTH=w, HEIGHT=h or, after "
      "XYPLOT, variable names";
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:8:6: error: " + width_size,
                   "deck.csmp:8:15: error: PAGE HEIGHT needs a size: inches (HEIGHT=4.0, 6 lines "
                   "to the inch) or a whole number of lines from 11 to 101",
                   "deck.csmp:8:23: error: PAGE XYPLOT takes no value",
                   "deck.csmp:8:33: error: unknown PAGE option 'CONTUR" + unknown,
                   // X is a variable, but XYPLOT=1 was refused: no names follow it
                   "deck.csmp:8:41: error: unknown PAGE option 'X" + unknown,
                   "deck.csmp:8:44: error: " + width_size}));
  EXPECT_NE(Diagnostics().find("deck.csmp:8:33: note: did you mean 'CONTOUR'?"), std::string::npos)
      << Diagnostics();
}

// CSMP III decks write the sizes in inches: 10 print positions and 6 lines to
// the inch. A whole number from 11 to 101 stays positions (lines); one up to
// 10 is inches too; inches outside 11..101 positions are drawn at the limit.
TEST_F(OutputTest, PageSizesInInches) {
  Analyze(std::string(kModel) + "OUTPUT X, Y1\nPAGE XYPLOT, HEIGHT=4.0, WIDTH=7.0\nEND\n" +
          "PAGE WIDTH=7, HEIGHT=61\nEND\nPAGE HEIGHT=1.0, WIDTH=12.5\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(model_->runs[0].output.page_height, 24);
  EXPECT_EQ(model_->runs[0].output.page_width, 70);
  EXPECT_EQ(model_->runs[1].output.page_width, 70);
  EXPECT_EQ(model_->runs[1].output.page_height, 61);
  EXPECT_EQ(model_->runs[2].output.page_height, 11);
  EXPECT_EQ(model_->runs[2].output.page_width, 101);
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:13:6: warning: PAGE HEIGHT=1.0 inches is 6 lines; the plot is drawn "
                   "11 lines (the limits are 11 to 101)",
                   "deck.csmp:13:18: warning: PAGE WIDTH=12.5 inches is 125 print positions; the "
                   "plot is drawn 101 print positions (the limits are 11 to 101)"}));
}

// PAGE XYPLOT,C,CIN: the names after XYPLOT are kept (one more XY plot); TIME
// on an OUTPUT card is kept too, so OUTPUT TIME, Y1 is Y1 against TIME.
TEST_F(OutputTest, XyplotNamesAndTimeOnOutput) {
  Analyze(std::string(kModel) + "OUTPUT TIME, Y1\nPAGE XYPLOT,X,Y2,GROUP,Y3\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(Diagnostics(), "");
  const OutputSpec& o = model_->runs[0].output;
  ASSERT_EQ(o.output.size(), 1u);
  EXPECT_EQ(o.output[0], (std::vector<SymbolId>{static_cast<SymbolId>(SystemVariable::kTime),
                                                model_->Find("Y1")}));
  EXPECT_EQ(o.page_xy_names,
            (std::vector<SymbolId>{model_->Find("X"), model_->Find("Y2"), model_->Find("Y3")}));
  EXPECT_EQ(o.page_xy_loc.line, 9u);
  EXPECT_EQ(o.page_xy_loc.column, 13u);
  EXPECT_TRUE(o.page_group);
}

TEST_F(OutputTest, ShadeContourMergeNtab) {
  Analyze(std::string(kModel) +
          "OUTPUT X, Y1, Z\nOUTPUT Y2, Y3\nPAGE SHADE, CONTOUR, MERGE, NTAB\nEND\n" +
          "PAGE NTAB\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  const OutputSpec& o = model_->runs[0].output;
  EXPECT_TRUE(o.page_shade && o.page_contour && o.page_merge && o.page_ntab);
  EXPECT_FALSE(o.page_xyplot);
  const OutputSpec& o2 = model_->runs[1].output;
  EXPECT_TRUE(o2.page_ntab);
  EXPECT_FALSE(o2.page_shade || o2.page_contour || o2.page_merge);
  // The second card is not X, Y, Z: drawn against TIME, said once (run 1).
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:9:1: warning: PAGE CONTOUR draws the levels of Z over X "
                               "and Y from a list X, Y, Z; this list of 2 variables is drawn as "
                               "without CONTOUR"}));
}

TEST_F(OutputTest, XyplotWithOneVariableIsPlottedAgainstTime) {
  Analyze(std::string(kModel) + "OUTPUT X\nOUTPUT Y1, Y2\nPAGE XYPLOT\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:8:1: warning: with PAGE XYPLOT the first variable of a "
                               "list goes across the page and the others are plotted against it; "
                               "a single variable is plotted against TIME instead"}));
}

TEST_F(OutputTest, AtMostFiveLabelsOf120Characters) {
  Analyze(std::string(kModel) + "LABEL ONE\nLABEL TWO\nLABEL THREE\nLABEL FOUR\nLABEL FIVE\n" +
          "LABEL SIX\nLABEL SEVEN\nOUTPUT X\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:13:1: error: more than 5 LABEL cards: a run has at most 5 heading "
                   "lines",
                   "deck.csmp:14:1: error: more than 5 LABEL cards: a run has at most 5 heading "
                   "lines"}));
  // A card has 80 columns: a longer LABEL is continued with "..." (the cards join with a blank).
  Analyze(std::string(kModel) + "LABEL " + std::string(60, 'A') + "...\n" + std::string(60, 'B') +
          "\nOUTPUT X\nEND\n");
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:8:1: error: LABEL text has 121 characters; at most 120"}));
  Analyze(std::string(kModel) + "LABEL " + std::string(60, 'A') + "...\n" + std::string(59, 'B') +
          "\nOUTPUT X\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(model_->runs[0].output.labels,
            Lines{std::string(60, 'A') + " " + std::string(59, 'B')});
}

// S/360 CSMP: "MORE THAN 10 PRTPLOT STATEMENTS ... Only the first ten will be used."
TEST_F(OutputTest, OnlyTheFirstTenPrtpltCardsAreUsed) {
  std::string deck = kModel;
  for (int i = 0; i < 12; ++i) deck += i == 10 ? "PRTPLT Z\n" : "PRTPLT X\n";
  Analyze(deck + "END\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:18:1: warning: more than 10 PRTPLT cards: only the first 10 are "
                   "used"}));
  const auto& p = model_->runs[0].output.prtplt;
  ASSERT_EQ(p.size(), 10u);
  for (const PrintPlot& one : p) EXPECT_EQ(one.variable, model_->Find("X"));
}

TEST_F(OutputTest, AnOutputCardListsAtMost55Variables) {
  std::string deck = "X = INTGRL(0.0, 1.0)\n";
  std::string card = "OUTPUT V1";
  for (int i = 1; i <= 56; ++i) {
    deck += "V" + std::to_string(i) + " = X\n";
    if (i > 1) card += (i % 10 == 0 ? ",...\n" : ",") + std::string("V") + std::to_string(i);
  }
  Analyze(deck + "TIMER FINTIM=1.0\n" + card + "\nEND\n");
  EXPECT_FALSE(model_);
  // V56 is on line 64, the 6th card of the OUTPUT statement (V10, V20 ... begin a card).
  ASSERT_EQ(Messages().size(), 1u) << Diagnostics();
  EXPECT_NE(Messages()[0].find(": error: an OUTPUT card lists at most 55 variables"),
            std::string::npos)
      << Diagnostics();
  EXPECT_EQ(Messages()[0].rfind("deck.csmp:64:", 0), 0u) << Diagnostics();
}

TEST_F(OutputTest, CallDebugInDynamic) {
  Analyze(
      "X = INTGRL(0.0, 1.0)\nCALL DEBUG(3, 0.5)\nCALL DEBUG(1, -1.0)\nTIMER FINTIM=1.0\n"
      "END\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->debug.size(), 2u);
  EXPECT_EQ(model_->debug[0].count, 3);
  EXPECT_EQ(model_->debug[0].time, 0.5);
  EXPECT_EQ(model_->debug[0].loc.line, 2u);
  EXPECT_EQ(model_->debug[1].count, 1);
  EXPECT_EQ(model_->debug[1].time, -1.0);
}

TEST_F(OutputTest, CallDebugErrors) {
  Analyze(
      "INITIAL\nCALL DEBUG(1, 0.0)\nDYNAMIC\nX = INTGRL(0.0, 1.0)\nCALL DEBUG(0, X)\n"
      "CALL DEBUG(1)\nCALL DEBUG(2.5, 1.0)\nCALL OTHER(1.0)\nTIMER FINTIM=1.0\nEND\n"
      "CALL DEBUG(1, 0.0)\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:2:1: error: CALL DEBUG belongs in DYNAMIC, not INITIAL: it dumps "
                   "the variables at the integration steps",
                   "deck.csmp:5:12: error: CALL DEBUG(N, T): N, the number of dumps, must be a "
                   "whole number from 1 to 1000000",
                   "deck.csmp:5:15: error: CALL DEBUG(N, T): T, the time of the first dump, must "
                   "be a number",
                   "deck.csmp:6:1: error: CALL DEBUG takes 2 arguments (N, T), not 1",
                   "deck.csmp:7:12: error: CALL DEBUG(N, T): N, the number of dumps, must be a "
                   "whole number from 1 to 1000000",
                   "deck.csmp:8:1: error: FORTRAN statements, statement numbers, CONTINUE and "
                   "CALL are allowed only in NOSORT sections, PROCEDUREs and TERMINAL",
                   "deck.csmp:11:1: error: only data and control cards may follow END: a rerun "
                   "cannot change the model"}));
}

}  // namespace
}  // namespace csmp::sema::testing
