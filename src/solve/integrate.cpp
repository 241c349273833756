// Takes: an OdeSystem, Settings, the initial state and a sampler. Gives: the run.
// Checks the settings, dispatches fixed-step methods to fixed_step.cpp and runs the
// adaptive ones interval by interval between breakpoints, sampling the solver's
// interpolant at the output times (docs/methods.md describes the rules).
#include <fmt/format.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "solve/adaptive_backend.hpp"
#include "solve/fixed_step.hpp"
#include "solve/solver.hpp"
#include "solve/sundials_handles.hpp"

namespace csmp::solve {

bool IsFixedStep(Method m) {
  switch (m) {
    case Method::kRksfx:
    case Method::kRect:
    case Method::kTrapz:
    case Method::kSimp:
    case Method::kAdams:
      return true;
    case Method::kRks:
    case Method::kRksdp:
    case Method::kMilne:
    case Method::kStiff:
      return false;
  }
  return false;
}

namespace {

// S/360 CSMP defaults when a deck gives no RELERR / ABSERR (see docs/methods.md).
constexpr double kDefaultRelerr = 1e-4;
constexpr double kDefaultAbserr = 1e-3;

Result Failed(double t, std::string message) {
  Result r;
  r.status = Result::Status::kFailed;
  r.t_end = t;
  r.message = std::move(message);
  return r;
}

/// Closer than this to an interval's start, a time is treated as that start: the
/// solvers refuse an output time within a few roundoffs of the current time.
double Tiny(double a, double b) { return 8 * DBL_EPSILON * std::fmax(std::fabs(a), std::fabs(b)); }

/// The step size printed in a SUNDIALS error message ("... and h = 1.2e-07, ...").
double StepInMessage(const std::string& msg) {
  const size_t at = msg.find("h = ");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(msg.c_str() + at + 4, nullptr);
}

/// A model with no state variables still runs over time (outputs, FINISH on TIME):
/// it is integrated as one dummy state with zero derivative.
class WithDummyState final : public OdeSystem {
 public:
  explicit WithDummyState(OdeSystem& inner) : inner_(inner) {}
  size_t size() const override { return 1; }
  bool Derivatives(double t, const double* y, double* ydot) override {
    ydot[0] = 0;
    return inner_.Derivatives(t, y, ydot + 1);
  }
  void SetInterval(double lo, double hi) override { inner_.SetInterval(lo, hi); }
  size_t root_count() const override { return inner_.root_count(); }
  size_t stop_root_count() const override { return inner_.stop_root_count(); }
  void Roots(double t, const double* y, double* g) override { inner_.Roots(t, y, g); }
  void RootDirections(int* dir) const override { inner_.RootDirections(dir); }
  void AcceptStep(double t, const double* y) override { inner_.AcceptStep(t, y); }
  void SwitchModes(double t, double* y, const std::vector<std::pair<int, int>>& crossed) override {
    inner_.SwitchModes(t, y + 1, crossed);
  }
  void AfterStep(double t, double* y) override { inner_.AfterStep(t, y + 1); }

 private:
  OdeSystem& inner_;
};

/// The SUNDIALS memory of the last adaptive run of this thread, kept for the next one
/// (the runs of a sweep share method and size). Per thread: the driver's worker threads
/// each reuse their own. Members are destroyed backend first, the context last.
struct Reused {
  Method method = Method::kRks;
  size_t n = 0;
  sundials::Context ctx;
  sundials::Vector yv;
  std::unique_ptr<AdaptiveBackend> backend;
};

Reused& ThisThreadsSolver() {
  thread_local Reused reused;
  return reused;
}

class AdaptiveRun {
 public:
  AdaptiveRun(OdeSystem& system, const Settings& s, std::vector<double>& y, const Sampler& sample)
      : system_(system), s_(s), y_(y), sample_(sample) {}
  Result Run() {
    Result r = Body();
    r.stats.failed_evals = cb_.failed_evals;
    return r;
  }

 private:
  Result Body();
  bool Setup();
  bool IntegrateInterval(double lo, double hi);
  /// Samples the output times up to t (inclusive) with the current state.
  bool SampleThrough(double t);
  /// Samples the output times inside the step that ended at t_step (before hi),
  /// from the solver's interpolant; y_ keeps the state at t_step.
  bool SampleStep(double t_step, double hi);
  bool Stop(double t) {
    result_.status = Result::Status::kStopped;
    result_.t_end = t;
    return false;
  }
  bool Fail(double t_reached);
  /// After a step failed at time t: true when a trial evaluation inside the step had no
  /// value and the integrator is restarted at t with a smaller first step.
  bool RetryAfterTrialFailure(double t, double hi);
  /// A root at t: false (run over) for a FINISH condition, else the switching event is
  /// handled and the integrator restarted there.
  bool OnRoot(double t, double hi);

  OdeSystem& system_;
  const Settings& s_;
  std::vector<double>& y_;
  const Sampler& sample_;
  std::vector<double> relerr_, abserr_;
  CallbackData cb_;
  N_Vector yv_ = nullptr;               ///< over y_, kept by the thread's Reused
  AdaptiveBackend* backend_ = nullptr;  ///< likewise
  size_t out_ = 0;
  std::vector<double> y_step_;
  bool started_ = false;
  bool accept_at_start_ = false;  ///< the last step ended at a breakpoint
  double last_event_ = -std::numeric_limits<double>::infinity();
  int events_here_ = 0;   ///< consecutive switching events without the time advancing
  int retries_here_ = 0;  ///< RetryAfterTrialFailure without a step accepted since
  Result result_;
};

bool AdaptiveRun::Setup() {
  const size_t n = y_.size();
  relerr_ = s_.relerr.empty() ? std::vector<double>(n, kDefaultRelerr) : s_.relerr;
  abserr_ = s_.abserr.empty() ? std::vector<double>(n, kDefaultAbserr) : s_.abserr;
  if (relerr_.size() != n || abserr_.size() != n) {
    result_ = Failed(s_.t0, fmt::format("RELERR/ABSERR give {}/{} values for {} states",
                                        relerr_.size(), abserr_.size(), n));
    return false;
  }
  cb_ = CallbackData{};
  cb_.system = &system_;
  cb_.n = n;
  cb_.relerr = relerr_.data();
  cb_.abserr = abserr_.data();
  // The runs of a sweep on one thread reuse one SUNDIALS memory per method and size:
  // the next run rebinds it and ReInits it (Restart) instead of creating it afresh.
  Reused& r = ThisThreadsSolver();
  if (r.backend && r.method == s_.method && r.n == n) {
    N_VSetArrayPointer(y_.data(), r.yv.get());
    if (r.backend->Rebind(s_, cb_)) {
      yv_ = r.yv.get();
      backend_ = r.backend.get();
      return true;
    }
  }
  r = Reused{};
  r.ctx = sundials::MakeContext();
  if (r.ctx) r.yv = sundials::MakeStateVectorOver(y_.data(), n, r.ctx.get());
  if (r.yv) {
    const bool cvode = s_.method == Method::kMilne || s_.method == Method::kStiff;
    r.backend = cvode ? MakeCvodeBackend(s_, r.ctx.get(), r.yv.get(), cb_)
                      : MakeErkBackend(s_, r.ctx.get(), r.yv.get(), cb_);
  }
  if (!r.backend) {
    r = Reused{};
    result_ = Failed(s_.t0, "the integrator could not be set up: " + cb_.solver_message);
    return false;
  }
  r.method = s_.method;
  r.n = n;
  yv_ = r.yv.get();
  backend_ = r.backend.get();
  return true;
}

bool AdaptiveRun::SampleThrough(double t) {
  while (out_ < s_.output_times.size() && s_.output_times[out_] <= t) {
    const double t_out = s_.output_times[out_++];
    if (!sample_(t_out, y_.data())) return Stop(t_out);
  }
  return true;
}

bool AdaptiveRun::SampleStep(double t_step, double hi) {
  while (out_ < s_.output_times.size() && s_.output_times[out_] <= t_step &&
         s_.output_times[out_] < hi) {
    const double t_out = s_.output_times[out_++];
    if (t_out == t_step) {
      if (!sample_(t_out, y_.data())) return Stop(t_out);
      continue;
    }
    y_step_ = y_;
    if (!backend_->Interpolate(t_out, yv_)) {
      result_ = Failed(t_out, "the solver could not interpolate at an output time");
      return false;
    }
    const bool go_on = sample_(t_out, y_.data());
    y_ = y_step_;  // y_ is the memory yv_ wraps: same size, same buffer
    if (!go_on) return Stop(t_out);
  }
  return true;
}

bool AdaptiveRun::Fail(double t_reached) {
  backend_->HarvestStats(result_.stats);
  result_.status = Result::Status::kFailed;
  result_.t_end = t_reached;
  if (cb_.rhs_failed) {
    const double t = std::isnan(cb_.fail_time) ? t_reached : cb_.fail_time;
    result_.message = fmt::format("at TIME = {:.10g}: {}", t, cb_.fail_reason);
    result_.bad_state = cb_.fail_state;
    result_.bad_value = cb_.fail_value;
    result_.bound_state = cb_.bound_state;
    return false;
  }
  const double h = StepInMessage(cb_.solver_message);
  const double h_abs = std::isnan(h) ? std::fabs(backend_->CurrentStep()) : std::fabs(h);
  if (backend_->StepTestFailed() && s_.delmin > 0 && h_abs <= s_.delmin * (1 + 1e-5)) {
    result_.message = fmt::format(
        "at TIME = {:.10g}: step size below DELMIN ({:.6g}): the error bounds "
        "ABSERR + RELERR*|Y| cannot be met",
        t_reached, s_.delmin);
    return false;
  }
  result_.message = fmt::format("at TIME = {:.10g}: {}: {}", t_reached,
                                backend_->FlagName(backend_->last_flag()), cb_.solver_message);
  return false;
}

// A trial point of a step (a stage, a predicted state, an iteration) may lie where the
// model has no value although the solution never goes there: the square root of a
// state that only an overshooting stage makes negative. CVODE retries such a step
// smaller itself (the callback answers "recoverable"); ERKStep 6.4 cannot, so the run
// restarts at the last accepted point with a quarter of the step, and of the distance
// to the failing point. The accepted point itself failing, DELMIN reached, or 40
// retries without a step accepted are a failure of the run, reported at the latest
// failing point.
bool AdaptiveRun::RetryAfterTrialFailure(double t, double hi) {
  constexpr int kRetriesHere = 40;
  if (!cb_.rhs_failed || cb_.gave_up || !(cb_.fail_time > t) || !std::isfinite(cb_.fail_time))
    return false;
  if (++retries_here_ > kRetriesHere) return false;
  const double h_failed = std::fabs(backend_->CurrentStep());
  double h0 = cb_.fail_time - t;
  if (h_failed > 0 && std::isfinite(h_failed)) h0 = std::fmin(h0, h_failed);
  h0 /= 4;
  if (h0 <= std::fmax(s_.delmin, 4 * Tiny(t, hi)) || t + h0 >= hi) return false;
  backend_->HarvestStats(result_.stats);
  ++result_.stats.restarts;
  return backend_->RestartWithStep(t, yv_, hi, h0);
}

// A switching event: the rows before t come from the interpolant with the old modes, the
// step is accepted at the root, the model decides its switches there (possibly setting
// states), the rows at t show the new modes, and the integrator restarts at t.
bool AdaptiveRun::OnRoot(double t, double hi) {
  backend_->HarvestStats(result_.stats);
  const std::vector<int>& flags = backend_->RootFlags();
  const size_t stops = system_.stop_root_count();
  std::vector<std::pair<int, int>> crossed;
  for (size_t i = 0; i < flags.size(); ++i) {
    if (flags[i] == 0) continue;
    if (i < stops) {  // a FINISH condition: the run ends at the root
      if (!SampleStep(t, std::numeric_limits<double>::infinity())) return false;
      system_.AcceptStep(t, y_.data());
      result_.status = Result::Status::kRoot;
      result_.t_end = t;
      result_.root_index = static_cast<int>(i);
      return false;
    }
    crossed.emplace_back(static_cast<int>(i), flags[i]);
  }
  // Chattering that the model did not stop: the time must advance.
  events_here_ = t - last_event_ <= Tiny(t, hi) ? events_here_ + 1 : 0;
  last_event_ = t;
  if (events_here_ > 100) {
    result_ = Failed(t, fmt::format("at TIME = {:.10g}: switching events repeat without the "
                                    "integration advancing",
                                    t));
    return false;
  }
  // Outputs at the event's time (up to the root finder's tolerance) come after it.
  if (!SampleStep(t, t - EventTimeTolerance(t))) return false;
  system_.AcceptStep(t, y_.data());
  system_.SwitchModes(t, y_.data(), crossed);
  if (!SampleThrough(std::fmin(t + EventTimeTolerance(t), hi))) return false;
  ++result_.stats.events;
  if (hi - t <= Tiny(t, hi)) return true;  // the next interval restarts anyway
  ++result_.stats.restarts;
  if (!backend_->Restart(t, yv_, hi)) return Fail(t);
  return true;
}

// One interval [lo, hi] between breakpoints: no step crosses hi (the stop time), and
// an output time equal to hi is left to the next interval (its right-hand value).
bool AdaptiveRun::IntegrateInterval(double lo, double hi) {
  system_.SetInterval(lo, hi);
  system_.SwitchModes(lo, y_.data(), {});
  // The step that ended at this breakpoint is accepted here, with the values from the
  // breakpoint on (an IMPULS due there fires, memory blocks see the switch after it).
  if (!started_ || accept_at_start_) system_.AcceptStep(lo, y_.data());
  started_ = true;
  accept_at_start_ = false;
  if (!SampleThrough(lo + Tiny(lo, hi))) return false;
  if (hi - lo <= Tiny(lo, hi)) return true;
  if (!backend_->Restart(lo, yv_, hi)) return Fail(lo);
  // One internal step at a time, so that every accepted step reaches the model's
  // memory blocks; the output times inside a step come from the interpolant.
  double t = lo;
  while (t < hi) {
    // tout only guides the solver's first step estimate, as in its normal mode.
    const bool to_output = out_ < s_.output_times.size() && s_.output_times[out_] < hi &&
                           s_.output_times[out_] - t > EventTimeTolerance(t);
    const double tout = to_output ? s_.output_times[out_] : hi;
    const StepOutcome outcome = backend_->OneStep(tout, yv_, &t);
    if (outcome == StepOutcome::kError) {
      if (RetryAfterTrialFailure(t, hi)) continue;
      return Fail(t);
    }
    // A step was accepted: the trial points that failed on the way are history.
    cb_.rhs_failed = false;
    retries_here_ = 0;
    if (outcome == StepOutcome::kRoot) {
      if (!OnRoot(t, hi)) return false;
      if (hi - t <= Tiny(t, hi)) break;
      continue;
    }
    if (outcome == StepOutcome::kStopTime || t > hi) t = hi;  // exactly, whatever roundoff said
    if (!SampleStep(t, hi)) {
      backend_->HarvestStats(result_.stats);
      return false;
    }
    if (t == hi && hi < s_.fintim) {
      accept_at_start_ = true;  // accepted at the start of the next interval
    } else {
      system_.AcceptStep(t, y_.data());
    }
    if (StopRequested(s_)) {
      backend_->HarvestStats(result_.stats);
      return Stop(t);
    }
  }
  backend_->HarvestStats(result_.stats);
  return true;
}

Result AdaptiveRun::Body() {
  if (!Setup()) return result_;
  std::vector<double> bounds{s_.t0};
  for (double b : s_.breakpoints) {
    if (b > bounds.back() && b < s_.fintim) bounds.push_back(b);
  }
  bounds.push_back(s_.fintim);
  for (size_t k = 0; k + 1 < bounds.size(); ++k) {
    if (k > 0) ++result_.stats.restarts;
    if (!IntegrateInterval(bounds[k], bounds[k + 1])) return result_;
  }
  if (!SampleThrough(s_.fintim)) return result_;
  result_.status = Result::Status::kFinished;
  result_.t_end = s_.fintim;
  return result_;
}

}  // namespace

Result Integrate(OdeSystem& system, const Settings& settings, std::vector<double>& y,
                 const Sampler& sample) {
  if (y.size() != system.size()) {
    return Failed(settings.t0, fmt::format("the state has {} values but the model has {}", y.size(),
                                           system.size()));
  }
  if (!(settings.fintim >= settings.t0)) {
    return Failed(settings.t0, "FINTIM lies before the start time");
  }
  if (IsFixedStep(settings.method) && !(settings.delt > 0)) {
    return Failed(settings.t0, "a fixed-step method needs DELT > 0");
  }
  if (y.empty()) {
    WithDummyState dummy(system);
    std::vector<double> y1{0.0};
    Settings s = settings;
    s.relerr.assign(1, kDefaultRelerr);
    s.abserr.assign(1, kDefaultAbserr);
    return Integrate(dummy, s, y1,
                     sample);  // the sampler sees the dummy, not read by a 0-state model
  }
  if (IsFixedStep(settings.method)) return IntegrateFixedStep(system, settings, y, sample);
  if (settings.s360) {
    if (settings.method == Method::kRks) return IntegrateRksS360(system, settings, y, sample);
    return Failed(settings.t0, "this method has no S/360 form (--compat 360: docs/compat.md)");
  }
  AdaptiveRun run(system, settings, y, sample);
  return run.Run();
}

}  // namespace csmp::solve
