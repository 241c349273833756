// Helpers for the tests of the compiled program (eval_program_test, eval_repeat_test,
// native_code_test): sema expressions and models built by hand, so that a test states the
// model it runs.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sema/model.hpp"

namespace csmp::testing {

using sema::Builtin;
using sema::Expr;
using sema::ExprKind;
using sema::Op;

inline Expr Num(double v, bool integer = false) {
  Expr e;
  e.kind = ExprKind::kNumber;
  e.number = v;
  e.integer = integer;
  return e;
}
inline Expr Sym(sema::SymbolId id, bool integer = false) {
  Expr e;
  e.kind = ExprKind::kSymbol;
  e.symbol = id;
  e.integer = integer;
  return e;
}
inline Expr Bin(Op op, Expr a, Expr b) {
  Expr e;
  e.kind = ExprKind::kBinary;
  e.op = op;
  e.integer = a.integer && b.integer;
  e.args = {std::move(a), std::move(b)};
  return e;
}
inline Expr Neg(Expr a) {
  Expr e;
  e.kind = ExprKind::kUnary;
  e.op = Op::kNeg;
  e.args = {std::move(a)};
  return e;
}
inline Expr Call(Builtin b, std::vector<Expr> args) {
  Expr e;
  e.kind = ExprKind::kCall;
  e.builtin = b;
  e.args = std::move(args);
  return e;
}

/// A model with named symbols; the tests add the equations. Each DYNAMIC equation is on a
/// line of its own (1, 2, ...), so that a statement the code names can be told apart.
struct ModelBuilder {
  sema::Model m;
  sema::SymbolId Add(const std::string& name, sema::SymbolKind kind, bool fixed = false) {
    sema::Symbol s;
    s.name = name;
    s.kind = kind;
    s.fixed = fixed;
    m.symbols.push_back(s);
    return static_cast<sema::SymbolId>(m.symbols.size() - 1);
  }
  void Dynamic(sema::SymbolId target, Expr value) {
    sema::Equation eq{target, std::move(value), {}};
    eq.loc.line = static_cast<uint32_t>(m.dynamic.size()) + 1;
    m.dynamic.push_back(std::move(eq));
  }
};

// Y(i) = K*(X(i-1) - X(i)) for i = 2..n, states X(1..n) and Y(2..n) each in consecutive symbols;
// `odd` (0: none) is the i whose statement reads 2 instead of K.
struct LineOfStatements {
  ModelBuilder b;
  sema::SymbolId k, x1, y2;
  explicit LineOfStatements(int n, int odd = 0) {
    b.Add("TIME", sema::SymbolKind::kSystem);
    k = b.Add("K", sema::SymbolKind::kData);
    // States (not run constants, which the program computes once per run instead).
    x1 = b.Add("X1", sema::SymbolKind::kState);
    for (int i = 2; i <= n; ++i) b.Add("X" + std::to_string(i), sema::SymbolKind::kState);
    y2 = b.Add("Y2", sema::SymbolKind::kComputed);
    for (int i = 3; i <= n; ++i) b.Add("Y" + std::to_string(i), sema::SymbolKind::kComputed);
    for (int i = 2; i <= n; ++i) {
      const auto x = static_cast<sema::SymbolId>(x1 + i - 1);
      const Expr gain = i == odd ? Num(2) : Sym(k);
      b.Dynamic(static_cast<sema::SymbolId>(y2 + i - 2),
                Bin(Op::kMul, gain, Bin(Op::kSub, Sym(x - 1), Sym(x))));
    }
  }
};

}  // namespace csmp::testing
