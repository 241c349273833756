// TIMER defaults and rounding (see timer.hpp).
#include "driver/timer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <utility>

namespace csmp::driver {

namespace {

// A whole number of intervals must fit into the run's span (FINTIM, or FINTIM - TIME
// for a continued run); CSMP III rounds the interval.
double RoundToFraction(double span, double interval, const char* name, bool continued,
                       std::vector<std::string>& adjustments) {
  double n = span / interval;
  if (!(n <= 1e9)) return interval;  // far too many output times: TimerTooLarge says so
  double whole = std::max(1.0, std::round(n));
  if (std::fabs(n - whole) <= 1e-9 * whole) return span / whole;
  double adjusted = span / whole;
  adjustments.push_back(fmt::format("{} {} is not a whole fraction of {} {}; using {}", name,
                                    interval, continued ? "the continued span" : "FINTIM", span,
                                    adjusted));
  return adjusted;
}

}  // namespace

ResolvedTimer ResolveTimer(const sema::Timer& t, std::vector<std::string>& adjustments, double t0) {
  ResolvedTimer r;
  r.fintim = t.fintim.value_or(0.0);
  const double span = r.fintim - t0;
  const bool continued = t0 != 0;
  // Either interval defaults to the other when only one is given (so that an
  // OUTDEL nobody asked for cannot shrink DELMAX), both to FINTIM/100 otherwise. One
  // that defaults to the other takes its rounded value: the rounding is said once.
  double hundredth = span / 100.0;
  if (t.prdel) r.prdel = RoundToFraction(span, *t.prdel, "PRDEL", continued, adjustments);
  if (t.outdel) r.outdel = RoundToFraction(span, *t.outdel, "OUTDEL", continued, adjustments);
  if (!t.prdel) r.prdel = t.outdel ? r.outdel : hundredth;
  if (!t.outdel) r.outdel = t.prdel ? r.prdel : hundredth;
  double finest = std::min(r.prdel, r.outdel);
  if (t.delt) {
    r.delt_given = true;
    // Round DELT down to a submultiple of PRDEL, so that print times fall on steps.
    double m = std::ceil(r.prdel / *t.delt - 1e-9);
    r.delt = r.prdel / std::max(1.0, m);
    if (std::fabs(r.delt - *t.delt) > 1e-12 * *t.delt)
      adjustments.push_back(fmt::format("DELT {} is not a submultiple of PRDEL {}; using {}",
                                        *t.delt, r.prdel, r.delt));
  } else {
    r.delt = finest / 16.0;
  }
  r.delmin = t.delmin.value_or(span * 1e-7);
  r.delmax = t.delmax.value_or(finest);
  return r;
}

std::string TimerTooLarge(const ResolvedTimer& t, double t0, bool fixed_step) {
  constexpr double kMaxOutputTimes = 1e7, kMaxSteps = 1e9, kTinyProduct = 1e-300;
  const double span = t.fintim - t0;
  const double outputs = span / std::min(t.prdel, t.outdel);
  if (!(outputs <= kMaxOutputTimes)) {
    return fmt::format(
        "FINTIM {} with PRDEL {} and OUTDEL {} asks for more than {:.0f} output "
        "times{}",
        t.fintim, t.prdel, t.outdel, kMaxOutputTimes,
        std::isfinite(outputs) ? fmt::format(" ({:.3g})", outputs) : "");
  }
  const double steps = span / t.delt;
  if (fixed_step && !(steps <= kMaxSteps)) {
    return fmt::format("FINTIM {} with DELT {} asks for more than {:.0f} fixed steps{}", t.fintim,
                       t.delt, kMaxSteps,
                       std::isfinite(steps) ? fmt::format(" ({:.3g})", steps) : "");
  }
  // The solvers compare times by the sign of products such as (TSTOP - T)*H: with times
  // and steps so small that such a product underflows to 0 they stop at once with a
  // message of their own. FINTIM 1E-160 still runs; the limit leaves a margin.
  const double finest = std::min({t.prdel, t.outdel, t.delmax > 0 ? t.delmax : t.prdel});
  if (!fixed_step && span * finest < kTinyProduct) {
    return fmt::format(
        "FINTIM {} is too small for the solver: FINTIM times the step limit "
        "{} is below {:g}, where its arithmetic on times underflows; give the "
        "model a larger unit of time",
        t.fintim, finest, kTinyProduct);
  }
  // A variable-step method takes at least FINTIM/DELMAX steps: past the same limit the
  // run would not end in any useful time (under STIFF, where no default DELMIN bounds
  // the steps from below, it would seem to hang).
  const double least = span / t.delmax;
  if (!fixed_step && t.delmax > 0 && !(least <= kMaxSteps)) {
    return fmt::format("FINTIM {} with DELMAX {} asks for more than {:.0f} steps{}", t.fintim,
                       t.delmax, kMaxSteps,
                       std::isfinite(least) ? fmt::format(" ({:.3g})", least) : "");
  }
  return "";
}

double NearestDecimal(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  const double d = std::strtod(text, nullptr);
  // Only a few roundoffs away: 0.30000000000000004 is 0.3, but a time such as
  // 3 * (1/3) keeps all its digits.
  const double ulp = std::nextafter(std::fabs(v), HUGE_VAL) - std::fabs(v);
  return std::fabs(d - v) <= 4 * ulp ? d : v;
}

namespace {

// DELMIN > DELMAX: SUNDIALS stops with "inconsistent step size limits"; say which
// values clash and where they come from. "" when the limits are consistent.
std::string StepLimitConflict(const sema::Timer& given, const ResolvedTimer& r) {
  if (!(r.delmin > r.delmax)) return "";
  return fmt::format(
      "TIMER DELMIN {}{} is larger than DELMAX {}{}: the solver needs DELMIN <= DELMAX", r.delmin,
      given.delmin ? "" : " (its default, FINTIM*1E-7)", r.delmax,
      given.delmax ? "" : " (its default, the smaller of PRDEL and OUTDEL)");
}

// The position of the first of `names` the timer has a value for; a --set value has no
// position, and `why` then starts with the option that gave it. A --set value comes
// first: the command line changed a deck that did without it. The END card when none
// is given.
SourceLoc WhereGiven(const sema::Timer& t, const sema::RunSpec& run,
                     std::initializer_list<const char*> names, std::string& why) {
  const SourceLoc* first = nullptr;
  for (const char* name : names) {
    auto it = t.locs.find(name);
    if (it == t.locs.end()) continue;
    if (!it->second.valid()) {
      why = fmt::format("--set {}: {}", name, why);
      return it->second;
    }
    if (first == nullptr) first = &it->second;
  }
  return first != nullptr ? *first : run.end_loc;
}

bool IsFixedStep(sema::Method m) {
  return m != sema::Method::kRks && m != sema::Method::kRksdp && m != sema::Method::kMilne &&
         m != sema::Method::kStiff;
}

// The TIMER problems of one run that starts at TIME 0 (or continues with the step
// limits given): what and where, or an empty text.
std::pair<std::string, SourceLoc> TimerProblem(const sema::RunSpec& run, sema::Method method) {
  const sema::Timer& t = run.timer;
  if (!t.fintim || !(*t.fintim > 0)) return {};  // sema has reported it
  std::vector<std::string> ignored;
  ResolvedTimer r = ResolveTimer(t, ignored);
  if (run.continues == 0) {
    std::string why = TimerTooLarge(r, 0, IsFixedStep(method));
    if (why.find("output times") != std::string::npos) {
      SourceLoc at = WhereGiven(t, run, {"OUTDEL", "PRDEL", "FINTIM"}, why);
      return {why, at};
    }
    if (why.find("too small") != std::string::npos) {
      SourceLoc at = WhereGiven(t, run, {"FINTIM"}, why);
      return {why, at};
    }
    // DELMIN above DELMAX (below) says more about such a DELMAX than its count of steps.
    const bool has_floor = method != sema::Method::kStiff || t.delmin.has_value();
    if (why.find("DELMAX") != std::string::npos && !(has_floor && r.delmin > r.delmax)) {
      SourceLoc at = WhereGiven(t, run, {"DELMAX", "FINTIM"}, why);
      return {why, at};
    }
    if (!why.empty() && why.find("DELMAX") == std::string::npos &&
        why.find("too small") == std::string::npos) {
      SourceLoc at = WhereGiven(t, run, {"DELT", "FINTIM"}, why);
      return {why, at};
    }
  }
  // A continued run's defaults depend on where the run before stops: only
  // values the deck gives both can be checked before it runs.
  if (run.continues > 0 && !(t.delmin && t.delmax)) return {};
  // Under STIFF only a DELMIN the deck gives is enforced (RunExecutor::Run).
  if (method == sema::Method::kStiff && !t.delmin) r.delmin = 0;
  std::string why = StepLimitConflict(t, r);
  if (why.empty()) return {};
  SourceLoc at = WhereGiven(t, run, {"DELMIN", "DELMAX", "PRDEL", "OUTDEL", "FINTIM"}, why);
  return {why, at};
}

// A state whose error bound ABSERR + RELERR*|Y| is zero: no step can meet it.
std::pair<std::string, SourceLoc> ZeroBound(const sema::Model& model, const sema::RunSpec& run,
                                            const CheckOptions& o) {
  // Every state either list names, in order: the two sorted maps walked side by side.
  auto rel = run.relerr.begin(), abs = run.abserr.begin();
  while (rel != run.relerr.end() || abs != run.abserr.end()) {
    const bool rel_first =
        abs == run.abserr.end() || (rel != run.relerr.end() && rel->first <= abs->first);
    const sema::SymbolId id = rel_first ? rel->first : abs->first;
    const bool has_rel = rel != run.relerr.end() && rel->first == id;
    const bool has_abs = abs != run.abserr.end() && abs->first == id;
    const bool rel_zero = o.relerr ? *o.relerr == 0 : has_rel && rel->second == 0;
    const bool abs_zero = o.abserr ? *o.abserr == 0 : has_abs && abs->second == 0;
    if (has_rel) ++rel;
    if (has_abs) ++abs;
    if (!rel_zero || !abs_zero) continue;
    const std::string& name = model.symbols[static_cast<size_t>(id)].name;
    if (o.relerr || o.abserr) {
      return {fmt::format("{} with the deck's {} of '{}' leaves '{}' no error bound (ABSERR + "
                          "RELERR*|Y| is zero): give one of them a positive value",
                          o.relerr ? "--relerr 0" : "--abserr 0",
                          o.relerr ? "ABSERR 0" : "RELERR 0", name, name),
              SourceLoc{}};
    }
    auto loc = run.bound_locs.find(id);
    return {fmt::format("RELERR and ABSERR of '{}' are both zero: its error bound ABSERR + "
                        "RELERR*|Y| is zero, which no step can meet; give one of them a positive "
                        "value",
                        name),
            loc != run.bound_locs.end() ? loc->second : run.end_loc};
  }
  return {};
}

// A CONTINUE whose FINTIM is not beyond the end of the run it continues, when that run
// has no FINISH and so ends at its own FINTIM.
std::pair<std::string, SourceLoc> ContinueBehind(const sema::Model& model,
                                                 const sema::RunSpec& run) {
  if (run.continues <= 0 || static_cast<size_t>(run.continues) > model.runs.size()) return {};
  const sema::RunSpec& before = model.runs[static_cast<size_t>(run.continues) - 1];
  if (!before.finish.empty() || !before.timer.fintim || !run.timer.fintim) return {};
  if (*run.timer.fintim > *before.timer.fintim) return {};
  std::string why = fmt::format(
      "run {} continues run {}, which ends at its FINTIM {:.6g}, but its FINTIM is {:.6g}: "
      "FINTIM counts from TIME 0, so give a larger one on a TIMER card before CONTINUE",
      run.index, run.continues, *before.timer.fintim, *run.timer.fintim);
  // A FINTIM inherited from the cards of an earlier run: the CONTINUE card is the place.
  SourceLoc at = WhereGiven(run.timer, run, {"FINTIM"}, why);
  if (at.valid() && at.file == before.end_loc.file && at.line < before.end_loc.line)
    at = run.end_loc;
  return {why, at};
}

// A variable-step method starts with a step of DELT, but never below DELMIN: SUNDIALS
// raises such a first step to DELMIN. Said (once) since the deck asked for something else.
bool WarnFirstStepBelowFloor(const sema::RunSpec& run, sema::Method method, DiagnosticSink& diag) {
  const sema::Timer& t = run.timer;
  if (IsFixedStep(method) || !t.fintim || !(*t.fintim > 0)) return false;
  if (method == sema::Method::kStiff && !t.delmin) return false;  // no floor by default
  std::vector<std::string> ignored;
  const ResolvedTimer r = ResolveTimer(t, ignored);
  if (!r.delt_given || !(r.delt < r.delmin) || r.delmin > r.delmax) return false;
  std::string why = fmt::format(
      "TIMER DELT {}, the first step of METHOD {}, is below DELMIN "
      "{}{}: the first step is DELMIN",
      r.delt, sema::MethodName(method), r.delmin, t.delmin ? "" : " (its default, FINTIM*1E-7)");
  const SourceLoc at = WhereGiven(t, run, {"DELT"}, why);
  diag.Warning(at, why);
  return true;
}

}  // namespace

bool CheckTimers(const sema::Model& model, const CheckOptions& options, DiagnosticSink& diag) {
  std::vector<std::string> reported;
  bool warned_bounds = false, warned_delt = false;
  auto report = [&](const std::pair<std::string, SourceLoc>& problem) {
    const auto& [why, where] = problem;
    if (why.empty() || std::find(reported.begin(), reported.end(), why) != reported.end()) return;
    reported.push_back(why);
    diag.Error(where, why);
  };
  for (const sema::RunSpec& run : model.runs) {
    const sema::Method method = options.method.value_or(run.method);
    report(TimerProblem(run, method));
    if (!IsFixedStep(method)) report(ZeroBound(model, run, options));
    if (IsFixedStep(method) && !run.bound_locs.empty() && !warned_bounds) {
      warned_bounds = true;
      diag.Warning(run.bound_locs.begin()->second,
                   fmt::format("RELERR and ABSERR have no effect under METHOD {}: a fixed-step "
                               "method takes steps of DELT",
                               sema::MethodName(method)));
    }
    report(ContinueBehind(model, run));
    if (!warned_delt) warned_delt = WarnFirstStepBelowFloor(run, method, diag);
  }
  return reported.empty();
}

namespace {

/// p in 0..15 with v = M / 10^p exactly for an integer M below 10^15, else -1: the
/// decimal scale of a time or interval given on a card (0.002 -> 3, M = 2).
int DecimalScale(double v) {
  double scale = 1;
  for (int p = 0; p <= 15; ++p, scale *= 10) {
    const double m = std::nearbyint(v * scale);
    if (std::fabs(m) >= 1e15) return -1;
    if (m / scale == v) return p;
  }
  return -1;
}

}  // namespace

std::vector<double> OutputGrid(double t0, double fintim, double interval) {
  auto n = static_cast<long>(std::llround((fintim - t0) / interval));
  std::vector<double> grid;
  grid.reserve(static_cast<size_t>(n) + 1);
  // Decimal t0 and interval (as cards give them): t0 + k*interval is the integer
  // T + k*I over 10^p, and one correctly rounded division gives the double nearest that
  // decimal, what NearestDecimal finds through text, a hundred times faster (a grid
  // may have ten million times). Otherwise, or past 15 digits, each time through text.
  const int p = std::max(DecimalScale(t0), DecimalScale(interval));
  const bool exact = DecimalScale(t0) >= 0 && DecimalScale(interval) >= 0;
  double scale = 1;  // 10^p, exact
  for (int i = 0; i < p; ++i) scale *= 10;
  const double first = std::nearbyint(t0 * scale), step = std::nearbyint(interval * scale);
  for (long k = 0; k < n; ++k) {
    const double m = first + static_cast<double>(k) * step;  // exact below 2^53
    grid.push_back(exact && std::fabs(m) < 1e15
                       ? m / scale
                       : NearestDecimal(t0 + static_cast<double>(k) * interval));
  }
  grid.push_back(fintim);
  return grid;
}

}  // namespace csmp::driver
