// A test of many values for NaN or infinity: the solver's callbacks run it on every
// state and derivative vector they are given.
#pragma once

#include <cmath>
#include <cstddef>

namespace csmp {

/// True when every entry of v is finite: x * 0 is 0 for a finite x and NaN otherwise, and
/// one NaN makes the sum NaN. Four sums, no branch per entry: on a model of many states
/// this runs twice an evaluation, and the test of each entry in turn cost a fifth of one.
inline bool AllFinite(const double* v, size_t n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += v[i] * 0.0;
    s1 += v[i + 1] * 0.0;
    s2 += v[i + 2] * 0.0;
    s3 += v[i + 3] * 0.0;
  }
  for (; i < n; ++i) s0 += v[i] * 0.0;
  return !std::isnan(s0 + s1 + s2 + s3);
}

}  // namespace csmp
