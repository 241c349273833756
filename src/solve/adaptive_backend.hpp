// Internal to src/solve: what the interval/output loop (integrate.cpp) needs from an
// adaptive SUNDIALS integrator, with CVODE and ARKODE-ERKStep behind it, and the
// callback data that the SUNDIALS callbacks share with that loop.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <memory>
#include <string>
#include <vector>

#include "solve/solver.hpp"

namespace csmp::solve {

class JacobianBuilder;

/// Passed as SUNDIALS user_data: the model plus what a callback has to report back.
struct CallbackData {
  OdeSystem* system = nullptr;
  size_t n = 0;
  const double* relerr = nullptr;  ///< n entries
  const double* abserr = nullptr;  ///< n entries
  /// An evaluation failed since the last accepted step (the latest is kept): a trial
  /// point of a step, which the solver retries smaller, or, if it gives up, the cause.
  bool rhs_failed = false;
  /// CVODE: a failed evaluation is answered "recoverable" (it retries the step smaller);
  /// ERKStep 6.4 takes every failure as final, so integrate.cpp restarts it smaller.
  bool recoverable = false;
  bool gave_up = false;   ///< a failure no smaller step can help: the run ends
  double fail_time = 0;   ///< the time of that evaluation
  long failed_evals = 0;  ///< all of them (Stats::failed_evals)
  std::string fail_reason;
  int fail_state = -1;         ///< the first state that was NaN or infinite there, if that was why
  double fail_value = 0;       ///< and its value
  int bound_state = -1;        ///< the first state whose error bound was zero or not finite
  std::string solver_message;  ///< the last error message SUNDIALS reported
  double step_end = 0;         ///< where the last accepted step ended
  /// The solver controls each step's error to this fraction of ABSERR + RELERR*|Y|
  /// (RKS: kRksToleranceScale, docs/methods.md §1); 1 for the multistep methods.
  double tolerance_scale = 1.0;
  // --- METHOD STIFF's exact Jacobian (JacCallback)
  JacobianBuilder* jacobian = nullptr;  ///< null: CVODE's difference quotients
  void* cvode_mem = nullptr;            ///< for the error weights and the step
  long jac_rhs_evals = 0;               ///< model evaluations of its difference-quotient columns
  bool jacobian_check = false;          ///< Settings::jacobian_check
  Stats check;                          ///< its largest disagreement (check_* fields)
};

/// RKS's Dormand-Prince pair controls its error to this fraction of CSMP's bound, so
/// that the error it achieves at the default RELERR/ABSERR is no larger than CSMP III's
/// own RKS shows in its published listings (docs/methods.md §1).
constexpr double kRksToleranceScale = 0.05;

/// The SUNDIALS callbacks (C linkage not needed: only their addresses are passed).
int RhsCallback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
int RootCallback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data);
int EwtCallback(N_Vector y, N_Vector ewt, void* user_data);
int JacCallback(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data,
                N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);
void ErrorCallback(int code, const char* module, const char* function, char* msg, void* data);

enum class StepOutcome { kReached, kStopTime, kRoot, kError };

class AdaptiveBackend {
 public:
  virtual ~AdaptiveBackend() = default;
  /// Takes the next run (same method, same number of states) on this memory instead of
  /// creating new: its settings and callback data from now on. False on error.
  virtual bool Rebind(const Settings& s, CallbackData& cb) = 0;
  /// (Re)starts at (t, y) with the integration not to pass t_stop. Returns false on error.
  virtual bool Restart(double t, N_Vector y, double t_stop) = 0;
  /// Restart with a first step of h0 (after a failed trial evaluation); the steps of
  /// later restarts are chosen as before again.
  virtual bool RestartWithStep(double t, N_Vector y, double t_stop, double h0) = 0;
  /// Takes one internal step towards tout (not past the stop time): y and t_reached
  /// are the state and time where it ended (the root, for kRoot).
  virtual StepOutcome OneStep(double tout, N_Vector y, double* t_reached) = 0;
  /// y at t inside the last step, from the solver's interpolant. False on error.
  virtual bool Interpolate(double t, N_Vector y) = 0;
  /// After kRoot: per g_i, +1 / -1 if it crossed zero rising / falling, else 0. Empty on error.
  virtual const std::vector<int>& RootFlags() = 0;
  virtual double CurrentTime() = 0;
  virtual double CurrentStep() = 0;
  /// Adds the counters accumulated since the last Restart to `stats`.
  virtual void HarvestStats(Stats& stats) = 0;
  /// The last error flag and its SUNDIALS name (e.g. CV_ERR_FAILURE).
  virtual int last_flag() const = 0;
  virtual std::string FlagName(int flag) const = 0;
  /// True when the last error is the error or convergence test failing (repeatedly, or
  /// at the minimum step): the case that may be CSMP's "DELT LESS THAN DELMIN".
  virtual bool StepTestFailed() const = 0;
};

/// Null (with cb.solver_message set) when SUNDIALS refuses the setup.
std::unique_ptr<AdaptiveBackend> MakeCvodeBackend(const Settings& s, SUNContext ctx, N_Vector y0,
                                                  CallbackData& cb);
std::unique_ptr<AdaptiveBackend> MakeErkBackend(const Settings& s, SUNContext ctx, N_Vector y0,
                                                CallbackData& cb);

}  // namespace csmp::solve
