// Expressions: precedence folding, builtin calls, INTEGER typing.
#include "sema_fixture.hpp"

namespace csmp::sema::testing {
namespace {

class ExpressionTest : public SemaTest {
 protected:
  /// Analyzes "TIMER FINTIM=1.0" + declarations + "Y = <rhs>" and returns Y's expression.
  const Expr& Rhs(const std::string& decls, const std::string& rhs) {
    Analyze("TIMER FINTIM=1.0\nPARAM A=1.0, B=2.0, C=3.0\n" + decls + "Y = " + rhs + "\nEND\n");
    EXPECT_TRUE(model_) << Diagnostics();
    if (!model_) {
      static const Expr kNone;
      return kNone;
    }
    for (const Equation& e : model_->dynamic) {
      if (Name(e.target) == "Y") return e.value;
    }
    static const Expr kNone;
    ADD_FAILURE() << "no equation for Y";
    return kNone;
  }

  /// The tree in prefix form: (op a b), names, numbers as written by %g.
  std::string Show(const Expr& e) const {
    switch (e.kind) {
      case ExprKind::kNumber: {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", e.number);
        return buf;
      }
      case ExprKind::kSymbol:
        return Name(e.symbol);
      case ExprKind::kElement:
        return "(ELEMENT " + Name(e.symbol) + " " + Show(e.args[0]) + ")";
      case ExprKind::kUserCall: {
        std::string s = "(USER";
        for (const Expr& a : e.args) s += " " + Show(a);
        return s + ")";
      }
      case ExprKind::kCall: {
        std::string s = std::string("(") + BuiltinName(e.builtin);
        for (const Expr& a : e.args) s += " " + Show(a);
        return s + ")";
      }
      case ExprKind::kUnary:
      case ExprKind::kBinary: {
        static const char* kOps[] = {"+",  "-",  "*",  "/",  "**",  "neg", "eq", "ne",
                                     "lt", "le", "gt", "ge", "and", "or",  "not"};
        std::string s = std::string("(") + kOps[static_cast<int>(e.op)];
        for (const Expr& a : e.args) s += " " + Show(a);
        return s + ")";
      }
    }
    return "?";
  }
};

TEST_F(ExpressionTest, SubtractionAndDivisionFoldLeft) {
  EXPECT_EQ(Show(Rhs("", "A - B - C")), "(- (- A B) C)");
  EXPECT_EQ(Show(Rhs("", "A/B/C")), "(/ (/ A B) C)");
}

TEST_F(ExpressionTest, PowerFoldsRight) { EXPECT_EQ(Show(Rhs("", "A**B**C")), "(** A (** B C))"); }

TEST_F(ExpressionTest, PrecedenceLevelsNest) {
  EXPECT_EQ(Show(Rhs("", "A + B*C**2")), "(+ A (* B (** C 2)))");
  EXPECT_EQ(Show(Rhs("", "(A + B)*C")), "(* (+ A B) C)");
  EXPECT_EQ(Show(Rhs("", "-A + +B")), "(+ (neg A) B)");
}

TEST_F(ExpressionTest, RelationalAndLogicalOperators) {
  EXPECT_EQ(Show(Rhs("", "A .GT. B .AND. .NOT. C .EQ. 1.0")), "(and (gt A B) (not (eq C 1)))");
}

TEST_F(ExpressionTest, BuiltinCalls) {
  EXPECT_EQ(Show(Rhs("", "AMAX1(A, B, C) + SQRT(A)")), "(+ (AMAX1 A B C) (SQRT A))");
}

TEST_F(ExpressionTest, IntegerLiteralsAndFixedNamesAreInteger) {
  EXPECT_TRUE(Rhs("", "2 + 3").integer);
  EXPECT_TRUE(Rhs("FIXED I, J\nI = 7\nJ = 2\n", "I/J").integer);
  EXPECT_TRUE(Rhs("FIXED I\nI = 7\n", "-I*2").integer);
}

TEST_F(ExpressionTest, MixedOperationsAreReal) {
  EXPECT_FALSE(Rhs("FIXED I\nI = 7\n", "I/2.0").integer);
  EXPECT_FALSE(Rhs("", "A/2").integer);
  EXPECT_FALSE(Rhs("", "2.0").integer);
  // The FORTRAN first-letter rule does not apply: IX is REAL unless FIXED.
  const Expr& e = Rhs("PARAM IX=7.0\n", "IX/2");
  EXPECT_FALSE(e.integer);
  EXPECT_FALSE(e.args.at(0).integer);
  EXPECT_FALSE(Sym("IX").fixed);
}

TEST_F(ExpressionTest, IntegerFunctionsAndGenericOnes) {
  EXPECT_TRUE(Rhs("FIXED I\nI = 7\n", "MOD(I, 2)").integer);
  EXPECT_TRUE(Rhs("", "IFIX(A)").integer);
  EXPECT_FALSE(Rhs("", "ABS(A)").integer);
  EXPECT_FALSE(Rhs("FIXED I\nI = 7\n", "FLOAT(I)").integer);
  // Comparisons give 1.0 or 0.0 (REAL) even between integers.
  EXPECT_FALSE(Rhs("FIXED I\nI = 7\n", "I .GT. 2").integer);
}

TEST_F(ExpressionTest, ArityErrorNamesFunctionAndCount) {
  Analyze("TIMER FINTIM=1.0\nY = ATAN2(1.0)\nZ = AMAX1(1.0)\nW = SQRT(1.0, 2.0)\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:2:5: error: 'ATAN2' takes 2 arguments, not 1",
                            "deck.csmp:3:5: error: 'AMAX1' takes at least 2 arguments, not 1",
                            "deck.csmp:4:5: error: 'SQRT' takes 1 argument, not 2"}));
}

TEST_F(ExpressionTest, UnknownFunctionSuggestsABuiltin) {
  // One edit away (ClosestName allows one edit per three characters).
  Analyze("TIMER FINTIM=1.0\nY = SQRTT(2.0)\nEND\n");
  EXPECT_FALSE(model_);
  EXPECT_EQ(Diagnostics(),
            "deck.csmp:2:5: error: unknown function 'SQRTT'\n"
            "    2 | Y = SQRTT(2.0)\n"
            "      |     ^\n"
            "deck.csmp:2:5: note: did you mean 'SQRT'?\n");
}

TEST_F(ExpressionTest, UnknownFunctionWithNothingClose) {
  Analyze("TIMER FINTIM=1.0\nY = QQQQQQ(2.0)\nEND\n");
  EXPECT_EQ(Messages(),
            (std::vector<std::string>{"deck.csmp:2:5: error: unknown function 'QQQQQQ'"}));
  EXPECT_TRUE(diag_.diagnostics().at(0).notes.empty());
}

TEST_F(ExpressionTest, ModeIntegratorInsideAnExpression) {
  Analyze("TIMER FINTIM=1.0\nY = 2.0*MODINT(0.0, 1.0, 0.0, TIME)\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:2:9: error: MODINT must be the whole right-hand side of "
                            "its statement, as in Y = MODINT(IC, X1, X2, X3)"}));
}

TEST_F(ExpressionTest, TwoOutputBlockInsideAnExpression) {
  Analyze("TIMER FINTIM=1.0\nY = 1.0 + OUTSW(TIME, 2.0)\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:2:11: error: 'OUTSW' has two outputs: write it as the "
                            "whole statement Y1, Y2 = OUTSW(...)"}));
}

TEST_F(ExpressionTest, TwoOutputsOfAOneOutputBlock) {
  Analyze("TIMER FINTIM=1.0\nA, B = LIMIT(0.0, 1.0, TIME)\nEND\n");
  EXPECT_EQ(Messages(),
            (std::vector<std::string>{"deck.csmp:2:8: error: 'LIMIT' has 1 output, not 2"}));
}

TEST_F(ExpressionTest, OutswGivesTwoSortedEquations) {
  Analyze("TIMER FINTIM=1.0\nC = A + B\nA, B = OUTSW(X, 2.0)\nX = TIME\nEND\n");
  ASSERT_TRUE(model_) << Messages().size();
  ASSERT_EQ(model_->dynamic.size(), 4u);
  EXPECT_EQ(model_->symbols[model_->dynamic[0].target].name, "X");
  EXPECT_EQ(model_->symbols[model_->dynamic[1].target].name, "A");
  EXPECT_EQ(model_->symbols[model_->dynamic[2].target].name, "B");
  EXPECT_EQ(model_->symbols[model_->dynamic[3].target].name, "C");
}

TEST_F(ExpressionTest, AfgenNeedsAFunctionTable) {
  Analyze(
      "TIMER FINTIM=1.0\nFUNCTION CURVE=0.,0.,1.,1.\nY = AFGEN(CURVF, TIME)\n"
      "Z = AFGEN(2.0*TIME, TIME)\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:3:11: error: no FUNCTION card gives the table 'CURVF'",
                            "deck.csmp:4:11: error: the first argument of 'AFGEN' must be the "
                            "name of a FUNCTION table"}));
  EXPECT_EQ(diag_.diagnostics().at(0).notes.at(0).message, "did you mean 'CURVE'?");
}

TEST_F(ExpressionTest, FunctionCardsAreChecked) {
  Analyze(
      "TIMER FINTIM=1.0\nFUNCTION A=0.,0.,1.\nFUNCTION B=0.,0.,2.,1.,1.,3.\n"
      "FUNCTION C=0.,0.\nFUNCTION D=0.,0.,1.,1.\n"
      "Y = AFGEN(A, TIME) + AFGEN(B, TIME) + AFGEN(C, TIME) + NLFGEN(D, TIME)\nEND\n");
  EXPECT_EQ(Messages(),
            (std::vector<std::string>{
                "deck.csmp:2:1: error: FUNCTION A has an odd number of values (3): it needs x, "
                "y pairs",
                "deck.csmp:3:1: error: FUNCTION B: x must increase, but point 3 has x = 1 after 2",
                "deck.csmp:4:1: error: FUNCTION C needs at least 2 points, not 1",
                "deck.csmp:6:63: error: NLFGEN needs at least 3 points, but FUNCTION D has 2"}));
}

TEST_F(ExpressionTest, TableFirstGivenAfterEnd) {
  Analyze("TIMER FINTIM=1.0\nY = AFGEN(F, TIME)\nEND\nFUNCTION F=0.,0.,1.,1.\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:2:11: error: table 'F' has no FUNCTION card in run 1; its "
                            "first FUNCTION card comes after END"}));
}

TEST_F(ExpressionTest, IntgrlInsideAnExpression) {
  Analyze("TIMER FINTIM=1.0\nY = 2.0*INTGRL(0.0, 1.0)\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:2:9: error: INTGRL must be the whole right-hand side "
                            "of its statement, as in Y = INTGRL(IC, RATE)"}));
}

TEST_F(ExpressionTest, IntgrlOutsideDynamic) {
  Analyze("TIMER FINTIM=1.0\nINITIAL\nY = INTGRL(0.0, 1.0)\nDYNAMIC\nZ = Y\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:3:5: error: INTGRL is allowed only in DYNAMIC, not in "
                            "INITIAL"}));
}

TEST_F(ExpressionTest, IntgrlArity) {
  Analyze("TIMER FINTIM=1.0\nY = INTGRL(0.0, 1.0, 2.0, 5)\nEND\n");
  EXPECT_EQ(Messages(),
            (std::vector<std::string>{"deck.csmp:2:5: error: 'INTGRL' takes 2 arguments (IC, "
                                      "RATE), or 3 for an array integrator (IC, RATE, N), not 4"}));
  // Three arguments are the array integrator, which names arrays.
  Analyze("TIMER FINTIM=1.0\nY = INTGRL(0.0, 1.0, 5)\nEND\n");
  EXPECT_EQ(Messages(), (std::vector<std::string>{
                            "deck.csmp:2:5: error: an array integrator names three arrays, as in "
                            "Y = INTGRL(IC, RATE, 5)"}));
}

TEST_F(ExpressionTest, IntgrlArgumentsAreAnyExpressions) {
  Analyze(
      "TIMER FINTIM=1.0\nPARAM K=2.0, X0=1.0\n"
      "X = INTGRL(2.0*X0 + 1.0, -K*X + SIN(TIME))\nEND\n");
  ASSERT_TRUE(model_) << Diagnostics();
  ASSERT_EQ(model_->integrators.size(), 1u);
  EXPECT_EQ(Show(model_->integrators[0].ic), "(+ (* 2 X0) 1)");
  EXPECT_EQ(Show(model_->integrators[0].rate), "(+ (neg (* K X)) (SIN TIME))");
  EXPECT_EQ(Sym("X").kind, SymbolKind::kState);
}

}  // namespace
}  // namespace csmp::sema::testing
