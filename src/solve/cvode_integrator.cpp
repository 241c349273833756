// Takes: Settings (METHOD MILNE or STIFF, DELMIN/DELMAX/DELT, per-state RELERR/ABSERR).
// Gives: an AdaptiveBackend on CVODE: Adams-Moulton with fixed-point iteration for
// MILNE, BDF with Newton for STIFF, its Jacobian exact from the model (dense, or sparse
// with the KLU solver) or CVODE's dense difference quotients (Settings::jacobian).
#include <cvode/cvode.h>
#include <fmt/format.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <cstdlib>

#include "solve/adaptive_backend.hpp"
#include "solve/jacobian.hpp"
#include "solve/sundials_handles.hpp"

namespace csmp::solve {

namespace {

/// Steps between evaluations of an exact Jacobian (CVODE's default is 51, for its own
/// difference quotients, which cost n evaluations of the rates each).
constexpr long kExactJacobianSteps = 20;

class CvodeBackend final : public AdaptiveBackend {
 public:
  CvodeBackend(const Settings& s, CallbackData& cb) : s_(&s), cb_(&cb) {}

  bool Setup(SUNContext ctx, N_Vector y0);
  bool Rebind(const Settings& s, CallbackData& cb) override;
  bool Restart(double t, N_Vector y, double t_stop) override;
  bool RestartWithStep(double t, N_Vector y, double t_stop, double h0) override;
  StepOutcome OneStep(double tout, N_Vector y, double* t_reached) override;
  bool Interpolate(double t, N_Vector y) override { return Ok(CVodeGetDky(mem_.get(), t, 0, y)); }
  const std::vector<int>& RootFlags() override;
  double CurrentTime() override;
  double CurrentStep() override;
  void HarvestStats(Stats& stats) override;
  int last_flag() const override { return flag_; }
  std::string FlagName(int flag) const override;
  bool StepTestFailed() const override;

 private:
  bool Ok(int flag) {
    if (flag < 0) flag_ = flag;
    return flag >= 0;
  }
  struct Counters {
    long steps = 0, rhs = 0, lin_rhs = 0, jac_rhs = 0, err_fails = 0, conv_fails = 0, jac = 0;
    long check_skipped = 0;
  };
  Counters Read();
  bool InitRoots();
  bool SetupNewton(SUNContext ctx, N_Vector y0);
  /// The exact Jacobian's builder for `cb`'s model under `s`, or null (and why).
  std::unique_ptr<JacobianBuilder> ChooseJacobian(const Settings& s, CallbackData& cb, bool& sparse,
                                                  std::string& why);
  void BindJacobian();

  const Settings* s_;  ///< the run's (Rebind: the next run's)
  CallbackData* cb_;
  bool stiff_ = false;
  int flag_ = 0;
  bool init_step_set_ = false;  ///< RestartWithStep's first step is pending
  Counters base_;
  std::vector<int> roots_found_;
  std::unique_ptr<JacobianBuilder> jac_;  ///< null: CVODE's difference quotients
  bool sparse_ = false;
  std::string jacobian_;  ///< Stats::jacobian
  // Destroyed in reverse order: the CVODE memory before the solvers it uses.
  sundials::Matrix a_;
  sundials::LinearSolver ls_;
  sundials::NonlinearSolver nls_;
  sundials::CvodeMemory mem_;
};

bool CvodeBackend::Setup(SUNContext ctx, N_Vector y0) {
  stiff_ = s_->method == Method::kStiff;
  mem_.reset(CVodeCreate(stiff_ ? CV_BDF : CV_ADAMS, ctx));
  if (!mem_) {
    cb_->solver_message = "CVodeCreate failed";
    return false;
  }
  void* m = mem_.get();
  if (!Ok(CVodeSetErrHandlerFn(m, ErrorCallback, cb_))) return false;
  cb_->recoverable = true;
  if (!Ok(CVodeInit(m, RhsCallback, s_->t0, y0))) return false;
  if (!Ok(CVodeSetUserData(m, cb_)) || !Ok(CVodeWFtolerances(m, EwtCallback))) return false;
  if (stiff_) {
    if (!SetupNewton(ctx, y0)) return false;
  } else {
    nls_.reset(SUNNonlinSol_FixedPoint(y0, 0, ctx));
    if (!nls_) return false;
  }
  if (!Ok(CVodeSetNonlinearSolver(m, nls_.get()))) return false;
  // A negative limit switches the mxstep test off: long runs are not a failure.
  if (!Ok(CVodeSetMaxNumSteps(m, -1))) return false;
  if (s_->delmin > 0 && !Ok(CVodeSetMinStep(m, s_->delmin))) return false;
  if (s_->delmax > 0 && !Ok(CVodeSetMaxStep(m, s_->delmax))) return false;
  if (s_->delt > 0 && !Ok(CVodeSetInitStep(m, s_->delt))) return false;
  roots_found_.assign(cb_->system->root_count(), 0);
  return InitRoots();
}

std::unique_ptr<JacobianBuilder> CvodeBackend::ChooseJacobian(const Settings& s, CallbackData& cb,
                                                              bool& sparse, std::string& why) {
  sparse = false;
  if (s.jacobian == JacobianMode::kDq) {
    why = "--jacobian dq";
    return nullptr;
  }
  const JacobianPattern* pattern = cb.system->Pattern(why);
  if (pattern == nullptr) return nullptr;
  auto jb = std::make_unique<JacobianBuilder>(*pattern, cb.n);
  sparse = s.jacobian == JacobianMode::kSparse ||
           (s.jacobian == JacobianMode::kAuto && cb.n >= kSparseMinStates &&
            jb->density() <= kSparseMaxDensity);
  return jb;
}

// Newton's linear systems: the exact Jacobian in a dense matrix (dense LU) or a sparse
// one (KLU), or without a Jacobian function CVODE's dense difference quotients.
bool CvodeBackend::SetupNewton(SUNContext ctx, N_Vector y0) {
  void* m = mem_.get();
  const auto n = static_cast<sunindextype>(cb_->n);
  std::string why;
  jac_ = ChooseJacobian(*s_, *cb_, sparse_, why);
  if (jac_ && sparse_) {
    a_.reset(SUNSparseMatrix(n, n, static_cast<sunindextype>(jac_->nonzeros()), CSC_MAT, ctx));
    if (a_) ls_.reset(SUNLinSol_KLU(y0, a_.get(), ctx));
  } else {
    a_.reset(SUNDenseMatrix(n, n, ctx));
    if (a_) ls_.reset(SUNLinSol_Dense(y0, a_.get(), ctx));
  }
  nls_.reset(SUNNonlinSol_Newton(y0, ctx));
  if (!a_ || !ls_ || !nls_) return false;
  if (!Ok(CVodeSetLinearSolver(m, ls_.get(), a_.get()))) return false;
  if (jac_ && !Ok(CVodeSetJacFn(m, JacCallback))) return false;
  // An exact Jacobian costs no evaluation of the model's rates: it is formed afresh at
  // every periodic setup of the Newton matrix (CVODE's 20 steps) instead of every 51
  // steps, so that Newton converges in fewer iterations (docs/methods.md §8, measured).
  if (jac_ && !Ok(CVodeSetJacEvalFrequency(m, kExactJacobianSteps))) return false;
  jacobian_ =
      jac_ ? fmt::format("exact, {}, {}", sparse_ ? "sparse (KLU)" : "dense", jac_->Describe())
           : "difference quotients (CVODE, dense): " + why;
  BindJacobian();
  return true;
}

void CvodeBackend::BindJacobian() {
  cb_->jacobian = jac_.get();
  cb_->cvode_mem = mem_.get();
  cb_->jacobian_check = s_->jacobian_check && jac_ != nullptr;
}

// Root functions and their directions; CVodeRootInit resets the directions to "both".
bool CvodeBackend::InitRoots() {
  void* m = mem_.get();
  if (roots_found_.empty()) return Ok(CVodeRootInit(m, 0, nullptr));
  if (!Ok(CVodeRootInit(m, static_cast<int>(roots_found_.size()), RootCallback))) return false;
  std::vector<int> dir(roots_found_.size(), 0);
  cb_->system->RootDirections(dir.data());
  return Ok(CVodeSetRootDirection(m, dir.data()));
}

// The next run of the same method and size on this memory: the options that differ
// between runs set again (0 restores SUNDIALS' default), the rest kept; Restart's
// CVodeReInit then starts it afresh.
bool CvodeBackend::Rebind(const Settings& s, CallbackData& cb) {
  s_ = &s;
  cb_ = &cb;
  void* m = mem_.get();
  if (!Ok(CVodeSetErrHandlerFn(m, ErrorCallback, cb_)) || !Ok(CVodeSetUserData(m, cb_)))
    return false;
  cb_->recoverable = true;
  init_step_set_ = false;
  if (!Ok(CVodeSetMinStep(m, s_->delmin > 0 ? s_->delmin : 0.0))) return false;
  if (!Ok(CVodeSetMaxStep(m, s_->delmax > 0 ? s_->delmax : 0.0))) return false;
  if (!Ok(CVodeSetInitStep(m, s_->delt > 0 ? s_->delt : 0.0))) return false;
  roots_found_.assign(cb_->system->root_count(), 0);
  if (stiff_) {
    // The same Jacobian (kind and pattern) or a fresh setup: another deck's model may
    // have as many states.
    bool sparse = false;
    std::string why;
    std::unique_ptr<JacobianBuilder> jb = ChooseJacobian(s, cb, sparse, why);
    if ((jb == nullptr) != (jac_ == nullptr) || sparse != sparse_) return false;
    if (jb != nullptr) {
      std::string ignored;
      const JacobianPattern* pattern = cb.system->Pattern(ignored);
      if (pattern == nullptr || !jac_->Same(*pattern)) return false;
    } else {
      jacobian_ = "difference quotients (CVODE, dense): " + why;
    }
    BindJacobian();
  }
  return true;
}

bool CvodeBackend::Restart(double t, N_Vector y, double t_stop) {
  void* m = mem_.get();
  // Also at the first start: SwitchModes may have set states at t0.
  if (!Ok(CVodeReInit(m, t, y)) || !InitRoots()) return false;
  base_ = Read();
  cb_->step_end = t;
  // The linear solver's counters (its difference-quotient evaluations, the Jacobian
  // evaluations) restart at zero only at the first step after CVodeReInit (the linear
  // solver's initialisation), so their reading now belongs to the run before.
  base_.lin_rhs = 0;
  base_.jac = 0;
  return Ok(CVodeSetStopTime(m, t_stop));
}

bool CvodeBackend::RestartWithStep(double t, N_Vector y, double t_stop, double h0) {
  // CVODE reads the initial step at the first step after the restart: it is put back
  // (DELT or SUNDIALS' estimate) once that step is taken.
  if (!Ok(CVodeSetInitStep(mem_.get(), h0))) return false;
  init_step_set_ = true;
  return Restart(t, y, t_stop);
}

StepOutcome CvodeBackend::OneStep(double tout, N_Vector y, double* t_reached) {
  const int flag = CVode(mem_.get(), tout, y, t_reached, CV_ONE_STEP);
  if (!Ok(flag)) return StepOutcome::kError;
  if (init_step_set_) {
    init_step_set_ = false;
    if (!Ok(CVodeSetInitStep(mem_.get(), s_->delt > 0 ? s_->delt : 0.0)))
      return StepOutcome::kError;
  }
  cb_->step_end = *t_reached;
  if (flag == CV_ROOT_RETURN) return StepOutcome::kRoot;
  if (flag == CV_TSTOP_RETURN) return StepOutcome::kStopTime;
  return StepOutcome::kReached;
}

const std::vector<int>& CvodeBackend::RootFlags() {
  if (CVodeGetRootInfo(mem_.get(), roots_found_.data()) < 0)
    roots_found_.assign(roots_found_.size(), 0);
  return roots_found_;
}

double CvodeBackend::CurrentTime() {
  sunrealtype t = s_->t0;
  CVodeGetCurrentTime(mem_.get(), &t);
  return t;
}

double CvodeBackend::CurrentStep() {
  sunrealtype h = 0;
  CVodeGetCurrentStep(mem_.get(), &h);
  return h;
}

CvodeBackend::Counters CvodeBackend::Read() {
  Counters c;
  void* m = mem_.get();
  CVodeGetNumSteps(m, &c.steps);
  CVodeGetNumRhsEvals(m, &c.rhs);
  CVodeGetNumErrTestFails(m, &c.err_fails);
  CVodeGetNumNonlinSolvConvFails(m, &c.conv_fails);
  if (stiff_) {
    CVodeGetNumLinRhsEvals(m, &c.lin_rhs);
    CVodeGetNumJacEvals(m, &c.jac);
    c.jac_rhs = cb_->jac_rhs_evals;
    c.check_skipped = cb_->check.check_skipped;
  }
  return c;
}

// Counters restart at zero on CVodeReInit; the difference to the reading taken at
// the restart is right whether or not they do.
void CvodeBackend::HarvestStats(Stats& stats) {
  const Counters c = Read();
  stats.steps += c.steps - base_.steps;
  stats.rhs_evals +=
      (c.rhs - base_.rhs) + (c.lin_rhs - base_.lin_rhs) + (c.jac_rhs - base_.jac_rhs);
  stats.jac_evals += c.jac - base_.jac;
  if (stiff_) stats.jacobian = jacobian_;
  if (cb_->check.check_deviation > stats.check_deviation) {
    stats.check_deviation = cb_->check.check_deviation;
    stats.check_row = cb_->check.check_row;
    stats.check_column = cb_->check.check_column;
    stats.check_time = cb_->check.check_time;
  }
  stats.check_skipped += cb_->check.check_skipped - base_.check_skipped;
  stats.failed_steps += (c.err_fails - base_.err_fails) + (c.conv_fails - base_.conv_fails);
  base_ = c;
}

std::string CvodeBackend::FlagName(int flag) const {
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name != nullptr ? name : "CV_UNKNOWN";
  free(name);  // allocated by SUNDIALS with malloc
  return result;
}

bool CvodeBackend::StepTestFailed() const {
  return flag_ == CV_ERR_FAILURE || flag_ == CV_CONV_FAILURE;
}

}  // namespace

std::unique_ptr<AdaptiveBackend> MakeCvodeBackend(const Settings& s, SUNContext ctx, N_Vector y0,
                                                  CallbackData& cb) {
  auto backend = std::make_unique<CvodeBackend>(s, cb);
  if (!backend->Setup(ctx, y0)) {
    cb.solver_message = backend->FlagName(backend->last_flag()) + ": " + cb.solver_message;
    return nullptr;
  }
  return backend;
}

}  // namespace csmp::solve
