// Runs: END blocks, inheritance of data and control cards, multi-valued PARAM
// lists, and the checks on TIMER, METHOD, RELERR/ABSERR, PRINT and FINTIM.
#include "sema_fixture.hpp"

namespace csmp::sema::testing {
namespace {

using Lines = std::vector<std::string>;
using Values = std::vector<std::pair<std::string, double>>;

class RunTest : public SemaTest {
 protected:
  Values Varied(const RunSpec& r) const {
    Values out;
    for (const auto& [sym, v] : r.varied) out.emplace_back(Name(sym), v);
    return out;
  }
  std::vector<uint32_t> CardLines(const RunSpec& r) const {
    std::vector<uint32_t> out;
    for (const SourceLoc& l : r.card_locs) out.push_back(l.line);
    return out;
  }
  Lines Print(const RunSpec& r) const {
    Lines out;
    for (SymbolId id : r.print) out.push_back(Name(id));
    return out;
  }
  Lines Prepare(const RunSpec& r) const {
    Lines out;
    for (SymbolId id : r.output.prepare) out.push_back(Name(id));
    return out;
  }
};

constexpr const char* kRerunDeck =
    "TITLE First Case\n"              // 1
    "PARAM K=1.0, M=2.0\n"            // 2
    "INCON X0=1.0\n"                  // 3
    "TIMER FINTIM=10.0, PRDEL=0.5\n"  // 4
    "PRINT X, V\n"                    // 5
    "METHOD RKSFX\n"                  // 6
    "X = INTGRL(X0, V)\n"             // 7
    "V = -K*X/M\n"                    // 8
    "END\n"                           // 9
    "PARAM K=4.0\n"                   // 10
    "END\n"                           // 11
    "PARAM M=8.0\n"                   // 12
    "PRINT V\n"                       // 13
    "TIMER FINTIM=20.0\n"             // 14
    "END\n"                           // 15
    "STOP\n";                         // 16

TEST_F(RunTest, EndBlocksMakeRunsThatInheritEverything) {
  Analyze(kRerunDeck);
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 3u);
  const RunSpec& r1 = model_->runs[0];
  EXPECT_EQ(r1.index, 1);
  EXPECT_EQ(DataValue(r1, "K"), 1.0);
  EXPECT_EQ(DataValue(r1, "M"), 2.0);
  EXPECT_EQ(DataValue(r1, "X0"), 1.0);
  EXPECT_TRUE(r1.varied.empty());
  EXPECT_EQ(*r1.timer.fintim, 10.0);
  EXPECT_EQ(*r1.timer.prdel, 0.5);
  EXPECT_FALSE(r1.timer.delt);
  EXPECT_EQ(Print(r1), (Lines{"X", "V"}));
  EXPECT_EQ(r1.method, Method::kRksfx);
  EXPECT_EQ(r1.title, "First Case");
  EXPECT_EQ(r1.end_loc.line, 9u);
  EXPECT_EQ(CardLines(r1), (std::vector<uint32_t>{1, 2, 3, 4, 5, 6}));

  const RunSpec& r2 = model_->runs[1];
  EXPECT_EQ(r2.index, 2);
  EXPECT_EQ(DataValue(r2, "K"), 4.0);
  EXPECT_EQ(DataValue(r2, "M"), 2.0);
  EXPECT_EQ(Varied(r2), (Values{{"K", 4.0}}));
  EXPECT_EQ(*r2.timer.fintim, 10.0);
  EXPECT_EQ(Print(r2), (Lines{"X", "V"}));
  EXPECT_EQ(r2.method, Method::kRksfx);
  EXPECT_EQ(r2.title, "First Case");
  EXPECT_EQ(CardLines(r2), (std::vector<uint32_t>{10}));
  EXPECT_EQ(r2.end_loc.line, 11u);

  // Run 3 changes only M, but K=4.0 from run 2 stays in force (S1 ex.2).
  const RunSpec& r3 = model_->runs[2];
  EXPECT_EQ(DataValue(r3, "K"), 4.0);
  EXPECT_EQ(DataValue(r3, "M"), 8.0);
  EXPECT_EQ(Varied(r3), (Values{{"K", 4.0}, {"M", 8.0}}));
  EXPECT_EQ(*r3.timer.fintim, 20.0);
  EXPECT_EQ(*r3.timer.prdel, 0.5);
  EXPECT_EQ(Print(r3), (Lines{"V"}));  // a PRINT card in a rerun replaces the list
  EXPECT_EQ(CardLines(r3), (std::vector<uint32_t>{12, 13, 14}));
}

TEST_F(RunTest, MultiValuedParamMakesOneRunPerValue) {
  // K=(0.1, 0.3, 3*0.2): 3*0.2 is 0.2 three times, so five runs.
  Analyze(
      "TIMER FINTIM=1.0\n"
      "PARAM K=(0.1, 0.3, 3*0.2), C=5.0\n"
      "Y = K*C\n"
      "END\n"
      "PARAM C=6.0\n"
      "END\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 6u);
  const double k[] = {0.1, 0.3, 0.2, 0.2, 0.2};
  for (int i = 0; i < 5; ++i) {
    const RunSpec& r = model_->runs[i];
    EXPECT_EQ(r.index, i + 1);
    EXPECT_EQ(DataValue(r, "K"), k[i]);
    EXPECT_EQ(DataValue(r, "C"), 5.0);
    EXPECT_EQ(Varied(r), (Values{{"K", k[i]}}));
    EXPECT_EQ(CardLines(r), (std::vector<uint32_t>{1, 2}));
    EXPECT_EQ(r.end_loc.line, 4u);
  }
  // The next block keeps the last value of the list; relative to run 1 (K=0.1, C=5)
  // both K and C differ.
  const RunSpec& r6 = model_->runs[5];
  EXPECT_EQ(r6.index, 6);
  EXPECT_EQ(DataValue(r6, "K"), 0.2);
  EXPECT_EQ(Varied(r6), (Values{{"K", 0.2}, {"C", 6.0}}));
}

TEST_F(RunTest, MultiValuedParamInARerun) {
  Analyze("TIMER FINTIM=1.0\nPARAM A=1.0, B=1.0\nY = A + B\nEND\nPARAM B=2.0, A=(3.0, 4.0)\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 3u);
  EXPECT_EQ(Varied(model_->runs[1]), (Values{{"A", 3.0}, {"B", 2.0}}));
  EXPECT_EQ(Varied(model_->runs[2]), (Values{{"A", 4.0}, {"B", 2.0}}));
}

TEST_F(RunTest, OnlyOneMultiValuedItemPerBlock) {
  Analyze("TIMER FINTIM=1.0\nPARAM A=(1.0,2.0), B=(3.0,4.0)\nY = A + B\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:2:20: error: only one multi-valued data item is allowed per END "
            "block; 'A' has a list too\n"
            "    2 | PARAM A=(1.0,2.0), B=(3.0,4.0)\n"
            "      |                    ^\n"
            "deck.csmp:2:7: note: the list of 'A' is here\n");
}

TEST_F(RunTest, FintimeMissingIsReportedAtTheEndCard) {
  Analyze("PARAM A=1.0\nY = A\nEND\n");
  EXPECT_EQ(Messages(),
            (Lines{"deck.csmp:3:1: error: FINTIM is not set; a TIMER card must give FINTIM"}));
}

TEST_F(RunTest, FintimeMissingWithoutEnd) {
  Analyze("PARAM A=1.0\nY = A\n");
  EXPECT_EQ(Messages(), (Lines{"csmp: error: FINTIM is not set; a TIMER card must give FINTIM"}));
}

TEST_F(RunTest, DeckWithoutEndMakesOneRun) {
  Analyze("TIMER FINTIM=3.0\nY = 1.0\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 1u);
  EXPECT_FALSE(model_->runs[0].end_loc.valid());
  EXPECT_EQ(model_->runs[0].method, Method::kRks);  // the default
}

TEST_F(RunTest, CardsAfterTheLastEndAreIgnoredWithAWarning) {
  Analyze("TIMER FINTIM=3.0\nPARAM A=1.0\nY = A\nEND\nPARAM A=2.0\nSTOP\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(model_->runs.size(), 1u);
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:5:1: warning: data and control cards after the last "
                               "END are ignored: no END follows them"}));
}

TEST_F(RunTest, UnknownTimerNameIsAWarningWithSuggestion) {
  Analyze("TIMER FINTIM=1.0, OUTDL=0.1\nY = 1.0\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:1:19: warning: unknown TIMER variable 'OUTDL' is ignored\n"
            "    1 | TIMER FINTIM=1.0, OUTDL=0.1\n"
            "      |                   ^\n"
            "deck.csmp:1:19: note: did you mean 'OUTDEL'?\n");
  EXPECT_FALSE(model_->runs[0].timer.outdel);
}

TEST_F(RunTest, TimerValuesMustBePositive) {
  Analyze("TIMER FINTIM=1.0, DELT=0.0\nY = 1.0\nEND\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:1:19: error: TIMER DELT must be positive"}));
}

TEST_F(RunTest, AllTimerNames) {
  Analyze(
      "TIMER FINTIM=8.0, DELT=0.01, PRDEL=0.5\n"
      "TIMER OUTDEL=0.25, DELMIN=1.0E-6, DELMAX=0.125\n"
      "Y = 1.0\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  const Timer& t = model_->runs[0].timer;
  EXPECT_EQ(*t.fintim, 8.0);
  EXPECT_EQ(*t.delt, 0.01);
  EXPECT_EQ(*t.prdel, 0.5);
  EXPECT_EQ(*t.outdel, 0.25);
  EXPECT_EQ(*t.delmin, 1.0e-6);
  EXPECT_EQ(*t.delmax, 0.125);
}

TEST_F(RunTest, MethodNames) {
  Analyze("TIMER FINTIM=1.0\nMETHOD TRAP\nY = 1.0\nEND\nMETHOD MILNE\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(model_->runs[0].method, Method::kTrapz);
  EXPECT_EQ(model_->runs[1].method, Method::kMilne);
  EXPECT_STREQ(MethodName(Method::kTrapz), "TRAPZ");
  EXPECT_STREQ(MethodName(Method::kRksdp), "RKSDP");
}

TEST_F(RunTest, UnknownAndUnsupportedMethods) {
  Analyze("TIMER FINTIM=1.0\nMETHOD RKSS\nY = 1.0\nEND\nMETHOD CENTRL\nEND\n");
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:2:8: error: unknown integration method 'RKSS'\n"
            "    2 | METHOD RKSS\n"
            "      |        ^\n"
            "deck.csmp:2:8: note: did you mean 'RKS'?\n"
            "deck.csmp:5:8: error: not supported yet: METHOD CENTRL\n"
            "    5 | METHOD CENTRL\n"
            "      |        ^\n");
}

TEST_F(RunTest, ErrorBoundsNameIntegratorOutputs) {
  Analyze(
      "TIMER FINTIM=1.0\nX = INTGRL(1.0, V)\nV = -X\nRELERR X=1.0E-4\nABSERR X=1.0E-3\n"
      "END\nRELERR V=1.0E-4\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:7:8: error: RELERR names 'V', which is not an integrator output\n"
            "    7 | RELERR V=1.0E-4\n"
            "      |        ^\n"
            "deck.csmp:7:8: note: did you mean 'X'?\n");
}

TEST_F(RunTest, ErrorBoundsAreKeptPerState) {
  Analyze("TIMER FINTIM=1.0\nX = INTGRL(1.0, -X)\nRELERR X=1.0E-4\nABSERR X=1.0E-3\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  SymbolId x = model_->Find("X");
  EXPECT_EQ(model_->runs[0].relerr.at(x), 1.0e-4);
  EXPECT_EQ(model_->runs[0].abserr.at(x), 1.0e-3);
}

TEST_F(RunTest, PrintChecksNamesAndDropsTime) {
  Analyze("TIMER FINTIM=1.0\nX = INTGRL(1.0, V)\nV = -X\nPRINT TIME, X, VV\nEND\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:4:16: error: PRINT names unknown variable 'VV'"}));
  Analyze("TIMER FINTIM=1.0\nX = INTGRL(1.0, V)\nV = -X\nPRINT TIME, X, DELT\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(Print(model_->runs[0]), (Lines{"X", "DELT"}));
}

TEST_F(RunTest, SeveralPrintCardsInOneBlockAddUp) {
  Analyze("TIMER FINTIM=1.0\nA = 1.0\nB = 2.0\nPRINT A\nPRINT B, A\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(Print(model_->runs[0]), (Lines{"A", "B"}));
}

// PREPARE keeps PRINT's rules: the first card of a block replaces the list in
// force, later cards add, TIME is implied, RESET PREPARE empties it.
TEST_F(RunTest, PrepareListsFollowPrintRules) {
  Analyze(
      "TIMER FINTIM=1.0\nA = 1.0\nB = 2.0\nC = 3.0\nPREPARE TIME, A\nPREPARE B, A\nPRINT C\n"
      "END\nEND\nPREPARE C\nEND\nRESET PREPARE\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 4u);
  EXPECT_EQ(Prepare(model_->runs[0]), (Lines{"A", "B"}));
  EXPECT_EQ(Print(model_->runs[0]), (Lines{"C"}));
  EXPECT_EQ(Prepare(model_->runs[1]), (Lines{"A", "B"}));  // stays in force
  EXPECT_EQ(Prepare(model_->runs[2]), (Lines{"C"}));
  EXPECT_EQ(Prepare(model_->runs[3]), Lines{});
}

TEST_F(RunTest, PrepareNamesUnknownVariables) {
  Analyze("TIMER FINTIM=1.0\nAA = 1.0\nPREPARE AB\nEND\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:3:9: error: PREPARE names unknown variable 'AB'"}));
}

TEST_F(RunTest, FixedDataTruncates) {
  Analyze(
      "TIMER FINTIM=1.0\nFIXED N\nPARAM N=3.7, R=3.7\nY = N*R\nEND\nPARAM N=(1.5, -2.9)\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->runs.size(), 3u);
  EXPECT_EQ(DataValue(model_->runs[0], "N"), 3.0);
  EXPECT_EQ(DataValue(model_->runs[0], "R"), 3.7);
  EXPECT_EQ(DataValue(model_->runs[1], "N"), 1.0);
  EXPECT_EQ(DataValue(model_->runs[2], "N"), -2.0);  // FORTRAN truncates toward zero
}

TEST_F(RunTest, OverriddenDataStillHasItsValue) {
  Analyze("TIMER FINTIM=1.0\nPARAM B=5.0\nB = 10.0\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  EXPECT_EQ(DataValue(model_->runs[0], "B"), 5.0);
}

TEST_F(RunTest, DataFirstGivenAfterEnd) {
  Analyze("TIMER FINTIM=1.0\nY = Z\nEND\nPARAM Z=1.0\nEND\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:4:7: error: 'Z' is first given a value after END; "
                               "run 1 has no value for it"}));
}

TEST_F(RunTest, RepeatCountNeedsAList) {
  Analyze("TIMER FINTIM=1.0\nPARAM A=3*2.0\nY = A\nEND\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:2:9: error: a repeat count n*v is allowed only in a "
                               "list in parentheses"}));
}

TEST_F(RunTest, TimerTakesOneValue) {
  Analyze("TIMER FINTIM=(1.0, 2.0)\nY = 1.0\nEND\n");
  // One error: "FINTIM is not set" would only repeat it.
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:1:7: error: TIMER takes one value for 'FINTIM'"}));
}

TEST_F(RunTest, FinishConditionsAddUpUntilReset) {
  Analyze(
      "Y = INTGRL(1.0, -Y)\nPARAM YS=0.2\nTIMER FINTIM=1.0\nFINISH Y=0.5, Y=YS\nEND\n"
      "FINISH Y=-1.0E-3\nEND\nRESET FINISH, PRINT\nEND\nFINISH Y .NE. 2.0\nRESET PREPARE\n"
      "END\n");
  EXPECT_EQ(Messages(), (Lines{"deck.csmp:10:8: error: FINISH X .NE. value cannot end a run "
                               "where X reaches a value: use X=value, or .GT., .GE., .LT., .LE."}));
  ASSERT_EQ(model_, std::nullopt);
}

TEST_F(RunTest, FinishTextsAndRunsInForce) {
  Analyze(
      "Y = INTGRL(1.0, -Y)\nPARAM YS=0.2\nTIMER FINTIM=1.0\nFINISH Y=0.5, Y=YS\nEND\n"
      "FINISH Y=-1.0E-3\nEND\nRESET FINISH\nEND\n");
  ASSERT_TRUE(model_);
  ASSERT_EQ(model_->finish.size(), 3u);
  EXPECT_EQ(model_->finish[0].text, "Y=0.5");
  EXPECT_EQ(model_->finish[1].text, "Y=YS");
  EXPECT_EQ(model_->finish[2].text, "Y=-0.001");
  ASSERT_EQ(model_->runs.size(), 3u);
  EXPECT_EQ(model_->runs[0].finish, (std::vector<int>{0, 1}));
  EXPECT_EQ(model_->runs[1].finish, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(model_->runs[2].finish.empty());
}

}  // namespace
}  // namespace csmp::sema::testing
