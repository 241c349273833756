// Takes: SUNDIALS 6.x object pointers. Gives: their destruction (RAII deleters),
// a context factory and the serial state vector with CSMP's per-state max norm.
#include "solve/sundials_handles.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <cmath>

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

sunrealtype WeightedMaxNorm(N_Vector x, N_Vector w) {
  const sunindextype n = N_VGetLength_Serial(x);
  const sunrealtype* xd = N_VGetArrayPointer_Serial(x);
  const sunrealtype* wd = N_VGetArrayPointer_Serial(w);
  sunrealtype norm = 0;
  for (sunindextype i = 0; i < n; ++i) {
    const sunrealtype a = std::fabs(xd[i] * wd[i]);
    if (!(a <= norm)) norm = a;  // written so that a NaN propagates (fmax would drop it)
  }
  return norm;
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
