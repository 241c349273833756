// csmp's linear combination of serial vectors (sundials_handles.cpp: element by element,
// two at a time) against SUNDIALS' own N_VLinearCombination_Serial, bit for bit: every
// number of vectors, lengths odd and even, and SUNDIALS' three cases (z a separate
// vector; z = X[0] with c_0 = 1; z = X[0] with another c_0) and the case it keeps to
// SUNDIALS' code (z among X[1..]).
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "solve/sundials_handles.hpp"

namespace csmp::solve::sundials {
namespace {

enum class Alias { kNone, kFirstUnit, kFirstScaled, kLater };

// z after N_VLinearCombination on vectors made by MakeStateVector (csmp's operation)
// or by N_VNew_Serial (SUNDIALS' own), from the same data.
std::vector<double> Combine(bool csmp_vectors, const std::vector<std::vector<double>>& data,
                            std::vector<double> c, Alias alias, const std::vector<double>& z0) {
  Context ctx = MakeContext();
  const size_t n = z0.size();
  std::vector<Vector> owned;
  auto make = [&](const std::vector<double>& v) {
    N_Vector raw = nullptr;
    if (csmp_vectors) {
      owned.push_back(MakeStateVector(n, ctx.get()));
      raw = owned.back().get();
    } else {
      owned.emplace_back(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
      raw = owned.back().get();
    }
    std::memcpy(N_VGetArrayPointer(raw), v.data(), n * sizeof(double));
    return raw;
  };
  std::vector<N_Vector> x;
  for (const auto& d : data) x.push_back(make(d));
  N_Vector z = make(z0);
  if (alias == Alias::kFirstUnit || alias == Alias::kFirstScaled) x[0] = z;
  if (alias == Alias::kFirstUnit) c[0] = 1.0;
  if (alias == Alias::kLater) x[x.size() / 2] = z;  // x.size() >= 2
  const int nvec = static_cast<int>(x.size());
  // csmp's through the vector's operation table, as the solvers call it; SUNDIALS' own
  // directly (without its fused operations the generic call would take another path).
  if (csmp_vectors) {
    EXPECT_EQ(N_VLinearCombination(nvec, c.data(), x.data(), z), 0);
  } else {
    EXPECT_EQ(N_VLinearCombination_Serial(nvec, c.data(), x.data(), z), 0);
  }
  const double* zd = N_VGetArrayPointer(z);
  return std::vector<double>(zd, zd + n);
}

TEST(LinearCombination, IsSundialsOwnToTheBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  int compared = 0;
  for (size_t n : {1u, 2u, 3u, 5u, 6u, 7u, 200u, 201u}) {
    for (int nvec = 1; nvec <= 10; ++nvec) {
      for (Alias alias : {Alias::kNone, Alias::kFirstUnit, Alias::kFirstScaled, Alias::kLater}) {
        if (alias == Alias::kLater && nvec < 2) continue;
        std::vector<std::vector<double>> data(static_cast<size_t>(nvec), std::vector<double>(n));
        std::vector<double> c(static_cast<size_t>(nvec)), z0(n);
        for (auto& v : data)
          for (double& e : v) e = u(rng) * std::pow(10.0, static_cast<int>(rng() % 12) - 6);
        for (double& e : z0) e = u(rng);
        for (double& e : c) e = u(rng) / 3.0;
        const auto want = Combine(false, data, c, alias, z0);
        const auto got = Combine(true, data, c, alias, z0);
        ASSERT_EQ(want.size(), got.size());
        for (size_t i = 0; i < n; ++i) {
          // Bit patterns, so that the test also holds for signed zeros and NaNs.
          EXPECT_EQ(std::memcmp(&want[i], &got[i], sizeof(double)), 0)
              << "n " << n << " nvec " << nvec << " case " << static_cast<int>(alias) << " element "
              << i << ": " << want[i] << " against " << got[i];
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 8 * (10 * 4 - 1));
}

TEST(LinearCombination, ByHand) {
  Context ctx = MakeContext();
  std::vector<Vector> v;
  for (int i = 0; i < 4; ++i) v.push_back(MakeStateVector(3, ctx.get()));
  const double data[4][3] = {{1, 2, 3}, {10, 20, 30}, {100, 200, 300}, {0.5, 0.25, 0.125}};
  for (int i = 0; i < 4; ++i)
    std::memcpy(N_VGetArrayPointer(v[static_cast<size_t>(i)].get()), data[i], sizeof data[i]);
  N_Vector x[] = {v[0].get(), v[1].get(), v[2].get()};
  double c[] = {2, -1, 0.5};
  N_VLinearCombination(3, c, x, v[3].get());  // z = 2 x0 - x1 + x2/2
  const double* z = N_VGetArrayPointer(v[3].get());
  EXPECT_EQ(z[0], 2 - 10 + 50);
  EXPECT_EQ(z[1], 4 - 20 + 100);
  EXPECT_EQ(z[2], 6 - 30 + 150);
  x[0] = v[3].get();  // z = 1 z + ... : z += -x1 + x2/2
  double c1[] = {1, -1, 0.5};
  N_VLinearCombination(3, c1, x, v[3].get());
  EXPECT_EQ(z[0], 42 - 10 + 50);
}

}  // namespace
}  // namespace csmp::solve::sundials
