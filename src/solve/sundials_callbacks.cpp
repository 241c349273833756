// Takes: SUNDIALS callback arguments and the CallbackData passed as user_data.
// Gives: the model's derivatives and roots, CSMP's per-state error weights, and the
// solver's error messages recorded instead of printed.
#include <nvector/nvector_serial.h>

#include <cmath>

#include "solve/adaptive_backend.hpp"
#include "solve/evaluation.hpp"

namespace csmp::solve {

namespace {

CallbackData& Data(void* user_data) { return *static_cast<CallbackData*>(user_data); }

int Fail(CallbackData& cb, double t, const char* reason) {
  if (!cb.rhs_failed) {  // keep the first failure: it is the cause
    cb.rhs_failed = true;
    cb.fail_time = t;
    cb.fail_reason = reason;
  }
  return -1;  // unrecoverable: the run stops at this time
}

}  // namespace

// Once an evaluation failed, every later one fails too: CVODE's fixed-point path
// (SUNDIALS 6.4.1) retries an unrecoverable failure with a smaller step, and would
// otherwise creep up to the failing time in ever smaller steps without end.
int RhsCallback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  CallbackData& cb = Data(user_data);
  if (cb.rhs_failed) return -1;
  const double* yv = N_VGetArrayPointer_Serial(y);
  const char* why = EvaluateDerivatives(*cb.system, t, yv, N_VGetArrayPointer_Serial(ydot), cb.n);
  if (why == nullptr) return 0;
  if (!cb.rhs_failed) {  // name the state when a step's update left one without a value
    for (size_t i = 0; i < cb.n && cb.fail_state < 0; ++i) {
      if (!std::isfinite(yv[i])) {
        cb.fail_state = static_cast<int>(i);
        cb.fail_value = yv[i];
      }
    }
  }
  return Fail(cb, t, why);
}

int RootCallback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  CallbackData& cb = Data(user_data);
  cb.system->Roots(t, N_VGetArrayPointer_Serial(y), g);
  return 0;
}

// w_i = 1 / (ABSERR_i + RELERR_i * |y_i|): with the max norm of sundials_handles the
// step is accepted when |err_i| <= ABSERR_i + RELERR_i * |y_i| for every i (CSMP's rule).
int EwtCallback(N_Vector y, N_Vector ewt, void* user_data) {
  CallbackData& cb = Data(user_data);
  const sunrealtype* yd = N_VGetArrayPointer_Serial(y);
  sunrealtype* wd = N_VGetArrayPointer_Serial(ewt);
  for (size_t i = 0; i < cb.n; ++i) {
    const double bound = cb.tolerance_scale * (cb.abserr[i] + cb.relerr[i] * std::fabs(yd[i]));
    if (!(bound > 0) || !std::isfinite(bound)) {
      return Fail(cb, std::nan(""),
                  "the error bound ABSERR + RELERR*|Y| of a state is zero or not finite");
    }
    wd[i] = 1.0 / bound;
  }
  return 0;
}

// ERKStep reports the failing stage time on an error and the last good state; this
// keeps the time that belongs to that state.
int StepDoneCallback(sunrealtype t, N_Vector /*y*/, void* user_data) {
  Data(user_data).step_end = t;
  return 0;
}

void ErrorCallback(int code, const char* /*module*/, const char* /*function*/, char* msg,
                   void* data) {
  if (code < 0) static_cast<CallbackData*>(data)->solver_message = msg;
}

}  // namespace csmp::solve
