// Statement parser: joined Statements -> ast::Units. Statements are told apart
// on their blank-free text the classic way: an assignment is NAME or
// NAME(...) followed by '=' at parenthesis level 0; "DO 10 I=1,N" differs from
// the assignment "DO10I=1.N" by its comma; anything else starts with a keyword.
#include "fortran/parser.hpp"

#include <cctype>
#include <string_view>

#include "fortran/expr_parser.hpp"
#include "fortran/lexer.hpp"

namespace csmp::fortran {

namespace {

using ast::Stmt;
using Kind = ast::Stmt::Kind;

bool Starts(const std::string& s, size_t from, std::string_view word) {
  return s.compare(from, word.size(), word) == 0;
}

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Index of the ')' matching the '(' at s[open]; npos if none.
size_t MatchParen(const std::string& s, size_t open) {
  int depth = 0;
  bool quoted = false;
  for (size_t i = open; i < s.size(); ++i) {
    if (s[i] == '\'') quoted = !quoted;
    if (quoted) continue;
    if (s[i] == '(') ++depth;
    if (s[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

// Position of the first '=' at level 0 after from, or npos.
size_t TopLevel(const std::string& s, size_t from, char what) {
  int depth = 0;
  bool quoted = false;
  for (size_t i = from; i < s.size(); ++i) {
    if (s[i] == '\'') quoted = !quoted;
    if (quoted) continue;
    if (s[i] == '(') ++depth;
    if (s[i] == ')') --depth;
    if (depth == 0 && s[i] == what) return i;
  }
  return std::string::npos;
}

// NAME or NAME(...) exactly filling s[from, eq).
bool IsReference(const std::string& s, size_t from, size_t eq) {
  if (from >= eq || !std::isalpha(static_cast<unsigned char>(s[from]))) return false;
  size_t i = from;
  while (i < eq && std::isalnum(static_cast<unsigned char>(s[i]))) ++i;
  if (i == eq) return true;
  return s[i] == '(' && MatchParen(s, i) == eq - 1;
}

const char* const kUnsupported[] = {"READ",      "PRINT",    "PUNCH",   "EQUIVALENCE",
                                    "DATA",      "EXTERNAL", "LOGICAL", "DOUBLEPRECISION",
                                    "COMPLEX",   "PAUSE",    "ASSIGN",  "ENTRY",
                                    "BLOCKDATA", "IMPLICIT", "REWIND",  "BACKSPACE",
                                    "ENDFILE",   "SAVE",     "NAMELIST"};

class StatementParser {
 public:
  StatementParser(const Statement& st, DiagnosticSink& diag) : st_(st), s_(st.text), diag_(diag) {}

  bool Parse(size_t from, Stmt& out, bool in_if) {
    out.loc = st_.At(from);
    out.label = in_if ? 0 : st_.label;
    size_t eq = TopLevel(s_, from, '=');
    if (eq != std::string::npos && Starts(s_, from, "DO") && from + 2 < s_.size() &&
        IsDigit(s_[from + 2]) && TopLevel(s_, eq, ',') != std::string::npos)
      return in_if ? Fail(from, "a DO cannot be the statement of a logical IF") : Do(from, out);
    if (eq != std::string::npos && IsReference(s_, from, eq)) return Assign(from, out);
    return Keyword(from, out, in_if);
  }

 private:
  bool Fail(size_t at, const std::string& message) {
    diag_.Error(st_.At(at), message);
    return false;
  }
  bool Tokens(size_t from, std::vector<Token>& toks) {
    return Lex(st_, from, s_.size(), toks, diag_);
  }
  bool Exact(size_t from, std::string_view word) const {
    return s_.size() - from == word.size() && Starts(s_, from, word);
  }

  bool Keyword(size_t from, Stmt& out, bool in_if) {
    if (Starts(s_, from, "GOTO")) return Goto(from + 4, out);
    if (Starts(s_, from, "IF(")) {
      if (in_if) return Fail(from, "a logical IF cannot hold another IF");
      return If(from + 2, out);
    }
    if (Starts(s_, from, "CALL")) return Call(from + 4, out);
    if (Starts(s_, from, "WRITE(")) return Write(from + 5, out);
    if (Exact(from, "CONTINUE")) return Simple(Kind::kContinue, out);
    if (Exact(from, "RETURN")) return Simple(Kind::kReturn, out);
    if (Starts(s_, from, "STOP")) {
      for (size_t i = from + 4; i < s_.size(); ++i)
        if (!IsDigit(s_[i])) return Fail(i, "STOP takes only a number");
      return Simple(Kind::kStop, out);
    }
    if (!in_if) {
      if (Exact(from, "END")) return Simple(Kind::kEnd, out);
      if (Starts(s_, from, "FORMAT(")) return FormatStmt(from + 6, out);
      if (Starts(s_, from, "DIMENSION")) return Decl(from + 9, Kind::kDimension, Type::kReal, out);
      if (Starts(s_, from, "COMMON")) return Common(from + 6, out);
      if (Starts(s_, from, "INTEGER")) return Decl(from + 7, Kind::kTypeDecl, Type::kInteger, out);
      if (Starts(s_, from, "REAL")) return Decl(from + 4, Kind::kTypeDecl, Type::kReal, out);
    }
    for (const char* word : kUnsupported)
      if (Starts(s_, from, word))
        return Fail(from, std::string("FORTRAN statement ") + word + " is not supported");
    return Fail(from, "unknown FORTRAN statement");
  }

  bool Simple(Kind kind, Stmt& out) {
    out.kind = kind;
    return true;
  }

  bool Assign(size_t from, Stmt& out) {
    std::vector<Token> toks;
    if (!Tokens(from, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    out.kind = Kind::kAssign;
    return p.Reference(out.lhs) && p.Expect("=") && p.Expression(out.expr) && p.ExpectEnd();
  }

  bool Do(size_t from, Stmt& out) {
    out.kind = Kind::kDo;
    size_t i = from + 2;
    SourceLoc loc = st_.At(i);
    int label = 0;
    while (i < s_.size() && IsDigit(s_[i]) && label < 100000) label = label * 10 + (s_[i++] - '0');
    if (label == 0 || label > 99999) return Fail(from + 2, "expected a statement number after DO");
    out.labels.push_back(label);
    out.label_locs.push_back(loc);
    std::vector<Token> toks;
    if (!Tokens(i, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    if (!p.Name(out.name, out.name_loc) || !p.Expect("=")) return false;
    for (;;) {
      out.args.emplace_back();
      if (!p.Expression(out.args.back())) return false;
      if (p.AtEnd()) break;
      if (!p.Expect(",")) return false;
    }
    if (out.args.size() > 3)
      return Fail(from, "a DO has a start, an end and an optional increment");
    return true;
  }

  bool Goto(size_t from, Stmt& out) {
    std::vector<Token> toks;
    if (!Tokens(from, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    if (!p.Accept("(")) {
      out.kind = Kind::kGoto;
      if (p.Peek().kind == Token::Kind::kName) return p.Fail("assigned GO TO is not supported");
      out.labels.emplace_back();
      out.label_locs.emplace_back();
      return p.Label(out.labels[0], out.label_locs[0]) && p.ExpectEnd();
    }
    out.kind = Kind::kComputedGoto;
    for (;;) {
      out.labels.emplace_back();
      out.label_locs.emplace_back();
      if (!p.Label(out.labels.back(), out.label_locs.back())) return false;
      if (p.Accept(")")) break;
      if (!p.Expect(",")) return false;
    }
    p.Accept(",");
    return p.Expression(out.expr) && p.ExpectEnd();
  }

  bool If(size_t open, Stmt& out) {
    size_t close = MatchParen(s_, open);
    if (close == std::string::npos) return Fail(open, "the IF condition is not closed with ')'");
    std::vector<Token> cond;
    if (!Lex(st_, open + 1, close, cond, diag_)) return false;
    TokenParser pc(st_, std::move(cond), diag_);
    if (close + 1 == s_.size()) return Fail(close, "an IF needs statement numbers or a statement");
    if (!pc.Expression(out.expr) || !pc.ExpectEnd()) return false;
    if (IsDigit(s_[close + 1]) && TopLevel(s_, close + 1, ',') != std::string::npos) {
      out.kind = Kind::kArithIf;
      std::vector<Token> toks;
      if (!Tokens(close + 1, toks)) return false;
      TokenParser p(st_, std::move(toks), diag_);
      for (int k = 0; k < 3; ++k) {
        out.labels.emplace_back();
        out.label_locs.emplace_back();
        if ((k > 0 && !p.Expect(",")) || !p.Label(out.labels.back(), out.label_locs.back()))
          return false;
      }
      return p.ExpectEnd();
    }
    out.kind = Kind::kLogicalIf;
    out.body = std::make_unique<Stmt>();
    return Parse(close + 1, *out.body, true);
  }

  bool Call(size_t from, Stmt& out) {
    std::vector<Token> toks;
    if (!Tokens(from, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    out.kind = Kind::kCall;
    if (!p.Name(out.name, out.name_loc)) return false;
    if (p.Accept("(") && !p.ExpressionList(out.args)) return false;
    return p.ExpectEnd();
  }

  bool Write(size_t from, Stmt& out) {
    std::vector<Token> toks;
    if (!Tokens(from, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    out.kind = Kind::kWrite;
    p.Expect("(");
    if (!p.Expression(out.expr)) return false;
    if (!p.Accept(",")) return p.Fail("WRITE needs a FORMAT statement number: WRITE(unit, label)");
    out.labels.emplace_back();
    out.label_locs.emplace_back();
    if (p.IsPunct("*")) return p.Fail("list-directed WRITE (*) is not supported");
    if (!p.Label(out.labels[0], out.label_locs[0]) || !p.Expect(")")) return false;
    return p.IoList(out.items);
  }

  bool FormatStmt(size_t open, Stmt& out) {
    out.kind = Kind::kFormat;
    if (st_.label == 0) return Fail(open - 6, "a FORMAT statement needs a statement number");
    size_t raw_open = st_.text_raw[open];
    std::vector<SourceLoc> locs(st_.raw_locs.begin() + static_cast<long>(raw_open),
                                st_.raw_locs.end());
    return ParseFormat(std::string_view(st_.raw).substr(raw_open), locs, out.format, diag_);
  }

  bool Decl(size_t from, Kind kind, Type type, Stmt& out) {
    out.kind = kind;
    out.decl_type = type;
    std::vector<Token> toks;
    if (!Tokens(from, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    if (!p.Declarators(out.decls)) return false;
    if (kind == Kind::kDimension)
      for (const auto& d : out.decls)
        if (d.dims.empty())
          return Fail(from, "DIMENSION " + d.name + " needs its bounds: " + d.name + "(n)");
    return true;
  }

  // COMMON A, B(3) /NAME/ C, D // E: blank COMMON until a /NAME/ (// is blank again).
  bool Common(size_t from, Stmt& out) {
    out.kind = Kind::kCommon;
    if (from == s_.size()) {
      diag_.Warning(st_.At(0), "COMMON without names declares nothing");
      return true;
    }
    std::vector<Token> toks;
    if (!Tokens(from, toks)) return false;
    TokenParser p(st_, std::move(toks), diag_);
    std::string block;
    for (;;) {
      if (p.Accept("/")) {
        block.clear();
        SourceLoc loc;
        if (!p.IsPunct("/") && !p.Name(block, loc)) return false;
        if (!p.Expect("/")) return false;
      }
      ast::Declarator d;
      if (!p.Name(d.name, d.loc)) return false;
      if (p.Accept("(") && !p.ExpressionList(d.dims)) return false;
      out.decls.push_back(std::move(d));
      out.blocks.push_back(block);
      if (p.AtEnd()) return true;
      if (!p.IsPunct("/") && !p.Expect(",")) return false;
    }
  }

  const Statement& st_;
  const std::string& s_;
  DiagnosticSink& diag_;
};

// "FUNCTION F(A,B)", "REAL FUNCTION F(A)", "INTEGER FUNCTION F(A)",
// "SUBROUTINE S(A)" or "SUBROUTINE S": a unit header. 0: not a header.
size_t HeaderStart(const std::string& s, ast::Unit& unit) {
  if (TopLevel(s, 0, '=') != std::string::npos) return 0;
  if (Starts(s, 0, "SUBROUTINE")) {
    unit.kind = UnitKind::kSubroutine;
    return 10;
  }
  unit.kind = UnitKind::kFunction;
  if (Starts(s, 0, "FUNCTION")) return 8;
  if (Starts(s, 0, "REALFUNCTION")) {
    unit.typed = true;
    unit.type = Type::kReal;
    return 12;
  }
  if (Starts(s, 0, "INTEGERFUNCTION")) {
    unit.typed = true;
    unit.type = Type::kInteger;
    return 15;
  }
  return 0;
}

bool ParseHeader(const Statement& st, size_t from, ast::Unit& unit, DiagnosticSink& diag) {
  std::vector<Token> toks;
  if (!Lex(st, from, st.text.size(), toks, diag)) return false;
  TokenParser p(st, std::move(toks), diag);
  unit.loc = st.loc();
  SourceLoc loc;
  if (!p.Name(unit.name, loc)) return false;
  if (p.Accept("(") && !p.Accept(")")) {
    for (;;) {
      unit.dummies.emplace_back();
      unit.dummy_locs.emplace_back();
      if (!p.Name(unit.dummies.back(), unit.dummy_locs.back())) return false;
      if (p.Accept(")")) break;
      if (!p.Expect(",")) return false;
    }
  }
  if (st.label != 0) diag.Warning(st.label_loc, "a statement number on a unit header is ignored");
  return p.ExpectEnd();
}

}  // namespace

bool ParseUnits(const std::vector<Statement>& statements, std::vector<ast::Unit>& units,
                DiagnosticSink& diag) {
  int errors = diag.error_count();
  bool open = false;
  for (const auto& st : statements) {
    ast::Unit header;
    if (size_t from = HeaderStart(st.text, header)) {
      if (open) {
        diag.Error(st.loc(), "a new unit starts before END of " + units.back().name);
        units.pop_back();
      }
      open = ParseHeader(st, from, header, diag);
      if (open) units.push_back(std::move(header));
      continue;
    }
    if (!open && st.text == "COMMON") {
      // A bare COMMON card between subprograms (the 1973 thesis has one before
      // FUNCTION VALUE): it names nothing, so it shares nothing (docs/fortran.md).
      diag.Warning(st.loc(),
                   "a COMMON card without names, outside a subprogram, declares "
                   "nothing; it is ignored");
      continue;
    }
    if (!open) {
      if (!diag.has_errors())  // one report for a unit whose header failed
        diag.Error(st.loc(),
                   "statement outside a FUNCTION or SUBROUTINE (a main program is "
                   "not supported)");
      continue;
    }
    Stmt stmt;
    if (!StatementParser(st, diag).Parse(0, stmt, false)) {
      units.back().incomplete = true;
      continue;
    }
    bool end = stmt.kind == Kind::kEnd;
    units.back().body.push_back(std::move(stmt));
    if (end) open = false;
  }
  if (open) {
    diag.Error(units.back().loc, units.back().name + " has no END statement");
    units.pop_back();
  }
  return diag.error_count() == errors;
}

}  // namespace csmp::fortran
