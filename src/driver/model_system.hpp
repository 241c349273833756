// The compiled program seen as an ODE system by the solver: DYNAMIC as the derivatives,
// FINISH conditions and (adaptive methods) the switching functions of the switches as
// roots, MODINT resets as state changes (docs/methods.md §5).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "driver/fortran_caller.hpp"
#include "eval/program.hpp"
#include "solve/solver.hpp"

namespace csmp::driver {

class ModelSystem final : public solve::OdeSystem {
 public:
  ModelSystem(const eval::Program& program, double* slots, eval::Runtime* rt = nullptr)
      : p_(program), slots_(slots), rt_(rt) {
    if (rt_ != nullptr) rt_->ResetSwitches(p_.switches.size());
    for (const eval::Switch& sw : p_.switches)
      has_modint_ = has_modint_ || sw.op == eval::Opcode::kModint;
    FindStateRuns();
  }

  size_t size() const override { return p_.state_slots.size(); }

  /// Puts (t, y) into the slots and runs DYNAMIC (computed values and rates).
  void Evaluate(double t, const double* y) {
    if (!state_runs_.empty())
      CopyStateRuns(y);
    else
      ScatterStates(y);
    slots_[p_.time_slot] = t;
    eval::Execute(p_.dynamic, slots_, rt_);
  }

  /// An output point (a printed row, PREPARE, DEBUG, TERMINAL's values): DYNAMIC at
  /// (t, y) with every block as defined at t, whatever the locked modes and the interval
  /// being integrated (the value that holds from a switching time on, STEP and IMPULS at
  /// FINTIM included); the recorded modes are not touched.
  void Sample(double t, const double* y) {
    if (rt_ == nullptr) return Evaluate(t, y);
    const eval::Runtime::SwitchPolicy policy = rt_->switch_policy;
    const double end = slots_[p_.interval_end_slot], rt_end = rt_->interval_end;
    for (size_t m = 0; m < event_time_.size(); ++m)
      rt_->at_equality[m] = std::fabs(t - event_time_[m]) <= solve::EventTimeTolerance(t);
    AsSampled(p_, *rt_, slots_);
    Evaluate(t, y);
    rt_->switch_policy = policy;
    slots_[p_.interval_end_slot] = end;
    rt_->interval_end = rt_end;
  }
  /// Sets `rt` and `slots` so that an evaluation gives every block as defined: locked
  /// switches sampled (free ones, under fixed-step methods, are so already), and no
  /// interval end making a STEP or IMPULS the left limit.
  static void AsSampled(const eval::Program& p, eval::Runtime& rt, double* slots) {
    if (rt.switch_policy == eval::Runtime::SwitchPolicy::kLocked)
      rt.switch_policy = eval::Runtime::SwitchPolicy::kSample;
    slots[p.interval_end_slot] = rt.interval_end = std::numeric_limits<double>::infinity();
  }

  bool TestsItsRates() const override { return true; }
  bool Derivatives(double t, const double* y, double* ydot) override {
    Trial(t, y);
    const size_t n = p_.rate_slots.size();
    // A rate is read from its own slot, or from the name's when it is a name.
    bool ok = Gather(ydot, n);
    // A subscript out of bounds or an implicit loop that failed: no value either. The
    // fault is the evaluation's, not the run's: the next one starts without it.
    if (rt_ != nullptr && rt_->fault.kind != eval::RuntimeFault::Kind::kNone) {
      ok = false;
      rt_->fault = {};
    }
    if (ok) return true;
    // The latest failing point since the last accepted step: where the solver gave up,
    // if it does (a trial point it steps around is forgotten at the next step).
    failed_ = true;
    fail_time_ = t;
    fail_state_.assign(y, y + n);
    return false;
  }

  /// An evaluation since the last accepted step whose derivatives had no value.
  bool failed() const { return failed_; }
  double fail_time() const { return fail_time_; }
  const std::vector<double>& fail_state() const { return fail_state_; }

  /// The FINISH conditions of this run (indices into Program::finish_slots) and their
  /// directions (+1: only reached from below, -1: from above, 0: either).
  void SetFinish(std::vector<int> active, std::vector<int> directions = {}) {
    finish_ = std::move(active);
    finish_dir_ = std::move(directions);
    finish_dir_.resize(finish_.size(), 0);
  }

  /// Adaptive methods: the switches are locked between events located as roots. Eight
  /// events of one switch within `chatter_span` unlock it (docs/methods.md §5).
  void LockSwitches(double chatter_span) {
    locked_ = rt_ != nullptr && !p_.switches.empty();
    if (rt_ != nullptr) rt_->impulse_points_only = true;
    chatter_span_ = chatter_span;
    history_.assign(p_.switches.size(), {});
  }
  /// A switch unlocked because it chattered: its index in Program::switches and the time.
  const std::vector<std::pair<size_t, double>>& unlocked() const { return unlocked_; }

  size_t root_count() const override {
    return finish_.size() + (locked_ ? 2 * p_.switches.size() : 0);
  }
  size_t stop_root_count() const override { return finish_.size(); }
  void RootDirections(int* dir) const override {
    for (size_t i = 0; i < root_count(); ++i) dir[i] = i < finish_.size() ? finish_dir_[i] : 0;
  }
  void Roots(double t, const double* y, double* g) override {
    Trial(t, y);
    eval::Execute(p_.finish, slots_, rt_);
    for (size_t i = 0; i < finish_.size(); ++i)
      g[i] = slots_[p_.finish_slots[static_cast<size_t>(finish_[i])]];
    if (locked_) std::copy(rt_->switch_g.begin(), rt_->switch_g.end(), g + finish_.size());
  }

  void SwitchModes(double t, double* y, const std::vector<std::pair<int, int>>& crossed) override {
    if (rt_ == nullptr || p_.switches.empty()) return;
    std::vector<int8_t> crossing(2 * p_.switches.size(), 0);
    event_time_.resize(p_.switches.size(), -std::numeric_limits<double>::infinity());
    for (auto [root, dir] : crossed) {
      const size_t j = static_cast<size_t>(root) - finish_.size();
      crossing[j] = static_cast<int8_t>(dir);
      event_time_[j / 2] = t;
      NoteEvent(j / 2, t);
    }
    const std::vector<int64_t> before = rt_->modes;
    Decide(t, y, before, crossing);
    std::fill(rt_->crossed.begin(), rt_->crossed.end(), 0);
    rt_->switch_policy =
        locked_ ? eval::Runtime::SwitchPolicy::kLocked : eval::Runtime::SwitchPolicy::kFree;
  }

  /// Fixed-step methods: the switches decide at every evaluation; a MODINT in reset
  /// takes its IC at the end of each step.
  void AfterStep(double t, double* y) override {
    if (rt_ == nullptr || !has_modint_) return;
    Evaluate(t, y);
    ResetModeIntegrators(y);
  }

  /// An accepted step: DYNAMIC once more at (t, y) with the memory blocks updating.
  void AcceptStep(double t, const double* y) override {
    failed_ = false;
    if (fortran_ != nullptr) fortran_->ClearError();  // a trial point's, stepped around
    const bool seen = t == accepted_before_;          // a continued run's start, accepted already
    accepted_before_ = std::numeric_limits<double>::quiet_NaN();
    if (p_.memory_count != 0 && rt_ != nullptr && !seen) {
      rt_->accepting = true;
      Evaluate(t, y);
      rt_->accepting = false;
    }
    if (accept_hook_) accept_hook_(t, y);
  }
  /// A continued run starts at the last accepted point of the run before: the memory
  /// blocks took that point then and must not take it twice (a second DELAY point, a
  /// second GAUSS draw) when the solver accepts its start.
  void SetAcceptedBefore(double t) { accepted_before_ = t; }
  /// The deck's FORTRAN subprograms, whose runtime error in a trial evaluation is
  /// forgotten with it when the step is accepted.
  void SetFortran(FortranCaller* fortran) { fortran_ = fortran; }
  /// Called at every accepted step after the memory update (CALL DEBUG's dumps).
  void SetAcceptHook(std::function<void(double, const double*)> hook) {
    accept_hook_ = std::move(hook);
  }

  /// METHOD STIFF's exact Jacobian: the pattern from DYNAMIC's data flow (once per system).
  const solve::JacobianPattern* Pattern(std::string& why) override {
    if (!pattern_done_) {
      pattern_done_ = true;
      eval::RateDependence dep = eval::AnalyseRates(p_);
      unavailable_ = dep.unavailable;
      pattern_.rows.assign(size(), {});
      for (size_t i = 0; i < dep.states.size(); ++i)
        for (int32_t j : dep.states[i])
          pattern_.rows[static_cast<size_t>(j)].push_back(static_cast<int32_t>(i));
      pattern_.dq = std::move(dep.opaque);
    }
    why = unavailable_;
    return unavailable_.empty() ? &pattern_ : nullptr;
  }

  /// J v for `lanes` seed directions: DYNAMIC at (t, y) as a trial evaluation, with its
  /// tangents (eval::ExecuteTangent).
  bool Tangents(double t, const double* y, size_t lanes, const double* seeds,
                double* out) override {
    const size_t n = p_.state_slots.size();
    dot_.assign(p_.slot_count * lanes, 0.0);
    for (size_t j = 0; j < n; ++j) {
      const size_t at = static_cast<size_t>(p_.state_slots[j]) * lanes;
      for (size_t k = 0; k < lanes; ++k) dot_[at + k] = seeds[j * lanes + k];
      slots_[p_.state_slots[j]] = y[j];
    }
    slots_[p_.time_slot] = t;
    if (rt_ != nullptr) rt_->trial = true;
    eval::ExecuteTangent(p_.dynamic, slots_, rt_, dot_.data(), lanes);
    if (rt_ != nullptr) rt_->trial = false;
    for (size_t i = 0; i < p_.rate_slots.size(); ++i) {
      const size_t at = static_cast<size_t>(p_.rate_slots[i]) * lanes;
      for (size_t k = 0; k < lanes; ++k) out[i * lanes + k] = dot_[at + k];
    }
    return rt_ == nullptr || rt_->fault.kind == eval::RuntimeFault::Kind::kNone;
  }

  void SetInterval(double /*t_lo*/, double t_hi) override {
    slots_[p_.interval_end_slot] = t_hi;
    if (rt_ != nullptr) rt_->interval_end = t_hi;
  }

 private:
  /// The states as runs (first state, count) whose slots are consecutive, when they are
  /// eight or more states long on average; empty otherwise (one slot at a time then).
  void FindStateRuns() {
    const std::vector<int32_t>& to = p_.state_slots;
    for (size_t j = 0; j < to.size();) {
      size_t k = j + 1;
      while (k < to.size() && to[k] == to[k - 1] + 1) ++k;
      state_runs_.emplace_back(j, k - j);
      j = k;
    }
    if (state_runs_.size() * kStateRunLength > to.size()) state_runs_.clear();
  }
  static constexpr size_t kStateRunLength = 8;
  /// The states into their slots one at a time, four at a time: on a model of many states
  /// the scatter (and the gather of the rates below) cost half as much as the model's own
  /// arithmetic.
  void ScatterStates(const double* y) {
    const size_t n = p_.state_slots.size();
    const int32_t* to = p_.state_slots.data();
    double* slots = slots_;
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      const double a = y[i], b = y[i + 1], c = y[i + 2], d = y[i + 3];
      slots[to[i]] = a;
      slots[to[i + 1]] = b;
      slots[to[i + 2]] = c;
      slots[to[i + 3]] = d;
    }
    for (; i < n; ++i) slots[to[i]] = y[i];
  }
  /// States in consecutive slots (a model written out element by element): a copy each.
  /// Out of line: the small models' path through Evaluate stays as short as it was.
  [[gnu::noinline]] void CopyStateRuns(const double* y) {
    for (const auto& [first, count] : state_runs_)
      std::memcpy(slots_ + p_.state_slots[first], y + first, count * sizeof(double));
  }

  /// ydot = the rates' slots; false when one is NaN or infinite (x * 0 is NaN then; two
  /// sums, so that each waits on the other's addition less).
  bool Gather(double* ydot, size_t n) const {
    const int32_t* from = p_.rate_slots.data();
    const double* slots = slots_;
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      const double a = slots[from[i]], b = slots[from[i + 1]];
      const double c = slots[from[i + 2]], d = slots[from[i + 3]];
      ydot[i] = a;
      ydot[i + 1] = b;
      ydot[i + 2] = c;
      ydot[i + 3] = d;
      s0 += a * 0.0;
      s1 += b * 0.0;
      s2 += c * 0.0;
      s3 += d * 0.0;
    }
    for (; i < n; ++i) s0 += (ydot[i] = slots[from[i]]) * 0.0;
    return !std::isnan(s0 + s1 + s2 + s3);
  }

  /// An evaluation for the solver (a stage, an iteration, root finding): not a point of
  /// the solution, so an IMPULS under an adaptive method is 0 there.
  void Trial(double t, const double* y) {
    if (rt_ != nullptr) rt_->trial = true;
    Evaluate(t, y);
    if (rt_ != nullptr) rt_->trial = false;
  }

  /// Decides every switch at (t, y) from the modes `before` and the crossings, in
  /// DYNAMIC's order (a switch fed by another sees its new output); resets the MODINT
  /// states that are in reset, and decides again if a state changed.
  void Decide(double t, double* y, const std::vector<int64_t>& before,
              const std::vector<int8_t>& crossing) {
    for (int pass = 0; pass < 3; ++pass) {
      rt_->modes = before;
      rt_->crossed = crossing;
      rt_->switch_policy = eval::Runtime::SwitchPolicy::kUpdate;
      Evaluate(t, y);
      if (!ResetModeIntegrators(y)) break;
    }
  }

  /// MODINT outputs whose mode is reset (X1 <= 0 and X2 <= 0) take their IC, as
  /// evaluated last. True when a state changed.
  bool ResetModeIntegrators(double* y) {
    bool changed = false;
    for (size_t m = 0; m < p_.switches.size(); ++m) {
      const eval::Switch& sw = p_.switches[m];
      if (sw.op != eval::Opcode::kModint || sw.state < 0 || rt_->modes[m] != 0) continue;
      double& state = y[static_cast<size_t>(sw.state)];
      if (state != rt_->switch_value[m]) {
        state = rt_->switch_value[m];
        changed = true;
      }
    }
    return changed;
  }

  /// Chattering: a switch with eight events within chatter_span_ is unlocked for the
  /// rest of the run (evaluated at every evaluation, as under a fixed-step method).
  void NoteEvent(size_t m, double t) {
    if (!locked_ || rt_->unlocked[m] != 0) return;
    std::deque<double>& h = history_[m];
    h.push_back(t);
    if (h.size() > kChatterEvents) h.pop_front();
    if (h.size() == kChatterEvents && h.back() - h.front() <= chatter_span_) {
      rt_->unlocked[m] = 1;
      unlocked_.emplace_back(m, t);
    }
  }

  static constexpr size_t kChatterEvents = 8;

  const eval::Program& p_;
  double* slots_;
  eval::Runtime* rt_;
  std::vector<std::pair<size_t, size_t>> state_runs_;
  std::vector<int> finish_;
  std::vector<int> finish_dir_;
  bool locked_ = false;
  bool has_modint_ = false;
  double chatter_span_ = 0;
  std::vector<std::deque<double>> history_;
  std::vector<std::pair<size_t, double>> unlocked_;
  std::vector<double> event_time_;  ///< per switch: the time of its last switching event
  bool failed_ = false;
  double fail_time_ = 0;
  std::vector<double> fail_state_;
  FortranCaller* fortran_ = nullptr;
  std::function<void(double, const double*)> accept_hook_;
  bool pattern_done_ = false;
  solve::JacobianPattern pattern_;
  std::string unavailable_;
  std::vector<double> dot_;  ///< the tangents, slot_count * lanes
  double accepted_before_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace csmp::driver
