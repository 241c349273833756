// Macro pass: takes the parsed deck and gives it back with its MACRO ... ENDMAC
// definitions taken out and every use of a macro replaced by the definition's
// statements, names substituted (docs/semantics.md "Macros"):
//   - the label's outputs become the call's targets, its inputs the call's
//     argument expressions;
//   - a name the body computes that is not an output is the macro's own: each
//     call gets a distinct one, NAME.k.X for the k-th expansion of macro NAME;
//   - any other name is the model's (a PARAM such as KS need not be an input).
// The expanded statements keep the definition's positions, marked with the
// expansion (SourceLoc::expansion), so that a diagnostic in them also names the
// call. The statement pass then sees only ordinary model statements.
#include <fmt/format.h>

#include <algorithm>
#include <boost/variant/get.hpp>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include "sema/builtin_table.hpp"
#include "sema/context.hpp"

namespace csmp::sema::detail {

namespace {

using ast::Keyword;
template <typename T>
using Fwd = ast::x3::forward_ast<T>;

struct MacroDef {
  const ast::HeaderStatement* header = nullptr;
  SourceLoc loc;  ///< the macro's name on its MACRO card
  std::vector<const ast::Statement*> body;
  std::set<std::string> internals;  ///< names the body computes, outputs excepted
  int calls = 0;                    ///< expansions so far (numbers the internal names)
  /// Statements one expansion emits, nested macros included (ExpansionSize), once known.
  std::optional<size_t> size;
  bool sizing = false;  ///< ExpansionSize is inside it (a recursive macro: counted as 0)
  bool bad = false;     ///< the definition has errors: its calls expand to nothing
};

/// The macros being expanded, innermost last (to find recursion).
struct Frame {
  const MacroDef* macro;
  const Frame* parent;
};

SourceLoc Where(const ast::Node& n, SourceLoc fallback) { return n.loc.valid() ? n.loc : fallback; }

/// Cards that cannot stand in a macro body: segment, data and control cards.
bool EndsDefinition(const ast::Statement& st) {
  const auto& body = st.body.get();
  if (const auto* b = boost::get<ast::BareStatement>(&body)) {
    return b->keyword != Keyword::kNoSort && b->keyword != Keyword::kSort &&
           b->keyword != Keyword::kEndPro && b->keyword != Keyword::kEndProcedure &&
           b->keyword != Keyword::kContinue;
  }
  return boost::get<ast::DataStatement>(&body) || boost::get<ast::ListStatement>(&body) ||
         boost::get<ast::TextStatement>(&body) || boost::get<ast::MethodStatement>(&body) ||
         boost::get<ast::FinishStatement>(&body) || boost::get<ast::TableStatement>(&body) ||
         boost::get<ast::FunctionStatement>(&body) || boost::get<ast::OptionStatement>(&body);
}

bool IsStructure(const ast::Statement& st) {
  const auto& body = st.body.get();
  if (const auto* b = boost::get<ast::BareStatement>(&body)) {
    return b->keyword == Keyword::kInitial || b->keyword == Keyword::kDynamic ||
           b->keyword == Keyword::kTerminal || b->keyword == Keyword::kNoSort ||
           b->keyword == Keyword::kSort;
  }
  if (const auto* h = boost::get<ast::HeaderStatement>(&body)) {
    return h->keyword == Keyword::kProcedure;
  }
  return boost::get<ast::Assignment>(&body) != nullptr;
}

/// Substitutes one expansion's names into a copy of a body statement and marks
/// every position taken from the definition with the expansion's id.
class Substitution {
 public:
  Substitution(uint32_t expansion, std::map<std::string, const ast::Expression*> inputs,
               std::map<std::string, std::string> names)
      : expansion_(expansion), inputs_(std::move(inputs)), names_(std::move(names)) {}

  void Statement(ast::Statement& st) {
    Mark(st);
    auto* a = boost::get<ast::Assignment>(&st.body.get());
    if (a == nullptr) return;
    Mark(*a);
    for (ast::Target& t : a->targets) {
      Mark(t);
      Name(t.name);
      for (ast::Expression& s : t.subscripts) Expression(s);
    }
    Expression(a->value);
  }

 private:
  void Mark(ast::Node& n) {
    if (n.loc.valid()) n.loc.expansion = expansion_;
  }

  void Name(ast::Identifier& id) {
    Mark(id);
    auto it = names_.find(id.name);
    if (it != names_.end()) id.name = it->second;
  }

  void Expression(ast::Expression& e) {
    Mark(e);
    Operand(e.first);
    for (ast::Operation& o : e.rest) {
      Mark(o);
      Operand(o.operand);
    }
  }

  void Operand(ast::Operand& o) {
    auto& v = o.get();
    if (auto* n = boost::get<ast::Number>(&v)) return Mark(*n);
    if (auto* u = boost::get<Fwd<ast::Unary>>(&v)) {
      Mark(u->get());
      return Operand(u->get().operand);
    }
    if (auto* c = boost::get<Fwd<ast::Call>>(&v)) {
      ast::Call& call = c->get();
      Mark(call);
      Mark(call.function);
      for (ast::Expression& a : call.args) Expression(a);
      return;
    }
    if (auto* e = boost::get<Fwd<ast::Expression>>(&v)) return Expression(e->get());
    auto* id = boost::get<ast::Identifier>(&v);
    if (id == nullptr) return;
    auto in = inputs_.find(id->name);
    if (in == inputs_.end()) return Name(*id);
    // An input: the argument as written at the call, with the call's positions.
    // A lone name or number stays one (AFGEN's table, storage association).
    const ast::Expression& arg = *in->second;
    if (arg.rest.empty()) {
      const auto& first = arg.first.get();
      if (const auto* name = boost::get<ast::Identifier>(&first)) {
        o = *name;
        return;
      }
      if (const auto* num = boost::get<ast::Number>(&first)) {
        o = *num;
        return;
      }
    }
    o = Fwd<ast::Expression>(arg);
  }

  uint32_t expansion_;
  std::map<std::string, const ast::Expression*> inputs_;
  std::map<std::string, std::string> names_;
};

class Expander {
 public:
  Expander(Context& ctx, ast::Deck& out)
      : ctx_(ctx), out_(out), max_expanded_(ctx.options.max_macro_statements) {}

  void Run(const ast::Deck& deck) {
    out_.file = deck.file;
    out_.fortran = deck.fortran;
    out_.unparsed = deck.unparsed;
    out_.unparsed_names = deck.unparsed_names;
    unparsed_ = &deck.unparsed_names;
    std::vector<const ast::Statement*> rest = Definitions(deck);
    for (const ast::Statement* st : rest) Statement(*st, nullptr);
  }

 private:
  // --- definitions

  /// Reads every MACRO ... ENDMAC; returns the statements outside them.
  std::vector<const ast::Statement*> Definitions(const ast::Deck& deck) {
    std::vector<const ast::Statement*> rest;
    MacroDef* open = nullptr;
    MacroDef* outer = nullptr;  ///< a definition holding the one open (an error)
    SourceLoc first_structure;
    for (const ast::Statement& st : deck.statements) {
      const auto& body = st.body.get();
      const auto* h = boost::get<ast::HeaderStatement>(&body);
      const auto* b = boost::get<ast::BareStatement>(&body);
      if (h != nullptr && h->keyword == Keyword::kMacro) {
        if (open != nullptr && outer == nullptr) {
          // The inner definition is read, to its ENDMAC, and dropped; the outer one is
          // unusable (its calls are then no further errors) and goes on after it.
          Diagnostic& d = ctx_.diag.Error(st.loc, "a MACRO definition cannot hold another one");
          DiagnosticSink::AddNote(
              d, open->loc,
              fmt::format("MACRO '{}' is not closed by ENDMAC before it", open->header->name.name));
          open->bad = true;
          outer = open;
          open = Scratch(*h, st.loc);
          continue;
        }
        if (open != nullptr) Close(*open);
        // A MACRO card that did not parse (no name) keeps its body and ENDMAC to itself.
        open = h->name.name.empty() ? Scratch(*h, st.loc) : Open(*h, st, first_structure);
      } else if (b != nullptr && b->keyword == Keyword::kEndMac) {
        if (open == nullptr) {
          ctx_.diag.Error(st.loc, "ENDMAC without a MACRO card before it");
        } else {
          if (outer == nullptr) Close(*open);
          open = outer;
          outer = nullptr;
        }
      } else if (open != nullptr && boost::get<ast::Assignment>(&body) != nullptr && !st.label) {
        open->body.push_back(&st);
      } else if (open != nullptr && !EndsDefinition(st)) {
        ctx_.diag.Error(st.loc,
                        "not supported yet: statements other than model statements in a "
                        "MACRO definition");
        open->bad = true;
      } else {
        outer = nullptr;
        if (open != nullptr && open->header->name.name.empty()) {
          open = nullptr;              // the MACRO card that did not parse has its error
        } else if (open != nullptr) {  // a card that cannot belong to the body: ENDMAC is missing
          Diagnostic& d = ctx_.diag.Error(
              st.loc, fmt::format("MACRO '{}' is not closed: ENDMAC expected before this card",
                                  open->header->name.name));
          DiagnosticSink::AddNote(d, open->loc,
                                  fmt::format("MACRO '{}' begins here", open->header->name.name));
          open->bad = true;
          open = nullptr;
        }
        if (!first_structure.valid() && IsStructure(st)) first_structure = st.loc;
        rest.push_back(&st);
      }
    }
    if (open != nullptr && !open->header->name.name.empty()) {
      ctx_.diag.Error(open->loc, fmt::format("MACRO '{}' has no ENDMAC", open->header->name.name));
      open->bad = true;
    }
    return rest;
  }

  MacroDef* Open(const ast::HeaderStatement& h, const ast::Statement& st,
                 SourceLoc first_structure) {
    SourceLoc loc = Where(h.name, st.loc);
    const std::string& name = h.name.name;
    if (first_structure.valid()) {
      Diagnostic& d =
          ctx_.diag.Error(st.loc,
                          "statement out of sequence: MACRO definitions must precede all structure "
                          "statements");
      DiagnosticSink::AddNote(d, first_structure, "the first structure statement is here");
    }
    if (FindBuiltin(name) != nullptr) {
      ctx_.diag.Error(loc, fmt::format("a MACRO cannot be named '{}', the name of a built-in "
                                       "function",
                                       name));
      return Scratch(h, loc);
    }
    auto [it, inserted] = macros_.try_emplace(name);
    if (!inserted) {
      Diagnostic& d = ctx_.diag.Error(loc, fmt::format("MACRO '{}' is defined twice", name));
      DiagnosticSink::AddNote(d, it->second.loc, "first defined here");
      return Scratch(h, loc);
    }
    MacroDef& m = it->second;
    m.header = &h;
    m.loc = loc;
    std::set<std::string> seen;
    for (const auto* list : {&h.outputs, &h.inputs}) {
      for (const ast::Identifier& id : *list) {
        if (!seen.insert(id.name).second) {
          ctx_.diag.Error(Where(id, loc), fmt::format("'{}' appears twice in the label of "
                                                      "MACRO '{}'",
                                                      id.name, name));
          m.bad = true;
        }
      }
    }
    return &m;
  }

  /// A definition that is checked but never used (a duplicate or a bad name).
  MacroDef* Scratch(const ast::HeaderStatement& h, SourceLoc loc) {
    scratch_.emplace_back();
    scratch_.back().header = &h;
    scratch_.back().loc = loc;
    scratch_.back().bad = true;
    return &scratch_.back();
  }

  /// Checks the body against the label once ENDMAC is read.
  void Close(MacroDef& m) {
    const ast::HeaderStatement& h = *m.header;
    std::set<std::string> outputs, inputs, computed;
    for (const ast::Identifier& id : h.outputs) outputs.insert(id.name);
    for (const ast::Identifier& id : h.inputs) inputs.insert(id.name);
    for (const ast::Statement* st : m.body) {
      const auto& a = boost::get<ast::Assignment>(st->body.get());
      for (const ast::Target& t : a.targets) {
        const std::string& n = t.name.name;
        if (inputs.count(n)) {
          ctx_.diag.Error(Where(t.name, st->loc),
                          fmt::format("'{}' is an input of MACRO '{}' and cannot be assigned in "
                                      "its body",
                                      n, h.name.name));
          m.bad = true;
          continue;
        }
        computed.insert(n);
        if (!outputs.count(n)) m.internals.insert(n);
      }
    }
    for (const ast::Identifier& id : h.outputs) {
      if (computed.count(id.name)) continue;
      m.bad = true;
      // A body card that did not parse seemed to compute it: that card has the error.
      if (unparsed_ != nullptr && unparsed_->count(id.name) > 0) continue;
      ctx_.diag.Error(Where(id, m.loc), fmt::format("output '{}' of MACRO '{}' is not computed "
                                                    "in its body",
                                                    id.name, h.name.name));
    }
  }

  // --- uses

  MacroDef* Find(const std::string& name) {
    auto it = macros_.find(name);
    return it == macros_.end() ? nullptr : &it->second;
  }

  /// One statement outside a definition, or one produced by an expansion.
  void Statement(const ast::Statement& st, const Frame* frame) {
    const auto* a = boost::get<ast::Assignment>(&st.body.get());
    if (a == nullptr || macros_.empty()) {
      out_.statements.push_back(st);
      return;
    }
    if (frame == nullptr) {
      call_site_ = st.loc;
      called_.clear();
    }
    ast::Statement copy = st;
    auto& assignment = boost::get<ast::Assignment>(copy.body.get());
    const ast::Call* sole = SoleCall(assignment.value);
    MacroDef* m = sole != nullptr ? Find(sole->function.name) : nullptr;
    if (m == nullptr) {
      if (!Nested(assignment.value, frame)) return Placeholders(copy, assignment);
      out_.statements.push_back(std::move(copy));
      return;
    }
    ast::Call call = *sole;
    bool ok = true;
    for (ast::Expression& arg : call.args) ok = Nested(arg, frame) && ok;
    for (const ast::Target& t : assignment.targets) {
      if (!t.subscripts.empty()) {
        ctx_.diag.Error(Where(t, st.loc), "not supported yet: array elements as macro outputs");
        ok = false;
      }
    }
    std::vector<ast::Identifier> targets;
    for (const ast::Target& t : assignment.targets) targets.push_back(t.name);
    if (!ok || !Expand(*m, call, targets, frame)) Placeholders(copy, assignment);
  }

  /// After an error in a macro call: each target = 0, so that the statements
  /// reading the targets are not reported as reading undefined names too.
  void Placeholders(const ast::Statement& st, const ast::Assignment& a) {
    ++failures_;
    for (const ast::Target& t : a.targets) {
      ast::Statement p = st;
      ast::Assignment one;
      one.loc = a.loc;
      one.targets = {t};
      one.value.loc = a.value.loc;
      ast::Number zero;
      zero.loc = a.value.loc;
      one.value.first = zero;
      p.body = one;
      out_.statements.push_back(std::move(p));
    }
  }

  /// Expands the macro calls inside e (not a whole right-hand side): each
  /// becomes a generated name that its expansion computes. False after an error.
  bool Nested(ast::Expression& e, const Frame* frame) {
    bool ok = Operand(e.first, frame);
    for (ast::Operation& o : e.rest) ok = Operand(o.operand, frame) && ok;
    return ok;
  }

  bool Operand(ast::Operand& o, const Frame* frame) {
    auto& v = o.get();
    if (auto* u = boost::get<Fwd<ast::Unary>>(&v)) return Operand(u->get().operand, frame);
    if (auto* e = boost::get<Fwd<ast::Expression>>(&v)) return Nested(e->get(), frame);
    auto* c = boost::get<Fwd<ast::Call>>(&v);
    if (c == nullptr) return true;
    ast::Call& call = c->get();
    bool ok = true;
    for (ast::Expression& arg : call.args) ok = Nested(arg, frame) && ok;
    MacroDef* m = Find(call.function.name);
    if (m == nullptr || !ok) return ok;
    SourceLoc loc = Where(call.function, call.loc);
    if (m->header->outputs.size() != 1) {
      ctx_.diag.Error(loc, fmt::format("MACRO '{}' has {} outputs; only a macro with one output "
                                       "can be used inside an expression",
                                       call.function.name, m->header->outputs.size()));
      return false;
    }
    // The value is the output of an expansion of its own, under a generated name.
    ast::Identifier result;
    result.loc = loc;
    result.name =
        fmt::format("{}.{}.{}", call.function.name, m->calls + 1, m->header->outputs.front().name);
    if (!Expand(*m, call, {result}, frame)) return false;
    o = result;
    return true;
  }

  /// Emits one expansion of m for the call (whose arguments hold no macro
  /// calls any more) computing `targets`. False after an error (reported).
  bool Expand(MacroDef& m, const ast::Call& call, const std::vector<ast::Identifier>& targets,
              const Frame* frame) {
    const ast::HeaderStatement& h = *m.header;
    const std::string& name = h.name.name;
    SourceLoc loc = Where(call.function, call.loc);
    for (const Frame* f = frame; f != nullptr; f = f->parent) {
      if (f->macro != &m) continue;
      std::string path = name;
      for (const Frame* g = frame; g != f; g = g->parent) {
        path = g->macro->header->name.name + " -> " + path;
      }
      Diagnostic& d = ctx_.diag.Error(
          loc, fmt::format("recursive use of MACRO '{}': {} -> {}", name, name, path));
      DiagnosticSink::AddNote(d, m.loc, "a macro may use other macros, but not itself");
      return false;
    }
    if (call.args.size() != h.inputs.size() || targets.size() != h.outputs.size()) {
      Diagnostic& d =
          call.args.size() != h.inputs.size()
              ? ctx_.diag.Error(loc, fmt::format("MACRO '{}' takes {} argument{}, not {}", name,
                                                 h.inputs.size(), h.inputs.size() == 1 ? "" : "s",
                                                 call.args.size()))
              : ctx_.diag.Error(
                    loc, fmt::format("MACRO '{}' has {} output{}, not {}", name, h.outputs.size(),
                                     h.outputs.size() == 1 ? "" : "s", targets.size()));
      DiagnosticSink::AddNote(d, m.loc, fmt::format("'{}' is defined here", name));
      return false;
    }
    for (const ast::Expression& arg : call.args) {
      if (arg.rest.empty() && boost::get<ast::Nil>(&arg.first.get()) != nullptr) {
        ctx_.diag.Error(Where(arg, loc), fmt::format("empty argument to MACRO '{}'", name));
        return false;
      }
    }
    if (m.bad) return false;  // its errors are already reported at the definition
    if (frame == nullptr && called_.empty()) called_ = name;
    // The whole expansion is counted before any of it is made: a deck past the limit is
    // refused at once, not after making 100000 statements.
    if (frame == nullptr && !Budget(m, ExpansionSize(m), false)) return false;
    if (!Budget(m, m.body.size(), true)) return false;
    const int k = ++m.calls;
    std::map<std::string, const ast::Expression*> inputs;
    for (size_t i = 0; i < h.inputs.size(); ++i) inputs[h.inputs[i].name] = &call.args[i];
    std::map<std::string, std::string> names;
    for (size_t i = 0; i < h.outputs.size(); ++i) names[h.outputs[i].name] = targets[i].name;
    for (const std::string& n : m.internals) names[n] = fmt::format("{}.{}.{}", name, k, n);
    Substitution sub(ctx_.diag.AddExpansion(name, loc), std::move(inputs), std::move(names));
    const Frame inner{&m, frame};
    const size_t failures = failures_;
    for (const ast::Statement* st : m.body) {
      ast::Statement copy = *st;
      sub.Statement(copy);
      // The outputs keep the positions of the call's targets, where they are named.
      auto& a = boost::get<ast::Assignment>(copy.body.get());
      for (ast::Target& t : a.targets) {
        for (const ast::Identifier& target : targets) {
          if (t.name.name == target.name && target.loc.valid()) t.name.loc = target.loc;
        }
      }
      Statement(copy, &inner);
    }
    // An error inside the body is the definition's (its nested calls are written in it):
    // reported once, here; later calls expand to nothing, as for any bad definition, and
    // do not repeat the work and the message at every use.
    if (failures_ != failures) m.bad = true;
    return true;
  }

  /// Counts the statements an expansion of m emits against max_expanded_. Each use of a
  /// macro copies its body, so macros that use others twice double at each level: 20
  /// levels are a million statements. Past the limit, one error at the deck's statement
  /// whose expansion crossed it; false from then on.
  bool Budget(const MacroDef& m, size_t statements, bool spend) {
    if (over_budget_) return false;
    if (expanded_ + statements <= max_expanded_) {
      if (spend) expanded_ += statements;
      return true;
    }
    over_budget_ = true;
    ctx_.diag.Error(call_site_,
                    fmt::format("the macro expansions reach more than {} statements here, "
                                "expanding MACRO '{}' (each use of a macro copies its body, so "
                                "macros that use others several times multiply)",
                                max_expanded_, called_.empty() ? m.header->name.name : called_));
    return false;
  }

  /// The statements one expansion of m emits (as Budget counts them): its body, and the
  /// expansion of every macro its statements call. Saturates past the limit.
  size_t ExpansionSize(MacroDef& m) {
    if (m.size) return *m.size;
    if (m.sizing) return 0;  // recursion: Expand reports it
    m.sizing = true;
    size_t n = m.body.size();
    for (const ast::Statement* st : m.body) {
      if (const auto* a = boost::get<ast::Assignment>(&st->body.get()))
        n = std::min(n + CallsSize(a->value), max_expanded_ + 1);
    }
    m.sizing = false;
    m.size = n;
    return n;
  }

  size_t CallsSize(const ast::Expression& e) {
    size_t n = OperandSize(e.first);
    for (const ast::Operation& o : e.rest)
      n = std::min(n + OperandSize(o.operand), max_expanded_ + 1);
    return n;
  }

  size_t OperandSize(const ast::Operand& o) {
    const auto& v = o.get();
    if (const auto* u = boost::get<Fwd<ast::Unary>>(&v)) return OperandSize(u->get().operand);
    if (const auto* e = boost::get<Fwd<ast::Expression>>(&v)) return CallsSize(e->get());
    const auto* c = boost::get<Fwd<ast::Call>>(&v);
    if (c == nullptr) return 0;
    const ast::Call& call = c->get();
    size_t n = 0;
    for (const ast::Expression& arg : call.args)
      n = std::min(n + CallsSize(arg), max_expanded_ + 1);
    if (MacroDef* m = Find(call.function.name); m != nullptr && !m->bad)
      n = std::min(n + ExpansionSize(*m), max_expanded_ + 1);
    return n;
  }

  Context& ctx_;
  ast::Deck& out_;
  const size_t max_expanded_;  ///< Options::max_macro_statements
  SourceLoc call_site_;        ///< the deck's statement being expanded
  std::string called_;         ///< the first macro it calls
  size_t expanded_ = 0;
  size_t failures_ = 0;  ///< statements replaced by placeholders after an error
  bool over_budget_ = false;
  const std::set<std::string>* unparsed_ = nullptr;  ///< ast::Deck::unparsed_names
  std::map<std::string, MacroDef> macros_;
  std::deque<MacroDef> scratch_;  ///< deque: `open` keeps pointing at its element
};

bool HasMacros(const ast::Deck& deck) {
  for (const ast::Statement& st : deck.statements) {
    const auto& body = st.body.get();
    if (const auto* h = boost::get<ast::HeaderStatement>(&body);
        h != nullptr && h->keyword == Keyword::kMacro)
      return true;
    if (const auto* b = boost::get<ast::BareStatement>(&body);
        b != nullptr && b->keyword == Keyword::kEndMac)
      return true;
  }
  return false;
}

}  // namespace

const ast::Deck& ExpandMacros(const ast::Deck& deck, Context& ctx, ast::Deck& storage) {
  if (!HasMacros(deck)) return deck;
  Expander(ctx, storage).Run(deck);
  return storage;
}

}  // namespace csmp::sema::detail
