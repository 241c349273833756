// Takes: Settings (METHOD RKS or RKSDP, DELMIN/DELMAX/DELT, per-state RELERR/ABSERR).
// Gives: an AdaptiveBackend on ARKODE's ERKStep with a fourth-order explicit
// Runge-Kutta pair (Dormand-Prince 5(4), see docs/methods.md for why this table).
#include <arkode/arkode_erkstep.h>

#include <cstdlib>

#include "solve/adaptive_backend.hpp"
#include "solve/sundials_handles.hpp"

namespace csmp::solve {

namespace {

class ErkBackend final : public AdaptiveBackend {
 public:
  ErkBackend(const Settings& s, CallbackData& cb) : s_(&s), cb_(&cb) {}

  bool Setup(SUNContext ctx, N_Vector y0);
  bool Rebind(const Settings& s, CallbackData& cb) override;
  bool Restart(double t, N_Vector y, double t_stop) override;
  bool RestartWithStep(double t, N_Vector y, double t_stop, double h0) override;
  StepOutcome OneStep(double tout, N_Vector y, double* t_reached) override;
  bool Interpolate(double t, N_Vector y) override { return Ok(ERKStepGetDky(mem_.get(), t, 0, y)); }
  const std::vector<int>& RootFlags() override;
  double CurrentTime() override;
  double CurrentStep() override;
  void HarvestStats(Stats& stats) override;
  int last_flag() const override { return flag_; }
  std::string FlagName(int flag) const override;
  bool StepTestFailed() const override { return flag_ == ARK_ERR_FAILURE; }

 private:
  bool Ok(int flag) {
    if (flag < 0) flag_ = flag;
    return flag >= 0;
  }
  struct Counters {
    long steps = 0, rhs = 0, err_fails = 0;
  };
  Counters Read();
  bool InitRoots();

  const Settings* s_;  ///< the run's (Rebind: the next run's)
  CallbackData* cb_;
  int flag_ = 0;
  bool init_step_set_ = false;  ///< RestartWithStep's first step is pending
  Counters base_;
  std::vector<int> roots_found_;
  sundials::ErkMemory mem_;
};

bool ErkBackend::Setup(SUNContext ctx, N_Vector y0) {
  mem_.reset(ERKStepCreate(RhsCallback, s_->t0, y0, ctx));
  if (!mem_) {
    cb_->solver_message = "ERKStepCreate failed";
    return false;
  }
  void* m = mem_.get();
  if (!Ok(ERKStepSetErrHandlerFn(m, ErrorCallback, cb_))) return false;
  if (!Ok(ERKStepSetUserData(m, cb_)) || !Ok(ERKStepWFtolerances(m, EwtCallback))) return false;
  if (!Ok(ERKStepSetTableNum(m, ARKODE_DORMAND_PRINCE_7_4_5))) return false;
  cb_->tolerance_scale = kRksToleranceScale;
  if (!Ok(ERKStepSetMaxNumSteps(m, -1))) return false;  // negative: no mxstep limit
  if (s_->delmin > 0 && !Ok(ERKStepSetMinStep(m, s_->delmin))) return false;
  if (s_->delmax > 0 && !Ok(ERKStepSetMaxStep(m, s_->delmax))) return false;
  if (s_->delt > 0 && !Ok(ERKStepSetInitStep(m, s_->delt))) return false;
  roots_found_.assign(cb_->system->root_count(), 0);
  return InitRoots();
}

bool ErkBackend::InitRoots() {
  void* m = mem_.get();
  if (roots_found_.empty()) return Ok(ERKStepRootInit(m, 0, nullptr));
  if (!Ok(ERKStepRootInit(m, static_cast<int>(roots_found_.size()), RootCallback))) return false;
  std::vector<int> dir(roots_found_.size(), 0);
  cb_->system->RootDirections(dir.data());
  return Ok(ERKStepSetRootDirection(m, dir.data()));
}

// The next run of the same method and size on this memory: the options that differ
// between runs set again (0 restores SUNDIALS' default), the rest kept; Restart's
// ERKStepReInit then starts it afresh.
bool ErkBackend::Rebind(const Settings& s, CallbackData& cb) {
  s_ = &s;
  cb_ = &cb;
  void* m = mem_.get();
  if (!Ok(ERKStepSetErrHandlerFn(m, ErrorCallback, cb_)) || !Ok(ERKStepSetUserData(m, cb_)))
    return false;
  init_step_set_ = false;
  cb_->tolerance_scale = kRksToleranceScale;
  if (!Ok(ERKStepSetMinStep(m, s_->delmin > 0 ? s_->delmin : 0.0))) return false;
  if (!Ok(ERKStepSetMaxStep(m, s_->delmax > 0 ? s_->delmax : 0.0))) return false;
  if (!Ok(ERKStepSetInitStep(m, s_->delt > 0 ? s_->delt : 0.0))) return false;
  roots_found_.assign(cb_->system->root_count(), 0);
  return true;
}

bool ErkBackend::Restart(double t, N_Vector y, double t_stop) {
  void* m = mem_.get();
  // Also at the first start: SwitchModes may have set states at t0.
  if (!Ok(ERKStepReInit(m, RhsCallback, t, y)) || !InitRoots()) return false;
  base_ = Read();
  cb_->step_end = t;
  return Ok(ERKStepSetStopTime(m, t_stop));
}

bool ErkBackend::RestartWithStep(double t, N_Vector y, double t_stop, double h0) {
  // ERKStep reads the initial step at the first step after the restart: it is put
  // back (DELT or SUNDIALS' estimate) once that step is taken.
  if (!Ok(ERKStepSetInitStep(mem_.get(), h0))) return false;
  init_step_set_ = true;
  return Restart(t, y, t_stop);
}

StepOutcome ErkBackend::OneStep(double tout, N_Vector y, double* t_reached) {
  const int flag = ERKStepEvolve(mem_.get(), tout, y, t_reached, ARK_ONE_STEP);
  if (!Ok(flag)) {
    *t_reached = cb_->step_end;  // y holds the state there, not at the failing stage
    return StepOutcome::kError;
  }
  if (init_step_set_) {
    init_step_set_ = false;
    if (!Ok(ERKStepSetInitStep(mem_.get(), s_->delt > 0 ? s_->delt : 0.0)))
      return StepOutcome::kError;
  }
  // ERKStep reports the failing stage time on an error and the last good state: keep
  // the time of that state, the end of the step just taken (not *t_reached, which is
  // the root's time at a root). Read here rather than in a post-step hook: with such a
  // hook ERKStep evaluates the right-hand side afresh at every step's end instead of
  // reusing Dormand-Prince's last stage, one evaluation in seven.
  ERKStepGetCurrentTime(mem_.get(), &cb_->step_end);
  if (flag == ARK_ROOT_RETURN) return StepOutcome::kRoot;
  if (flag == ARK_TSTOP_RETURN) return StepOutcome::kStopTime;
  return StepOutcome::kReached;
}

const std::vector<int>& ErkBackend::RootFlags() {
  if (ERKStepGetRootInfo(mem_.get(), roots_found_.data()) < 0)
    roots_found_.assign(roots_found_.size(), 0);
  return roots_found_;
}

double ErkBackend::CurrentTime() {
  sunrealtype t = s_->t0;
  ERKStepGetCurrentTime(mem_.get(), &t);
  return t;
}

double ErkBackend::CurrentStep() {
  sunrealtype h = 0;
  ERKStepGetCurrentStep(mem_.get(), &h);
  return h;
}

ErkBackend::Counters ErkBackend::Read() {
  Counters c;
  void* m = mem_.get();
  ERKStepGetNumSteps(m, &c.steps);
  ERKStepGetNumRhsEvals(m, &c.rhs);
  ERKStepGetNumErrTestFails(m, &c.err_fails);
  return c;
}

void ErkBackend::HarvestStats(Stats& stats) {
  const Counters c = Read();
  stats.steps += c.steps - base_.steps;
  stats.rhs_evals += c.rhs - base_.rhs;
  stats.failed_steps += c.err_fails - base_.err_fails;
  base_ = c;
}

std::string ErkBackend::FlagName(int flag) const {
  char* name = ERKStepGetReturnFlagName(flag);
  std::string result = name != nullptr ? name : "ARK_UNKNOWN";
  free(name);  // allocated by SUNDIALS with malloc
  return result;
}

}  // namespace

std::unique_ptr<AdaptiveBackend> MakeErkBackend(const Settings& s, SUNContext ctx, N_Vector y0,
                                                CallbackData& cb) {
  auto backend = std::make_unique<ErkBackend>(s, cb);
  if (!backend->Setup(ctx, y0)) {
    cb.solver_message = backend->FlagName(backend->last_flag()) + ": " + cb.solver_message;
    return nullptr;
  }
  return backend;
}

}  // namespace csmp::solve
