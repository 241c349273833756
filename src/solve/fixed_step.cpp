// Takes: an OdeSystem, a fixed-step Method and DELT. Gives: the run over the grid
// t_n = t0 + n*DELT (never an accumulated sum), the state handed to the sampler at
// the output times, state events found as a sign change of g between two steps.
#include "solve/fixed_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "base/s360_float.hpp"
#include "solve/evaluation.hpp"

namespace csmp::solve {

namespace {

/// One step of each method. Every method writes y only after all its evaluations
/// succeeded, so a failure leaves y at the last good step.
class FixedStepper {
 public:
  FixedStepper(OdeSystem& system, Method method, size_t n, bool hex = false)
      : system_(system),
        method_(method),
        n_(n),
        hex_(hex),
        k1_(n),
        k2_(n),
        k3_(n),
        k4_(n),
        tmp_(n),
        f_prev_(n) {}

  /// Advances y from t to t_next = t + h. Returns nullptr or why it failed.
  const char* Step(double t, double h, double t_next, double* y) {
    if (hex_) return StepHex(t, h, t_next, y);
    switch (method_) {
      case Method::kRect:
        return Rect(t, h, y);
      case Method::kTrapz:
        return Trapz(t, h, t_next, y);
      case Method::kSimp:
        return Simp(t, h, t_next, y);
      case Method::kAdams:
        return Adams(t, h, t_next, y);
      default:
        return Rk4(t, h, t_next, y);
    }
  }
  long rhs_evals() const { return rhs_evals_; }
  double fail_time() const { return fail_time_; }

  const char* Eval(double t, const double* y, std::vector<double>& f) {
    ++rhs_evals_;
    fail_time_ = t;
    return EvaluateDerivatives(system_, t, y, f.data(), n_);
  }

  // --- S/360 short arithmetic (`--compat 360`, docs/compat.md). Every operation is
  // truncated as the hardware did it, in the order written, which is CSMP's: the RK4
  // update Y + (H*(K1 + 2*K2 + 2*K3 + K4))/6 reproduces CSMP III's printed tables to the
  // last digit, where multiplying by a truncated H/6 or adding the terms one by one
  // does not. The other methods' updates are written in the same form.

  /// One RK4 step in S/360 arithmetic from (t, y) whose rate k1 is known.
  const char* Rk4HexFrom(double t, double h, double t_next, double* y,
                         const std::vector<double>& k1) {
    const double h2 = s360::Div(h, 2.0), tm = s360::Add(t, h2);
    for (size_t i = 0; i < n_; ++i) tmp_[i] = AddProduct(y[i], h2, k1[i]);
    if (const char* e = Eval(tm, tmp_.data(), k2_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = AddProduct(y[i], h2, k2_[i]);
    if (const char* e = Eval(tm, tmp_.data(), k3_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = AddProduct(y[i], h, k3_[i]);
    if (const char* e = Eval(t_next, tmp_.data(), k4_)) return e;
    for (size_t i = 0; i < n_; ++i) {
      using s360::Add, s360::Mul;
      const double sum = Add(Add(Add(k1[i], Mul(2.0, k2_[i])), Mul(2.0, k3_[i])), k4_[i]);
      y[i] = Add(y[i], s360::Div(Mul(h, sum), 6.0));
    }
    return nullptr;
  }

 private:
  /// y + h*k in S/360 arithmetic.
  static double AddProduct(double y, double h, double k) { return s360::Add(y, s360::Mul(h, k)); }
  /// y + (h*sum)/d in S/360 arithmetic.
  static double AddWeighted(double y, double h, double sum, double d) {
    return s360::Add(y, s360::Div(s360::Mul(h, sum), d));
  }
  const char* StepHex(double t, double h, double t_next, double* y) {
    using s360::Add, s360::Mul, s360::Sub;
    switch (method_) {
      case Method::kRect:  // Y + H*K1
        if (const char* e = Eval(t, y, k1_)) return e;
        for (size_t i = 0; i < n_; ++i) y[i] = AddProduct(y[i], h, k1_[i]);
        return nullptr;
      case Method::kTrapz:  // P = Y + H*K1; Y + (H*(K1 + K2))/2
        return TrapzHex(t, h, t_next, y);
      case Method::kSimp: {  // M = Y + (H/2)*K1, E = M + (H/2)*K2; Y + (H*(K1 + 4*K2 + K3))/6
        const double h2 = s360::Div(h, 2.0);
        if (const char* e = Eval(t, y, k1_)) return e;
        for (size_t i = 0; i < n_; ++i) tmp_[i] = AddProduct(y[i], h2, k1_[i]);
        if (const char* e = Eval(Add(t, h2), tmp_.data(), k2_)) return e;
        for (size_t i = 0; i < n_; ++i) tmp_[i] = AddProduct(tmp_[i], h2, k2_[i]);
        if (const char* e = Eval(t_next, tmp_.data(), k3_)) return e;
        for (size_t i = 0; i < n_; ++i)
          y[i] = AddWeighted(y[i], h, Add(Add(k1_[i], Mul(4.0, k2_[i])), k3_[i]), 6.0);
        return nullptr;
      }
      case Method::kAdams:  // Y + (H*(3*K1 - F(n-1)))/2, the first step a TRAPZ step
        if (!have_prev_) {
          if (const char* e = TrapzHex(t, h, t_next, y)) return e;
          f_prev_.swap(k1_);
          have_prev_ = true;
          return nullptr;
        }
        if (const char* e = Eval(t, y, k1_)) return e;
        for (size_t i = 0; i < n_; ++i)
          y[i] = AddWeighted(y[i], h, Sub(Mul(3.0, k1_[i]), f_prev_[i]), 2.0);
        f_prev_.swap(k1_);
        return nullptr;
      default:
        if (const char* e = Eval(t, y, k1_)) return e;
        return Rk4HexFrom(t, h, t_next, y, k1_);
    }
  }
  const char* TrapzHex(double t, double h, double t_next, double* y) {
    if (const char* e = Eval(t, y, k1_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = AddProduct(y[i], h, k1_[i]);
    if (const char* e = Eval(t_next, tmp_.data(), k2_)) return e;
    for (size_t i = 0; i < n_; ++i) y[i] = AddWeighted(y[i], h, s360::Add(k1_[i], k2_[i]), 2.0);
    return nullptr;
  }

  // Euler: y1 = y0 + h f(t0, y0).
  const char* Rect(double t, double h, double* y) {
    if (const char* e = Eval(t, y, k1_)) return e;
    for (size_t i = 0; i < n_; ++i) y[i] += h * k1_[i];
    return nullptr;
  }
  // Heun: Euler predictor, then the trapezoid of the two end slopes.
  const char* Trapz(double t, double h, double t_next, double* y) {
    if (const char* e = Eval(t, y, k1_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + h * k1_[i];
    if (const char* e = Eval(t_next, tmp_.data(), k2_)) return e;
    for (size_t i = 0; i < n_; ++i) y[i] += 0.5 * h * (k1_[i] + k2_[i]);
    return nullptr;
  }
  // Simpson's rule over the step, its midpoint and end values from two Euler half-steps.
  const char* Simp(double t, double h, double t_next, double* y) {
    if (const char* e = Eval(t, y, k1_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + 0.5 * h * k1_[i];
    if (const char* e = Eval(t + 0.5 * h, tmp_.data(), k2_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] += 0.5 * h * k2_[i];
    if (const char* e = Eval(t_next, tmp_.data(), k3_)) return e;
    for (size_t i = 0; i < n_; ++i) y[i] += h / 6.0 * (k1_[i] + 4.0 * k2_[i] + k3_[i]);
    return nullptr;
  }
  // Two-step Adams-Bashforth; its first step (no f_{n-1} yet) is a Heun step.
  const char* Adams(double t, double h, double t_next, double* y) {
    if (!have_prev_) {
      if (const char* e = Trapz(t, h, t_next, y)) return e;
      f_prev_.swap(k1_);  // f(t0, y0) from the Heun step
      have_prev_ = true;
      return nullptr;
    }
    if (const char* e = Eval(t, y, k1_)) return e;
    for (size_t i = 0; i < n_; ++i) y[i] += 0.5 * h * (3.0 * k1_[i] - f_prev_[i]);
    f_prev_.swap(k1_);
    return nullptr;
  }
  // Classical fourth-order Runge-Kutta.
  const char* Rk4(double t, double h, double t_next, double* y) {
    const double tm = t + 0.5 * h;
    if (const char* e = Eval(t, y, k1_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + 0.5 * h * k1_[i];
    if (const char* e = Eval(tm, tmp_.data(), k2_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + 0.5 * h * k2_[i];
    if (const char* e = Eval(tm, tmp_.data(), k3_)) return e;
    for (size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + h * k3_[i];
    if (const char* e = Eval(t_next, tmp_.data(), k4_)) return e;
    for (size_t i = 0; i < n_; ++i) {
      y[i] += h / 6.0 * (k1_[i] + 2.0 * (k2_[i] + k3_[i]) + k4_[i]);
    }
    return nullptr;
  }

  OdeSystem& system_;
  Method method_;
  size_t n_;
  bool hex_;
  std::vector<double> k1_, k2_, k3_, k4_, tmp_, f_prev_;
  bool have_prev_ = false;
  long rhs_evals_ = 0;
  double fail_time_ = 0;
};

/// g_i changed sign between two steps (CSMP checks FINISH after each step), in the
/// direction dir_i asks for (+1 rising, -1 falling, 0 either). A g_i that is exactly
/// zero at the earlier step only counts once it has left zero.
int FirstSignChange(const std::vector<double>& before, const std::vector<double>& after,
                    const std::vector<int>& dir) {
  for (size_t i = 0; i < before.size(); ++i) {
    const bool rises = before[i] < 0 && after[i] >= 0;
    const bool falls = before[i] > 0 && after[i] <= 0;
    if ((rises && dir[i] >= 0) || (falls && dir[i] <= 0)) return static_cast<int>(i);
  }
  return -1;
}

class FixedRun {
 public:
  FixedRun(OdeSystem& system, const Settings& s, std::vector<double>& y, const Sampler& sample)
      : system_(system),
        s_(s),
        y_(y),
        sample_(sample),
        stepper_(system, s.method, y.size(), s.s360),
        g_prev_(system.root_count()),
        g_(system.root_count()),
        dir_(system.root_count()) {
    if (!dir_.empty()) system.RootDirections(dir_.data());
  }

  Result Run();

 private:
  long StepIndex(double t) const { return std::lround((t - s_.t0) / s_.delt); }
  /// Hands over every output time on grid points up to step n; false when stopped.
  bool SampleThrough(long n) {
    while (out_ < s_.output_times.size() && StepIndex(s_.output_times[out_]) <= n) {
      const double t = Time(s_.output_times[out_++]);
      if (!sample_(t, y_.data())) {
        result_.status = Result::Status::kStopped;
        result_.t_end = t;
        return false;
      }
    }
    return true;
  }
  /// A time as the run holds it: a short float under --compat 360.
  double Time(double t) const { return s_.s360 ? s360::Chop(t) : t; }
  Result Finish(Result::Status status, double t_end) {
    result_.status = status;
    result_.t_end = t_end;
    return Done();
  }
  Result Done() {
    result_.stats.rhs_evals = stepper_.rhs_evals();
    return result_;
  }

  OdeSystem& system_;
  const Settings& s_;
  std::vector<double>& y_;
  const Sampler& sample_;
  FixedStepper stepper_;
  std::vector<double> g_prev_, g_;
  std::vector<int> dir_;
  size_t out_ = 0;
  Result result_;
};

Result FixedRun::Run() {
  // Switches act on the whole step (CSMP's behaviour): no breakpoint restarts here.
  system_.SetInterval(s_.t0, std::numeric_limits<double>::infinity());
  const long steps = StepIndex(s_.fintim);
  const bool roots = !g_.empty();
  if (roots) system_.Roots(Time(s_.t0), y_.data(), g_prev_.data());
  if (!SampleThrough(0)) return Done();
  system_.AcceptStep(Time(s_.t0), y_.data());
  for (long n = 0; n < steps; ++n) {
    const double t = Time(s_.t0 + static_cast<double>(n) * s_.delt);
    const double t_next = Time(s_.t0 + static_cast<double>(n + 1) * s_.delt);
    if (const char* why = stepper_.Step(t, Time(s_.delt), t_next, y_.data())) {
      result_.message = fmt::format("at TIME = {:.10g}: {}", stepper_.fail_time(), why);
      return Finish(Result::Status::kFailed, t);
    }
    ++result_.stats.steps;
    system_.AfterStep(t_next, y_.data());
    if (const int bad = FirstNonFinite(y_.data(), y_.size()); bad >= 0) {
      result_.message =
          fmt::format("at TIME = {:.10g}: a state variable is NaN or infinite", t_next);
      result_.bad_state = bad;
      result_.bad_value = y_[static_cast<size_t>(bad)];
      return Finish(Result::Status::kFailed, t_next);
    }
    int root = -1;
    if (roots) {
      system_.Roots(t_next, y_.data(), g_.data());
      root = FirstSignChange(g_prev_, g_, dir_);
      g_prev_.swap(g_);
    }
    if (!SampleThrough(n + 1)) return Done();
    system_.AcceptStep(t_next, y_.data());  // after the row: it shows the step's own memory
    if (root >= 0) {
      result_.root_index = root;
      return Finish(Result::Status::kRoot, t_next);
    }
    if (StopRequested(s_)) return Finish(Result::Status::kStopped, t_next);
  }
  return Finish(Result::Status::kFinished, s_.fintim);
}

// CSMP's RKS in S/360 short arithmetic (docs/compat.md, "RKS"). A step of H from (t, y0)
// is two RK4 steps of H/2 (y1 at t + H/2, y2 at t + H) and is checked against Simpson's
// rule over H, ys = y0 + (H*(f0 + 4*f1 + f2))/6 with the rates at y0, y1 and y2:
// r = max |y2 - ys| / (ABSERR + RELERR*|y2|). r > 1: H is halved and the step taken
// again; r < 1/32: the next H is doubled, up to DELMAX. A step is cut to land exactly on
// the next output time, the uncut H kept for the step after it. Switches act on the
// whole step, as under the fixed-step methods; FINISH is checked after each step.
class RksS360Run {
 public:
  RksS360Run(OdeSystem& system, const Settings& s, std::vector<double>& y, const Sampler& sample)
      : system_(system),
        s_(s),
        y_(y),
        sample_(sample),
        n_(y.size()),
        stepper_(system, Method::kRksfx, y.size(), true),
        y0_(n_),
        f0_(n_),
        f1_(n_),
        f2_(n_),
        g_prev_(system.root_count()),
        g_(system.root_count()),
        dir_(system.root_count()) {
    if (!dir_.empty()) system.RootDirections(dir_.data());
    for (double t : s.output_times) outputs_.push_back(s360::Chop(t));
    // The times every step lands on: the output times and the switching times known in
    // advance (STEP, RAMP, IMPULS), each the end of an interval as under the adaptive
    // methods (a switch there is its left limit until the next interval starts).
    stops_ = outputs_;
    for (double b : s.breakpoints) stops_.push_back(s360::Chop(b));
    std::sort(stops_.begin(), stops_.end());
    stops_.erase(std::unique(stops_.begin(), stops_.end()), stops_.end());
  }
  Result Run();

 private:
  /// Samples the output times up to t (they are landed on exactly); false when stopped.
  bool SampleThrough(double t) {
    while (out_ < outputs_.size() && outputs_[out_] <= t) {
      const double t_out = outputs_[out_++];
      if (!sample_(t_out, y_.data())) {
        result_.status = Result::Status::kStopped;
        result_.t_end = t_out;
        return false;
      }
    }
    return true;
  }
  /// The largest relative error of the step against Simpson's rule (in units of the bound).
  double SimpsonError(double h) const {
    using s360::Add, s360::Mul;
    double worst = 0;
    for (size_t i = 0; i < n_; ++i) {
      const double sum = Add(Add(f0_[i], Mul(4.0, f1_[i])), f2_[i]);
      const double ys = Add(y0_[i], s360::Div(Mul(h, sum), 6.0));
      const double bound = abserr_[i] + relerr_[i] * std::fabs(y_[i]);
      const double r = std::fabs(y_[i] - ys) / bound;
      worst = std::isnan(r) || r > worst ? r : worst;
    }
    return worst;
  }
  /// Two RK4 half-steps of h from (t, y0_) into y_, the rates at the middle and the end
  /// into f1_ and f2_; nullptr or why it failed.
  const char* TwoHalves(double t, double h, double t_end) {
    const double half = s360::Div(h, 2.0), t_mid = s360::Add(t, half);
    y_ = y0_;
    if (const char* e = stepper_.Rk4HexFrom(t, half, t_mid, y_.data(), f0_)) return e;
    if (const char* e = stepper_.Eval(t_mid, y_.data(), f1_)) return e;
    if (const char* e = stepper_.Rk4HexFrom(t_mid, half, t_end, y_.data(), f1_)) return e;
    return stepper_.Eval(t_end, y_.data(), f2_);
  }
  Result Fail(double t, std::string message) {
    result_.status = Result::Status::kFailed;
    result_.t_end = t;
    result_.message = std::move(message);
    result_.stats.rhs_evals = stepper_.rhs_evals();
    return result_;
  }

  OdeSystem& system_;
  const Settings& s_;
  std::vector<double>& y_;
  const Sampler& sample_;
  size_t n_;
  FixedStepper stepper_;
  std::vector<double> y0_, f0_, f1_, f2_;
  std::vector<double> relerr_, abserr_;
  std::vector<double> g_prev_, g_;
  std::vector<int> dir_;
  std::vector<double> outputs_, stops_;
  size_t out_ = 0;
  Result result_;
};

Result RksS360Run::Run() {
  relerr_ = s_.relerr.size() == n_ ? s_.relerr : std::vector<double>(n_, 1e-4);
  abserr_ = s_.abserr.size() == n_ ? s_.abserr : std::vector<double>(n_, 1e-3);
  using s360::Chop;
  const double t0 = Chop(s_.t0), fintim = Chop(s_.fintim);
  const double h_max = Chop(s_.delmax > 0 ? s_.delmax : fintim - t0);
  // The first H: DELT when the deck gives it, else half the largest step (choice,
  // docs/compat.md "Start-up": the published five-CSTR table rules out a start at the
  // header's DELT = PRDEL/16 and is reproduced by this one).
  double h = s_.delt > 0 ? std::fmin(Chop(s_.delt), h_max) : s360::Div(h_max, 2.0);
  const bool roots = !g_.empty();
  if (roots) system_.Roots(t0, y_.data(), g_prev_.data());
  if (!SampleThrough(t0)) return result_;
  system_.AcceptStep(t0, y_.data());
  double t = t0;
  bool have_f0 = false;
  size_t stop = 0;
  while (t < fintim) {
    if (stop < stops_.size() && stops_[stop] <= t) {  // a new interval starts at t
      while (stop < stops_.size() && stops_[stop] <= t) ++stop;
      system_.SetInterval(t, stop < stops_.size() ? stops_[stop] : fintim);
      have_f0 = false;  // the rate at t was the last interval's left limit
    }
    const double target = stop < stops_.size() ? std::fmin(stops_[stop], fintim) : fintim;
    const double room = s360::Sub(target, t);
    const bool lands = !(h < room);
    const double step = lands ? room : h;
    const double t_end = lands ? target : s360::Add(t, step);
    if (!(t_end > t)) {  // 6 hex digits of TIME cannot hold t + H
      return Fail(t, fmt::format("at TIME = {:.10g}: the step {:.6g} is below the resolution of "
                                 "TIME in S/360 single precision (--compat 360)",
                                 t, step));
    }
    y0_ = y_;
    if (!have_f0) {
      if (const char* e = stepper_.Eval(t, y0_.data(), f0_))
        return Fail(t, fmt::format("at TIME = {:.10g}: {}", stepper_.fail_time(), e));
    }
    have_f0 = true;
    if (const char* e = TwoHalves(t, step, t_end)) {
      y_ = y0_;
      // A trial point of the step without a value: halved, as for the error test, down
      // to DELMIN (docs/methods.md, "trial evaluations").
      const double halved = s360::Div(step, 2.0);
      if (stepper_.fail_time() > t && !(halved < s_.delmin || halved == 0)) {
        ++result_.stats.failed_evals;
        ++result_.stats.failed_steps;
        h = halved;
        continue;
      }
      return Fail(t, fmt::format("at TIME = {:.10g}: {}", stepper_.fail_time(), e));
    }
    const double r = SimpsonError(step);
    if (!(r <= 1)) {  // halve and take the step again (NaN too: it fails at DELMIN)
      y_ = y0_;
      ++result_.stats.failed_steps;
      const double halved = s360::Div(step, 2.0);
      if (halved < s_.delmin || halved == 0) {
        return Fail(t, fmt::format("at TIME = {:.10g}: step size below DELMIN ({:.6g}): the "
                                   "error bounds ABSERR + RELERR*|Y| cannot be met",
                                   t, s_.delmin));
      }
      h = halved;
      continue;
    }
    ++result_.stats.steps;
    t = t_end;
    const std::vector<double> before = y_;
    system_.AfterStep(t, y_.data());  // MODINT's reset may set a state
    f0_.swap(f2_);
    have_f0 = y_ == before;
    int root = -1;
    if (roots) {
      system_.Roots(t, y_.data(), g_.data());
      root = FirstSignChange(g_prev_, g_, dir_);
      g_prev_.swap(g_);
    }
    if (!SampleThrough(t)) {
      result_.stats.rhs_evals = stepper_.rhs_evals();
      return result_;
    }
    system_.AcceptStep(t, y_.data());
    if (root >= 0) {
      result_.status = Result::Status::kRoot;
      result_.root_index = root;
      result_.t_end = t;
      result_.stats.rhs_evals = stepper_.rhs_evals();
      return result_;
    }
    if (!lands && r < 1.0 / 32.0) h = std::fmin(s360::Mul(2.0, h), h_max);
    if (StopRequested(s_)) {
      result_.status = Result::Status::kStopped;
      result_.t_end = t;
      result_.stats.rhs_evals = stepper_.rhs_evals();
      return result_;
    }
  }
  result_.status = Result::Status::kFinished;
  result_.t_end = fintim;
  result_.stats.rhs_evals = stepper_.rhs_evals();
  return result_;
}

}  // namespace

Result IntegrateFixedStep(OdeSystem& system, const Settings& settings, std::vector<double>& y,
                          const Sampler& sample) {
  FixedRun run(system, settings, y, sample);
  return run.Run();
}

Result IntegrateRksS360(OdeSystem& system, const Settings& settings, std::vector<double>& y,
                        const Sampler& sample) {
  RksS360Run run(system, settings, y, sample);
  return run.Run();
}

}  // namespace csmp::solve
