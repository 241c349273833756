// UnitCompiler pass 2: executable statements -> instructions. Checks the
// statement numbers (defined once, jumps to executable statements, WRITE to a
// FORMAT) and the DO ranges (terminal after its DO, nested ranges end no later
// than the outer ones, several DOs may share one terminal) and links jumps.
#include <algorithm>

#include "fortran/compiler.hpp"

namespace csmp::fortran {

using ast::Expr;
using ast::Stmt;
using prog::Instr;
using prog::InstrOp;
using SK = ast::Stmt::Kind;

namespace {

bool EndsFlow(SK k) {
  return k == SK::kGoto || k == SK::kComputedGoto || k == SK::kArithIf || k == SK::kReturn ||
         k == SK::kStop || k == SK::kDo || k == SK::kEnd;
}

/// Whether `st` can give `name` a value: an assignment to it, a DO on it, or a CALL
/// that passes it (a subroutine may set its arguments).
bool Sets(const Stmt& st, const std::string& name) {
  switch (st.kind) {
    case SK::kAssign:
      return st.lhs.kind == Expr::Kind::kName && st.lhs.name == name;
    case SK::kDo:
      return st.name == name;
    case SK::kCall:
      for (const Expr& a : st.args)
        if (a.kind == Expr::Kind::kName && a.name == name) return true;
      return false;
    case SK::kLogicalIf:
      return st.body && Sets(*st.body, name);
    default:
      return false;
  }
}

}  // namespace

void UnitCompiler::CompileBody() {
  CheckLabels();
  for (size_t i = first_executable_; i < src_.body.size(); ++i) {
    const Stmt& st = src_.body[i];
    if (st.kind == SK::kFormat) {
      continue;
    }
    if (st.label) label_pc_[st.label] = static_cast<uint32_t>(u().code.size());
    Statement(st);
    if (st.label) CloseLoops(st);
  }
  for (const auto& d : open_dos_)
    Fail(d.loc, "DO " + std::to_string(d.label) + ": statement " + std::to_string(d.label) +
                    " does not follow it in " + src_.name);
  // A FUNCTION returns the value last given to its name; without one it returns nothing.
  if (src_.kind == UnitKind::kFunction && !src_.incomplete &&
      std::none_of(src_.body.begin(), src_.body.end(),
                   [&](const Stmt& st) { return Sets(st, src_.name); }))
    Fail(src_.loc, "FUNCTION " + src_.name + " never assigns a value to " + src_.name +
                       ", which is what it returns");
  if (u().code.empty() || u().code.back().op != InstrOp::kReturn) {
    Instr ret;
    ret.op = InstrOp::kReturn;
    u().code.push_back(ret);
  }
  Link();
}

void UnitCompiler::CheckLabels() {
  for (const auto& st : src_.body) {
    if (!st.label) continue;
    if (!label_stmt_.emplace(st.label, &st).second) {
      Fail(st.loc, "statement number " + std::to_string(st.label) + " is defined twice");
      continue;
    }
    if (st.kind == SK::kFormat) {
      format_of_label_[st.label] = static_cast<uint32_t>(u().formats.size());
      u().formats.push_back(st.format);
    }
  }
}

void UnitCompiler::CloseLoops(const Stmt& st) {
  bool ends_any = false;
  while (!open_dos_.empty() && open_dos_.back().label == st.label) {
    if (!ends_any && EndsFlow(st.kind))
      Fail(st.loc, "a DO range cannot end on a GO TO, arithmetic IF, RETURN, STOP, DO or END");
    ends_any = true;
    OpenDo d = open_dos_.back();
    open_dos_.pop_back();
    Instr next;
    next.op = InstrOp::kDoNext;
    next.a = d.loop;
    next.target = d.init_pc + 1;
    next.loc = st.loc;
    u().code.push_back(next);
    u().code[d.init_pc].target = static_cast<uint32_t>(u().code.size());
  }
  for (auto d = open_dos_.begin(); d != open_dos_.end(); ++d)
    if (d->label == st.label) {
      Fail(st.loc, "statement " + std::to_string(st.label) +
                       " ends a DO range that contains an "
                       "unfinished inner DO range");
      open_dos_.erase(d);  // reported once, not again at END
      break;
    }
}

uint32_t UnitCompiler::Jumps(const std::vector<int>& labels, const std::vector<SourceLoc>& locs) {
  uint32_t first = static_cast<uint32_t>(u().targets.size());
  for (size_t i = 0; i < labels.size(); ++i) {
    u().targets.push_back(static_cast<uint32_t>(labels[i]));
    jump_uses_.push_back({labels[i], locs[i]});
  }
  return first;
}

void UnitCompiler::Statement(const Stmt& st) {
  Instr in;
  in.loc = st.loc;
  switch (st.kind) {
    case SK::kAssign:
      return Assign(st);
    case SK::kDo:
      return Do(st);
    case SK::kWrite:
      return WriteStmt(st);
    case SK::kContinue:
      return;
    case SK::kReturn:
    case SK::kEnd:
      in.op = InstrOp::kReturn;
      break;
    case SK::kStop:
      in.op = InstrOp::kStop;
      break;
    case SK::kGoto:
      in.op = InstrOp::kGoto;
      in.b = Jumps(st.labels, st.label_locs);
      break;
    case SK::kComputedGoto:
      in.op = InstrOp::kComputedGoto;
      in.a = IntegerExpr(st.expr, "the index of a computed GO TO");
      in.b = Jumps(st.labels, st.label_locs);
      in.c = static_cast<uint32_t>(st.labels.size());
      if (in.a == prog::kNone) return;
      break;
    case SK::kArithIf:
      in.op = InstrOp::kArithIf;
      in.a = Expr(st.expr);
      if (in.a == prog::kNone) return;
      if (TypeOfNode(in.a) == prog::VType::kLogical) {
        Fail(st.expr.loc, "an arithmetic IF needs a number, not a LOGICAL value");
        return;
      }
      in.b = Jumps(st.labels, st.label_locs);
      break;
    case SK::kLogicalIf: {
      in.op = InstrOp::kIfFalse;
      in.a = Expr(st.expr);
      if (in.a == prog::kNone) return;
      if (TypeOfNode(in.a) != prog::VType::kLogical) {
        Fail(st.expr.loc, "a logical IF needs a LOGICAL condition (a relation such as A.GT.B)");
        return;
      }
      size_t at = u().code.size();
      u().code.push_back(in);
      Statement(*st.body);
      u().code[at].target = static_cast<uint32_t>(u().code.size());
      return;
    }
    case SK::kCall:
      in.op = InstrOp::kCall;
      in.a = CallSite(st.name, st.name_loc, st.args, UnitKind::kSubroutine);
      if (in.a == prog::kNone) return;
      break;
    default:
      return;
  }
  u().code.push_back(in);
}

void UnitCompiler::Assign(const Stmt& st) {
  uint32_t target = Expr(st.lhs);
  uint32_t value = Expr(st.expr);
  if (target == prog::kNone || value == prog::kNone) return;
  const prog::Node& t = u().nodes[target];
  if (t.op != prog::NodeOp::kScalar && t.op != prog::NodeOp::kElement) {
    Fail(st.lhs.loc, st.lhs.name + " is not an array: statement functions are not supported");
    return;
  }
  if (TypeOfNode(value) == prog::VType::kLogical) {
    Fail(st.expr.loc, "a LOGICAL value cannot be stored (LOGICAL variables are not supported)");
    return;
  }
  Instr in;
  in.op = InstrOp::kStore;
  in.a = target;
  in.b = value;
  in.to_integer = t.type == prog::VType::kInteger;
  in.loc = st.loc;
  u().code.push_back(in);
}

uint32_t UnitCompiler::LoopOver(const std::string& var, SourceLoc var_loc,
                                const std::vector<ast::Expr>& b, SourceLoc loc) {
  Symbol& s = Sym(var, var_loc);
  if (s.array != prog::kNone || TypeOf(var, s) != Type::kInteger) {
    Fail(var_loc, "the DO variable " + var + " must be an INTEGER scalar");
    return prog::kNone;
  }
  prog::Loop loop;
  loop.var = Scalar(var, s);
  loop.loc = loc;
  if (b.size() < 2) {
    Fail(loc, "a DO needs a start and an end: DO 10 I=1,N");
    return prog::kNone;
  }
  loop.start = IntegerExpr(b[0], "a DO parameter");
  loop.end = IntegerExpr(b[1], "a DO parameter");
  if (b.size() > 2) loop.step = IntegerExpr(b[2], "a DO parameter");
  if (loop.start == prog::kNone || loop.end == prog::kNone ||
      (b.size() > 2 && loop.step == prog::kNone))
    return prog::kNone;
  loop.trips = NewSlot();
  loop.incr = NewSlot();
  u().loops.push_back(loop);
  return static_cast<uint32_t>(u().loops.size() - 1);
}

void UnitCompiler::Do(const Stmt& st) {
  int label = st.labels[0];
  auto it = label_stmt_.find(label);
  if (it == label_stmt_.end() || it->second <= &st) {
    Fail(st.label_locs[0], "DO " + std::to_string(label) + ": statement " + std::to_string(label) +
                               " does not follow it in " + src_.name);
    return;
  }
  uint32_t loop = LoopOver(st.name, st.name_loc, st.args, st.loc);
  if (loop == prog::kNone) return;
  Instr in;
  in.op = InstrOp::kDoInit;
  in.a = loop;
  in.loc = st.loc;
  open_dos_.push_back({label, static_cast<uint32_t>(u().code.size()), loop, st.loc});
  u().code.push_back(in);
}

bool UnitCompiler::WriteItems(const std::vector<ast::IoItem>& in,
                              std::vector<prog::WriteItem>& out) {
  for (const auto& item : in) {
    prog::WriteItem w;
    if (item.implied_do) {
      w.kind = prog::WriteItem::Kind::kDo;
      w.loop = LoopOver(item.var, item.var_loc, item.bounds, item.var_loc);
      if (w.loop == prog::kNone || !WriteItems(item.items, w.items)) return false;
    } else {
      auto it = item.expr.kind == ast::Expr::Kind::kName ? syms_.find(item.expr.name) : syms_.end();
      if (it != syms_.end() && it->second.array != prog::kNone) {
        w.kind = prog::WriteItem::Kind::kArray;
        w.array = it->second.array;
        w.is_integer = u().arrays[w.array].type == Type::kInteger;
      } else {
        w.node = Expr(item.expr);
        if (w.node == prog::kNone) return false;
        if (TypeOfNode(w.node) == prog::VType::kLogical)
          return Fail(item.expr.loc, "LOGICAL values cannot be written (no L edit)");
        w.is_integer = TypeOfNode(w.node) == prog::VType::kInteger;
      }
    }
    out.push_back(std::move(w));
  }
  return true;
}

void UnitCompiler::WriteStmt(const Stmt& st) {
  prog::Write w;
  w.loc = st.loc;
  w.unit_node = IntegerExpr(st.expr, "a WRITE unit");
  w.format_label = st.labels[0];
  if (w.unit_node == prog::kNone || !WriteItems(st.items, w.items)) return;
  auto it = format_of_label_.find(w.format_label);
  if (it == format_of_label_.end()) {
    Fail(st.label_locs[0],
         label_stmt_.count(w.format_label)
             ? "statement " + std::to_string(w.format_label) + " is not a FORMAT statement"
             : "FORMAT statement " + std::to_string(w.format_label) + " is not defined in " +
                   src_.name);
    return;
  }
  w.format = it->second;
  Instr in;
  in.op = InstrOp::kWrite;
  in.a = static_cast<uint32_t>(u().writes.size());
  in.loc = st.loc;
  u().writes.push_back(std::move(w));
  u().code.push_back(in);
}

void UnitCompiler::Link() {
  for (const auto& use : jump_uses_) {
    auto it = label_stmt_.find(use.label);
    if (it == label_stmt_.end())
      Fail(use.loc,
           "statement number " + std::to_string(use.label) + " is not defined in " + src_.name);
    else if (it->second->kind == SK::kFormat)
      Fail(use.loc, "a jump to FORMAT statement " + std::to_string(use.label));
    else if (!label_pc_.count(use.label))
      Fail(use.loc,
           "a jump to statement " + std::to_string(use.label) + ", which is not executable");
  }
  for (auto& t : u().targets) {
    auto it = label_pc_.find(static_cast<int>(t));
    t = it == label_pc_.end() ? 0 : it->second;
  }
}

}  // namespace csmp::fortran
