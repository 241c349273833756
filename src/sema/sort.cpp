// Sort pass: orders the INITIAL and DYNAMIC equations so that every name is
// computed before it is read (a stable topological sort: independent statements
// keep their deck order). INTGRL outputs are known when DYNAMIC starts, so they
// are not nodes and break every loop through an integrator. An implicit loop
// (IMPL and its statements) is one node. A name read only through DELAY's
// stored past is a weak need: it is dropped when nothing else can be placed,
// which makes the delay close the loop. A loop that remains is an algebraic
// loop and is reported with each statement of it.
#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <functional>
#include <iterator>
#include <map>
#include <queue>
#include <set>
#include <tuple>

#include "sema/context.hpp"

namespace csmp::sema::detail {

namespace {

void MarkPastOnly(Expr& e) {
  if (e.kind == ExprKind::kCall && e.builtin == Builtin::kDelay) e.past_only = true;
  for (Expr& a : e.args) MarkPastOnly(a);
}

bool Before(const SourceLoc& a, const SourceLoc& b) {
  if (a.file != b.file) return a.file < b.file;
  return a.line != b.line ? a.line < b.line : a.column < b.column;
}

class SegmentSorter {
 public:
  /// The nodes of one sorted section (NOSORT sections split a segment): its
  /// equations and its PROCEDUREs, each of these one node with all its outputs.
  SegmentSorter(Context& ctx, Segment segment, int section) : ctx_(ctx), segment_(segment) {
    std::vector<std::pair<PendingEquation*, int>> nodes;
    for (PendingEquation& eq : ctx.equations) {
      if (eq.segment == segment && eq.section == section && eq.unit < 0 && !eq.dropped &&
          !eq.integrator && eq.loop < 0)
        nodes.push_back({&eq, -1});
    }
    for (size_t k = 0; k < ctx.units.size(); ++k) {
      const PendingUnit& u = ctx.units[k];
      if (u.segment != segment || u.section != section || !u.block.procedure) continue;
      PendingEquation& eq = procedures_.emplace_back();
      eq.segment = segment;
      eq.target = u.block.outputs.empty() ? kNoSymbol : u.block.outputs.front();
      eq.target_loc = u.name_loc;
      eq.loc = u.block.loc;
      eq.uses = u.uses;
      nodes.push_back({&eq, static_cast<int>(k)});
    }
    // Deck order, which the sort keeps among independent statements.
    std::stable_sort(nodes.begin(), nodes.end(), [](const auto& a, const auto& b) {
      return Before(a.first->loc, b.first->loc);
    });
    for (const auto& [eq, k] : nodes) {
      nodes_.push_back(eq);
      procedure_.push_back(k);
    }
    node_of_.assign(ctx.model.symbols.size(), -1);
    uses_.resize(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const PendingEquation& eq = *nodes_[i];
      if (procedure_[i] >= 0) {
        for (SymbolId t : ctx.units[static_cast<size_t>(procedure_[i])].block.outputs)
          node_of_[t] = static_cast<int>(i);
      } else {
        node_of_[eq.target] = static_cast<int>(i);
      }
      uses_[i] = eq.uses;
      for (size_t m : eq.members) {  // an implicit loop computes all its members' names
        const PendingEquation& member = ctx.equations[m];
        if (member.dropped) continue;
        node_of_[member.target] = static_cast<int>(i);
        uses_[i].insert(uses_[i].end(), member.uses.begin(), member.uses.end());
      }
    }
    needs_.resize(nodes_.size());
    weak_.resize(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      for (const Use& u : uses_[i]) AddNeeds(static_cast<int>(i), u);
    }
  }

  std::vector<Equation> Sort() {
    // Kahn's algorithm, always taking the ready statement that comes first in the deck;
    // when none is ready, the first one that lacks only names it reads through a delay.
    const size_t n = nodes_.size();
    std::vector<int> missing(n), missing_weak(n);
    std::vector<std::vector<int>> users(n), weak_users(n);
    for (size_t i = 0; i < n; ++i) {
      missing[i] = static_cast<int>(needs_[i].size());
      missing_weak[i] = static_cast<int>(weak_[i].size());
      for (int j : needs_[i]) users[j].push_back(static_cast<int>(i));
      for (int j : weak_[i]) weak_users[j].push_back(static_cast<int>(i));
    }
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    std::vector<bool> placed(n, false), queued(n, false);
    auto enqueue = [&](int i) {
      if (!queued[i] && missing[i] == 0 && missing_weak[i] == 0) {
        queued[i] = true;
        ready.push(i);
      }
    };
    for (size_t i = 0; i < n; ++i) enqueue(static_cast<int>(i));
    std::vector<Equation> out;
    while (out.size() < n) {
      int i = -1;
      bool early = false;
      if (!ready.empty()) {
        i = ready.top();
        ready.pop();
      } else {
        for (size_t k = 0; k < n && i < 0; ++k) {
          if (!placed[k] && missing[k] == 0) i = static_cast<int>(k);
        }
        if (i < 0) break;  // an algebraic loop
        early = true;
        queued[i] = true;
      }
      placed[i] = true;
      if (procedure_[i] >= 0) {
        Equation e;
        e.loc = nodes_[i]->loc;
        e.procedure = procedure_[i];
        out.push_back(e);
      } else {
        out.push_back(Emit(*nodes_[i], early));
      }
      for (int u : users[i]) {
        --missing[u];
        enqueue(u);
      }
      for (int u : weak_users[i]) {
        --missing_weak[u];
        enqueue(u);
      }
    }
    if (out.size() != n) ReportLoops(placed);
    return out;
  }

 private:
  /// What node i needs for the use u: the statement computing the name, and for a name
  /// passed to a FORTRAN array dummy (or subscripted at run time) those of the storage after it.
  void AddNeeds(int i, const Use& u) {
    size_t size = node_of_.size();
    size_t first = static_cast<size_t>(u.symbol);
    size_t last = u.extent > size - first ? size : first + u.extent;
    for (size_t s = first; s < last; ++s) {
      int j = node_of_[s];
      if (j < 0) continue;
      // The array after a name may cover the statement's own target; that is no loop
      // (the name itself reading the target still is one). An implicit loop reads its
      // own names by design.
      // A PROCEDURE reading its own output reads the value it had before.
      if (j == i && (s != first || !nodes_[i]->members.empty() || procedure_[i] >= 0)) continue;
      std::vector<int>& into = u.past ? weak_[i] : needs_[i];
      if (std::find(into.begin(), into.end(), j) == into.end()) into.push_back(j);
    }
  }

  // The statement's expressions move into the model: the sort is their last reader
  // (SortSegments), so a large deck does not hold every expression twice.
  Equation Emit(PendingEquation& eq, bool early) {
    Equation e{eq.target, std::move(eq.value), eq.loc};
    if (early) MarkPastOnly(e.value);
    if (!eq.implicit) return e;
    ImplicitLoop loop;
    loop.output = eq.target;
    loop.guess = std::move(eq.ic);
    loop.error = std::move(eq.impl_error);
    loop.fofy = eq.fofy;
    loop.loc = eq.loc;
    for (size_t m : eq.members) {
      PendingEquation& member = ctx_.equations[m];
      if (member.dropped) continue;
      loop.body.push_back({member.target, std::move(member.value), member.loc});
      if (early) MarkPastOnly(loop.body.back().value);
    }
    e.implicit = static_cast<int32_t>(ctx_.model.implicit_loops.size());
    ctx_.model.implicit_loops.push_back(std::move(loop));
    return e;
  }

  /// Tarjan's strongly connected components over the statements left unplaced.
  void ReportLoops(const std::vector<bool>& placed) {
    size_t n = nodes_.size();
    index_.assign(n, -1);
    low_.assign(n, 0);
    on_stack_.assign(n, false);
    for (size_t i = 0; i < n; ++i) {
      if (!placed[i] && index_[i] < 0) Connect(static_cast<int>(i));
    }
    std::sort(loops_.begin(), loops_.end());  // by first statement in the deck
    for (const std::vector<int>& loop : loops_) ReportLoop(loop);
  }

  void Connect(int v) {
    index_[v] = low_[v] = next_index_++;
    stack_.push_back(v);
    on_stack_[v] = true;
    for (int w : needs_[v]) {
      if (index_[w] < 0) {
        Connect(w);
        low_[v] = std::min(low_[v], low_[w]);
      } else if (on_stack_[w]) {
        low_[v] = std::min(low_[v], index_[w]);
      }
    }
    if (low_[v] != index_[v]) return;
    std::vector<int> component;
    int w;
    do {
      w = stack_.back();
      stack_.pop_back();
      on_stack_[w] = false;
      component.push_back(w);
    } while (w != v);
    bool self = std::find(needs_[v].begin(), needs_[v].end(), v) != needs_[v].end();
    if (component.size() > 1 || self) {
      std::sort(component.begin(), component.end());
      loops_.push_back(std::move(component));
    }
  }

  void ReportLoop(const std::vector<int>& loop) {
    std::string names;
    for (int i : loop) {
      if (!names.empty()) names += ", ";
      names += ctx_.Name(nodes_[i]->target);
    }
    Diagnostic& d =
        ctx_.diag.Error(nodes_[loop.front()]->target_loc,
                        fmt::format("algebraic loop in {}: {}", SegmentName(segment_), names));
    for (int i : loop) {
      // The first name of the loop that this statement reads (not through a delay).
      int next = -1;
      SymbolId name = kNoSymbol;
      for (const Use& u : uses_[i]) {
        if (u.past || u.symbol < 0 || static_cast<size_t>(u.symbol) >= node_of_.size()) continue;
        int j = node_of_[u.symbol];
        if (next < 0 && j >= 0 && std::find(loop.begin(), loop.end(), j) != loop.end()) {
          next = j;
          name = u.symbol;
        }
      }
      if (next < 0) name = nodes_[i]->target;  // read through an array's storage
      const PendingEquation& eq = *nodes_[i];
      DiagnosticSink::AddNote(d, eq.target_loc,
                              fmt::format("'{}' (line {}) needs '{}'", ctx_.Name(eq.target),
                                          eq.target_loc.line, ctx_.Name(name)));
    }
  }

  Context& ctx_;
  Segment segment_;
  std::vector<PendingEquation*> nodes_;     ///< deck order
  std::vector<int> procedure_;              ///< per node: its Context::units index, or -1
  std::deque<PendingEquation> procedures_;  ///< the nodes of the PROCEDUREs
  std::vector<int> node_of_;                ///< symbol -> node computing it, or -1
  std::vector<std::vector<Use>> uses_;      ///< per node (an implicit loop: all of it)
  std::vector<std::vector<int>> needs_;     ///< needs_[i]: nodes whose output node i reads
  std::vector<std::vector<int>> weak_;      ///< ... reads only through a delay
  std::vector<int> index_, low_, stack_;
  std::vector<bool> on_stack_;
  int next_index_ = 0;
  std::vector<std::vector<int>> loops_;
};

/// One segment: its sorted sections (TERMINAL's in deck order), each followed
/// by the NOSORT sections that come after it in the deck.
std::vector<Equation> SegmentOrder(Context& ctx, Segment segment) {
  int sections = 1;
  for (const PendingEquation& eq : ctx.equations)
    if (eq.segment == segment) sections = std::max(sections, eq.section + 1);
  for (const PendingUnit& u : ctx.units)
    if (u.segment == segment) sections = std::max(sections, u.section + 1);
  std::vector<Equation> out;
  for (int s = 0; s < sections; ++s) {
    if (segment != Segment::kTerminal) {
      std::vector<Equation> part = SegmentSorter(ctx, segment, s).Sort();
      out.insert(out.end(), std::make_move_iterator(part.begin()),
                 std::make_move_iterator(part.end()));
    } else {
      std::vector<Equation> part;
      for (PendingEquation& eq : ctx.equations)
        if (eq.segment == segment && eq.section == s && eq.unit < 0 && !eq.dropped &&
            !eq.integrator)
          part.push_back({eq.target, std::move(eq.value), eq.loc});
      for (size_t k = 0; k < ctx.units.size(); ++k) {
        const PendingUnit& u = ctx.units[k];
        if (u.segment != segment || u.section != s || !u.block.procedure) continue;
        Equation e;
        e.loc = u.block.loc;
        e.procedure = static_cast<int32_t>(k);
        part.push_back(e);
      }
      std::stable_sort(part.begin(), part.end(),
                       [](const Equation& a, const Equation& b) { return Before(a.loc, b.loc); });
      out.insert(out.end(), std::make_move_iterator(part.begin()),
                 std::make_move_iterator(part.end()));
    }
    for (size_t k = 0; k < ctx.units.size(); ++k) {
      const PendingUnit& u = ctx.units[k];
      if (u.segment != segment || u.section != s || u.block.procedure) continue;
      Equation e;
      e.loc = u.block.loc;
      e.procedure = static_cast<int32_t>(k);
      out.push_back(e);
    }
  }
  return out;
}

/// Where a statement runs within its segment: sorted section k and its PROCEDUREs, then
/// the NOSORT sections that follow section k, in deck order.
using RunPosition = std::tuple<int, int, size_t>;

RunPosition PositionOf(const Context& ctx, int section, int unit) {
  if (unit < 0 || ctx.units[static_cast<size_t>(unit)].block.procedure) return {section, 0, 0};
  return {section, 1, static_cast<size_t>(unit)};
}

/// A NOSORT section that reads a name which only a later statement of its segment computes
/// sees the value of the evaluation before (0 at the first): legal CSMP, and at times meant
/// as a memory, but more often a section in the wrong place, so it is a warning.
void WarnNosortReadingLater(Context& ctx, Segment segment) {
  std::map<SymbolId, std::pair<RunPosition, SourceLoc>> first;  // the earliest definition
  for (const PendingEquation& eq : ctx.equations) {
    if (eq.segment != segment || eq.dropped || eq.integrator || eq.target == kNoSymbol) continue;
    const RunPosition at = PositionOf(ctx, eq.section, eq.unit);
    auto [it, inserted] = first.try_emplace(eq.target, at, eq.target_loc);
    if (!inserted && at < it->second.first) it->second = {at, eq.target_loc};
  }
  for (size_t k = 0; k < ctx.units.size(); ++k) {
    const PendingUnit& u = ctx.units[k];
    if (u.segment != segment || u.block.procedure) continue;
    const RunPosition reader = PositionOf(ctx, u.section, static_cast<int>(k));
    std::set<SymbolId> said;
    for (const Use& use : u.uses) {
      auto it = first.find(use.symbol);
      if (it == first.end() || !(reader < it->second.first) || use.past) continue;
      if (!said.insert(use.symbol).second) continue;
      const std::string& name = ctx.model.symbols[use.symbol].name;
      Diagnostic& d = ctx.diag.Warning(
          use.loc, fmt::format("'{}' is read here before {} computes it: a NOSORT section runs "
                               "where it stands, so it sees the value of the evaluation before "
                               "(0 at the first)",
                               name, segment == Segment::kInitial ? "INITIAL" : "DYNAMIC"));
      DiagnosticSink::AddNote(d, it->second.second, fmt::format("'{}' is computed here", name));
    }
  }
}

}  // namespace

void SortSegments(Context& ctx) {
  WarnNosortReadingLater(ctx, Segment::kInitial);
  WarnNosortReadingLater(ctx, Segment::kDynamic);
  ctx.model.initial = SegmentOrder(ctx, Segment::kInitial);
  ctx.model.dynamic = SegmentOrder(ctx, Segment::kDynamic);
  ctx.model.terminal = SegmentOrder(ctx, Segment::kTerminal);
  size_t integrators = 0;
  for (const PendingEquation& eq : ctx.equations) integrators += !eq.dropped && eq.integrator;
  ctx.model.integrators.reserve(ctx.model.integrators.size() + integrators);
  for (PendingEquation& eq : ctx.equations) {
    if (eq.dropped) continue;
    if (eq.integrator)
      ctx.model.integrators.push_back({eq.target, std::move(eq.ic), std::move(eq.value), eq.loc});
  }
  for (PendingUnit& u : ctx.units) ctx.model.procedures.push_back(std::move(u.block));
}

}  // namespace csmp::sema::detail
