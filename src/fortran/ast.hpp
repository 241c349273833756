// FORTRAN AST: what the parser gives the compiler. Names are upper case.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/source.hpp"
#include "fortran/format.hpp"
#include "fortran/fortran.hpp"

namespace csmp::fortran::ast {

enum class Op {
  kAdd,
  kSub,
  kMul,
  kDiv,
  kPow,
  kNeg,
  kPlus,
  kLt,
  kLe,
  kEq,
  kNe,
  kGt,
  kGe,
  kAnd,
  kOr,
  kNot,
};

struct Expr {
  enum class Kind { kInt, kReal, kLogical, kName, kApply, kUnary, kBinary };
  Kind kind = Kind::kInt;
  int64_t ival = 0;  ///< kInt, kLogical (1 or 0)
  double rval = 0;   ///< kReal
  std::string name;  ///< kName, kApply (array element or function reference)
  Op op = Op::kAdd;
  std::vector<Expr> args;  ///< kApply arguments, unary/binary operands
  SourceLoc loc;
};

/// A WRITE list item: an expression or an implied DO (items, V = e1, e2 [, e3]).
struct IoItem {
  Expr expr;
  bool implied_do = false;
  std::vector<IoItem> items;
  std::string var;
  SourceLoc var_loc;
  std::vector<Expr> bounds;
};

struct Declarator {
  std::string name;
  SourceLoc loc;
  std::vector<Expr> dims;  ///< empty: scalar
};

struct Stmt {
  enum class Kind {
    kAssign,
    kGoto,
    kComputedGoto,
    kArithIf,
    kLogicalIf,
    kDo,
    kContinue,
    kReturn,
    kStop,
    kCall,
    kWrite,
    kFormat,
    kDimension,
    kTypeDecl,
    kCommon,
    kEnd,
  };
  Kind kind = Kind::kContinue;
  int label = 0;
  SourceLoc loc;
  Expr lhs;                 ///< kAssign target
  Expr expr;                ///< kAssign value; IF / computed GO TO selector; WRITE unit
  std::vector<int> labels;  ///< GO TO targets, arithmetic IF (3), DO terminal, WRITE format
  std::vector<SourceLoc> label_locs;
  std::string name;  ///< kCall subroutine; kDo variable
  SourceLoc name_loc;
  std::vector<Expr> args;           ///< kCall arguments; kDo start, end [, step]
  std::unique_ptr<Stmt> body;       ///< kLogicalIf
  std::vector<IoItem> items;        ///< kWrite
  Format format;                    ///< kFormat
  Type decl_type = Type::kReal;     ///< kTypeDecl
  std::vector<Declarator> decls;    ///< kDimension, kTypeDecl, kCommon
  std::vector<std::string> blocks;  ///< kCommon: each of decls' block ("" = blank COMMON)
};

struct Unit {
  std::string name;
  SourceLoc loc;
  UnitKind kind = UnitKind::kFunction;
  bool typed = false;  ///< REAL FUNCTION / INTEGER FUNCTION
  Type type = Type::kReal;
  std::vector<std::string> dummies;
  std::vector<SourceLoc> dummy_locs;
  std::vector<Stmt> body;  ///< END included
  bool incomplete = false;  ///< a statement of the body had an error and is not in it
};

}  // namespace csmp::fortran::ast
