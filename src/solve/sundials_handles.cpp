// Takes: SUNDIALS 6.x object pointers. Gives: their destruction (RAII deleters),
// a context factory and the serial state vector with CSMP's per-state max norm.
#include "solve/sundials_handles.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace csmp::solve::sundials {

void ContextDeleter::operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
void VectorDeleter::operator()(N_Vector v) const { N_VDestroy(v); }
void MatrixDeleter::operator()(SUNMatrix m) const { SUNMatDestroy(m); }
void LinearSolverDeleter::operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
void NonlinearSolverDeleter::operator()(SUNNonlinearSolver nls) const { SUNNonlinSolFree(nls); }
void CvodeDeleter::operator()(void* mem) const { CVodeFree(&mem); }
void ErkDeleter::operator()(void* mem) const { ERKStepFree(&mem); }

Context MakeContext() {
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) return Context();
  return Context(ctx);
}

namespace {

// max_i |x_i w_i|, NaN when any product is NaN (the step is then rejected; a plain max
// would drop it). A max is the same in any order, so the entries go two at a time where
// SSE2 is there (x86-64 always): CVODE takes this norm several times a step, and on a
// model of many states it was the largest cost after the vector sums. The NaN test is
// a sum of the |x_i w_i|, which is NaN exactly when one of them is (they are >= 0).
sunrealtype WeightedMaxNorm(N_Vector x, N_Vector w) {
  const sunindextype n = N_VGetLength_Serial(x);
  const sunrealtype* xd = N_VGetArrayPointer_Serial(x);
  const sunrealtype* wd = N_VGetArrayPointer_Serial(w);
  sunindextype i = 0;
  double norm = 0, sum = 0;
#if defined(__SSE2__)
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
  __m128d vmax = _mm_setzero_pd(), vsum = _mm_setzero_pd();
  for (; i + 2 <= n; i += 2) {
    const __m128d a = _mm_and_pd(_mm_mul_pd(_mm_loadu_pd(xd + i), _mm_loadu_pd(wd + i)), abs_mask);
    vmax = _mm_max_pd(vmax, a);
    vsum = _mm_add_pd(vsum, a);
  }
  double lanes[2];
  _mm_storeu_pd(lanes, vmax);
  norm = lanes[0] > lanes[1] ? lanes[0] : lanes[1];
  _mm_storeu_pd(lanes, vsum);
  sum = lanes[0] + lanes[1];
#endif
  for (; i < n; ++i) {
    const double a = std::fabs(xd[i] * wd[i]);
    norm = a > norm ? a : norm;
    sum += a;
  }
  return std::isnan(sum) ? sum : norm;
}

}  // namespace

void UseWeightedMaxNorm(N_Vector v) { v->ops->nvwrmsnorm = WeightedMaxNorm; }

namespace {

// The serial vector's fused operations (off by default): a linear combination of k
// vectors is then one pass over the data instead of a scaling and k - 1 calls of
// N_VLinearSum, each with its own pass and call overhead. Each element gets the same
// operations in the same order either way (c0*x0, then + ci*xi for i = 1, 2, ...), so
// the results are the same to the bit. Clones inherit the setting and the norm.
Vector Prepared(N_Vector raw) {
  Vector v(raw);
  if (v) {
    N_VEnableFusedOps_Serial(v.get(), SUNTRUE);
    UseWeightedMaxNorm(v.get());
  }
  return v;
}

}  // namespace

Vector MakeStateVector(size_t n, SUNContext ctx) {
  return Prepared(N_VNew_Serial(static_cast<sunindextype>(n), ctx));
}

Vector MakeStateVectorOver(double* data, size_t n, SUNContext ctx) {
  return Prepared(N_VMake_Serial(static_cast<sunindextype>(n), data, ctx));
}

}  // namespace csmp::solve::sundials
