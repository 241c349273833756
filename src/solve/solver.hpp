// Solver driver interface: integrates an OdeSystem from t0 to FINTIM and hands
// the state to a sampler at each requested output time.
//
// Adaptive methods run on SUNDIALS (CVODE, ARKODE); CSMP's fixed-step methods
// are implemented here exactly as CSMP defines them. Output values come from
// the solver's interpolant at t0 + k*interval, never from forcing small steps.
// Breakpoints (STEP/RAMP switching times) are stop-and-restart points.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace csmp::solve {

/// Where d(ydot)/dy may be nonzero, for an exact Jacobian (METHOD STIFF, docs/methods.md).
struct JacobianPattern {
  /// Per column j (state j): the rows i (rates) whose d(ydot_i)/dy_j may be nonzero,
  /// increasing.
  std::vector<std::vector<int32_t>> rows;
  /// Per column: 1 when it is formed by difference quotients (its state reaches a rate
  /// through a block that is not differentiated).
  std::vector<uint8_t> dq;
};

/// The model as the solver sees it (implemented by the driver on the compiled program).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual size_t size() const = 0;
  /// dy/dt at (t, y). Returns false when the evaluation produced NaN/Inf or
  /// failed otherwise; the solver then stops with kFailed at that time.
  virtual bool Derivatives(double t, const double* y, double* ydot) = 0;
  /// True when Derivatives itself returns false for a NaN or infinite rate, so that the
  /// solver need not test the rates again.
  virtual bool TestsItsRates() const { return false; }
  /// The interval [t_lo, t_hi] being integrated, between two breakpoints. The
  /// model evaluates a switch at a breakpoint as the limit from inside the interval.
  virtual void SetInterval(double t_lo, double t_hi) = 0;
  /// State events: g_i(t, y). The first stop_root_count() are FINISH conditions, whose
  /// sign change stops the run; the others are switching functions (adaptive methods
  /// only): at their sign change the solver stops there, calls SwitchModes and restarts.
  virtual size_t root_count() const { return 0; }
  virtual size_t stop_root_count() const { return root_count(); }
  virtual void Roots(double /*t*/, const double* /*y*/, double* /*g*/) {}
  /// Per root: +1 only a rising crossing counts, -1 only a falling one, 0 both.
  virtual void RootDirections(int* dir) const {
    for (size_t i = 0; i < root_count(); ++i) dir[i] = 0;
  }
  /// Adaptive methods: called where the integration (re)starts, at the start of each
  /// interval between breakpoints (crossed empty) and at each switching event with the
  /// switching functions that crossed (root index, +1 rising / -1 falling). The model
  /// decides its switches there and may set states (MODINT's reset); the solver then
  /// restarts from y.
  virtual void SwitchModes(double /*t*/, double* /*y*/,
                           const std::vector<std::pair<int, int>>& /*crossed*/) {}
  /// Fixed-step methods: called after each step with its end state, before the step's
  /// output; may set states (MODINT's reset).
  virtual void AfterStep(double /*t*/, double* /*y*/) {}
  /// Called once at t0 and then after every accepted step with the state there,
  /// never for the solver's trial evaluations: the memory blocks (DELAY, ZHOLD,
  /// DERIV, ...) update their memory here. The output times inside a step are
  /// sampled before the step is accepted (they see the memory of the step's start).
  virtual void AcceptStep(double /*t*/, const double* /*y*/) {}
  /// The exact Jacobian's pattern; null when the model's derivative cannot be formed
  /// (then `why` says why, and the solver uses difference quotients).
  virtual const JacobianPattern* Pattern(std::string& why) {
    why = "the model does not give its derivative";
    return nullptr;
  }
  /// Directional derivatives at (t, y), an evaluation like Derivatives: for `lanes`
  /// directions v_k (seeds[j * lanes + k] = v_k[j]), out[i * lanes + k] = (J v_k)_i.
  /// False when the evaluation failed.
  virtual bool Tangents(double /*t*/, const double* /*y*/, size_t /*lanes*/,
                        const double* /*seeds*/, double* /*out*/) {
    return false;
  }
};

enum class Method {
  kRks,    ///< variable-step explicit Runge-Kutta (CSMP's default) -> ARKODE ERK, order 4
  kRksdp,  ///< same in double precision (CSMP's RKSDP) -> ARKODE ERK, order 4
  kMilne,  ///< variable-step predictor-corrector -> CVODE Adams-Moulton, fixed-point iteration
  kStiff,  ///< -> CVODE BDF, Newton with an exact Jacobian (Settings::jacobian)
  kRksfx,  ///< fixed-step classical RK4
  kRect,   ///< fixed-step rectangular (Euler)
  kTrapz,  ///< fixed-step trapezoidal (Heun)
  kSimp,   ///< fixed-step Simpson
  kAdams,  ///< fixed-step second-order Adams-Bashforth
};
bool IsFixedStep(Method m);

/// METHOD STIFF's Newton matrix (`--jacobian`, docs/methods.md): kAuto chooses dense or
/// sparse by the model's size and density (kSparseMinStates, kSparseMaxDensity); kDq is
/// CVODE's own dense difference quotients.
enum class JacobianMode { kAuto, kDq, kDense, kSparse };
/// kAuto takes the sparse (KLU) Jacobian from this many states on ...
constexpr size_t kSparseMinStates = 64;
/// ... when at most this fraction of its entries may be nonzero (measured: docs/performance.md).
constexpr double kSparseMaxDensity = 0.25;

struct Settings {
  Method method = Method::kRks;
  double t0 = 0;
  double fintim = 0;
  double delt = 0;    ///< fixed step; for adaptive methods the first step (0: solver chooses)
  double delmin = 0;  ///< smallest step an adaptive method may take
  double delmax = 0;  ///< largest step (0: unbounded)
  std::vector<double> relerr;  ///< per state
  std::vector<double> abserr;  ///< per state
  /// Output times, increasing, within [t0, fintim]; t0 and fintim included.
  std::vector<double> output_times;
  /// Time-known discontinuities, increasing, strictly inside (t0, fintim).
  std::vector<double> breakpoints;
  /// `--compat 360` (docs/compat.md): the state, TIME and every update in IBM System/360
  /// short hexadecimal arithmetic; RKS is CSMP's own step schedule (two RK4 half-steps
  /// per step, Simpson's rule as the error check) and the fixed-step methods use CSMP's
  /// update formulas. MILNE, STIFF and RKSDP are not available (Integrate fails).
  bool s360 = false;
  /// Set from another thread to stop the integration after the step in progress
  /// (Result::Status::kStopped): an interrupt (Ctrl-C in Python) ends a long run promptly.
  const std::atomic<bool>* stop = nullptr;
  JacobianMode jacobian = JacobianMode::kAuto;
  /// `--jacobian-check`: at every Jacobian evaluation also central difference quotients,
  /// the largest disagreement kept in Stats (a diagnostic; its evaluations are not counted).
  bool jacobian_check = false;
};

/// Whether `s.stop` asks the integration to stop now.
inline bool StopRequested(const Settings& s) {
  return s.stop != nullptr && s.stop->load(std::memory_order_relaxed);
}

/// Called at each output time with the state there; return false to stop.
using Sampler = std::function<bool(double t, const double* y)>;

/// An output time this close to a switching event is that event's time: it is sampled
/// after the event, and the switch shows its value at the switching point (the root
/// finder locates the event only to about 100 roundoffs of the time and step).
inline double EventTimeTolerance(double t) { return 1e-12 * (t < 0 ? -t : t) + 1e-12; }

struct Stats {
  long steps = 0;
  long rhs_evals = 0;
  long failed_steps = 0;
  long restarts = 0;   ///< at breakpoints and switching events
  long events = 0;     ///< switching events (roots of switching functions)
  long jac_evals = 0;  ///< Jacobian evaluations (METHOD STIFF)
  /// Trial evaluations without a value (NaN, a fault) that the solver stepped around by
  /// retrying the step smaller (docs/methods.md, "trial evaluations").
  long failed_evals = 0;
  /// METHOD STIFF: the Jacobian used, e.g. "exact, sparse (KLU), 3 sweeps of 3 columns".
  std::string jacobian;
  /// --jacobian-check: the largest |exact - central| / scale over all evaluations, and where.
  double check_deviation = -1;
  int check_row = -1, check_column = -1;
  long check_skipped = 0;  ///< entries at a kink or switch, where central differences mean nothing
  double check_time = 0;
};

struct Result {
  enum class Status { kFinished, kRoot, kStopped, kFailed };
  Status status = Status::kFinished;
  double t_end = 0;      ///< where the integration ended
  int root_index = -1;   ///< for kRoot: which g_i crossed zero
  std::string message;   ///< for kFailed: what went wrong, with the solver's flag name
  int bad_state = -1;    ///< for kFailed: the state that an update made NaN or infinite, if any
  double bad_value = 0;  ///< and its value
  /// For kFailed: the state whose error bound ABSERR + RELERR*|Y| was zero or not finite
  /// at the start of a step (no step can meet it), if that was why; bad_value is its Y.
  int bound_state = -1;
  Stats stats;
};

/// Integrates `system` from y0 over settings.t0 .. settings.fintim.
/// y0 is overwritten with the final state.
Result Integrate(OdeSystem& system, const Settings& settings, std::vector<double>& y,
                 const Sampler& sample);

}  // namespace csmp::solve
