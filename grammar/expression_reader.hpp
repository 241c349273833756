// FORTRAN expressions read by recursive descent, one function per precedence level,
// lowest first:
//   .OR.  <  .AND.  <  .NOT.  <  relational  <  + - (binary and unary)  <  * /  <  **
//
// This is the expression grammar of csmp.ebnf, with the assignment (targets '='
// expression) and subscripts built on it. The statement grammar (X3) reaches it through
// primitives of expression_def.hpp and statement_def.hpp. It is written by hand because
// the same grammar as X3 rules, seven levels deep with an attribute built and moved at
// each, cost 15 000 machine instructions per expression and a third of the whole front
// end (docs/performance.md).
//
// What it keeps from the rules it replaces, exactly:
// - The tree: each level is `operand (op operand)*` into one ast::Expression, and a
//   level without an operator is its operand alone, so `X` is not wrapped seven times.
//   '**' is right-associative and nested (2**3**2 is 2**(3**2)); at most one relational
//   operator per level (A .LT. B .LT. C stops before the second); unary minus at the
//   additive level (-A**2 is -(A**2), -A*B is -(A*B)), and after '*', '/' or '**'
//   (A*-B, A**-B: the sign binds the following power only). A parenthesised operand is
//   an Expression operand, so `(X)` stays visible to sema.
// - Positions: every node at its first character after blanks (an Operation at its
//   operator, a Unary at its sign, an Expression at its first operand).
// - Failures: where a rule of the old grammar stopped with an expectation failure, this
//   throws x3::expectation_failure with the same position and name: "expression" right
//   after an operator or '(' (before any blanks), "argument" right after a ',' of an
//   argument list, "')'" where the closing parenthesis is missing (after blanks). The
//   statement rule's error handler takes it as before.
// - Otherwise a function that cannot read its construct returns false and leaves the
//   position where it was; on success the position is just after the last character read
//   (trailing blanks are left to whatever comes next).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "grammar/ast.hpp"
#include "grammar/common.hpp"
#include "grammar/config.hpp"

namespace csmp::grammar {

class ExpressionReader {
 public:
  using It = iterator_type;

  ExpressionReader(It last, const ParseState& state) : last_(last), state_(state) {}

  /// A whole expression (the lowest level) as an ast::Expression.
  bool Expression(It& p, ast::Expression& out) const {
    const It s = Skip(p);
    ast::Operand o;
    if (!Or(p, o)) return false;
    if (auto* e = boost::get<x3::forward_ast<ast::Expression>>(&o.get())) {
      out = std::move(e->get());
    } else {
      out = ast::Expression{};
      out.first = std::move(o);
    }
    out.loc = At(s);
    return true;
  }

  /// '(' [arguments] ')' after a call's name: `()` has none; an omitted argument (as in
  /// PRTPLT Z(,4.0) or F(A,)) is an Expression whose first is Nil.
  bool CallArgs(It& p, std::vector<ast::Expression>& out) const {
    const It open = Skip(p);
    if (!At(open, '(')) return false;
    It q = open + 1;
    std::vector<ast::Expression> args;
    ast::Expression first;
    if (Expression(q, first)) {
      args.push_back(std::move(first));
      ArgumentTail(q, args);
    } else if (It at = Skip(q); At(at, ',')) {
      // An omitted first argument counts only before a ',': `()` is no argument at all.
      args.push_back(Omitted(at));
      ArgumentTail(q, args);
    }
    const It close = Skip(q);
    if (!At(close, ')')) Fail(close, "')'");
    p = close + 1;
    out = std::move(args);
    return true;
  }

  /// '(' subscript {',' subscript} ')' of an array element or TABLE item; false if no '('.
  bool Subscripts(It& p, std::vector<ast::Expression>& out) const {
    const It open = Skip(p);
    if (!At(open, '(')) return false;
    std::vector<ast::Expression> subscripts;
    It q = open + 1;
    for (;;) {
      const It at = q;
      ast::Expression e;
      if (!Expression(q, e)) Fail(at, "subscript");
      subscripts.push_back(std::move(e));
      const It comma = Skip(q);
      if (!At(comma, ',')) break;
      q = comma + 1;
    }
    const It close = Skip(q);
    if (!At(close, ')')) Fail(close, "')'");
    p = close + 1;
    out = std::move(subscripts);
    return true;
  }

  /// Looks ahead, consuming nothing: NAME [(...)] {, NAME [(...)]} '=' and not '==', the
  /// shape that makes a statement an assignment (PRINTX=1 assigns PRINTX; PARAM A=1 is a
  /// data statement). The parentheses need only balance here.
  bool AssignmentShape(It p) const {
    for (;;) {
      const It n = Skip(p);
      if (!NameAt(n)) return false;
      p = NameEnd(n);
      if (It open = Skip(p), close; At(open, '(') && Balanced(open, close)) p = close;
      const It comma = Skip(p);
      if (!At(comma, ',')) break;
      const It next = Skip(comma + 1);
      if (!NameAt(next)) break;
      p = comma + 1;
    }
    const It eq = Skip(p);
    return At(eq, '=') && !At(Skip(eq + 1), '=');
  }

  /// target {',' target} '=' expression, a target being NAME [subscripts].
  bool Assignment(It& p, ast::Assignment& out) const {
    ast::Assignment a;
    It q = p;
    for (;;) {
      const It t = Skip(q);
      if (!NameAt(t)) break;
      It e = NameEnd(t);
      ast::Target target;
      target.loc = target.name.loc = At(t);
      target.name.name.assign(t, e);
      Subscripts(e, target.subscripts);  // none without a '('
      a.targets.push_back(std::move(target));
      q = e;
      // A ',' continues the list only before another name.
      const It comma = Skip(q);
      if (!At(comma, ',')) break;
      const It next = Skip(comma + 1);
      if (!NameAt(next)) break;
      q = comma + 1;
    }
    if (a.targets.empty()) return false;
    const It eq = Skip(q);
    if (!At(eq, '=')) Fail(eq, "'='");
    It r = eq + 1;
    if (!Expression(r, a.value)) Fail(eq + 1, "expression");
    a.loc = At(Skip(p));
    p = r;
    out = std::move(a);
    return true;
  }

 private:
  /// A group from `open` ('(') to its matching ')'; `close` is just past it.
  bool Balanced(It open, It& close) const {
    int depth = 0;
    for (It i = open; i != last_; ++i) {
      if (*i == '(') {
        ++depth;
      } else if (*i == ')' && --depth == 0) {
        close = i + 1;
        return true;
      }
    }
    return false;
  }

  [[noreturn]] static void Fail(It where, const char* which) {
    throw x3::expectation_failure<It>(where, which);
  }

  It Skip(It p) const {
    while (p != last_ && *p == ' ') ++p;
    return p;
  }
  SourceLoc At(It p) const { return state_.At(p); }
  bool At(It p, char c) const { return p != last_ && *p == c; }
  /// A name starts at p (a letter), and where it ends (letters and digits).
  bool NameAt(It p) const { return p != last_ && IsAlpha(*p); }
  It NameEnd(It p) const {
    while (p != last_ && IsAlnum(*p)) ++p;
    return p;
  }
  bool At(It p, std::string_view word) const {
    return static_cast<size_t>(last_ - p) >= word.size() &&
           std::string_view(&*p, word.size()) == word;
  }

  template <typename T>
  static ast::Operand Node(T&& node) {
    return ast::Operand(std::forward<T>(node));
  }
  static ast::Unary MakeUnary(SourceLoc loc, ast::OpCode op, ast::Operand operand) {
    ast::Unary u;
    u.loc = loc;
    u.op = op;
    u.operand = std::move(operand);
    return u;
  }

  /// One level: `sub (op rhs)*`, at most `max_ops` operators; `op(t)` gives the length
  /// of an operator of this level at t (0: none) and its code.
  template <typename Sub, typename Op, typename Rhs>
  bool Level(It& p, ast::Operand& out, Sub sub, Op op, Rhs rhs, size_t max_ops) const {
    const It s = Skip(p);
    It q = p;
    // The first operand goes straight into `out`: most levels have no operator, and an
    // operand moved up through seven levels costs a variant move at each. The level's
    // node is made only when an operator follows (Operators).
    if (!(this->*sub)(q, out)) return false;
    const It t = Skip(q);
    ast::OpCode code{};
    const size_t n = max_ops == 0 ? 0 : (this->*op)(t, code);
    if (n != 0) return Operators(p, out, s, t, n, code, op, rhs, max_ops);
    p = q;
    return true;
  }

  /// The rest of Level once an operator of length n and code `code` is found at t.
  template <typename Op, typename Rhs>
  bool Operators(It& p, ast::Operand& out, It s, It t, size_t n, ast::OpCode code, Op op, Rhs rhs,
                 size_t max_ops) const {
    ast::Expression level;
    It q;
    for (;;) {
      It r = t + static_cast<std::ptrdiff_t>(n);
      ast::Operation operation;
      operation.loc = At(t);
      operation.op = code;
      if (!(this->*rhs)(r, operation.operand))
        Fail(t + static_cast<std::ptrdiff_t>(n), "expression");
      level.rest.push_back(std::move(operation));
      q = r;
      if (level.rest.size() >= max_ops) break;
      t = Skip(q);
      code = {};
      n = (this->*op)(t, code);
      if (n == 0) break;
    }
    p = q;
    level.first = std::move(out);
    level.loc = At(s);
    out = Node(std::move(level));
    return true;
  }

  bool Or(It& p, ast::Operand& out) const {
    return Level(p, out, &ExpressionReader::And, &ExpressionReader::OrOp, &ExpressionReader::And,
                 SIZE_MAX);
  }
  bool And(It& p, ast::Operand& out) const {
    return Level(p, out, &ExpressionReader::Not, &ExpressionReader::AndOp, &ExpressionReader::Not,
                 SIZE_MAX);
  }
  /// .NOT. applies to a whole relational level, and may repeat.
  bool Not(It& p, ast::Operand& out) const {
    const It t = Skip(p);
    if (!At(t, ".NOT.")) return Relational(p, out);
    It r = t + 5;
    ast::Operand operand;
    if (!Not(r, operand)) Fail(t + 5, "expression");
    out = Node(MakeUnary(At(t), ast::OpCode::kNot, std::move(operand)));
    p = r;
    return true;
  }
  bool Relational(It& p, ast::Operand& out) const {
    return Level(p, out, &ExpressionReader::Additive, &ExpressionReader::RelOp,
                 &ExpressionReader::Additive, 1);
  }
  bool Additive(It& p, ast::Operand& out) const {
    return Level(p, out, &ExpressionReader::AddOperand, &ExpressionReader::AddOp,
                 &ExpressionReader::AddOperand, SIZE_MAX);
  }
  /// [sign] multiplicative level: -A*B is -(A*B).
  bool AddOperand(It& p, ast::Operand& out) const {
    return Signed(p, out, &ExpressionReader::Multiplicative);
  }
  bool Multiplicative(It& p, ast::Operand& out) const {
    return Level(p, out, &ExpressionReader::Power, &ExpressionReader::MulOp,
                 &ExpressionReader::PowerOperand, SIZE_MAX);
  }
  /// The operand after '*', '/' or '**': [sign] power.
  bool PowerOperand(It& p, ast::Operand& out) const {
    return Signed(p, out, &ExpressionReader::Power);
  }
  bool Power(It& p, ast::Operand& out) const {
    return Level(p, out, &ExpressionReader::Primary, &ExpressionReader::PowOp,
                 &ExpressionReader::PowerOperand, 1);
  }

  /// A sign and then `sub`, as a Unary; else `sub` alone.
  template <typename Sub>
  bool Signed(It& p, ast::Operand& out, Sub sub) const {
    const It t = Skip(p);
    if (At(t, '+') || At(t, '-')) {
      It r = t + 1;
      ast::Operand operand;
      if (!(this->*sub)(r, operand)) return false;  // nothing else starts with a sign
      out = Node(
          MakeUnary(At(t), *t == '-' ? ast::OpCode::kNeg : ast::OpCode::kPlus, std::move(operand)));
      p = r;
      return true;
    }
    return (this->*sub)(p, out);
  }

  /// number | NAME(args) | NAME | '(' expression ')'
  bool Primary(It& p, ast::Operand& out) const {
    const It t = Skip(p);
    if (t == last_) return false;
    if (ScannedNumber n = ScanNumber(Rest(t, last_)); n.length != 0) {
      ast::Number number;
      number.loc = At(t);
      number.value = n.value;
      number.integer = n.integer;
      out = number;
      p = t + static_cast<std::ptrdiff_t>(n.length);
      return true;
    }
    if (NameAt(t)) {
      It e = NameEnd(t);
      ast::Identifier name;
      name.loc = At(t);
      name.name.assign(t, e);
      if (It open = Skip(e); At(open, '(')) {
        ast::Call call;
        call.loc = name.loc;
        call.function = std::move(name);
        CallArgs(e, call.args);  // reads through ')' or fails with an expectation
        out = Node(std::move(call));
      } else {
        out = std::move(name);
      }
      p = e;
      return true;
    }
    if (*t != '(') return false;
    // '(' expression ')': the expression as Expression() makes it, kept as an Expression
    // operand. Read at the lowest level directly, so that an inner level with operators
    // keeps the node it already has rather than being moved out of it and wrapped again.
    It r = t + 1;
    ast::Operand inner;
    if (!Or(r, inner)) Fail(t + 1, "expression");
    const It close = Skip(r);
    if (!At(close, ')')) Fail(close, "')'");
    if (auto* e = boost::get<x3::forward_ast<ast::Expression>>(&inner.get())) {
      e->get().loc = At(Skip(t + 1));
      out = std::move(inner);
    } else {
      ast::Expression wrapped;
      wrapped.first = std::move(inner);
      wrapped.loc = At(Skip(t + 1));
      out = Node(std::move(wrapped));
    }
    p = close + 1;
    return true;
  }

  /// (',' argument)* after the first argument; an argument left out before ',' or ')'
  /// is an omitted one.
  void ArgumentTail(It& q, std::vector<ast::Expression>& args) const {
    for (;;) {
      const It comma = Skip(q);
      if (!At(comma, ',')) return;
      It r = comma + 1;
      ast::Expression arg;
      if (Expression(r, arg)) {
        args.push_back(std::move(arg));
      } else if (It at = Skip(r); At(at, ',') || At(at, ')')) {
        args.push_back(Omitted(at));
      } else {
        Fail(comma + 1, "argument");
      }
      q = r;
    }
  }
  ast::Expression Omitted(It at) const {
    ast::Expression e;
    e.loc = At(at);
    return e;
  }

  // --- operators: the length at t (0: none) and the code

  size_t OrOp(It t, ast::OpCode& op) const {
    op = ast::OpCode::kOr;
    return At(t, ".OR.") ? 4 : 0;
  }
  size_t AndOp(It t, ast::OpCode& op) const {
    op = ast::OpCode::kAnd;
    return At(t, ".AND.") ? 5 : 0;
  }
  size_t RelOp(It t, ast::OpCode& op) const {
    using ast::OpCode;
    if (t == last_) return 0;
    if (*t == '.') {
      static constexpr std::pair<std::string_view, OpCode> kDotted[] = {
          {".EQ.", OpCode::kEq}, {".NE.", OpCode::kNe}, {".LT.", OpCode::kLt},
          {".LE.", OpCode::kLe}, {".GT.", OpCode::kGt}, {".GE.", OpCode::kGe}};
      for (auto [word, code] : kDotted)
        if (At(t, word)) return op = code, 4;
      return 0;
    }
    const bool eq = At(t + 1, '=');
    switch (*t) {
      case '=':
        return eq ? (op = OpCode::kEq, 2) : 0;
      case '/':
        return eq ? (op = OpCode::kNe, 2) : 0;
      case '<':
        return eq ? (op = OpCode::kLe, 2) : (op = OpCode::kLt, 1);
      case '>':
        return eq ? (op = OpCode::kGe, 2) : (op = OpCode::kGt, 1);
      default:
        return 0;
    }
  }
  size_t AddOp(It t, ast::OpCode& op) const {
    if (At(t, '+')) return op = ast::OpCode::kAdd, 1;
    if (At(t, '-')) return op = ast::OpCode::kSub, 1;
    return 0;
  }
  /// '*' or '/', but not the start of '**', '*=' or '/='.
  size_t MulOp(It t, ast::OpCode& op) const {
    if (!At(t, '*') && !At(t, '/')) return 0;
    if (At(t + 1, '*') || At(t + 1, '=')) return 0;
    op = *t == '*' ? ast::OpCode::kMul : ast::OpCode::kDiv;
    return 1;
  }
  size_t PowOp(It t, ast::OpCode& op) const {
    op = ast::OpCode::kPow;
    return At(t, "**") ? 2 : 0;
  }

  It last_;
  const ParseState& state_;
};

}  // namespace csmp::grammar
