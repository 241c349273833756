// Takes: SUNDIALS 6.x object pointers. Gives: their destruction (RAII deleters),
// a context factory and the serial state vector with CSMP's per-state max norm.
#include "solve/sundials_handles.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <utility>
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

// z = c_0 x_0 + c_1 x_1 + ... element by element: each element's sum formed in a register
// and stored once, two elements at a time where SSE2 is there, where SUNDIALS' serial
// version makes one pass over z per vector (a load and a store of z each time, and a
// loop's set-up per vector). Each element gets SUNDIALS' operations in SUNDIALS' order
// (`acc` starts as z_j, c_0 z_j or c_0 x_0j as its three cases do, then + c_i x_ij for
// i = 1, 2, ...), so the result is the same to the bit. ERKStep's Dormand-Prince stages
// and solution take 3 to 8 vectors; K known at compile time unrolls the inner sum.
enum class Start { kZ, kScaledZ, kScaledX0 };

template <Start S, size_t... I>
void Combine(sunindextype n, const sunrealtype* c_in, const sunrealtype* const* x_in,
             sunrealtype* z, std::index_sequence<I...>) {
  // I = 1 .. K-1. Coefficients and pointers in locals, so that the stores to z do not
  // make the compiler read them again at every element.
  const sunrealtype c0 = c_in[0];
  const sunrealtype* const x0 = x_in[0];
  const sunrealtype c[] = {c_in[I]...};
  const sunrealtype* const x[] = {x_in[I]...};
  sunindextype j = 0;
#if defined(__SSE2__)
  const __m128d c0v = _mm_set1_pd(c0);
  const __m128d cv[] = {_mm_set1_pd(c_in[I])...};
  for (; j + 2 <= n; j += 2) {
    __m128d acc = S == Start::kZ         ? _mm_loadu_pd(z + j)
                  : S == Start::kScaledZ ? _mm_mul_pd(c0v, _mm_loadu_pd(z + j))
                                         : _mm_mul_pd(c0v, _mm_loadu_pd(x0 + j));
    ((acc = _mm_add_pd(acc, _mm_mul_pd(cv[I - 1], _mm_loadu_pd(x[I - 1] + j)))), ...);
    _mm_storeu_pd(z + j, acc);
  }
#endif
  for (; j < n; ++j) {
    sunrealtype acc = S == Start::kZ ? z[j] : c0 * (S == Start::kScaledZ ? z[j] : x0[j]);
    ((acc += c[I - 1] * x[I - 1][j]), ...);
    z[j] = acc;
  }
}

template <size_t K>
void Combine(Start start, sunindextype n, const sunrealtype* c, const sunrealtype* const* x,
             sunrealtype* z) {
  using Rest = decltype(std::make_index_sequence<K - 1>{});
  auto from_one = []<size_t... I>(std::index_sequence<I...>) {
    return std::index_sequence<(I + 1)...>{};
  };
  using Seq = decltype(from_one(Rest{}));
  if (start == Start::kZ) return Combine<Start::kZ>(n, c, x, z, Seq{});
  if (start == Start::kScaledZ) return Combine<Start::kScaledZ>(n, c, x, z, Seq{});
  Combine<Start::kScaledX0>(n, c, x, z, Seq{});
}

int LinearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  constexpr int kMax = 8;
  if (nvec < 3 || nvec > kMax) return N_VLinearCombination_Serial(nvec, c, X, z);
  sunrealtype* zd = NV_DATA_S(z);
  const sunrealtype* x[kMax];
  for (int i = 0; i < nvec; ++i) {
    x[i] = NV_DATA_S(X[i]);
    // SUNDIALS' passes read z as updated by the earlier vectors: keep its order exactly.
    if (i > 0 && x[i] == zd) return N_VLinearCombination_Serial(nvec, c, X, z);
  }
  const Start start = X[0] != z ? Start::kScaledX0 : c[0] == 1.0 ? Start::kZ : Start::kScaledZ;
  const sunindextype n = NV_LENGTH_S(z);
  switch (nvec) {
    case 3:
      Combine<3>(start, n, c, x, zd);
      break;
    case 4:
      Combine<4>(start, n, c, x, zd);
      break;
    case 5:
      Combine<5>(start, n, c, x, zd);
      break;
    case 6:
      Combine<6>(start, n, c, x, zd);
      break;
    case 7:
      Combine<7>(start, n, c, x, zd);
      break;
    default:
      Combine<8>(start, n, c, x, zd);
      break;
  }
  return 0;
}

// The serial vector's fused operations (off by default): a linear combination of k
// vectors is then one pass over the data instead of a scaling and k - 1 calls of
// N_VLinearSum, each with its own pass and call overhead. Each element gets the same
// operations in the same order either way (c0*x0, then + ci*xi for i = 1, 2, ...), so
// the results are the same to the bit. Clones inherit the setting and the norm.
Vector Prepared(N_Vector raw) {
  Vector v(raw);
  if (v) {
    N_VEnableFusedOps_Serial(v.get(), SUNTRUE);
    v->ops->nvlinearcombination = LinearCombination;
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
