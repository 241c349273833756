// Segment order, statements not supported yet, what may follow END and STOP,
// and that independent errors are all reported in one call.
#include "sema_fixture.hpp"

namespace csmp::sema::testing {
namespace {

using StatementTest = SemaTest;
using Lines = std::vector<std::string>;

TEST_F(StatementTest, InitialAfterDynamicIsOutOfSequence) {
  Analyze("TIMER FINTIM=1.0\nDYNAMIC\nY = 1.0\nINITIAL\nZ = 2.0\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:4:1: error: statement out of sequence: INITIAL cannot follow DYNAMIC\n"
            "    4 | INITIAL\n"
            "      | ^\n"
            "deck.csmp:2:1: note: DYNAMIC begins here\n"
            "    2 | DYNAMIC\n"
            "      | ^\n");
}

TEST_F(StatementTest, ModelStatementsBeforeAnySegmentCardAreDynamic) {
  Analyze("TIMER FINTIM=1.0\nY = 1.0\nINITIAL\nZ = 2.0\nEND\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:3:1: error: statement out of sequence: INITIAL "
                               "cannot follow DYNAMIC"}));
  ASSERT_EQ(diag_.diagnostics().at(0).notes.size(), 1u);
  EXPECT_EQ(diag_.diagnostics()[0].notes[0].message,
            "DYNAMIC begins here (a model statement before any segment card)");
}

TEST_F(StatementTest, DynamicAfterTerminalAndRepeatedSegments) {
  Analyze("TIMER FINTIM=1.0\nTERMINAL\nDYNAMIC\nDYNAMIC\nEND\n");
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:3:1: error: statement out of sequence: DYNAMIC cannot follow "
                   "TERMINAL",
                   "deck.csmp:4:1: error: statement out of sequence: DYNAMIC cannot follow "
                   "DYNAMIC"}));
}

TEST_F(StatementTest, DataCardsMayStandAnywhereBeforeEnd) {
  Analyze(
      "INITIAL\nPARAM A=1.0\nB = A\nDYNAMIC\nTIMER FINTIM=2.0\nY = B\nTERMINAL\n"
      "PRINT Y\nZ = Y\nMETHOD RECT\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 1u);
  EXPECT_EQ(model_->runs[0].method, Method::kRect);
  EXPECT_EQ(*model_->runs[0].timer.fintim, 2.0);
}

TEST_F(StatementTest, UnsupportedStatementsAreNamed) {
  Analyze(
      "TIMER FINTIM=1.0\n"
      "PREPARE Y\n"
      "P, Q = UNKNWN(2.0)\n"
      "Y = 1.0\n"
      "END\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:3:1: error: not supported yet: several assignment targets"}));
}

TEST_F(StatementTest, SeveralTargetsNeedABlockWithSeveralOutputs) {
  Analyze(
      "TIMER FINTIM=1.0\n"
      "P, Q = 2.0*TIME\n"
      "END\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:2:1: error: several targets need a block with several "
                               "outputs, as in Y1, Y2 = OUTSW(X1, X2) or a MACRO with several "
                               "outputs: this right-hand side has one value"}));
}

TEST_F(StatementTest, FortranStatementsAndNumbers) {
  Analyze("TIMER FINTIM=1.0\nIF (TIME.GT.1.0) GO TO 10\n10 CONTINUE\nEND\n");
  // Outside NOSORT sections, PROCEDUREs and TERMINAL (docs/semantics.md).
  const std::string where =
      "FORTRAN statements, statement numbers, CONTINUE and CALL are allowed only in NOSORT "
      "sections, PROCEDUREs and TERMINAL";
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:2:1: error: " + where, "deck.csmp:3:1: error: " + where}));
}

TEST_F(StatementTest, FortranSubprogramsAfterStop) {
  Analyze(
      "TIMER FINTIM=1.0\nY = 1.0\nEND\nSTOP\n      FUNCTION F(X)\n      F = X\n"
      "      RETURN\n      END\nENDJOB\n");
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:5:1: error: not supported yet: FORTRAN subprograms after STOP"}));
}

TEST_F(StatementTest, ModelCannotChangeAfterEnd) {
  Analyze("TIMER FINTIM=1.0\nY = 1.0\nEND\nZ = 2.0\nEND\n");
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:4:1: error: only data and control cards may follow END: a rerun "
            "cannot change the model\n"
            "    4 | Z = 2.0\n"
            "      | ^\n"
            "deck.csmp:3:1: note: the first END is here\n"
            "    3 | END\n"
            "      | ^\n");
}

TEST_F(StatementTest, AllIndependentErrorsInOneCall) {
  Analyze(
      "TIMER FINTIM=1.0\n"
      "Y = UNDEF1\n"
      "Z = SQTR(2.0)\n"
      "TIME = 1.0\n"
      "W = ATAN2(1.0)\n"
      "METHOD RK\n"
      "END\n");
  EXPECT_EQ(diag_.error_count(), 5) << Diagnostics();
}

TEST_F(StatementTest, OddInputDoesNotCrash) {
  Analyze("");
  EXPECT_FALSE(model_);  // no FINTIM
  Analyze("END\nEND\nEND\n");
  EXPECT_FALSE(model_);
  Analyze("STOP\n");
  EXPECT_FALSE(model_);
}

// Statements after STOP only reach sema from a hand-built deck (the card
// reader keeps the cards after STOP apart as FORTRAN).
TEST(StatementAfterStop, IsAnError) {
  auto bare = [](ast::Keyword k, uint32_t line) {
    ast::Statement st;
    st.loc = {0, line, 1};
    ast::BareStatement b;
    b.keyword = k;
    b.loc = st.loc;
    st.body = b;
    return st;
  };
  ast::Deck deck;
  ast::Statement timer;
  timer.loc = {0, 1, 1};
  ast::DataStatement d;
  d.keyword = ast::Keyword::kTimer;
  ast::DataItem item;
  item.name.name = "FINTIM";
  ast::DataValue v;
  v.value = 1.0;
  item.rhs = v;
  d.items.push_back(item);
  timer.body = d;
  deck.statements = {timer,
                     bare(ast::Keyword::kEnd, 2),
                     bare(ast::Keyword::kStop, 3),
                     bare(ast::Keyword::kInitial, 4),
                     bare(ast::Keyword::kEndJob, 5),
                     bare(ast::Keyword::kInitial, 6)};
  DiagnosticSink diag;
  std::optional<Model> m = Analyze(deck, diag);
  EXPECT_FALSE(m);
  ASSERT_EQ(diag.diagnostics().size(), 2u);
  EXPECT_EQ(diag.diagnostics()[0].message, "statement after STOP; only ENDJOB may follow");
  EXPECT_EQ(diag.diagnostics()[0].loc.line, 4u);
  EXPECT_EQ(diag.diagnostics()[1].severity, Severity::kWarning);
  EXPECT_EQ(diag.diagnostics()[1].message, "statements after ENDJOB are ignored");
}

}  // namespace
}  // namespace csmp::sema::testing

namespace csmp::sema::testing {
namespace {

// A right-hand side with no operand (only a hand-built AST can hold one) is
// reported, not dereferenced.
TEST(HandBuiltDeck, EmptyExpressionIsReported) {
  ast::Deck deck;
  ast::Statement st;
  st.loc = {0, 1, 1};
  ast::Assignment a;
  ast::Target t;
  t.name.name = "Y";
  t.name.loc = st.loc;
  a.targets.push_back(t);
  a.value.loc = {0, 1, 5};
  st.body = a;
  deck.statements.push_back(st);
  DiagnosticSink diag;
  EXPECT_FALSE(Analyze(deck, diag));
  ASSERT_GE(diag.diagnostics().size(), 1u);
  EXPECT_EQ(diag.diagnostics()[0].message, "expected expression");
  EXPECT_EQ(diag.diagnostics()[0].loc.column, 5u);
}

TEST_F(StatementTest, MacroExpansionLimitIsAnOption) {
  // A body of 3 statements (one nested call of a 1-statement macro): 4 statements
  // per use. Two uses are 8 statements, three are 12.
  const std::string defs =
      "MACRO Y=ONE(X)\n"
      "   Y = X + 1.0\n"
      "ENDMAC\n"
      "MACRO Y=M(X)\n"
      "   A = ONE(X)\n"
      "   B = 2.0*A\n"
      "   Y = B - 1.0\n"
      "ENDMAC\n";
  Options opts;
  opts.max_macro_statements = 8;
  Analyze(defs + "Z1 = M(TIME)\nZ2 = M(2.0)\nTIMER FINTIM=1.0\nEND\n", opts);
  EXPECT_TRUE(model_) << Diagnostics();
  Analyze(defs + "Z1 = M(TIME)\nZ2 = M(2.0)\nZ3 = M(3.0)\nTIMER FINTIM=1.0\nEND\n", opts);
  EXPECT_FALSE(model_);
  ASSERT_EQ(Messages().size(), 1u) << Diagnostics();
  EXPECT_EQ(Messages()[0],
            "deck.csmp:11:1: error: the macro expansions reach more than 8 statements here, "
            "expanding MACRO 'M' (each use of a macro copies its body, so macros that use "
            "others several times multiply)");
  // The default is far above any deck of this size.
  Analyze(defs + "Z1 = M(TIME)\nZ2 = M(2.0)\nZ3 = M(3.0)\nTIMER FINTIM=1.0\nEND\n");
  EXPECT_TRUE(model_) << Diagnostics();
}

}  // namespace
}  // namespace csmp::sema::testing
