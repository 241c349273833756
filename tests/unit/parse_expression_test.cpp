// Expression grammar: precedence, associativity, number forms, calls.
//
// Expected trees are written by hand from FORTRAN's rules (lowest first:
// .OR. .AND. .NOT. relational, + -, * /, **; '**' right-associative and above
// unary minus). Show() prints one precedence level as "(a op b op c)", a number
// with a trailing "i" when it is an integer constant.
#include "parse_test_support.hpp"

namespace csmp::parse::testing {
namespace {

TEST(ParseExpression, MultiplicationBindsTighterThanAddition) {
  EXPECT_EQ(Expr("A+B*C"), "(A + (B * C))");
  EXPECT_EQ(Expr("A*B+C"), "((A * B) + C)");
}

TEST(ParseExpression, SameLevelOperatorsStayInOneLevelLeftToRight) {
  EXPECT_EQ(Expr("A-B-C"), "(A - B - C)");
  EXPECT_EQ(Expr("A/B*C"), "(A / B * C)");
}

TEST(ParseExpression, PowerIsRightAssociativeAndNested) {
  // 2**3**2 = 2**(3**2) = 512, not (2**3)**2 = 64: each '**' level has one operation.
  ast::Expression e = As<ast::Assignment>(One("Y = 2**3**2")).value;
  ASSERT_EQ(e.rest.size(), 1u);
  EXPECT_EQ(e.rest[0].op, ast::OpCode::kPow);
  EXPECT_EQ(Show(e), "(2i ** (3i ** 2i))");
  EXPECT_EQ(Expr("A**B*C"), "((A ** B) * C)");
}

TEST(ParseExpression, UnaryMinusIsBelowPower) {
  EXPECT_EQ(Expr("-A**2"), "(- (A ** 2i))");
  EXPECT_EQ(Expr("-A*B"), "(- (A * B))");
  EXPECT_EQ(Expr("-A+B"), "((- A) + B)");
  EXPECT_EQ(Expr("+A"), "(+ A)");
}

TEST(ParseExpression, SignAfterOperatorIsAcceptedAsExtension) {
  EXPECT_EQ(Expr("A**-B"), "(A ** (- B))");
  EXPECT_EQ(Expr("A*-B"), "(A * (- B))");
  EXPECT_EQ(Expr("A - -B"), "(A - (- B))");
}

TEST(ParseExpression, ParenthesesGroup) {
  EXPECT_EQ(Expr("(A+B)*C"), "((A + B) * C)");
  EXPECT_EQ(Expr("A-(B-C)"), "(A - (B - C))");
  EXPECT_EQ(Expr("((X))"), "X");
}

TEST(ParseExpression, LogicalAndRelationalPrecedence) {
  EXPECT_EQ(Expr("A.GT.B.AND.C.LT.D.OR..NOT.E"), "(((A .GT. B) .AND. (C .LT. D)) .OR. (.NOT. E))");
  EXPECT_EQ(Expr("A+B.GT.C"), "((A + B) .GT. C)");
  EXPECT_EQ(Expr(".NOT.A.AND.B"), "((.NOT. A) .AND. B)");
  EXPECT_EQ(Expr("A.OR.B.OR.C"), "(A .OR. B .OR. C)");
}

TEST(ParseExpression, SymbolicRelationalOperators) {
  EXPECT_EQ(Expr("A>=B"), "(A .GE. B)");
  EXPECT_EQ(Expr("A<B"), "(A .LT. B)");
  EXPECT_EQ(Expr("A/=B"), "(A .NE. B)");
  EXPECT_EQ(Expr("A==B"), "(A .EQ. B)");
  EXPECT_EQ(Expr("A<=B"), "(A .LE. B)");
}

TEST(ParseExpression, NumberDoesNotSwallowDottedOperator) {
  EXPECT_EQ(Expr("1.EQ.2"), "(1i .EQ. 2i)");
  EXPECT_EQ(Expr("X.GT.1."), "(X .GT. 1)");
  EXPECT_EQ(Expr("1..AND.X"), "(1 .AND. X)");
  EXPECT_EQ(Expr("2.E1.LT.X"), "(20 .LT. X)");
}

ast::Number NumberOf(const std::string& text) {
  ast::Expression e = As<ast::Assignment>(One("Y = " + text)).value;
  EXPECT_TRUE(e.rest.empty());
  const ast::Number* n = boost::get<ast::Number>(&e.first.get());
  EXPECT_NE(n, nullptr) << text;
  return n ? *n : ast::Number{};
}

TEST(ParseExpression, NumberForms) {
  struct Case {
    const char* text;
    double value;
    bool integer;
  };
  const Case cases[] = {{"3", 3.0, true},           {"1.", 1.0, false},  {".5", 0.5, false},
                        {"1.E-3", 0.001, false},    {"1E5", 1e5, false}, {"2.5D0", 2.5, false},
                        {"12.5E+2", 1250.0, false}, {"7D-1", 0.7, false}};
  for (const Case& c : cases) {
    ast::Number n = NumberOf(c.text);
    EXPECT_DOUBLE_EQ(n.value, c.value) << c.text;
    EXPECT_EQ(n.integer, c.integer) << c.text;
  }
}

TEST(ParseExpression, Calls) {
  EXPECT_EQ(Expr("INTGRL(X0, -K*X)"), "INTGRL[X0, (- (K * X))]");
  EXPECT_EQ(Expr("F(G(X), 2)"), "F[G[X], 2i]");
  EXPECT_EQ(Expr("RNDGEN()"), "RNDGEN[]");
  EXPECT_EQ(Expr("A + F(X)**2"), "(A + (F[X] ** 2i))");
}

TEST(ParseExpression, OmittedArguments) {
  EXPECT_EQ(Expr("F(,X)"), "F[<nil>, X]");
  EXPECT_EQ(Expr("F(A,)"), "F[A, <nil>]");
  EXPECT_EQ(Expr("F(,)"), "F[<nil>, <nil>]");
  EXPECT_EQ(Expr("F( )"), "F[]");
  EXPECT_EQ(Expr("F (A , , B)"), "F[A, <nil>, B]");
}

TEST(ParseExpression, NotRepeatsAndAppliesToAWholeComparison) {
  EXPECT_EQ(Expr(".NOT..NOT.A"), "(.NOT. (.NOT. A))");
  EXPECT_EQ(Expr(".NOT. A+B .GT. C"), "(.NOT. ((A + B) .GT. C))");
}

TEST(ParseExpression, AParenthesisedOperandStaysAnExpression) {
  // Sema sees `(X)` as an Expression operand (the parenthesis as written), not as X.
  ast::Expression e = As<ast::Assignment>(One("Y = (X)*2")).value;
  ASSERT_EQ(e.rest.size(), 1u);
  const auto* inner = boost::get<ast::x3::forward_ast<ast::Expression>>(&e.first.get());
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(Show(inner->get()), "X");
  EXPECT_EQ(inner->get().loc.column, 6u);  // at X, inside the parenthesis
  EXPECT_EQ(e.loc.column, 5u);             // at '('
  EXPECT_EQ(e.rest[0].loc.column, 8u);     // at '*'
}

TEST(ParseExpression, LongNamesAndBlanks) {
  EXPECT_EQ(Expr("  VERYLONGNAME12 *  ( B1 + C ) "), "(VERYLONGNAME12 * (B1 + C))");
}

}  // namespace
}  // namespace csmp::parse::testing
