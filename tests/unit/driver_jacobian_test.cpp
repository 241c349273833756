// METHOD STIFF's exact Jacobian from the compiled program (eval::AnalyseRates,
// eval::ExecuteTangent through ModelSystem): against Jacobians derived by hand, against
// central difference quotients, and the sparsity pattern of a chain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "driver/model_system.hpp"
#include "driver_test_support.hpp"
#include "eval/program.hpp"
#include "solve/jacobian.hpp"

namespace csmp::driver {
namespace {

using Matrix = std::vector<std::vector<double>>;  // [row][column]

class JacobianTest : public ::testing::Test, protected CompiledDeck {
 protected:
  void Load(std::string_view text) {
    CompiledDeck::Load(text);
    if (HasFatalFailure()) return;
    system_.emplace(prog, slots.data(), &rt);
  }

  /// The index of state NAME among the program's states.
  size_t State(const std::string& name) const {
    const sema::SymbolId id = model->Find(name);
    for (size_t j = 0; j < prog.state_slots.size(); ++j)
      if (prog.state_slots[j] == id) return j;
    ADD_FAILURE() << name << " is not a state";
    return 0;
  }
  size_t n() const { return prog.state_slots.size(); }

  /// The exact Jacobian at (t, y), one seed direction per column.
  Matrix Exact(double t, const std::vector<double>& y) {
    const size_t m = n();
    std::vector<double> seeds(m * m, 0.0), out(m * m, 0.0);
    for (size_t j = 0; j < m; ++j) seeds[j * m + j] = 1.0;
    EXPECT_TRUE(system_->Tangents(t, y.data(), m, seeds.data(), out.data()));
    Matrix jac(m, std::vector<double>(m));
    for (size_t i = 0; i < m; ++i)
      for (size_t j = 0; j < m; ++j) jac[i][j] = out[i * m + j];
    return jac;
  }

  /// Central difference quotients with increment h (relative to max(|y_j|, 1)).
  Matrix Central(double t, const std::vector<double>& y, double h = 1e-6) {
    const size_t m = n();
    Matrix jac(m, std::vector<double>(m));
    std::vector<double> up(m), down(m);
    for (size_t j = 0; j < m; ++j) {
      std::vector<double> yp = y, ym = y;
      const double inc = h * std::fmax(std::fabs(y[j]), 1.0);
      yp[j] += inc;
      ym[j] -= inc;
      EXPECT_TRUE(system_->Derivatives(t, yp.data(), up.data()));
      EXPECT_TRUE(system_->Derivatives(t, ym.data(), down.data()));
      for (size_t i = 0; i < m; ++i) jac[i][j] = (up[i] - down[i]) / (yp[j] - ym[j]);
    }
    return jac;
  }

  void ExpectNear(const Matrix& got, const Matrix& want, double rtol) {
    for (size_t i = 0; i < want.size(); ++i)
      for (size_t j = 0; j < want.size(); ++j)
        EXPECT_NEAR(got[i][j], want[i][j], rtol * std::fmax(1.0, std::fabs(want[i][j])))
            << "row " << i << " column " << j;
  }

  std::optional<ModelSystem> system_;
};

constexpr std::string_view kVanDerPol = R"(PARAM MU=1000.0
INCON X10=2.0, X20=0.0
   X2DOT = MU*(1.0 - X1*X1)*X2 - X1
   X1    = INTGRL(X10, X2)
   X2    = INTGRL(X20, X2DOT)
TIMER FINTIM=1.0, PRDEL=0.5
METHOD STIFF
END
STOP
)";

// x' = y, y' = mu (1 - x^2) y - x: J = [[0, 1], [-2 mu x y - 1, mu (1 - x^2)]].
TEST_F(JacobianTest, VanDerPolMatchesTheHandDerivedJacobian) {
  Load(kVanDerPol);
  const size_t x = State("X1"), v = State("X2");
  const double mu = 1000.0;
  for (auto [px, py] :
       std::vector<std::pair<double, double>>{{2.0, 0.0}, {1.5, -0.7}, {-0.3, 12.0}, {0.0, 1e-3}}) {
    std::vector<double> y(2);
    y[x] = px;
    y[v] = py;
    const Matrix j = Exact(0.0, y);
    EXPECT_EQ(j[x][x], 0.0);
    EXPECT_EQ(j[x][v], 1.0);
    EXPECT_DOUBLE_EQ(j[v][x], -2 * mu * px * py - 1);
    EXPECT_DOUBLE_EQ(j[v][v], mu * (1 - px * px));
  }
  std::string why;
  const solve::JacobianPattern* p = system_->Pattern(why);
  ASSERT_NE(p, nullptr) << why;
  EXPECT_EQ(p->rows[x], (std::vector<int32_t>{int32_t(v)}));  // x reaches only y'
  EXPECT_EQ(p->rows[v], (std::vector<int32_t>{int32_t(x), int32_t(v)}));
  EXPECT_EQ(p->dq, (std::vector<uint8_t>{0, 0}));
}

// The chain: X(I)' = V(I), V(I)' = K(X(I-1) - X(I)) + K(X(I+1) - X(I)) - C V(I): the
// pattern is banded (each V' reads three X and its own V), and three colours do.
TEST_F(JacobianTest, ChainPatternIsBanded) {
  const int m = 40;
  std::string deck = "CONSTANT K=1.0E3, C=0.1\n";
  deck += "   A1 = K*(X2 - X1) - K*X1 - C*V1\n";
  for (int i = 2; i < m; ++i)
    deck += "   A" + std::to_string(i) + " = K*(X" + std::to_string(i - 1) + " - X" +
            std::to_string(i) + ") + K*(X" + std::to_string(i + 1) + " - X" + std::to_string(i) +
            ") - C*V" + std::to_string(i) + "\n";
  deck += "   A" + std::to_string(m) + " = K*(X" + std::to_string(m - 1) + " - X" +
          std::to_string(m) + ") - C*V" + std::to_string(m) + "\n";
  for (int i = 1; i <= m; ++i) {
    deck += "   X" + std::to_string(i) + " = INTGRL(0.0, V" + std::to_string(i) + ")\n";
    deck += "   V" + std::to_string(i) + " = INTGRL(0.0, A" + std::to_string(i) + ")\n";
  }
  deck += "TIMER FINTIM=1.0, PRDEL=1.0\nMETHOD STIFF\nEND\nSTOP\n";
  Load(deck);
  std::string why;
  const solve::JacobianPattern* p = system_->Pattern(why);
  ASSERT_NE(p, nullptr) << why;
  auto name = [](char c, int i) { return std::string(1, c) + std::to_string(i); };
  for (int i = 1; i <= m; ++i) {
    // Column X(i): the rates of V(i-1), V(i), V(i+1); column V(i): X(i)' and V(i)'.
    std::vector<int32_t> want_x, want_v;
    for (int k = std::max(1, i - 1); k <= std::min(m, i + 1); ++k)
      want_x.push_back(static_cast<int32_t>(State(name('V', k))));
    want_v = {static_cast<int32_t>(State(name('X', i))), static_cast<int32_t>(State(name('V', i)))};
    std::sort(want_x.begin(), want_x.end());
    std::sort(want_v.begin(), want_v.end());
    EXPECT_EQ(p->rows[State(name('X', i))], want_x) << "X" << i;
    EXPECT_EQ(p->rows[State(name('V', i))], want_v) << "V" << i;
  }
  solve::JacobianBuilder jb(*p, n());
  EXPECT_LE(jb.colours(), 4);  // a band of half-width 2 (the diagonal added): few colours
  EXPECT_LT(jb.density(), 0.1);
  // Through the colouring the values are the exact ones.
  std::vector<double> y(n());
  for (size_t j = 0; j < n(); ++j) y[j] = std::sin(0.37 * static_cast<double>(j));
  std::vector<double> fy(n()), ewt(n(), 1e6);
  ASSERT_TRUE(system_->Derivatives(0.0, y.data(), fy.data()));
  long evals = 0;
  ASSERT_TRUE(jb.Evaluate(*system_, 0.0, y.data(), fy.data(), ewt.data(), 1e-3, evals));
  EXPECT_EQ(evals, 0);
  const Matrix full = Exact(0.0, y);
  for (size_t j = 0; j < n(); ++j)
    for (int64_t q = jb.column_start()[j]; q < jb.column_start()[j + 1]; ++q) {
      const auto i = static_cast<size_t>(jb.row_index()[static_cast<size_t>(q)]);
      EXPECT_EQ(jb.values()[static_cast<size_t>(q)], full[i][j]) << i << "," << j;
    }
  // V5' = K X4 - 2 K X5 + K X6 - C V5.
  EXPECT_EQ(full[State("V5")][State("X4")], 1e3);
  EXPECT_EQ(full[State("V5")][State("X5")], -2e3);
  EXPECT_EQ(full[State("V5")][State("V5")], -0.1);
  EXPECT_EQ(full[State("V5")][State("X7")], 0.0);
}

// The piecewise blocks: the derivative of the branch taken at the point.
TEST_F(JacobianTest, PiecewiseBlocksTakeTheBranchInForce) {
  Load(R"(FUNCTION TAB=0.0,0.0, 1.0,2.0, 3.0,3.0
   R1 = LIMIT(-1.0, 1.0, X)
   R2 = INSW(X - 1.0, 2.0*X, 3.0*X)
   R3 = FCNSW(X - 1.0, 5.0*X, 6.0*X, 7.0*X)
   R4 = ABS(X - 1.0) + DIM(X, 0.5) + AMOD(3.0*X, 1.0)
   R5 = AFGEN(TAB, X) + DEADSP(-0.5, 0.5, X)
   R6 = AMAX1(X, 1.5*X, 0.2) + SIGN(X, -1.0)
   X  = INTGRL(0.3, R1 + R2 + R3)
   Z  = INTGRL(0.0, R4 + R5 + R6)
TIMER FINTIM=1.0, PRDEL=1.0
METHOD STIFF
END
STOP
)");
  const size_t x = State("X"), z = State("Z");
  auto slope = [&](double px) {
    std::vector<double> y(2, 0.0);
    y[x] = px;
    return Exact(0.0, y);
  };
  // X = 0.5: LIMIT 1, INSW 2 (X-1 < 0), FCNSW 5; ABS -1, DIM 0 (X not above 0.5:
  // 0.5 - MIN(0.5, 0.5)), AMOD 3, AFGEN 2, DEADSP 0, AMAX1 1.5 (0.75 > 0.5, 0.2),
  // SIGN(X, -1) = -|X|: -1.
  Matrix j = slope(0.5);
  EXPECT_DOUBLE_EQ(j[x][x], 1 + 2 + 5);
  EXPECT_DOUBLE_EQ(j[z][x], -1 + 0 + 3 + 2 + 0 + 1.5 - 1);
  // X = 2: LIMIT 0, INSW 3, FCNSW 7; ABS 1, DIM 1, AMOD 3, AFGEN 0.5, DEADSP 1,
  // AMAX1 1.5, SIGN -1.
  j = slope(2.0);
  EXPECT_DOUBLE_EQ(j[x][x], 0 + 3 + 7);
  EXPECT_DOUBLE_EQ(j[z][x], 1 + 1 + 3 + 0.5 + 1 + 1.5 - 1);
  // X = -0.1: AMAX1 picks the constant 0.2, AFGEN is clamped below its range.
  j = slope(-0.1);
  EXPECT_DOUBLE_EQ(j[z][x], -1 + 0 + 3 + 0 + 0 + 0 + 1);
  EXPECT_EQ(j[x][z], 0.0);
  EXPECT_EQ(j[z][z], 0.0);
}

// Smooth functions and a procedural block against central differences.
TEST_F(JacobianTest, SmoothFunctionsAgreeWithCentralDifferences) {
  Load(R"(PARAM P=2.5
   R1 = SQRT(X*X + 1.0)*EXP(-Y) + ALOG(2.0 + SIN(X)) + ATAN(X*Y)
   R3 = ABS(X)**P + COSH(X)*TAN(0.3*Y)
   R2 = Y**3 - COS(X)*TANH(Y) + ATAN2(X, Y + 3.0) + SINH(0.1*Y)
   R4 = ALOG10(X + 5.0) + (X + 3.0)**Y
PROCEDURE Q = BRANCH(X, Y)
   IF (X .GT. 0.0) GO TO 10
   Q = X*Y
   GO TO 20
10 Q = X + Y*Y
20 CONTINUE
ENDPRO
   X = INTGRL(1.2, R1 + Q + R3)
   Y = INTGRL(0.4, R2 - Q + R4)
TIMER FINTIM=1.0, PRDEL=1.0
METHOD STIFF
END
STOP
)");
  for (auto [px, py] :
       std::vector<std::pair<double, double>>{{1.2, 0.4}, {-0.8, 0.9}, {0.3, -1.1}}) {
    std::vector<double> y(2);
    y[State("X")] = px;
    y[State("Y")] = py;
    ExpectNear(Exact(0.0, y), Central(0.0, y), 1e-7);
  }
}

// Memory blocks and implicit loops are not differentiated: their states' columns are
// marked for difference quotients, the others stay exact.
TEST_F(JacobianTest, MemoryBlocksAndImplicitLoopsMarkTheirColumns) {
  Load(R"(   D = DELAY(10, 0.5, A)
   W = IMPL(1.0, 1.0E-14, FW)
   FW = 0.5*(W + B/W)
   A = INTGRL(1.0, -A + D)
   B = INTGRL(2.0, -W)
   C = INTGRL(0.0, -C*C + A)
TIMER FINTIM=1.0, PRDEL=1.0
METHOD STIFF
END
STOP
)");
  std::string why;
  const solve::JacobianPattern* p = system_->Pattern(why);
  ASSERT_NE(p, nullptr) << why;
  EXPECT_EQ(p->dq[State("A")], 1);  // through the DELAY
  EXPECT_EQ(p->dq[State("B")], 1);  // through the implicit loop
  EXPECT_EQ(p->dq[State("C")], 0);
  // The exact column of C: d(C')/dC = -2C, d(A')/dC = d(B')/dC = 0.
  std::vector<double> y(3, 1.0);
  y[State("C")] = 0.75;
  const Matrix j = Exact(0.0, y);
  EXPECT_DOUBLE_EQ(j[State("C")][State("C")], -1.5);
  EXPECT_EQ(j[State("A")][State("C")], 0.0);
  EXPECT_EQ(j[State("B")][State("C")], 0.0);
  // The builder forms the marked columns by difference quotients: B' = -sqrt(B),
  // so d(B')/dB = -1/(2 sqrt(B)).
  solve::JacobianBuilder jb(*p, n());
  std::vector<double> fy(3), ewt(3, 1e6);
  ASSERT_TRUE(system_->Derivatives(0.0, y.data(), fy.data()));
  long evals = 0;
  ASSERT_TRUE(jb.Evaluate(*system_, 0.0, y.data(), fy.data(), ewt.data(), 1e-3, evals));
  EXPECT_GE(evals, 1);
  const size_t b = State("B");
  for (int64_t q = jb.column_start()[b]; q < jb.column_start()[b + 1]; ++q) {
    if (jb.row_index()[static_cast<size_t>(q)] == static_cast<int64_t>(b)) {
      EXPECT_NEAR(jb.values()[static_cast<size_t>(q)], -0.5, 1e-5);
    }
  }
}

}  // namespace
}  // namespace csmp::driver
