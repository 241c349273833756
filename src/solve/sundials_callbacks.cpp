// Takes: SUNDIALS callback arguments and the CallbackData passed as user_data.
// Gives: the model's derivatives and roots, CSMP's per-state error weights, and the
// solver's error messages recorded instead of printed.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cfloat>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "solve/adaptive_backend.hpp"
#include "solve/evaluation.hpp"
#include "solve/jacobian.hpp"

namespace csmp::solve {

namespace {

CallbackData& Data(void* user_data) { return *static_cast<CallbackData*>(user_data); }

/// A failed evaluation: recorded (the latest one: if the solver gives up, it is where)
/// and answered recoverable where the solver can retry the step with a smaller one.
int Fail(CallbackData& cb, double t, const char* reason) {
  cb.rhs_failed = true;
  ++cb.failed_evals;
  cb.fail_time = t;
  cb.fail_reason = reason;
  if (!cb.recoverable) return -1;
  // No smaller step can help a point within roundoff of the last accepted time (with
  // DELMIN = 0, CVODE would go on retrying steps that no longer advance the time).
  const double tn = cb.step_end;
  if (std::fabs(t - tn) > 64 * DBL_EPSILON * std::fmax(1.0, std::fabs(tn))) return 1;
  cb.gave_up = true;
  return -1;
}

}  // namespace

// A trial point of a step where the model has no value (a NaN, a fault) is not a
// failure of the run: the step is retried smaller, and only when the solver can go no
// further is the latest failing point reported (docs/methods.md, "trial evaluations").
int RhsCallback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  CallbackData& cb = Data(user_data);
  // CVODE's fixed-point path (SUNDIALS 6.4.1) retries even an unrecoverable failure
  // with a smaller step: once given up, every evaluation fails until the run ends.
  if (cb.gave_up) return -1;
  const double* yv = N_VGetArrayPointer_Serial(y);
  const char* why = EvaluateDerivatives(*cb.system, t, yv, N_VGetArrayPointer_Serial(ydot), cb.n);
  if (why == nullptr) return 0;
  // Name the state when a step's update left one without a value.
  cb.fail_state = FirstNonFinite(yv, cb.n);
  cb.fail_value = cb.fail_state >= 0 ? yv[cb.fail_state] : 0.0;
  return Fail(cb, t, why);
}

int RootCallback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  CallbackData& cb = Data(user_data);
  cb.system->Roots(t, N_VGetArrayPointer_Serial(y), g);
  return 0;
}

// w_i = 1 / (ABSERR_i + RELERR_i * |y_i|): with the max norm of sundials_handles the
// step is accepted when |err_i| <= ABSERR_i + RELERR_i * |y_i| for every i (CSMP's rule).
// Two states at a time where SSE2 is there (x86-64 always), with the same operations in
// the same order as one at a time: the solvers ask for the weights at every step.
int EwtCallback(N_Vector y, N_Vector ewt, void* user_data) {
  CallbackData& cb = Data(user_data);
  const sunrealtype* yd = N_VGetArrayPointer_Serial(y);
  sunrealtype* wd = N_VGetArrayPointer_Serial(ewt);
  const double* abserr = cb.abserr;
  const double* relerr = cb.relerr;
  const double scale = cb.tolerance_scale;
  auto bound_of = [&](size_t k) { return scale * (abserr[k] + relerr[k] * std::fabs(yd[k])); };
  auto usable = [](double bound) { return bound > 0 && std::isfinite(bound); };
  bool ok = true;
  size_t i = 0;
#if defined(__SSE2__)
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
  const __m128d vscale = _mm_set1_pd(scale), zero = _mm_setzero_pd();
  const __m128d one = _mm_set1_pd(1.0), huge = _mm_set1_pd(DBL_MAX);
  __m128d good = _mm_castsi128_pd(_mm_set1_epi64x(-1));
  for (; i + 2 <= cb.n; i += 2) {
    const __m128d magnitude = _mm_and_pd(_mm_loadu_pd(yd + i), abs_mask);
    const __m128d bound = _mm_mul_pd(
        vscale,
        _mm_add_pd(_mm_loadu_pd(abserr + i), _mm_mul_pd(_mm_loadu_pd(relerr + i), magnitude)));
    // 0 < bound <= DBL_MAX: false for zero, negative, infinite and NaN bounds.
    good = _mm_and_pd(good, _mm_and_pd(_mm_cmpgt_pd(bound, zero), _mm_cmple_pd(bound, huge)));
    _mm_storeu_pd(wd + i, _mm_div_pd(one, bound));
  }
  ok = _mm_movemask_pd(good) == 3;
#endif
  for (; i < cb.n; ++i) {
    const double bound = bound_of(i);
    ok = ok && usable(bound);
    wd[i] = 1.0 / bound;
  }
  if (ok) return 0;
  i = 0;  // the first state without a bound, for the message
  while (i < cb.n && usable(bound_of(i))) ++i;
  cb.bound_state = static_cast<int>(i);
  cb.fail_value = i < cb.n ? yd[i] : 0.0;
  Fail(cb, std::nan(""), "the error bound ABSERR + RELERR*|Y| of a state is zero or not finite");
  return -1;  // the weights are the accepted state's: nothing to retry
}

// METHOD STIFF's exact Jacobian into CVODE's matrix: dense column by column, or the
// compressed sparse columns of the KLU solver's matrix (the same structure every time).
int JacCallback(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data,
                N_Vector tmp1, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  CallbackData& cb = Data(user_data);
  if (cb.gave_up) return -1;
  JacobianBuilder& jb = *cb.jacobian;
  const double* yd = N_VGetArrayPointer_Serial(y);
  if (!AllFinite(yd, cb.n)) return Fail(cb, t, "a state variable is NaN or infinite");
  sunrealtype h = 0;
  if (CVodeGetErrWeights(cb.cvode_mem, tmp1) < 0 || CVodeGetCurrentStep(cb.cvode_mem, &h) < 0)
    return -1;
  const double* ewt = N_VGetArrayPointer_Serial(tmp1);
  if (!jb.Evaluate(*cb.system, t, yd, N_VGetArrayPointer_Serial(fy), ewt, h, cb.jac_rhs_evals))
    return Fail(cb, t, "the model's derivatives could not be evaluated");
  if (cb.jacobian_check && cb.n <= kJacobianCheckMaxStates &&
      !jb.Check(*cb.system, t, yd, ewt, cb.check))
    return Fail(cb, t, "the model's derivatives could not be evaluated");
  const std::vector<int64_t>& start = jb.column_start();
  const std::vector<int64_t>& rows = jb.row_index();
  const std::vector<double>& v = jb.values();
  if (SUNMatGetID(jac) == SUNMATRIX_SPARSE) {
    sunindextype* ptr = SUNSparseMatrix_IndexPointers(jac);
    sunindextype* idx = SUNSparseMatrix_IndexValues(jac);
    sunrealtype* data = SUNSparseMatrix_Data(jac);
    for (size_t j = 0; j <= cb.n; ++j) ptr[j] = static_cast<sunindextype>(start[j]);
    for (size_t p = 0; p < rows.size(); ++p) {
      idx[p] = static_cast<sunindextype>(rows[p]);
      data[p] = v[p];
    }
    return 0;
  }
  SUNMatZero(jac);
  for (size_t j = 0; j < cb.n; ++j) {
    sunrealtype* col = SUNDenseMatrix_Column(jac, static_cast<sunindextype>(j));
    for (int64_t p = start[j]; p < start[j + 1]; ++p)
      col[rows[static_cast<size_t>(p)]] = v[static_cast<size_t>(p)];
  }
  return 0;
}

void ErrorCallback(int code, const char* /*module*/, const char* /*function*/, char* msg,
                   void* data) {
  if (code < 0) static_cast<CallbackData*>(data)->solver_message = msg;
}

}  // namespace csmp::solve
