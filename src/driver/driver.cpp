// Driver: Model + Program + RunSpecs -> solver runs -> observer rows (see driver.hpp).
#include "driver/driver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "base/s360_float.hpp"
#include "driver/debug_dumps.hpp"
#include "driver/fortran_caller.hpp"
#include "driver/model_system.hpp"
#include "driver/model_writes.hpp"
#include "driver/output_plan.hpp"
#include "driver/run_recorder.hpp"
#include "driver/timer.hpp"

namespace csmp::driver {

namespace {

const char* const kTimerNames[] = {"FINTIM", "DELT", "PRDEL", "OUTDEL", "DELMIN", "DELMAX"};

bool IsTimerName(const std::string& n) {
  return std::find(std::begin(kTimerNames), std::end(kTimerNames), n) != std::end(kTimerNames);
}

void ApplyTimerOverride(sema::Timer& t, const std::string& name, double v) {
  if (name == "FINTIM") t.fintim = v;
  if (name == "DELT") t.delt = v;
  if (name == "PRDEL") t.prdel = v;
  if (name == "OUTDEL") t.outdel = v;
  if (name == "DELMIN") t.delmin = v;
  if (name == "DELMAX") t.delmax = v;
}

solve::Method ToSolver(sema::Method m) {
  switch (m) {
    case sema::Method::kRks:
      return solve::Method::kRks;
    case sema::Method::kRksdp:
      return solve::Method::kRksdp;
    case sema::Method::kMilne:
      return solve::Method::kMilne;
    case sema::Method::kStiff:
      return solve::Method::kStiff;
    case sema::Method::kRksfx:
      return solve::Method::kRksfx;
    case sema::Method::kRect:
      return solve::Method::kRect;
    case sema::Method::kTrapz:
      return solve::Method::kTrapz;
    case sema::Method::kSimp:
      return solve::Method::kSimp;
    case sema::Method::kAdams:
      return solve::Method::kAdams;
  }
  return solve::Method::kRks;
}

// The card images of the statement that starts at `loc` (continuations included).
std::vector<std::string> CardsAt(const SourceSet& sources, SourceLoc loc) {
  std::vector<std::string> cards;
  if (!loc.valid() || loc.file >= sources.size()) return cards;
  const SourceFile& f = sources.Get(loc.file);
  for (uint32_t line = loc.line; line <= f.line_count(); ++line) {
    std::string card(f.Line(line).substr(0, 72));
    while (!card.empty() && card.back() == ' ') card.pop_back();
    bool continued = card.size() >= 3 && card.compare(card.size() - 3, 3, "...") == 0;
    cards.push_back(std::move(card));
    if (!continued) break;
  }
  return cards;
}

class RunExecutor {
 public:
  RunExecutor(const sema::Model& model, const eval::Program& program, const SourceSet& sources,
              const Options& options, out::Observer& observer, DiagnosticSink& diag)
      : model_(model),
        prog_(program),
        sources_(sources),
        opt_(options),
        obs_(observer),
        diag_(diag),
        writes_(model, observer) {
    rt_.writes = &writes_;
    // The subprograms' WRITEs print where the model's own do: in INITIAL and TERMINAL
    // and at output points, in order with the rows, never in the solver's trials.
    if (opt_.fortran) {
      opt_.fortran->SetS360(opt_.s360);
      opt_.fortran->SetOutput([this](int, std::string_view record) {
        if (rt_.writing) writes_.Record(std::string(record));
      });
    }
  }

  /// Names shown as the varied values of every run, in order of first appearance.
  void SetVariedNames(std::vector<sema::SymbolId> ids) { varied_names_ = std::move(ids); }
  /// Returns false when the run failed.
  bool Run(const sema::RunSpec& run, int run_count, solve::Stats& stats);

 private:
  /// The system variables' names in the deck (RENAME), for the headers.
  out::SystemNames SystemNames() const {
    auto name = [this](sema::SystemVariable v) {
      sema::SymbolId id = model_.System(v);
      return id >= 0 ? model_.symbols[id].name : std::string(sema::SystemVariableName(v));
    };
    using V = sema::SystemVariable;
    return {name(V::kTime),  name(V::kDelt),   name(V::kDelmin), name(V::kFintim),
            name(V::kPrdel), name(V::kOutdel), name(V::kDelmax)};
  }
  void SetSystemValue(sema::SystemVariable var, double v) {
    sema::SymbolId id = model_.System(var);
    if (id >= 0) slots_[id] = v;
  }
  std::vector<double> Breakpoints(double t0, double fintim, const sema::RunSpec& run);
  /// Where the last run that ended well stopped, for a run that continues it.
  struct Carry {
    int run = 0;  ///< its index
    double time = 0;
  };
  std::optional<Carry> carry_;
  /// The card echo of the last run's cards (Header), and where they are.
  out::SharedLines cards_;
  std::vector<SourceLoc> cards_locs_;
  bool cards_made_ = false;
  /// A continued run's start: checks that it can continue, returns its start time.
  std::optional<double> ContinueFrom(const sema::RunSpec& run);
  bool RunInitial(const sema::RunSpec& run);
  bool RunTerminal(const sema::RunSpec& run);
  bool SegmentOk(const sema::RunSpec& run, const char* segment, const eval::Block& block,
                 const std::vector<double>& before, const eval::Runtime& rt_before);
  void AddFortranError(Diagnostic& d);
  /// Reports a failed run; returns the short reason for the table's closing line.
  std::string ReportBoundFailure(const sema::RunSpec& run, const solve::Result& r, double time);
  std::string ReportFailure(const sema::RunSpec& run, const solve::Result& r,
                            const ModelSystem& system);
  /// The first statement of DYNAMIC whose value is NaN or infinite after an evaluation.
  const eval::StatementMark* NotFinite() const;
  /// An output point where a value is not finite: the run fails there.
  void ReportNotFinite(const sema::RunSpec& run, double t);
  /// Re-evaluates DYNAMIC on a copy of a failing point and reports the statement that
  /// went wrong there (or `why`); returns the short reason.
  std::string ReportBadStatement(const sema::RunSpec& run, double time, std::vector<double> copy,
                                 eval::Runtime rt_copy, const std::string& why);
  out::RunInfo Header(const sema::RunSpec& run, int run_count, const ResolvedTimer& timer,
                      sema::Method method, const std::vector<sema::SymbolId>& columns);

  const sema::Model& model_;
  const eval::Program& prog_;
  const SourceSet& sources_;
  const Options& opt_;
  out::Observer& obs_;
  DiagnosticSink& diag_;
  std::vector<double> slots_;
  std::vector<sema::SymbolId> varied_names_;
  eval::Runtime rt_;    ///< the FUNCTION tables of the current run
  ModelWrites writes_;  ///< the model's WRITE statements -> the listing
  /// Runs a block whose WRITE statements print (INITIAL, TERMINAL).
  void ExecuteWriting(const eval::Block& block) {
    rt_.writing = true;
    eval::Execute(block, slots_.data(), &rt_);
    rt_.writing = false;
  }
  void SetTables(const sema::RunSpec& run, bool keep_memory);
  /// --compat 360: every REAL value of the run's slots (constants, data, the TIMER
  /// variables the model reads) becomes a short float, truncated (docs/compat.md,
  /// "Constants"). The solver makes its own times short floats from the decimal grid.
  void ToShortFloats();
  void WarnClamps(const sema::RunSpec& run);
  void WarnChattering(const sema::RunSpec& run, const ModelSystem& system);
  int FinishMetAtStart(const sema::RunSpec& run, ModelSystem& system, const std::vector<double>& y);
};

/// The first relational FINISH condition (X.GT.v, ...) of the run that holds at the start,
/// or -1 (an X=v condition never stops a run at its start).
int RunExecutor::FinishMetAtStart(const sema::RunSpec& run, ModelSystem& system,
                                  const std::vector<double>& y) {
  bool relational = false;
  for (int f : run.finish) relational |= model_.finish.at(static_cast<size_t>(f)).direction != 0;
  if (!relational) return -1;
  system.Evaluate(slots_[prog_.time_slot], y.data());
  eval::Execute(prog_.finish, slots_.data(), &rt_);
  for (size_t i = 0; i < run.finish.size(); ++i) {
    const sema::FinishCondition& c = model_.finish.at(static_cast<size_t>(run.finish[i]));
    const double g = slots_[prog_.finish_slots[static_cast<size_t>(run.finish[i])]];
    const bool holds = c.direction > 0 ? (c.strict ? g > 0 : g >= 0) : (c.strict ? g < 0 : g <= 0);
    if (c.direction != 0 && holds) return static_cast<int>(i);
  }
  return -1;
}

/// One warning per switch that chattered and was unlocked (ModelSystem::LockSwitches).
void RunExecutor::WarnChattering(const sema::RunSpec& run, const ModelSystem& system) {
  for (auto [m, t] : system.unlocked()) {
    diag_.Warning(prog_.switches[m].loc,
                  fmt::format("run {}: this switch chatters at TIME = {:.6g} (its mode flips "
                              "back at once); from there on it is evaluated at every evaluation, "
                              "as under a fixed-step method, instead of being located as a root",
                              run.index, t));
  }
}

void RunExecutor::ToShortFloats() {
  for (size_t i = 0; i < slots_.size(); ++i) {
    // INTEGER (FIXED) values are binary fullwords on the S/360, not floats.
    const bool fixed = i < model_.symbols.size() && model_.symbols[i].fixed;
    if (!fixed) slots_[i] = s360::Chop(slots_[i]);
  }
}

void RunExecutor::SetTables(const sema::RunSpec& run, bool keep_memory) {
  rt_.tables.assign(model_.tables.size(), {});
  // Memory blocks start empty in every run but a continued one.
  if (!keep_memory) rt_.memory.assign(prog_.memory_count, {});
  rt_.accepting = false;
  rt_.fault = {};
  for (size_t i = 0; i < run.tables.size() && i < rt_.tables.size(); ++i) {
    rt_.tables[i].x = run.tables[i].x;
    rt_.tables[i].y = run.tables[i].y;
  }
}

/// One warning per table and run: the first input outside the table's range
/// (CSMP: "INPUT TO FUNCTION GENERATOR ... BELOW SPECIFIED RANGE", printed once).
void RunExecutor::WarnClamps(const sema::RunSpec& run) {
  for (size_t i = 0; i < rt_.tables.size(); ++i) {
    const eval::TableRuntime& t = rt_.tables[i];
    if (!t.clamped) continue;
    // Said at the call that went outside (a table can have several), the table beside it.
    const SourceLoc* call = eval::TableCallAt(prog_, t.clamp_at);
    Diagnostic& d = diag_.Warning(
        call ? *call : run.tables[i].loc,
        fmt::format("run {}: input {:.6g} to FUNCTION {} is {} its range [{:.6g}, "
                    "{:.6g}] at TIME = {:.6g}; the {} value is used",
                    run.index, t.clamp_input, model_.tables[i], t.above ? "above" : "below",
                    t.x.front(), t.x.back(), t.clamp_time, t.above ? "last" : "first"));
    if (call) DiagnosticSink::AddNote(d, run.tables[i].loc, "the table is given here");
  }
}

std::vector<double> RunExecutor::Breakpoints(double t0, double fintim, const sema::RunSpec& run) {
  eval::Execute(prog_.breakpoints, slots_.data(), &rt_);
  std::vector<double> times;
  for (const eval::Breakpoint& b : prog_.breakpoint_slots) {
    double t = slots_[b.slot];
    if (!std::isfinite(t)) {
      diag_.Warning(b.loc, fmt::format("run {}: switching time is not a finite number", run.index));
      continue;
    }
    if (t > t0 && t < fintim) times.push_back(t);
  }
  // IMPULS(P1, P2) fires at P1 + k*P2 (computed, not accumulated); P2 <= 0: at P1 only.
  // A train is capped at a million breakpoints (then it fires at accepted steps only).
  for (const eval::Program::ImpulseTrain& train : prog_.impulse_trains) {
    const double p1 = slots_[train.first], p2 = slots_[train.period];
    if (!std::isfinite(p1) || !std::isfinite(p2)) continue;
    const double count = p2 > 0 ? std::floor((fintim - p1) / p2) + 1 : 1;
    if (!(count <= 1e6)) continue;
    for (long k = 0; k < static_cast<long>(count); ++k) {
      const double t = p1 + static_cast<double>(k) * p2;
      if (t > t0 && t < fintim) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

out::RunInfo RunExecutor::Header(const sema::RunSpec& run, int run_count,
                                 const ResolvedTimer& timer, sema::Method method,
                                 const std::vector<sema::SymbolId>& columns) {
  out::RunInfo info;
  info.index = run.index;
  info.count = run_count;
  info.continues = run.continues;
  info.title = run.title;
  info.method = sema::MethodName(method);
  info.timer = {timer.delt, timer.delmin, timer.fintim, timer.prdel, timer.outdel, timer.delmax};
  info.names = SystemNames();
  for (auto [id, v] : run.data) info.data.push_back({model_.symbols[id].name, slots_[id]});
  // Every run reports the same varied names (those varied in any run of the
  // deck), so CSV columns and JSON keys agree across runs.
  for (sema::SymbolId id : varied_names_)
    info.varied.push_back({model_.symbols[id].name, slots_[id]});
  // The runs of one block (a PARAM list's) have the same cards: made once, shared.
  if (!cards_made_ || run.card_locs != cards_locs_) {
    std::vector<std::string> cards;
    for (SourceLoc loc : run.card_locs)
      for (std::string& c : CardsAt(sources_, loc)) cards.push_back(std::move(c));
    // The values the command line put in place of the deck's, after the cards they
    // override, so that the echo shows what the run used.
    for (const std::string& line : opt_.echo) cards.push_back(line);
    cards_ = std::move(cards);
    cards_locs_ = run.card_locs;
    cards_made_ = true;
  }
  info.cards = cards_;
  for (sema::SymbolId id : columns) info.columns.push_back(model_.symbols[id].name);
  return info;
}

// The variable a failure text names: the first quoted name ("state 'Y' is NaN",
// "rate of 'Y' is +Inf"), or empty.
std::string QuotedName(const std::string& what) {
  const size_t a = what.find('\'');
  const size_t b = a == std::string::npos ? a : what.find('\'', a + 1);
  return b == std::string::npos ? "" : what.substr(a + 1, b - a - 1);
}

// S/360 CSMP's bounds for a state the deck gives none (docs/methods.md §3).
constexpr double kDefaultRelErr = 1e-4, kDefaultAbsErr = 1e-3;

// The RELERR or ABSERR a state runs with: the command line's, else the deck's, else
// the default.
double StateBound(const std::optional<double>& option, const FlatMap<sema::SymbolId, double>& deck,
                  sema::SymbolId state, double fallback) {
  auto it = deck.find(state);
  return option.value_or(it != deck.end() ? it->second : fallback);
}

// A value in a message: NaN and infinities by name (fmt would say "-nan").
std::string ShowValue(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  return fmt::format("{:.6g}", v);
}

// Splits the solver's "at TIME = t: why" into t and why.
std::pair<double, std::string> SplitSolverMessage(const std::string& msg, double t_end) {
  const std::string prefix = "at TIME = ";
  if (msg.rfind(prefix, 0) == 0) {
    size_t colon = msg.find(": ", prefix.size());
    if (colon != std::string::npos)
      return {std::strtod(msg.c_str() + prefix.size(), nullptr), msg.substr(colon + 2)};
  }
  return {t_end, msg};
}

// A state whose error bound ABSERR + RELERR*|Y| is zero (ABSERR 0 while Y is 0) or not
// finite at the start of a step: named, with its bounds and where the deck gives them.
std::string RunExecutor::ReportBoundFailure(const sema::RunSpec& run, const solve::Result& r,
                                            double time) {
  const sema::SymbolId id = prog_.state_slots[static_cast<size_t>(r.bound_state)];
  const sema::Symbol& s = model_.symbols[id];
  const double rel = StateBound(opt_.relerr, run.relerr, id, kDefaultRelErr);
  const double abs = StateBound(opt_.abserr, run.abserr, id, kDefaultAbsErr);
  std::string what = fmt::format(
      "the error bound ABSERR + RELERR*|Y| of '{}' is {} (ABSERR {}, RELERR {}, {} = {}), "
      "which no step can meet",
      s.name, std::isfinite(abs + rel * std::fabs(r.bad_value)) ? "zero" : "not finite",
      ShowValue(abs), ShowValue(rel), s.name, ShowValue(r.bad_value));
  Diagnostic& d = diag_.Error(
      run.end_loc,
      fmt::format("run {}: simulation failed at TIME = {:.6g}: {}", run.index, time, what));
  auto loc = run.bound_locs.find(id);
  if (loc != run.bound_locs.end())
    DiagnosticSink::AddNote(d, loc->second,
                            fmt::format("the bounds of '{}' are given here", s.name));
  return what;
}

// The FORTRAN runtime error behind a failure, if there was one, as a note.
void RunExecutor::AddFortranError(Diagnostic& d) {
  if (!opt_.fortran || !opt_.fortran->error()) return;
  d.notes.push_back(fortran::ToDiagnostic(*opt_.fortran->error()));
  d.notes.back().severity = Severity::kNote;
}

std::string RunExecutor::ReportFailure(const sema::RunSpec& run, const solve::Result& r,
                                       const ModelSystem& system) {
  auto [time, why] = SplitSolverMessage(r.message, r.t_end);
  if (r.bound_state >= 0 && static_cast<size_t>(r.bound_state) < prog_.state_slots.size())
    return ReportBoundFailure(run, r, time);
  if (!system.failed() && r.bad_state >= 0) {  // a step's update left a state without a value
    const sema::Symbol& s = model_.symbols[prog_.state_slots[static_cast<size_t>(r.bad_state)]];
    std::string what = fmt::format("state '{}' is {}", s.name, ShowValue(r.bad_value));
    Diagnostic& d = diag_.Error(
        run.end_loc,
        fmt::format("run {}: simulation failed at TIME = {:.6g}: {}", run.index, time, what));
    DiagnosticSink::AddNote(d, s.defined_at, fmt::format("'{}' is integrated here", s.name));
    return what;
  }
  if (!system.failed()) {
    Diagnostic& d = diag_.Error(
        run.end_loc,
        fmt::format("run {}: simulation failed at TIME = {:.6g}: {}", run.index, time, why));
    AddFortranError(d);
    return why;
  }
  // Re-evaluate at the first failing point and name what went wrong there.
  time = system.fail_time();
  std::vector<double> copy = slots_;
  const std::vector<double>& y = system.fail_state();
  for (size_t i = 0; i < y.size(); ++i) {
    const sema::Symbol& s = model_.symbols[prog_.state_slots[i]];
    if (!std::isfinite(y[i])) {
      std::string what = fmt::format("state '{}' is {}", s.name, ShowValue(y[i]));
      Diagnostic& d = diag_.Error(run.end_loc, fmt::format("run {}: simulation failed at TIME = "
                                                           "{:.6g}: {}",
                                                           run.index, time, what));
      DiagnosticSink::AddNote(d, s.defined_at, fmt::format("'{}' is integrated here", s.name));
      return what;
    }
    copy[prog_.state_slots[i]] = y[i];
  }
  copy[prog_.time_slot] = time;
  return ReportBadStatement(run, time, std::move(copy), rt_, why);
}

std::string RunExecutor::ReportBadStatement(const sema::RunSpec& run, double time,
                                            std::vector<double> copy, eval::Runtime rt_copy,
                                            const std::string& why) {
  // The re-evaluation runs on copies: it must not record table clamps.
  rt_copy.fault = {};
  const eval::StatementMark* bad = eval::FindBadStatement(prog_.dynamic, copy.data(), &rt_copy);
  std::string what = bad ? fmt::format("{} is {}", bad->what, ShowValue(copy[bad->slot])) : why;
  const bool fault = rt_copy.fault.kind != eval::RuntimeFault::Kind::kNone;
  if (fault) what = eval::DescribeFault(rt_copy.fault, model_);
  if (bad && bad->runaway) what = bad->what;
  // A FORTRAN subprogram that failed is the cause; the NaN it left is only the symptom.
  const fortran::RunStatus* fortran_error =
      opt_.fortran && opt_.fortran->error() ? &*opt_.fortran->error() : nullptr;
  if (fortran_error) what = fortran::ToDiagnostic(*fortran_error).message;
  Diagnostic& d = diag_.Error(
      run.end_loc,
      fmt::format("run {}: simulation failed at TIME = {:.6g}: {}", run.index, time, what));
  if (fortran_error) {
    DiagnosticSink::AddNote(d, fortran_error->loc, "the subprogram fails here");
    if (bad) DiagnosticSink::AddNote(d, bad->loc, fmt::format("{} is computed here", bad->what));
    return what;
  }
  if (bad && bad->runaway) {
    DiagnosticSink::AddNote(d, bad->loc, "the block begins here");
  } else if (bad && fault) {  // the NaN is the fault's mark, not a value of the model
    DiagnosticSink::AddNote(d, bad->loc, fmt::format("in {}", bad->what));
  } else if (bad) {
    DiagnosticSink::AddNote(
        d, bad->loc, fmt::format("{} becomes {} here", bad->what, ShowValue(copy[bad->slot])));
  }
  AddFortranError(d);
  return what;
}

const eval::StatementMark* RunExecutor::NotFinite() const {
  for (const eval::StatementMark& m : prog_.dynamic.marks)
    if (!std::isfinite(slots_[m.slot])) return &m;
  return nullptr;
}

void RunExecutor::ReportNotFinite(const sema::RunSpec& run, double t) {
  // The output point again, every block as defined there (ModelSystem::Sample).
  eval::Runtime rt_copy = rt_;
  std::vector<double> copy = slots_;
  ModelSystem::AsSampled(prog_, rt_copy, copy.data());
  const std::string what = ReportBadStatement(run, t, std::move(copy), std::move(rt_copy),
                                              "a value is not a finite number");
  obs_.End({out::RunEnd::Reason::kFailed, t, what, QuotedName(what)});
  WarnClamps(run);
}

/// A continued run goes on from where the run before stopped; that run must have ended
/// well, and FINTIM (counted from TIME 0) must lie beyond the time it stopped at.
std::optional<double> RunExecutor::ContinueFrom(const sema::RunSpec& run) {
  if (!carry_ || carry_->run != run.continues) {
    diag_.Error(run.end_loc, fmt::format("run {} continues run {}, which did not end at FINTIM "
                                         "or a FINISH condition; run {} is not run",
                                         run.index, run.continues, run.index));
    return std::nullopt;
  }
  return carry_->time;
}

/// After INITIAL or TERMINAL ran from `before`: false (reported) when a subscript was out
/// of bounds, a procedural loop ran away or a FORTRAN subprogram failed there.
bool RunExecutor::SegmentOk(const sema::RunSpec& run, const char* segment, const eval::Block& block,
                            const std::vector<double>& before, const eval::Runtime& rt_before) {
  const eval::StatementMark* runaway = nullptr;
  for (const eval::StatementMark& m : block.marks)
    if (m.runaway && !std::isfinite(slots_[m.slot])) runaway = &m;
  if (rt_.fault.kind != eval::RuntimeFault::Kind::kNone) {
    // Find the statement on a copy: the segment again from the values it started with.
    std::vector<double> copy = before;
    eval::Runtime rt_copy = rt_before;
    const eval::StatementMark* bad = eval::FindBadStatement(block, copy.data(), &rt_copy);
    Diagnostic& d =
        diag_.Error(run.end_loc, fmt::format("run {}: {} failed: {}", run.index, segment,
                                             eval::DescribeFault(rt_.fault, model_)));
    if (bad) DiagnosticSink::AddNote(d, bad->loc, fmt::format("in {}", bad->what));
    return false;
  }
  // A failed CALL leaves NaN in its block's flag, which looks like a runaway loop: the
  // subprogram's own error is the cause.
  if (opt_.fortran && opt_.fortran->error()) {
    const fortran::RunStatus& e = *opt_.fortran->error();
    Diagnostic& d = diag_.Error(
        run.end_loc,
        fmt::format("run {}: {} failed: {}", run.index, segment, fortran::ToDiagnostic(e).message));
    DiagnosticSink::AddNote(d, e.loc, "the subprogram fails here");
    if (runaway != nullptr)
      DiagnosticSink::AddNote(d, runaway->loc, "in the block that begins here");
    return false;
  }
  if (runaway != nullptr) {
    Diagnostic& d = diag_.Error(
        run.end_loc, fmt::format("run {}: {} failed: {}", run.index, segment, runaway->what));
    DiagnosticSink::AddNote(d, runaway->loc, "the block begins here");
    return false;
  }
  // A NaN or an infinity is no value: the segment failed at the first statement giving one
  // (as DYNAMIC's values fail at an output point), not at the integrator that reads it.
  for (const eval::StatementMark& m : block.marks) {
    if (std::isfinite(slots_[m.slot])) continue;
    Diagnostic& d =
        diag_.Error(run.end_loc, fmt::format("run {}: {} failed: {} is {}", run.index, segment,
                                             m.what, ShowValue(slots_[m.slot])));
    DiagnosticSink::AddNote(d, m.loc,
                            fmt::format("{} becomes {} here", m.what, ShowValue(slots_[m.slot])));
    return false;
  }
  return true;
}

/// INITIAL and the initial conditions; false (reported) when they failed.
bool RunExecutor::RunInitial(const sema::RunSpec& run) {
  const std::vector<double> before = slots_;
  const eval::Runtime rt_before = rt_;
  ExecuteWriting(prog_.initial);
  if (!SegmentOk(run, "INITIAL", prog_.initial, before, rt_before)) return false;
  const std::vector<double> after_initial = slots_;
  const eval::Runtime rt_after = rt_;
  eval::Execute(prog_.ics, slots_.data(), &rt_);
  return SegmentOk(run, "the initial conditions", prog_.ics, after_initial, rt_after);
}

/// TERMINAL, once at the end of a run that ended well; false (reported) when it failed.
bool RunExecutor::RunTerminal(const sema::RunSpec& run) {
  rt_.fault = {};
  if (opt_.fortran) opt_.fortran->ClearError();
  const std::vector<double> before = slots_;
  const eval::Runtime rt_before = rt_;
  ExecuteWriting(prog_.terminal);
  return SegmentOk(run, "TERMINAL", prog_.terminal, before, rt_before);
}

bool RunExecutor::Run(const sema::RunSpec& run, int run_count, solve::Stats& stats) {
  stats = {};
  // A continued run keeps every value where the run before left it (states, TIME,
  // memory blocks, TERMINAL's results); its data cards are applied on top.
  const bool continued = run.continues > 0;
  std::optional<double> start = continued ? ContinueFrom(run) : 0.0;
  carry_.reset();
  if (!start) return false;
  const double t0 = *start;
  if (!continued) slots_ = prog_.initial_slots;
  for (auto [id, v] : run.data) slots_[id] = model_.symbols[id].fixed ? std::trunc(v) : v;
  sema::Timer timer_in = run.timer;
  for (const Override& o : opt_.overrides) {
    if (IsTimerName(o.name)) {
      ApplyTimerOverride(timer_in, o.name, o.value);
    } else {
      sema::SymbolId id = model_.Find(o.name);
      slots_[id] = model_.symbols[id].fixed ? std::trunc(o.value) : o.value;
    }
  }
  if (continued && !(timer_in.fintim.value_or(0.0) > t0)) {
    diag_.Error(run.end_loc,
                fmt::format("run {} continues run {}, which stopped at TIME = {:.6g}, but its "
                            "FINTIM is {:.6g}: FINTIM counts from TIME 0, so give a larger one "
                            "on a TIMER card before CONTINUE",
                            run.index, run.continues, t0, timer_in.fintim.value_or(0.0)));
    return false;
  }
  std::vector<std::string> adjustments;
  ResolvedTimer timer = ResolveTimer(timer_in, adjustments, t0);
  for (const std::string& a : adjustments) {
    // Each adjustment starts with the name of the value it adjusts: the warning goes there.
    auto given = timer_in.locs.find(a.substr(0, a.find(' ')));
    const bool located = given != timer_in.locs.end() && given->second.valid();
    diag_.Warning(located ? given->second : run.end_loc, fmt::format("run {}: {}", run.index, a));
  }
  sema::Method method = opt_.method.value_or(run.method);
  // A stiff method's steps span many decades (a fast transient, then steps of
  // the order of FINTIM): CSMP's default floor FINTIM*1E-7 would stop it at the
  // first transient, so under STIFF only a DELMIN the deck gives is enforced.
  if (method == sema::Method::kStiff && !timer_in.delmin) timer.delmin = 0;
  if (std::string why = TimerTooLarge(timer, t0, solve::IsFixedStep(ToSolver(method)));
      !why.empty()) {
    diag_.Error(run.end_loc, fmt::format("run {}: {}", run.index, why));
    return false;
  }

  SetSystemValue(sema::SystemVariable::kFintim, timer.fintim);
  SetSystemValue(sema::SystemVariable::kDelt, timer.delt);
  SetSystemValue(sema::SystemVariable::kPrdel, timer.prdel);
  SetSystemValue(sema::SystemVariable::kOutdel, timer.outdel);
  SetSystemValue(sema::SystemVariable::kDelmin, timer.delmin);
  SetSystemValue(sema::SystemVariable::kDelmax, timer.delmax);
  slots_[prog_.time_slot] = t0;
  rt_.s360 = opt_.s360;
  if (opt_.s360) ToShortFloats();

  SetTables(run, continued);
  if (opt_.fortran) opt_.fortran->ClearError();
  writes_.Hold();  // INITIAL's WRITEs follow the run's header
  if (!continued && !RunInitial(run)) {
    writes_.Discard();
    return false;
  }

  solve::Settings s;
  s.method = ToSolver(method);
  s.t0 = t0;
  s.fintim = timer.fintim;
  bool fixed = solve::IsFixedStep(s.method);
  s.delt = fixed || timer.delt_given ? timer.delt : 0.0;
  s.delmin = timer.delmin;
  s.delmax = timer.delmax;
  s.output_times = OutputGrid(t0, timer.fintim, timer.prdel);
  const OutputPlan plan = PlanOutput(run.output);
  OutputTimes grid =
      MergeGrids(s.output_times, OutputGrid(t0, timer.fintim, timer.outdel), timer.fintim);
  if (!plan.sampled.empty()) s.output_times = grid.times;
  s.breakpoints = Breakpoints(t0, timer.fintim, run);
  s.s360 = opt_.s360;
  s.stop = opt_.stop;
  s.jacobian = opt_.jacobian;
  s.jacobian_check = opt_.jacobian_check;
  for (sema::SymbolId st : prog_.state_slots) {
    s.relerr.push_back(StateBound(opt_.relerr, run.relerr, st, kDefaultRelErr));
    s.abserr.push_back(StateBound(opt_.abserr, run.abserr, st, kDefaultAbsErr));
  }

  std::vector<sema::SymbolId> columns = run.print;
  if (columns.empty()) {
    for (sema::SymbolId st : prog_.state_slots)
      if (!model_.symbols[st].hidden) columns.push_back(st);
  }
  out::RunInfo info = Header(run, run_count, timer, method, columns);
  info.start_time = t0;
  AddPlan(plan, model_, info);
  obs_.Begin(info);
  writes_.Release();

  ModelSystem system(prog_, slots_.data(), &rt_);
  system.SetFortran(opt_.fortran);
  if (continued) system.SetAcceptedBefore(t0);
  std::vector<int> finish_dir;
  for (int f : run.finish) finish_dir.push_back(model_.finish.at(static_cast<size_t>(f)).direction);
  system.SetFinish(run.finish, finish_dir);
  // Adaptive methods locate the switches as roots; eight events of one switch within
  // this span are chattering (docs/methods.md §5).
  // (--compat 360: CSMP's RKS, whose switches act on the whole step like the fixed ones.)
  if (!fixed && !opt_.s360) system.LockSwitches(std::fmax(timer.delmin, 1e-9 * timer.fintim));
  std::vector<double> y(prog_.state_slots.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = slots_[prog_.state_slots[i]];
  DebugDumps debug(model_, prog_, run, y, OutputGrid(t0, timer.fintim, timer.prdel), timer.delt,
                   grid.tolerance);
  if (debug.active()) {
    system.SetAcceptHook([&](double t, const double* state) {
      if (!debug.active()) return;
      system.Sample(t, state);
      debug.At(t, slots_.data(), obs_);
    });
  }
  std::vector<double> row(columns.size());
  double last_row = -std::numeric_limits<double>::infinity();
  std::vector<double> sample(plan.sampled.size());
  bool not_finite = false;  // a value at an output point was NaN or infinite: the run stops
  double not_finite_at = 0;
  auto emit = [&](double t, const double* state) {
    // An output point: DYNAMIC's WRITEs print here, before the row (never in the
    // solver's trial evaluations, docs/semantics.md "WRITE and FORMAT"). Every block
    // gives its defined value at t, and no NaN or infinity is ever printed.
    rt_.writing = true;
    system.Sample(t, state);
    rt_.writing = false;
    if ((not_finite = NotFinite() != nullptr)) {
      not_finite_at = t;
      return false;
    }
    last_row = t;
    auto [print, sampled] = plan.sampled.empty() ? std::pair{true, false} : grid.At(t);
    if (print) {
      for (size_t i = 0; i < columns.size(); ++i) row[i] = slots_[columns[i]];
      obs_.Row(t, row);
    }
    if (sampled) {  // OUTDEL: the values of the plots and RANGE
      for (size_t i = 0; i < sample.size(); ++i) sample[i] = slots_[plan.sampled[i]];
      obs_.OutRow(t, sample);
    }
    return true;
  };
  if (y.empty()) {
    // No integrators: the model is a function of TIME only; print it on the grid.
    for (double t : s.output_times) {
      if (solve::StopRequested(s)) {
        obs_.End({out::RunEnd::Reason::kFailed, t, "interrupted"});
        return false;
      }
      if (!emit(t, y.data())) {
        ReportNotFinite(run, not_finite_at);
        return false;
      }
      system.AcceptStep(t, y.data());  // the print grid is its step grid
    }
    const bool terminal_ok = RunTerminal(run);
    obs_.End({out::RunEnd::Reason::kFinTim, timer.fintim, ""});
    WarnClamps(run);
    if (terminal_ok) carry_ = Carry{run.index, timer.fintim};
    return terminal_ok;
  }
  const int met = FinishMetAtStart(run, system, y);
  solve::Result r;
  if (met >= 0) {  // a relational FINISH that holds at the start ends the run there
    emit(s.t0, y.data());
    r.status = solve::Result::Status::kRoot;
    r.t_end = s.t0;
    r.root_index = met;
  } else {
    r = solve::Integrate(system, s, y, emit);
  }
  stats = r.stats;
  WarnChattering(run, system);
  if (r.status == solve::Result::Status::kStopped && not_finite) {
    ReportNotFinite(run, not_finite_at);
    return false;
  }
  if (r.status == solve::Result::Status::kStopped) {  // Options::stop
    obs_.End({out::RunEnd::Reason::kFailed, r.t_end, "interrupted"});
    return false;
  }
  if (r.status == solve::Result::Status::kFailed) {
    std::string why = ReportFailure(run, r, system);
    double when =
        system.failed() ? system.fail_time() : SplitSolverMessage(r.message, r.t_end).first;
    obs_.End({out::RunEnd::Reason::kFailed, when, why, QuotedName(why)});
    WarnClamps(run);
    return false;
  }
  out::RunEnd end{out::RunEnd::Reason::kFinTim, r.t_end, ""};
  if (r.status == solve::Result::Status::kRoot && r.root_index >= 0) {
    // FINISH: a last row at the stop time, then the condition on the closing line.
    if (last_row < r.t_end && !emit(r.t_end, y.data())) {
      ReportNotFinite(run, not_finite_at);
      return false;
    }
    const size_t which = static_cast<size_t>(run.finish.at(static_cast<size_t>(r.root_index)));
    end = {out::RunEnd::Reason::kFinish, r.t_end, model_.finish.at(which).text};
  }
  system.Sample(r.t_end, y.data());
  const bool terminal_ok = RunTerminal(run);
  obs_.End(end);
  WarnClamps(run);
  if (terminal_ok) carry_ = Carry{run.index, r.t_end};
  return terminal_ok;
}

/// The deck's own runs.
class DeckRuns final : public RunSource {
 public:
  explicit DeckRuns(const sema::Model& m) : m_(m) {}
  size_t size() const override { return m_.runs.size(); }
  bool Selected(size_t) const override { return true; }
  bool ContinuesPrevious(size_t index) const override {
    return index > 1 && m_.runs[index - 1].continues > 0;
  }
  sema::RunSpec Run(size_t index) const override { return m_.runs[index - 1]; }
  std::vector<sema::SymbolId> VariedNames() const override {
    std::vector<sema::SymbolId> varied;
    for (const sema::RunSpec& run : m_.runs)
      for (auto [id, v] : run.varied)
        if (std::find(varied.begin(), varied.end(), id) == varied.end()) varied.push_back(id);
    return varied;
  }

 private:
  const sema::Model& m_;
};

/// What the runs need besides the executor's own state, shared by every thread.
/// Chains are handed out in run order: a chain is a selected run and the runs that
/// CONTINUE it (each starts where the one before stopped, so they stay together).
struct Job {
  const sema::Model& model;
  const eval::Program& program;
  const SourceSet& sources;
  const Options& options;
  const RunSource& runs;
  std::vector<sema::SymbolId> varied;
  size_t cursor = 1;  ///< the next run not yet handed out
  int executed = 0, failed = 0;
  std::vector<solve::Stats> stats;
  std::vector<size_t> indices;

  /// The next chain [first, last), or false when every run is handed out.
  bool NextChain(size_t& first, size_t& last) {
    if (options.stop && options.stop->load()) return false;
    const size_t n = runs.size();
    while (cursor <= n && !runs.Selected(cursor)) ++cursor;
    if (cursor > n) return false;
    first = cursor++;
    while (cursor <= n && runs.Selected(cursor) && runs.ContinuesPrevious(cursor)) ++cursor;
    last = cursor;
    return true;
  }
};

struct ChainResult {
  int executed = 0, failed = 0;
  std::vector<solve::Stats> stats;
  std::vector<size_t> indices;
};

ChainResult RunChain(const Job& job, RunExecutor& exec, size_t first, size_t last) {
  ChainResult r;
  const int count = static_cast<int>(job.runs.size());
  for (size_t i = first; i < last; ++i) {
    const sema::RunSpec run = job.runs.Run(i);
    solve::Stats stats;
    if (!exec.Run(run, count, stats)) ++r.failed;
    ++r.executed;
    if (job.options.keep_stats) r.stats.push_back(stats);
    r.indices.push_back(i);
  }
  return r;
}

void Collect(Job& job, const ChainResult& r) {
  job.executed += r.executed;
  job.failed += r.failed;
  job.stats.insert(job.stats.end(), r.stats.begin(), r.stats.end());
  job.indices.insert(job.indices.end(), r.indices.begin(), r.indices.end());
}

/// The chains on `jobs` threads. Each worker records a chain's observer calls and
/// diagnostics; this thread passes them on in chain order as they complete. Workers
/// keep at most a few chains ahead of that order, so the memory held does not grow
/// with the number of runs.
void RunParallel(Job& job, int jobs, out::Observer& observer, DiagnosticSink& diag) {
  struct Done {
    RunRecorder recorder;
    ChainResult result;
    std::vector<Diagnostic> diagnostics;
    std::exception_ptr error;
  };
  const size_t window = 4 * static_cast<size_t>(jobs);
  std::map<size_t, std::unique_ptr<Done>> done;  ///< by chain number
  std::mutex mu;
  std::condition_variable cv;
  size_t handed = 0, passed = 0;  ///< chains handed out, chains passed on
  bool all_handed = false, stop = false;
  // Each worker's sink starts as a copy of the job's (without its diagnostics), so that
  // positions inside macro expansions still get their chain of calls.
  DiagnosticSink blank = diag;
  blank.Clear();
  auto work = [&, blank]() mutable {
    Redirect redirect;
    RunExecutor exec(job.model, job.program, job.sources, job.options, redirect, blank);
    exec.SetVariedNames(job.varied);
    for (;;) {
      size_t chain = 0, first = 0, last = 0;
      {
        std::unique_lock lock(mu);
        cv.wait(lock, [&] { return stop || all_handed || handed < passed + window; });
        if (stop || all_handed) return;
        if (!job.NextChain(first, last)) {
          all_handed = true;
          cv.notify_all();
          return;
        }
        chain = handed++;
      }
      auto d = std::make_unique<Done>();
      redirect.To(&d->recorder);
      try {
        d->result = RunChain(job, exec, first, last);
      } catch (...) {
        d->error = std::current_exception();
      }
      d->diagnostics = blank.Take();
      {
        std::lock_guard lock(mu);
        done[chain] = std::move(d);
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> threads;
  auto finish = [&] {
    {
      std::lock_guard lock(mu);
      stop = true;
    }
    cv.notify_all();
    for (std::thread& t : threads) t.join();
    threads.clear();
  };
  for (int k = 0; k < jobs; ++k) threads.emplace_back(work);
  try {
    for (size_t chain = 0;; ++chain) {
      std::unique_ptr<Done> d;
      {
        std::unique_lock lock(mu);
        cv.wait(lock, [&] { return done.count(chain) > 0 || (all_handed && chain >= handed); });
        if (done.count(chain) == 0) break;
        d = std::move(done[chain]);
        done.erase(chain);
      }
      d->recorder.Replay(observer);
      for (Diagnostic& x : d->diagnostics) diag.Append(std::move(x));
      if (d->error) std::rethrow_exception(d->error);
      Collect(job, d->result);
      {
        std::lock_guard lock(mu);
        ++passed;
      }
      cv.notify_all();
    }
  } catch (...) {
    finish();
    throw;
  }
  finish();
}

}  // namespace

bool CheckCompatMethods(const std::vector<sema::RunSpec>& runs, std::optional<sema::Method> method,
                        DiagnosticSink& diag) {
  bool ok = true;
  for (const sema::RunSpec& run : runs) {
    const sema::Method m = method.value_or(run.method);
    if (m != sema::Method::kMilne && m != sema::Method::kStiff && m != sema::Method::kRksdp)
      continue;
    ok = false;
    diag.Error(method ? SourceLoc{} : run.end_loc,
               fmt::format("run {}: METHOD {} has no --compat 360 form: CSMP's formulas for it "
                           "are not known (docs/compat.md); use RKS, RKSFX, RECT, TRAPZ, SIMP or "
                           "ADAMS, or run without --compat",
                           run.index, sema::MethodName(m)));
    if (method) break;  // --method: one error for the command line
  }
  return ok;
}

namespace {

/// The constants of an expression beyond the short floats' range, each reported once.
void CheckConstants(const sema::Expr& e, std::set<std::pair<uint32_t, uint32_t>>& seen,
                    DiagnosticSink& diag, bool& ok) {
  if (e.kind == sema::ExprKind::kNumber && std::fabs(e.number) > s360::kMax &&
      seen.insert({e.loc.line, e.loc.column}).second) {
    ok = false;
    diag.Error(e.loc, fmt::format("the constant {:.6g} is beyond the largest System/360 short "
                                  "float (about 7.2E+75): --compat 360 cannot represent it",
                                  e.number));
  }
  for (const sema::Expr& a : e.args) CheckConstants(a, seen, diag, ok);
}

}  // namespace

bool CheckCompatRange(const sema::Model& model, const std::vector<Override>& overrides,
                      DiagnosticSink& diag) {
  auto set_here = [&](sema::SymbolId id) {
    return std::any_of(overrides.begin(), overrides.end(),
                       [&](const Override& o) { return model.Find(o.name) == id; });
  };
  bool ok = true;
  auto beyond = [](double v) { return std::isfinite(v) && std::fabs(v) > s360::kMax; };
  std::set<std::string> said;  // a value given once and in force in every run: said once
  auto report = [&](SourceLoc loc, const std::string& what, double v) {
    if (!said.insert(fmt::format("{}:{}:{}", loc.line, loc.column, what)).second) return;
    ok = false;
    diag.Error(loc, fmt::format("{} = {:.6g} is beyond the largest System/360 short float "
                                "(about 7.2E+75): --compat 360 cannot represent it",
                                what, v));
  };
  for (const sema::RunSpec& run : model.runs) {
    for (auto [id, v] : run.data) {
      if (!beyond(v)) continue;
      const std::string& name = model.symbols[id].name;
      if (set_here(id))
        report({}, "--set " + name, v);
      else
        report(model.symbols[id].defined_at, "'" + name + "'", v);
    }
    const sema::Timer& t = run.timer;
    const std::pair<const char*, const std::optional<double>*> timers[] = {
        {"FINTIM", &t.fintim}, {"DELT", &t.delt},     {"PRDEL", &t.prdel},
        {"OUTDEL", &t.outdel}, {"DELMIN", &t.delmin}, {"DELMAX", &t.delmax}};
    for (auto [name, value] : timers) {
      if (!*value || !beyond(**value)) continue;
      auto at = t.locs.find(name);
      const bool located = at != t.locs.end() && at->second.valid();
      report(located ? at->second : SourceLoc{}, located ? name : std::string("--set ") + name,
             **value);
    }
    for (size_t i = 0; i < run.tables.size() && i < model.tables.size(); ++i)
      for (const std::vector<double>* points : {&run.tables[i].x, &run.tables[i].y})
        for (double v : *points)
          if (beyond(v)) report(run.tables[i].loc, "a point of FUNCTION " + model.tables[i], v);
  }
  std::set<std::pair<uint32_t, uint32_t>> seen;
  auto equations = [&](const std::vector<sema::Equation>& eqs) {
    for (const sema::Equation& eq : eqs) CheckConstants(eq.value, seen, diag, ok);
  };
  equations(model.initial);
  equations(model.dynamic);
  equations(model.terminal);
  for (const sema::Integrator& in : model.integrators) {
    CheckConstants(in.ic, seen, diag, ok);
    CheckConstants(in.rate, seen, diag, ok);
  }
  for (const sema::ImplicitLoop& loop : model.implicit_loops) {
    CheckConstants(loop.guess, seen, diag, ok);
    CheckConstants(loop.error, seen, diag, ok);
    equations(loop.body);
  }
  for (const sema::ProceduralBlock& pb : model.procedures)
    for (const sema::ProcStatement& st : pb.statements) {
      CheckConstants(st.value, seen, diag, ok);
      for (const sema::Expr& a : st.args) CheckConstants(a, seen, diag, ok);
    }
  for (const sema::FinishCondition& f : model.finish) CheckConstants(f.value, seen, diag, ok);
  return ok;
}

JobResult RunAll(const sema::Model& model, const eval::Program& program, const SourceSet& sources,
                 const Options& options, out::Observer& observer, DiagnosticSink& diag) {
  DeckRuns deck(model);
  const RunSource& runs = options.runs ? *options.runs : deck;
  Job job{model, program, sources, options, runs, runs.VariedNames(), 1, 0, 0, {}, {}};
  for (const Override& o : options.overrides) {
    sema::SymbolId id = IsTimerName(o.name) ? sema::kNoSymbol : model.Find(o.name);
    if (id >= 0 && std::find(job.varied.begin(), job.varied.end(), id) == job.varied.end())
      job.varied.push_back(id);
  }
  // A deck with FORTRAN subprograms runs on one thread: their local and COMMON values
  // carry over from run to run, so its runs depend on each other.
  const int jobs = options.fortran ? 1 : std::max(1, options.jobs);
  if (jobs <= 1 || runs.size() <= 1) {
    RunExecutor exec(model, program, sources, options, observer, diag);
    exec.SetVariedNames(job.varied);
    size_t first = 0, last = 0;
    while (job.NextChain(first, last)) Collect(job, RunChain(job, exec, first, last));
  } else {
    RunParallel(job, jobs, observer, diag);
  }
  JobResult result;
  result.runs = job.executed;
  result.failed_runs = job.failed;
  result.stats = std::move(job.stats);
  result.indices = std::move(job.indices);
  result.stopped = options.stop && options.stop->load();
  observer.Finish();
  return result;
}

}  // namespace csmp::driver
