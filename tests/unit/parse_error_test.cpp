// Syntax errors: one diagnostic per bad statement, at the exact failure
// position, compared as the whole rendered text (csmp::Render).
#include "parse_test_support.hpp"

namespace csmp::parse::testing {
namespace {

// The rendered form of one error at `col` of the single card `card`.
std::string At(const std::string& card, int col, const std::string& message) {
  return "t.csmp:1:" + std::to_string(col) + ": error: " + message + "\n    1 | " + card +
         "\n      | " + std::string(static_cast<size_t>(col - 1), ' ') + "^\n";
}

TEST(ParseError, MissingOperand) {
  EXPECT_EQ(ErrorsOf("Y = A +"), At("Y = A +", 8, "expected expression"));
  EXPECT_EQ(ErrorsOf("Y = "), At("Y = ", 4, "expected expression"));
}

TEST(ParseError, ComparisonsDoNotChain) {
  // One relational operator per level: the second .LT. is where the statement stops.
  EXPECT_EQ(ErrorsOf("Y = A .LT. B .LT. C\n"),
            "t.csmp:1:14: error: expected end of statement\n"
            "    1 | Y = A .LT. B .LT. C\n"
            "      |              ^\n");
}

TEST(ParseError, StarEqualsIsNoMultiplication) {
  EXPECT_EQ(ErrorsOf("Y = A *= B\n"),
            "t.csmp:1:7: error: expected end of statement\n"
            "    1 | Y = A *= B\n"
            "      |       ^\n");
}

TEST(ParseError, MissingSubscript) {
  EXPECT_EQ(ErrorsOf("Z( ) = 1.0\n"),
            "t.csmp:1:4: error: expected subscript\n"
            "    1 | Z( ) = 1.0\n"
            "      |    ^\n");
}

TEST(ParseError, MissingClosingParenthesis) {
  EXPECT_EQ(ErrorsOf("Y = (A + B"), At("Y = (A + B", 11, "expected ')'"));
  EXPECT_EQ(ErrorsOf("Y = F(A B)"), At("Y = F(A B)", 9, "expected ',' or ')'"));
}

TEST(ParseError, MissingEqualsNamesTheItem) {
  EXPECT_EQ(ErrorsOf("TIMER FINTIM 10."),
            At("TIMER FINTIM 10.", 14, "expected '=' after 'FINTIM'"));
  EXPECT_EQ(ErrorsOf("PROCEDURE A,B NAME(X)"),
            At("PROCEDURE A,B NAME(X)", 15, "expected '=' after 'B'"));
}

TEST(ParseError, UnknownStatementSuggestsKeyword) {
  EXPECT_EQ(ErrorsOf("PRNT X, Y"), At("PRNT X, Y", 1, "unknown statement 'PRNT'") +
                                       "t.csmp:1:1: note: did you mean 'PRINT'?\n");
  // Too far from every keyword: no note.
  EXPECT_EQ(ErrorsOf("XYZZY Q"), At("XYZZY Q", 1, "unknown statement 'XYZZY'"));
  // A keyword glued to the next word is no keyword.
  EXPECT_EQ(ErrorsOf("PRINTX Y"), At("PRINTX Y", 1, "unknown statement 'PRINTX'") +
                                      "t.csmp:1:1: note: did you mean 'PRINT'?\n");
}

TEST(ParseError, TrailingGarbage) {
  EXPECT_EQ(ErrorsOf("END X"), At("END X", 5, "expected end of statement"));
  EXPECT_EQ(ErrorsOf("PRINT X Y"), At("PRINT X Y", 9, "expected end of statement"));
  EXPECT_EQ(ErrorsOf("Y = 3X"), At("Y = 3X", 6, "expected end of statement"));
}

TEST(ParseError, DataValueMustBeNumber) {
  EXPECT_EQ(ErrorsOf("PARAM A=B"), At("PARAM A=B", 9, "expected number"));
  EXPECT_EQ(ErrorsOf("PARAM K=(0.1, X)"), At("PARAM K=(0.1, X)", 15, "expected number"));
  EXPECT_EQ(ErrorsOf("PARAM K=(0.1 0.2)"), At("PARAM K=(0.1 0.2)", 14, "expected ',' or ')'"));
}

TEST(ParseError, MissingName) {
  EXPECT_EQ(ErrorsOf("METHOD"), At("METHOD", 7,
                                   "METHOD needs the name of a method: RKS, RKSDP, MILNE, "
                                   "STIFF, RKSFX, RECT, TRAPZ, SIMP or ADAMS"));
  EXPECT_EQ(ErrorsOf("PRINT 3"), At("PRINT 3", 7, "expected name"));
  EXPECT_EQ(ErrorsOf("CALL (X)"), At("CALL (X)", 6, "expected name"));
}

TEST(ParseError, FinishNeedsRelation) {
  EXPECT_EQ(ErrorsOf("FINISH X 5"), At("FINISH X 5", 10, "expected '=' or relational operator"));
}

TEST(ParseError, GoNeedsTo) {
  EXPECT_EQ(ErrorsOf("GO 10"), At("GO 10", 4, "expected 'TO' after 'GO'"));
}

TEST(ParseError, FunctionPairs) {
  EXPECT_EQ(ErrorsOf("FUNCTION F=(0.,1.),(2.)"), At("FUNCTION F=(0.,1.),(2.)", 23, "expected ','"));
}

TEST(ParseError, NotAStatement) {
  EXPECT_EQ(ErrorsOf("+X = 1"), At("+X = 1", 1, "expected statement"));
}

TEST(ParseError, ErrorOnContinuationCardPointsThere) {
  // The failure is on card 2: its position comes from the location map.
  EXPECT_EQ(ErrorsOf("Y = A + ...\n    * B\n"),
            "t.csmp:2:5: error: expected expression\n    2 |     * B\n      |     ^\n");
}

TEST(ParseError, EveryBadStatementIsReported) {
  auto p = ParseDeckText("Y = (A\nX = 1.\nPRNT X\nZ = 2.\n");
  EXPECT_EQ(p->diag.error_count(), 2);
  EXPECT_EQ(p->deck.statements.size(), 2u);  // X and Z
  EXPECT_EQ(p->Errors(), At("Y = (A", 7, "expected ')'") +
                             "t.csmp:3:1: error: unknown statement 'PRNT'\n    3 | PRNT X\n"
                             "      | ^\nt.csmp:3:1: note: did you mean 'PRINT'?\n");
}

}  // namespace
}  // namespace csmp::parse::testing

namespace csmp::parse::testing {
namespace {

TEST(ParseError, NestingIsBounded) {
  // 100 levels parse; 101 are refused with one diagnostic instead of deep recursion.
  // Cards hold 72 columns, so the 100 levels are spread over five cards.
  std::string ok = "Y = ...\n" + std::string(50, '(') + " ...\n" + std::string(50, '(') +
                   " ...\nX" + std::string(50, ')') + " ...\n" + std::string(50, ')') + "\n";
  EXPECT_EQ(Show(As<ast::Assignment>(One(ok)).value), "X");
  std::string deep;
  for (int i = 0; i < 30; ++i) deep += "(((( ...\n";
  deep = "Y = ...\n" + deep + "X\n";
  auto p = ParseDeckText(deep);
  ASSERT_EQ(p->diag.error_count(), 1);
  EXPECT_EQ(p->diag.diagnostics()[0].message,
            "statement nested too deeply (more than 100 levels of parentheses, '**' and "
            "'.NOT.')");
}

}  // namespace
}  // namespace csmp::parse::testing
