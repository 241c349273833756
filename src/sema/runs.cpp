// Run pass: reads the data and control cards of each END block on top of the
// state left by the blocks before it, and turns every block into a RunSpec (a
// block with a multi-valued PARAM into one RunSpec per value; a block ended by
// CONTINUE into one RunSpec that continues the run before it). Checks TIMER,
// METHOD, RELERR/ABSERR and PRINT cards and that every run has a FINTIM.
#include <fmt/format.h>

#include <algorithm>
#include <boost/variant/get.hpp>
#include <cmath>
#include <set>

#include "sema/context.hpp"
#include "sema/output_cards.hpp"

namespace csmp::sema::detail {

namespace {

using ast::Keyword;

/// The most values a data list or a FUNCTION card may give (a list is a run per value).
constexpr size_t kMaxListValues = 100000;

/// What the cards read so far have put in force.
struct RunState {
  std::vector<std::pair<SymbolId, double>> data;  ///< in the order first given
  Timer timer;
  Method method = Method::kRks;
  FlatMap<SymbolId, double> relerr, abserr;
  FlatMap<SymbolId, SourceLoc> bound_locs;  ///< the item that last set a state's bound
  std::vector<SymbolId> print;
  std::string title;
  std::vector<TableData> tables;  ///< indexed like Model::tables
  std::vector<int> finish;        ///< Model::finish indices in force
  OutputSpec output;              ///< PRTPLT, OUTPUT, PAGE, RANGE, LABEL in force

  void SetData(SymbolId id, double v) {
    for (auto& [sym, value] : data) {
      if (sym == id) {
        value = v;
        return;
      }
    }
    data.emplace_back(id, v);
  }
};

struct MultiValue {
  SymbolId symbol = kNoSymbol;
  std::vector<double> values;
  SourceLoc loc;
};

class RunBuilder {
 public:
  explicit RunBuilder(Context& ctx) : ctx_(ctx) {}

  void Run() {
    state_.tables.resize(ctx_.model.tables.size());
    CheckLateData();
    for (const RunBlock& block : ctx_.blocks) Block(block);
  }

 private:
  /// Data first given after an END has no value in the runs before it.
  void CheckLateData() {
    for (const auto& [id, def] : ctx_.data_defs) {
      if (def.block == 0 || ctx_.model.symbols[id].kind != SymbolKind::kData) continue;
      const std::string& name = ctx_.Name(id);
      if (ctx_.options.unset_is_zero) {
        ctx_.diag.Warning(def.loc, fmt::format("'{}' is first given a value after END; it is "
                                               "zero in the runs before",
                                               name));
      } else {
        ctx_.diag.Error(def.loc, fmt::format("'{}' is first given a value after END; run 1 "
                                             "has no value for it",
                                             name));
      }
    }
  }

  void Block(const RunBlock& block) {
    multi_ = MultiValue{};
    incon_locs_.clear();
    given_in_block_.clear();
    previous_start_ = block_start_;
    block_start_ = ctx_.model.runs.size();
    print_replaced_ = false;
    prepare_replaced_ = false;
    titled_in_block_ = false;
    output_cards_.NewBlock();
    std::vector<SourceLoc> locs;
    for (const ast::Statement* st : block.cards) {
      locs.push_back(st->loc);
      Card(*st);
    }
    output_cards_.EndBlock();
    // The runs read the bounds sorted (RunSpec's are always normalized).
    state_.relerr.Normalize();
    state_.abserr.Normalize();
    state_.bound_locs.Normalize();
    SourceLoc end = block.end.value_or(SourceLoc{});
    CheckTables();
    // A TIMER card whose FINTIM was refused has its error: "not set" would repeat it.
    if (!state_.timer.fintim && !ctx_.deck_incomplete && !fintim_refused_) {
      const std::string& fintim = ctx_.Name(static_cast<SymbolId>(SystemVariable::kFintim));
      ctx_.diag.Error(end, fmt::format("{0} is not set; a TIMER card must give {0}", fintim));
    }
    if (block.continues) return Continuation(end, locs);
    if (multi_.symbol == kNoSymbol) {
      Emit(state_, end, locs, std::nullopt);
      return;
    }
    for (double v : multi_.values) {
      RunState s = state_;
      s.SetData(multi_.symbol, v);
      Emit(s, end, locs, std::make_pair(multi_.symbol, v));
    }
    state_.SetData(multi_.symbol, multi_.values.back());  // the last value stays in force
  }

  /// A block ended by CONTINUE: one run that continues the last run emitted. A
  /// multi-valued PARAM in it keeps only its last value (S/360 CSMP: "ONLY LAST
  /// VALUE OF FAMILY USED FOR CONTIN RUN").
  void Continuation(SourceLoc end, const std::vector<SourceLoc>& locs) {
    if (ctx_.model.runs.empty()) return;  // the first block failed to give a run
    const int before = ctx_.model.runs.back().index;
    if (multi_.symbol != kNoSymbol) {
      ctx_.diag.Warning(multi_.loc,
                        fmt::format("a continued run takes one value: only the last value of "
                                    "'{}', {}, is used",
                                    ctx_.Name(multi_.symbol), multi_.values.back()));
      state_.SetData(multi_.symbol, multi_.values.back());
    } else if (block_start_ - previous_start_ > 1) {
      ctx_.diag.Warning(end, fmt::format("CONTINUE continues run {}, the last run of the "
                                         "multi-valued PARAM before it",
                                         before));
    }
    for (SourceLoc loc : incon_locs_) {
      ctx_.diag.Warning(loc,
                        "INCON in a continued run changes no state: the integrators go on "
                        "from where the run before stopped");
    }
    Emit(state_, end, locs, std::nullopt);
    ctx_.model.runs.back().continues = before;  // Emit may move the vector: no reference
  }

  void Emit(const RunState& s, SourceLoc end, const std::vector<SourceLoc>& locs,
            std::optional<std::pair<SymbolId, double>> multi) {
    RunSpec r;
    r.index = static_cast<int>(ctx_.model.runs.size()) + 1;
    r.data = s.data;
    if (multi) r.varied.push_back(*multi);
    if (!ctx_.model.runs.empty()) {
      const auto& first = ctx_.model.runs.front().data;
      for (const auto& entry : s.data) {
        if (multi && entry.first == multi->first) continue;
        auto it = std::find_if(first.begin(), first.end(),
                               [&](const auto& p) { return p.first == entry.first; });
        if (it == first.end() || it->second != entry.second) r.varied.push_back(entry);
      }
    }
    r.timer = s.timer;
    r.method = s.method;
    r.relerr = s.relerr;
    r.abserr = s.abserr;
    r.bound_locs = s.bound_locs;
    r.print = s.print;
    r.title = s.title;
    r.end_loc = end;
    r.card_locs = locs;
    r.tables = s.tables;
    r.finish = s.finish;
    r.output = s.output;
    ctx_.model.runs.push_back(std::move(r));
  }

  void Card(const ast::Statement& st) {
    if (output_cards_.Card(st)) return;
    const auto& body = st.body.get();
    if (const auto* d = boost::get<ast::DataStatement>(&body)) {
      if (d->keyword == Keyword::kIncon) incon_locs_.push_back(st.loc);
      for (const ast::DataItem& item : d->items) DataItem(d->keyword, item, st.loc);
    } else if (const auto* l = boost::get<ast::ListStatement>(&body)) {
      if (l->keyword == Keyword::kReset) return Reset(*l, st.loc);
      if (l->keyword == Keyword::kPrepare) return Prepare(*l, st.loc);
      Print(*l, st.loc);
    } else if (const auto* fin = boost::get<ast::FinishStatement>(&body)) {
      for (const ast::FinishItem& item : fin->items) FinishItem(item, st.loc);
    } else if (const auto* t = boost::get<ast::TextStatement>(&body)) {
      // Several TITLE cards before one END: every line is printed, in order.
      state_.title = titled_in_block_ && !state_.title.empty() ? state_.title + "\n" + Trim(t->text)
                                                               : Trim(t->text);
      titled_in_block_ = true;
    } else if (const auto* m = boost::get<ast::MethodStatement>(&body)) {
      MethodCard(*m, st.loc);
    } else if (const auto* f = boost::get<ast::FunctionStatement>(&body)) {
      TableCard(*f, st.loc);
    } else if (const auto* tab = boost::get<ast::TableStatement>(&body)) {
      TableValues(*tab);
    }
  }

  /// TABLE items: one data value per element (the elements were resolved, and their
  /// errors reported, by the statement pass).
  void TableValues(const ast::TableStatement& t) {
    for (const ast::TableItem& item : t.items) {
      auto it = ctx_.table_elements.find(&item);
      if (it == ctx_.table_elements.end()) continue;
      size_t k = 0;
      for (const ast::DataValue& v : item.values) {
        for (unsigned r = 0; r < v.repeat.value_or(1) && k < it->second.size(); ++r) {
          SymbolId id = it->second[k++];
          state_.SetData(id, ctx_.model.symbols[id].fixed ? std::trunc(v.value) : v.value);
        }
      }
    }
  }

  /// FINISH X=value: cards add to the conditions in force; RESET FINISH clears them.
  void FinishItem(const ast::FinishItem& item, SourceLoc card) {
    SourceLoc loc = item.loc.valid() ? item.loc : card;
    const std::string& r = item.relation;
    if (r == ".NE.") {
      ctx_.diag.Error(loc,
                      "FINISH X .NE. value cannot end a run where X reaches a value: use "
                      "X=value, or .GT., .GE., .LT., .LE.");
      return;
    }
    const bool rises = r == ".GT." || r == ">" || r == ".GE." || r == ">=";
    const bool falls = r == ".LT." || r == "<" || r == ".LE." || r == "<=";
    SymbolId id = KnownName(item.name.name, item.name.loc.valid() ? item.name.loc : loc);
    std::vector<Use> uses;
    std::optional<Expr> value = ConvertExpression(item.value, ctx_, uses);
    bool ok = id != kNoSymbol && value;
    for (const Use& u : uses) ok = KnownName(ctx_.Name(u.symbol), u.loc) != kNoSymbol && ok;
    if (!ok) return;
    const std::string shown = r == "=" ? "=" : (r.front() == '.' ? r : " " + r + " ");
    FinishCondition c{id,
                      std::move(*value),
                      item.name.name + shown + Show(item.value),
                      loc,
                      rises ? 1 : (falls ? -1 : 0),
                      r == ".GT." || r == ">" || r == ".LT." || r == "<"};
    for (int i : state_.finish)
      if (ctx_.model.finish[static_cast<size_t>(i)].text == c.text) return;  // already in force
    state_.finish.push_back(static_cast<int>(ctx_.model.finish.size()));
    ctx_.model.finish.push_back(std::move(c));
  }

  /// A name FINISH may read: one with a value (unknown ones are errors, with a suggestion).
  SymbolId KnownName(const std::string& name, SourceLoc loc) {
    SymbolId id = ctx_.Lookup(name);
    if (id != kNoSymbol && ctx_.model.symbols[id].kind != SymbolKind::kUnset) return id;
    if (ctx_.OnBadCard(name) || ctx_.NotAVariable(name, loc)) return kNoSymbol;
    Diagnostic& d = ctx_.diag.Error(loc, fmt::format("FINISH names unknown variable '{}'", name));
    if (!ctx_.NoteRenamed(d, name)) Context::SuggestName(d, loc, name, ctx_.KnownNames());
    return kNoSymbol;
  }

  /// The value of a FINISH item as the closing line shows it: a number in FORTRAN
  /// style (0.0, 5000.0, 1.5E-03), a name, or "expression".
  static std::string Show(const ast::Expression& e) {
    if (!e.rest.empty()) return "expression";
    const auto& v = e.first.get();
    if (const auto* id = boost::get<ast::Identifier>(&v)) return id->name;
    if (const auto* n = boost::get<ast::Number>(&v)) return ShowNumber(n->value);
    if (const auto* u = boost::get<ast::x3::forward_ast<ast::Unary>>(&v)) {
      const auto* n = boost::get<ast::Number>(&u->get().operand.get());
      if (n != nullptr && u->get().op == ast::OpCode::kNeg) return "-" + ShowNumber(n->value);
    }
    if (const auto* x = boost::get<ast::x3::forward_ast<ast::Expression>>(&v))
      return Show(x->get());
    return "expression";
  }

  static std::string ShowNumber(double v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  }

  /// RESET PRINT / RESET FINISH: the list in force is emptied (S1 p.20).
  void Reset(const ast::ListStatement& l, SourceLoc card) {
    for (const ast::ListItem& item : l.items) {
      SourceLoc loc = item.loc.valid() ? item.loc : card;
      if (item.name.name == "PRINT") {
        state_.print.clear();
      } else if (item.name.name == "FINISH") {
        state_.finish.clear();
      } else if (item.name.name == "PREPARE") {
        state_.output.prepare.clear();
      } else if (output_cards_.Reset(item.name.name)) {
      } else if (item.name.name == "TIMER") {
        ctx_.diag.Error(loc, "not supported yet: RESET " + item.name.name);
      } else {
        Diagnostic& d = ctx_.diag.Error(
            loc, fmt::format("unknown RESET list '{}'; RESET takes PRINT, FINISH, PREPARE, "
                             "PRTPLT, OUTPUT, PAGE, RANGE or LABEL",
                             item.name.name));
        Context::SuggestName(
            d, loc, item.name.name,
            {"PRINT", "FINISH", "PREPARE", "PRTPLT", "OUTPUT", "PAGE", "RANGE", "LABEL"});
      }
    }
  }

  /// FUNCTION F = x1, y1, x2, y2, ...: at least two points, x increasing strictly
  /// (CSMP: "ERROR IN COORDINATE ENTRIES"). n*v repeats v n times, as on data cards.
  void TableCard(const ast::FunctionStatement& f, SourceLoc card) {
    std::vector<double> v;
    const std::string& name = f.name.name;
    GivenOnce("FUNCTION " + name, card);
    bad_tables_.insert(name);  // until the card is found good: no follow-on errors at the uses
    for (const ast::DataValue& d : f.values) {
      if (v.size() + d.repeat.value_or(1) > kMaxListValues) {
        ctx_.diag.Error(d.loc.valid() ? d.loc : card,
                        fmt::format("FUNCTION {} has more than {} values", name, kMaxListValues));
        return;
      }
      v.insert(v.end(), d.repeat.value_or(1), d.value);
    }
    if (v.size() % 2 != 0) {
      ctx_.diag.Error(card, fmt::format("FUNCTION {} has an odd number of values ({}): it "
                                        "needs x, y pairs",
                                        name, v.size()));
      return;
    }
    if (v.size() < 4) {
      ctx_.diag.Error(
          card, fmt::format("FUNCTION {} needs at least 2 points, not {}", name, v.size() / 2));
      return;
    }
    TableData t;
    t.loc = card;
    for (size_t i = 0; i < v.size(); i += 2) {
      if (!t.x.empty() && !(v[i] > t.x.back())) {
        ctx_.diag.Error(card, fmt::format("FUNCTION {}: x must increase, but point {} has x = "
                                          "{} after {}",
                                          name, i / 2 + 1, v[i], t.x.back()));
        return;
      }
      t.x.push_back(v[i]);
      t.y.push_back(v[i + 1]);
    }
    state_.tables[ctx_.table_ids.at(name)] = std::move(t);
    bad_tables_.erase(name);
  }

  /// Every table a model statement uses must be given in this run; NLFGEN needs 3 points.
  void CheckTables() {
    for (const auto& use : ctx_.table_uses) {
      const TableData& t = state_.tables[use.table];
      const std::string& name = ctx_.model.tables[use.table];
      if (t.x.empty()) {
        if (!bad_tables_.count(name) && reported_tables_.insert(name).second) {
          ctx_.diag.Error(use.loc, fmt::format("table '{}' has no FUNCTION card in run {}; "
                                               "its first FUNCTION card comes after END",
                                               name, ctx_.model.runs.size() + 1));
        }
      } else if (use.builtin == Builtin::kNlfgen && t.x.size() < 3 &&
                 reported_cards_.insert(t.loc.line).second) {
        Diagnostic& d = ctx_.diag.Error(
            use.loc, fmt::format("NLFGEN needs at least 3 points, but FUNCTION {} has {}", name,
                                 t.x.size()));
        DiagnosticSink::AddNote(d, t.loc, fmt::format("FUNCTION {} is given here", name));
      }
    }
  }

  static std::string Trim(const std::string& s) {
    size_t b = s.find_first_not_of(' ');
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(' ') - b + 1);
  }

  /// The values of a data item into `out`: one, or a list with n*v meaning v repeated n
  /// times; empty after an error (reported).
  void Values(const ast::DataItem& item, SourceLoc loc, std::vector<double>& out) {
    out.clear();
    auto add = [&](const ast::DataValue& v, bool in_list) {
      SourceLoc vloc = v.loc.valid() ? v.loc : loc;
      if (v.repeat && !in_list) {
        ctx_.diag.Error(vloc, "a repeat count n*v is allowed only in a list in parentheses");
        return false;
      }
      if (v.repeat && *v.repeat == 0) {
        ctx_.diag.Error(vloc, "a repeat count must be at least 1");
        return false;
      }
      // Each value of a list is a run: a billion of them is a mistyped count, not a study.
      if (out.size() + v.repeat.value_or(1) > kMaxListValues) {
        ctx_.diag.Error(vloc, fmt::format("the list of '{}' has more than {} values (one run "
                                          "each){}",
                                          item.name.name, kMaxListValues,
                                          v.repeat ? fmt::format(": {}*{} repeats its value {} "
                                                                 "times",
                                                                 *v.repeat, v.value, *v.repeat)
                                                   : ""));
        return false;
      }
      out.insert(out.end(), v.repeat.value_or(1), v.value);
      return true;
    };
    const auto& rhs = item.rhs.get();
    if (const auto* v = boost::get<ast::DataValue>(&rhs)) {
      if (!add(*v, false)) out.clear();
    } else if (const auto* l = boost::get<ast::DataList>(&rhs)) {
      if (l->values.empty()) {
        ctx_.diag.Error(loc, fmt::format("no value for '{}'", item.name.name));
        return;
      }
      for (const ast::DataValue& x : l->values) {
        if (!add(x, true)) return out.clear();
      }
    }
  }

  void DataItem(Keyword k, const ast::DataItem& item, SourceLoc card) {
    SourceLoc loc = item.loc.valid() ? item.loc : card;
    // One buffer for every item: a deck's data cards are tens of thousands of items.
    std::vector<double>& values = values_;
    Values(item, loc, values);
    if (values.empty()) return;
    switch (k) {
      case Keyword::kTimer:
        return TimerItem(item, values, loc);
      case Keyword::kRelErr:
        return ErrorItem(k, state_.relerr, item, values, loc);
      case Keyword::kAbsErr:
        return ErrorItem(k, state_.abserr, item, values, loc);
      default:
        return Data(item, values, loc);
    }
  }

  bool Single(Keyword k, const ast::DataItem& item, const std::vector<double>& values,
              SourceLoc loc) {
    if (values.size() == 1) return true;
    ctx_.diag.Error(
        loc, fmt::format("{} takes one value for '{}'", ast::KeywordSpelling(k), item.name.name));
    return false;
  }

  void Data(const ast::DataItem& item, std::vector<double>& values, SourceLoc loc) {
    if (!item.subscripts.empty() || ctx_.FindArray(item.name.name) != nullptr) return;  // reported
    SymbolId id = ctx_.Lookup(item.name.name);
    if (id == kNoSymbol || ctx_.IsSystem(id)) return;  // reported by the statement pass
    if (ctx_.model.symbols[id].fixed) {
      for (double& v : values) v = std::trunc(v);
    }
    GivenOnce(item.name.name, loc);
    if (values.size() == 1) return state_.SetData(id, values.front());
    if (multi_.symbol != kNoSymbol) {
      Diagnostic& d = ctx_.diag.Error(
          loc, fmt::format("only one multi-valued data item is allowed per END block; '{}' "
                           "has a list too",
                           ctx_.Name(multi_.symbol)));
      DiagnosticSink::AddNote(d, multi_.loc,
                              fmt::format("the list of '{}' is here", ctx_.Name(multi_.symbol)));
      return;
    }
    state_.SetData(id, values.front());  // keeps the data in the order given
    multi_ = MultiValue{id, values, loc};
  }

  /// TIMER names the system variables by the names RENAME gave them (S/360 CSMP's
  /// "INCORRECT TIMER VAR. NAME" asks to check "that the system variable has been renamed").
  void TimerItem(const ast::DataItem& item, const std::vector<double>& values, SourceLoc loc) {
    Timer& t = state_.timer;
    const std::pair<SystemVariable, std::optional<double>*> kSlots[] = {
        {SystemVariable::kFintim, &t.fintim}, {SystemVariable::kDelt, &t.delt},
        {SystemVariable::kPrdel, &t.prdel},   {SystemVariable::kOutdel, &t.outdel},
        {SystemVariable::kDelmin, &t.delmin}, {SystemVariable::kDelmax, &t.delmax}};
    const std::string& name = item.name.name;
    std::optional<double>* slot = nullptr;
    std::vector<std::string> names;
    for (const auto& [v, s] : kSlots) {
      names.push_back(ctx_.Name(static_cast<SymbolId>(v)));
      if (names.back() == name) slot = s;
    }
    if (slot == nullptr) {
      Diagnostic& w =
          ctx_.diag.Warning(loc, fmt::format("unknown TIMER variable '{}' is ignored", name));
      for (const auto& [v, where] : ctx_.renamed) {
        if (name != SystemVariableName(v)) continue;
        DiagnosticSink::AddNote(w, where,
                                fmt::format("RENAME calls {} '{}' here", SystemVariableName(v),
                                            ctx_.Name(static_cast<SymbolId>(v))));
        return;
      }
      Context::SuggestName(w, loc, name, names);
      return;
    }
    fintim_refused_ = fintim_refused_ || slot == &t.fintim;  // until the value is taken
    if (!Single(Keyword::kTimer, item, values, loc)) return;
    if (!item.subscripts.empty()) {
      ctx_.diag.Error(loc, fmt::format("TIMER {} takes no subscript", name));
      return;
    }
    double v = values.front();
    if (!(v > 0)) {
      ctx_.diag.Error(loc, fmt::format("TIMER {} must be positive", name));
      return;
    }
    if (slot == &t.fintim) fintim_refused_ = false;
    GivenOnce("TIMER " + name, loc);
    *slot = v;
    for (const auto& [var, s] : kSlots)
      if (s == slot) t.locs[SystemVariableName(var)] = loc;
  }

  /// A value given twice in one END block: the later one is used, which is seldom what
  /// the deck meant (a copied card, a name mistyped for another).
  void GivenOnce(const std::string& key, SourceLoc loc) {
    auto [it, first] = given_in_block_.emplace(key, loc);
    if (first) return;
    const bool table = key.rfind("FUNCTION ", 0) == 0;
    const std::string name = key.rfind("TIMER ", 0) == 0 ? key.substr(6) : key;
    Diagnostic& w = ctx_.diag.Warning(
        loc, table ? fmt::format("{} is given twice before the same END: this table replaces "
                                 "the first",
                                 name)
                   : fmt::format("'{}' is given twice before the same END: this value replaces "
                                 "the first",
                                 name));
    DiagnosticSink::AddNote(w, it->second, "first given here");
    it->second = loc;
  }

  void ErrorItem(Keyword k, FlatMap<SymbolId, double>& into, const ast::DataItem& item,
                 const std::vector<double>& values, SourceLoc loc) {
    std::vector<SymbolId>& ids = ids_;  // one buffer for every item, as values_
    ErrorTargets(k, item, loc, ids);
    if (ids.empty() || !Single(k, item, values, loc)) return;
    if (values.front() < 0) {
      ctx_.diag.Error(loc, fmt::format("{} for '{}' must not be negative", ast::KeywordSpelling(k),
                                       item.name.name));
      return;
    }
    for (SymbolId id : ids) {
      into.Set(id, values.front());
      state_.bound_locs.Set(id, loc);
    }
  }

  /// The integrator outputs a RELERR/ABSERR item names, into `ids`: X, or Y(2), Y(1-3)
  /// or the whole array Y of an array integrator (one bound each); empty after an error
  /// (reported).
  void ErrorTargets(Keyword k, const ast::DataItem& item, SourceLoc loc,
                    std::vector<SymbolId>& ids) {
    ids.clear();
    const std::string& name = item.name.name;
    if (!item.subscripts.empty() || ctx_.FindArray(name) != nullptr) {
      ids = ctx_.ListElements(name, item.subscripts, loc);
      for (SymbolId id : ids) {
        if (ctx_.model.symbols[id].kind == SymbolKind::kState) continue;
        // The whole array named: the array is what is not an integrator output.
        ctx_.diag.Error(loc, fmt::format("{} names '{}', which is not an integrator output",
                                         ast::KeywordSpelling(k),
                                         item.subscripts.empty() ? name : ctx_.Name(id)));
        return ids.clear();
      }
      return;
    }
    SymbolId id = ctx_.Lookup(name);
    if (id == kNoSymbol || ctx_.model.symbols[id].kind != SymbolKind::kState) {
      Diagnostic& d =
          ctx_.diag.Error(loc, fmt::format("{} names '{}', which is not an integrator output",
                                           ast::KeywordSpelling(k), name));
      Context::SuggestName(d, loc, name, StateNames());
      return;
    }
    ids.push_back(id);
  }

  std::vector<std::string> StateNames() const {
    std::vector<std::string> names;
    for (const Symbol& s : ctx_.model.symbols) {
      if (s.kind == SymbolKind::kState && !s.hidden) names.push_back(s.name);
    }
    return names;
  }

  void MethodCard(const ast::MethodStatement& m, SourceLoc card) {
    static const std::vector<std::pair<std::string, Method>> kMethods = {
        {"RKS", Method::kRks},     {"RKSDP", Method::kRksdp}, {"MILNE", Method::kMilne},
        {"STIFF", Method::kStiff}, {"RKSFX", Method::kRksfx}, {"RECT", Method::kRect},
        {"TRAPZ", Method::kTrapz}, {"TRAP", Method::kTrapz},  {"SIMP", Method::kSimp},
        {"ADAMS", Method::kAdams}};
    const std::string& name = m.method.name;
    SourceLoc loc = m.method.loc.valid() ? m.method.loc : card;
    for (const auto& [spelling, method] : kMethods) {
      if (spelling == name) {
        state_.method = method;
        return;
      }
    }
    if (name == "CENTRL") {
      ctx_.diag.Error(loc, "not supported yet: METHOD CENTRL");
      return;
    }
    Diagnostic& d = ctx_.diag.Error(loc, fmt::format("unknown integration method '{}'", name));
    std::vector<std::string> names;
    for (const auto& entry : kMethods) names.push_back(entry.first);
    Context::SuggestName(d, loc, name, names);
  }

  /// The first PRINT card of a block replaces the list in force; more PRINT
  /// cards in the same block add to it.
  void Print(const ast::ListStatement& l, SourceLoc card) {
    if (!print_replaced_) state_.print.clear();
    print_replaced_ = true;
    Names(l, card, "PRINT", state_.print);
  }

  /// PREPARE keeps PRINT's rules: the first card of a block replaces the list,
  /// later ones add; TIME is always written and is not listed.
  void Prepare(const ast::ListStatement& l, SourceLoc card) {
    if (!prepare_replaced_) state_.output.prepare.clear();
    prepare_replaced_ = true;
    Names(l, card, "PREPARE", state_.output.prepare);
  }

  void Names(const ast::ListStatement& l, SourceLoc card, const char* what,
             std::vector<SymbolId>& list) {
    std::map<std::string, SourceLoc> on_card;  // a name twice on one card: a slip, said once
    for (const ast::ListItem& item : l.items) {
      SourceLoc loc = item.loc.valid() ? item.loc : card;
      const std::string& name = item.name.name;
      if (item.args.empty()) {
        auto [it, first] = on_card.emplace(name, loc);
        if (!first) {
          Diagnostic& w = ctx_.diag.Warning(
              loc,
              fmt::format("'{}' is named twice on this {} card: it is listed once", name, what));
          DiagnosticSink::AddNote(w, it->second, "first named here");
          continue;
        }
      }
      if (!item.args.empty() || ctx_.FindArray(name) != nullptr) {
        for (SymbolId e : ctx_.ListElements(name, item.args, loc)) AddOnce(list, e);
        continue;
      }
      SymbolId id = ctx_.Lookup(name);
      if (id == kNoSymbol) {
        if (ctx_.OnBadCard(name) || ctx_.NotAVariable(name, loc)) continue;
        Diagnostic& d =
            ctx_.diag.Error(loc, fmt::format("{} names unknown variable '{}'", what, name));
        if (!ctx_.NoteRenamed(d, name)) Context::SuggestName(d, loc, name, ctx_.KnownNames());
        continue;
      }
      if (id == static_cast<SymbolId>(SystemVariable::kTime)) continue;  // always printed
      AddOnce(list, id);
    }
  }

  static void AddOnce(std::vector<SymbolId>& list, SymbolId id) {
    if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
  }

  Context& ctx_;
  RunState state_;
  MultiValue multi_;
  std::vector<double> values_;                       ///< the values of the data item being read
  std::vector<SymbolId> ids_;                        ///< the integrators a RELERR/ABSERR item names
  std::map<std::string, SourceLoc> given_in_block_;  ///< data and TIMER names given so far
  std::vector<SourceLoc> incon_locs_;                ///< INCON cards of the block being read
  size_t block_start_ = 0;     ///< index of the first run of the block being read
  size_t previous_start_ = 0;  ///< ... and of the block before it
  bool print_replaced_ = false;
  bool fintim_refused_ = false;
  bool titled_in_block_ = false;  ///< a TITLE card came in this run block  ///< a TIMER card gave
                                  ///< FINTIM a value it refused
  bool prepare_replaced_ = false;
  OutputCards output_cards_{ctx_, state_.output};
  std::set<std::string> reported_tables_;
  std::set<std::string> bad_tables_;  ///< tables whose FUNCTION card was refused
  std::set<uint32_t> reported_cards_;
};

}  // namespace

void BuildRuns(Context& ctx) { RunBuilder(ctx).Run(); }

}  // namespace csmp::sema::detail
