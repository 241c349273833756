// Helpers of the output stage's unit tests.
#pragma once

#include <vector>

#include "output/observer.hpp"

namespace csmp::out {

/// Plot samples from the times and one row of values per time.
inline Samples Sampled(const std::vector<double>& times,
                       const std::vector<std::vector<double>>& rows) {
  Samples s;
  s.times = times;
  for (const auto& r : rows) s.values.insert(s.values.end(), r.begin(), r.end());
  return s;
}

}  // namespace csmp::out
