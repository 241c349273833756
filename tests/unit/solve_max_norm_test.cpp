// The weighted max norm that holds every state to its own bound (docs/methods.md §3),
// against a plain loop, and its NaN rule: one NaN product anywhere makes the norm NaN,
// so that the step is rejected (a running max would drop a NaN met before the end).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "solve/sundials_handles.hpp"

namespace csmp::solve::sundials {
namespace {

double Norm(std::vector<double> x, std::vector<double> w) {
  Context ctx = MakeContext();
  Vector vx = MakeStateVectorOver(x.data(), x.size(), ctx.get());
  Vector vw = MakeStateVectorOver(w.data(), w.size(), ctx.get());
  return N_VWrmsNorm(vx.get(), vw.get());  // the operation the solvers call
}

TEST(MaxNorm, IsTheLargestWeightedMagnitude) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3, 3);
  for (size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 1000u, 1001u}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> x(n), w(n);
      double want = 0;
      for (size_t i = 0; i < n; ++i) {
        x[i] = u(rng) * std::pow(10.0, static_cast<int>(rng() % 20) - 10);
        w[i] = std::fabs(u(rng));
        want = std::max(want, std::fabs(x[i] * w[i]));
      }
      EXPECT_EQ(Norm(x, w), want) << "n = " << n;
    }
  }
}

TEST(MaxNorm, ANanAnywhereGivesNan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t n : {1u, 2u, 3u, 6u, 11u}) {
    for (size_t at = 0; at < n; ++at) {
      std::vector<double> x(n, 0.5), w(n, 2.0);
      x[at] = nan;
      EXPECT_TRUE(std::isnan(Norm(x, w))) << "n = " << n << ", NaN at " << at;
      x[at] = 0.5;
      w[at] = nan;
      EXPECT_TRUE(std::isnan(Norm(x, w))) << "n = " << n << ", NaN weight at " << at;
    }
  }
}

TEST(MaxNorm, InfinityAndHugeValuesAreNotNan) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Norm({1.0, -inf, 2.0}, {1.0, 1.0, 1.0}), inf);
  EXPECT_EQ(Norm({1e308, 1e308, 1e308}, {1.0, 1.0, 1.0}), 1e308);  // the sum overflows
  EXPECT_EQ(Norm({-0.0, 0.0}, {1.0, 1.0}), 0.0);
}

}  // namespace
}  // namespace csmp::solve::sundials
