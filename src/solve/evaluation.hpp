// Internal to src/solve: one guarded derivative evaluation, shared by the SUNDIALS
// right-hand side callback and the fixed-step methods, so that both report a failing
// model in the same words.
#pragma once

#include <cmath>
#include <cstddef>

#include "base/finite.hpp"
#include "solve/solver.hpp"

namespace csmp::solve {

/// The index of the first NaN or infinite entry of v, or -1 when all are finite.
inline int FirstNonFinite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return static_cast<int>(i);
  }
  return -1;
}

/// dy/dt at (t, y) into ydot. Returns nullptr on success, else why it failed.
inline const char* EvaluateDerivatives(OdeSystem& system, double t, const double* y, double* ydot,
                                       size_t n) {
  if (!AllFinite(y, n)) return "a state variable is NaN or infinite";
  if (!system.Derivatives(t, y, ydot)) return "the model's derivatives could not be evaluated";
  if (!system.TestsItsRates() && !AllFinite(ydot, n)) return "a derivative is NaN or infinite";
  return nullptr;
}

}  // namespace csmp::solve
