// End to end: STORAGE/TABLE arrays, the array integrator, implicit loops and a
// loop closed through a DELAY, run by the real binary. Every expected value is an
// analytic solution, a matrix exponential computed here with Eigen, or a hand
// recurrence written out below.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

Csv RunCsv(const std::string& deck) {
  Outcome o = RunCsmp("run --format csv " + deck);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  return ParseCsv(o.out);
}

std::string Element(const std::string& name, int i) { return name + "(" + std::to_string(i) + ")"; }

TEST(Arrays, FiveUncoupledDecaysThroughOneArrayIntegrator) {
  Csv csv = RunCsv("tests/golden/array_decay.csmp");
  ASSERT_EQ(csv.rows.size(), 9u);  // TIME 0, 0.25, ..., 2
  const double k[] = {0.1, 0.5, 1.0, 2.0, 4.0};
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    double t = csv.Value(r, "TIME");
    double total = 0;
    double total_tol = 0;
    for (int i = 1; i <= 5; ++i) {
      double y = i * std::exp(-k[i - 1] * t);  // IC(I) = I
      total += y;
      // RK4 with h = DELT = 0.005 on y' = -k*y: each step is exp(-kh) up to -(kh)**5/120,
      // so the relative error at TIME t is t*k*(kh)**4/120 to leading order (10% margin).
      double kh = k[i - 1] * 0.005;
      double tol = 1.1 * t * k[i - 1] * kh * kh * kh * kh / 120 * y + 1e-14;
      total_tol += tol;
      EXPECT_NEAR(csv.Value(r, Element("Y", i)), y, tol) << "TIME " << t << " Y(" << i << ")";
    }
    EXPECT_NEAR(csv.Value(r, "TOTAL"), total, total_tol + 1e-14) << "TIME " << t;
  }
}

TEST(Arrays, HeatEquationChainMatchesTheMatrixExponential) {
  Csv csv = RunCsv("tests/golden/heat_chain.csmp");
  ASSERT_EQ(csv.rows.size(), 11u);
  const double h = 0.1666666666666667, c = 1.0 / (h * h);
  Eigen::Matrix<double, 5, 5> a = Eigen::Matrix<double, 5, 5>::Zero();
  for (int i = 0; i < 5; ++i) {
    a(i, i) = -2 * c;
    if (i > 0) a(i, i - 1) = c;
    if (i < 4) a(i, i + 1) = c;
  }
  // A is symmetric: EXP(A*t) = V * diag(EXP(lambda*t)) * V'.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> eig(a);
  Eigen::Matrix<double, 5, 1> u0;
  u0 << 1, 2, 3, 2, 1;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    double t = csv.Value(r, "TIME");
    Eigen::Matrix<double, 5, 1> growth = (eig.eigenvalues() * t).array().exp().matrix();
    Eigen::Matrix<double, 5, 1> u =
        eig.eigenvectors() * growth.asDiagonal() * eig.eigenvectors().transpose() * u0;
    for (int i = 1; i <= 5; ++i) {
      // RK4, DELT 5E-4, fastest mode lambda*h = -0.067: error far below 1e-7.
      EXPECT_NEAR(csv.Value(r, Element("U", i)), u(i - 1), 1e-7) << "TIME " << t << " U(" << i;
    }
  }
}

TEST(Arrays, ImplicitLoopsFindTheirRoots) {
  Csv csv = RunCsv("tests/golden/implicit_loops.csmp");
  ASSERT_EQ(csv.rows.size(), 9u);
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    double t = csv.Value(r, "TIME");
    EXPECT_NEAR(csv.Value(r, "X"), 0.7390851332151607, 1e-10) << "TIME " << t;
    double y = (std::sqrt(4 * t + 5) - 1) / 2;
    EXPECT_NEAR(csv.Value(r, "Y"), y, 1e-9 * y) << "TIME " << t;
    // Z = integral of Y: ((4t + 5)**1.5 - 5**1.5)/12 - t/2.
    double z = (std::pow(4 * t + 5, 1.5) - std::pow(5.0, 1.5)) / 12 - t / 2;
    EXPECT_NEAR(csv.Value(r, "Z"), z, 1e-6) << "TIME " << t;
  }
}

TEST(Arrays, ANonConvergentImplicitLoopStopsTheRunNamingItsStatements) {
  Outcome o = RunCsmp("run tests/golden/implicit_fails.csmp");
  EXPECT_EQ(o.exit_code, 1);
  // F = X*X + 1 > X for every X: the loop has no root. After 100 iterations the
  // run stops at TIME 0 (the first evaluation) with the loop's statements named.
  EXPECT_EQ(o.err,
            "tests/golden/implicit_fails.csmp:9:1: error: run 1: simulation failed at TIME = 0: "
            "the implicit loop of 'X' (IMPL at line 4: X, G, F) did not converge to the error "
            "bound 1e-06 in 100 iterations\n"
            "    9 | END\n"
            "      | ^\n"
            "tests/golden/implicit_fails.csmp:4:4: note: in implicit loop of 'X'\n"
            "    4 |    X = IMPL(1.0, 1.0E-6, F)\n"
            "      |    ^\n");
}

TEST(Arrays, AVariableSubscriptOutOfBoundsStopsTheRun) {
  Outcome o = RunCsmp("run --format csv tests/golden/subscript_runtime.csmp");
  EXPECT_EQ(o.exit_code, 1);
  // I = 1 + IFIX(TIME) reaches 4 at TIME 3; A has 3 elements.
  EXPECT_NE(o.err.find("run 1: simulation failed at TIME = 3: subscript 4 of 'A' is outside "
                       "its bounds, 1 to 3"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("subscript_runtime.csmp:8:4: note: in 'X'"), std::string::npos)
      << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_GE(csv.rows.size(), 3u);
  EXPECT_EQ(csv.Value(0, "X"), 10.0);  // A(1)
  EXPECT_EQ(csv.Value(1, "X"), 20.0);  // A(2) at TIME 1
  EXPECT_EQ(csv.Value(2, "X"), 30.0);  // A(3) at TIME 2
}

TEST(Arrays, ProceduralStoresFillArraysByHand) {
  Csv csv = RunCsv("tests/golden/array_stores.csmp");
  ASSERT_EQ(csv.rows.size(), 5u);  // TIME 0, 0.5, ..., 2
  // ICC(I) = I*Z with Z = 2, then ICC(5) = 10 + 1.
  const double icc[] = {2.0, 4.0, 6.0, 8.0, 11.0};
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    double t = csv.Value(r, "TIME");
    double decay = std::exp(-0.5 * t);
    for (int i = 1; i <= 5; ++i) {
      EXPECT_EQ(csv.Value(r, Element("ICC", i)), icc[i - 1]) << "TIME " << t;
      // RK4 with h = 0.01 on y' = -0.5y: relative error below t*0.5*(0.005)**4/120.
      EXPECT_NEAR(csv.Value(r, Element("C", i)), icc[i - 1] * decay, 1e-10) << "TIME " << t;
    }
    EXPECT_NEAR(csv.Value(r, "SUM"), 31.0 * decay, 1e-9) << "TIME " << t;  // 2+4+6+8+11
    // N(J) = INT(2J + 0.7) = 2, 4, 6; NS = 12 (not 14.1: N is FIXED); M2 = N(2).
    EXPECT_EQ(csv.Value(r, "NS"), 12.0) << "TIME " << t;
    EXPECT_EQ(csv.Value(r, "M2"), 4.0) << "TIME " << t;
  }
}

TEST(Arrays, ImplicitLoopInInitialFindsTheClosedFormRoot) {
  Csv csv = RunCsv("tests/golden/implicit_initial.csmp");
  ASSERT_EQ(csv.rows.size(), 6u);  // two runs of TIME 0, 0.5, 1
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    double p = r < 3 ? 2.0 : 6.0;
    double root = (1 + std::sqrt(1 + 4 * p)) / 2;  // Y = SQRT(P + Y): Y*Y - Y - P = 0
    // Converged when |F - Y| <= 1E-9*Y; |dF/dY - 1| >= 0.75 at the root, so
    // |Y - root| <= 1E-9*Y/0.75.
    EXPECT_NEAR(csv.Value(r, "Y0"), root, 1.4e-9 * root) << r;
    EXPECT_NEAR(csv.Value(r, "X"), root + csv.Value(r, "TIME"), 1.4e-9 * root) << r;
  }
}

TEST(Arrays, RelerrOnAnArrayElementTightensItsAccuracy) {
  Csv csv = RunCsv("tests/golden/array_relerr.csmp");
  ASSERT_EQ(csv.rows.size(), 6u);  // two runs of TIME 0, 1, 2
  double loose = 0, tight = 0;
  for (size_t r = 0; r < 3; ++r) {
    double exact = std::exp(-csv.Value(r, "TIME"));
    loose = std::max(loose, std::fabs(csv.Value(r, "Y(2)") - exact));
    tight = std::max(tight, std::fabs(csv.Value(r + 3, "Y(2)") - exact));
  }
  // The default bounds (ABSERR 1E-3, RELERR 1E-4) allow an error of the order of
  // 1E-5 here; 1E-9 on Y(2) must bring it below 1E-7, a hundredfold at least.
  EXPECT_GT(loose, 0.0);
  EXPECT_LT(tight, 1e-7);
  EXPECT_LT(tight * 100, loose) << "loose " << loose << " tight " << tight;
}

TEST(Arrays, ALoopThroughADelayIsNoAlgebraicLoop) {
  Csv csv = RunCsv("tests/golden/delay_loop.csmp");
  ASSERT_EQ(csv.rows.size(), 8u);  // TIME 0, 0.5, ..., 3.5
  // Step m of RECT is at TIME m*h, h = 0.1: X = 2 - 2**-k with k = m/10 (whole
  // periods of the delay behind), D = X(TIME - 1) = 2*(X - 1), and
  // Y(m) = h * (X(0) + ... + X(m - 1)).
  const double h = 0.1;
  double y = 0;
  for (int m = 0; m <= 35; ++m) {
    double x = 2 - std::pow(2.0, -(m / 10));
    if (m % 5 == 0) {
      size_t r = static_cast<size_t>(m / 5);
      EXPECT_NEAR(csv.Value(r, "X"), x, 1e-12) << "step " << m;
      EXPECT_NEAR(csv.Value(r, "D"), 2 * (x - 1), 1e-12) << "step " << m;
      EXPECT_NEAR(csv.Value(r, "Y"), y, 1e-12) << "step " << m;
    }
    y += h * x;
  }
}

}  // namespace
}  // namespace csmp::testing
