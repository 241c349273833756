// End to end: the CSMP function blocks (docs/blocks.md) run by the real binary;
// every value is compared with the block's definition written out here, or with
// the analytic response of the system the deck describes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

Csv RunCsv(const std::string& deck, const std::string& options = "") {
  Outcome o = RunCsmp("run --format csv " + options + deck);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  return ParseCsv(o.out);
}

TEST(Blocks, StatelessBlocksOnARamp) {
  Csv csv = RunCsv("tests/golden/switch_blocks.csmp");
  ASSERT_EQ(csv.rows.size(), 17u);  // TIME 0, 0.25, ..., 4
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = 0.25 * static_cast<double>(i);
    double x = t - 2.0;  // exact in binary at every row
    ASSERT_EQ(csv.Value(i, "X"), x);
    EXPECT_EQ(csv.Value(i, "L"), x < -1 ? -1 : (x > 1 ? 1 : x)) << "TIME " << t;
    // QNTZR(0.5, X): k*0.5 with (k - 1/2)*0.5 < X <= (k + 1/2)*0.5. The rows hit the
    // boundaries X = +-0.25, +-0.75, ... exactly, which go to the lower level.
    const double q_table[17] = {-2, -2,  -1.5, -1.5, -1, -1,  -0.5, -0.5, 0,
                                0,  0.5, 0.5,  1,    1,  1.5, 1.5,  2};
    EXPECT_EQ(csv.Value(i, "Q"), q_table[i]) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "D"), x > 0.5 ? x - 0.5 : (x < -0.5 ? x + 0.5 : 0)) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "F"), x < 0 ? -1 : (x == 0 ? 0 : 1)) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "S"), x < 0 ? 10 : 20) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "A"), x < 0 ? 3 : 0) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "B"), x < 0 ? 0 : 3) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "C"), x < 0 ? 0 : 1) << "TIME " << t;
    bool p = x > 0;  // the logic blocks read > 0 as true
    double n1 = (p ? 1 : 0) + 2.0 * (p ? 1 : 0) + 4.0 * (p ? 0 : 1);
    double n2 = (p ? 0 : 1) + 2.0 * (p ? 0 : 1) + 4.0 * (p ? 0 : 1) + 8.0 * (p ? 0 : 1);
    EXPECT_EQ(csv.Value(i, "N1"), n1) << "TIME " << t;
    EXPECT_EQ(csv.Value(i, "N2"), n2) << "TIME " << t;
    double w = t >= 1.0 ? std::sin(2.0 * (t - 1.0) + 0.5) : 0.0;
    EXPECT_NEAR(csv.Value(i, "W"), w, 1e-15) << "TIME " << t;
  }
}

// G = (0,1), (1,2), (2,5), (4,1) by hand. AFGEN: the chords. NLFGEN: on [0,2] the
// parabola through the first three points, 1 + x^2; on [2,4] the one through (1,2),
// (2,5), (4,1): a + b x + c x^2 with b + 3c = 3, 2b + 12c = -4, so c = -5/3, b = 8,
// a = -13/3. Run 2's table (0,0), (2,4), (4,8) is the line 2x for both.
double G1Linear(double x) {
  if (x <= 0) return 1;
  if (x <= 1) return 1 + x;
  if (x <= 2) return 2 + 3 * (x - 1);
  if (x <= 4) return 5 - 2 * (x - 2);
  return 1;
}

double G1Quadratic(double x) {
  if (x <= 0) return 1;
  if (x <= 2) return 1 + x * x;
  if (x <= 4) return -13.0 / 3 + 8 * x - 5.0 / 3 * x * x;
  return 1;
}

TEST(Blocks, FunctionTablesChangeBetweenRuns) {
  Outcome o = RunCsmp("run --format csv tests/golden/function_tables.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 2u * 25u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double x = csv.Value(i, "X");
    ASSERT_EQ(x, 0.25 * static_cast<double>(i % 25) - 1.0);
    bool run2 = csv.Value(i, "run") == 2;
    double lin = run2 ? std::clamp(2 * x, 0.0, 8.0) : G1Linear(x);
    double quad = run2 ? std::clamp(2 * x, 0.0, 8.0) : G1Quadratic(x);
    EXPECT_NEAR(csv.Value(i, "Y"), lin, 1e-14) << "row " << i;
    EXPECT_NEAR(csv.Value(i, "Z"), quad, 1e-14) << "row " << i;
  }
  // One warning per table and run, at the call (6:8), naming the table and the first TIME it
  // happened, although the input is outside the range at many evaluations of both runs; the
  // note shows the table of that run.
  EXPECT_NE(o.err.find("6:8: warning: run 1: input -1 to FUNCTION G is below its range [0, 4] "
                       "at TIME = 0; the first value is used\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("6:8: warning: run 2: input -1 to FUNCTION G is below"), std::string::npos)
      << o.err;
  const size_t run2 = o.err.find("warning: run 2:");
  ASSERT_NE(run2, std::string::npos);
  EXPECT_NE(o.err.find("4:1: note: the table is given here"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("12:1: note: the table is given here", run2), std::string::npos) << o.err;
  size_t count = 0;
  for (size_t p = o.err.find("warning:"); p != std::string::npos; p = o.err.find("warning:", p + 1))
    ++count;
  EXPECT_EQ(count, 2u) << o.err;
}

// The rows of one run, in order.
std::vector<size_t> RowsOfRun(const Csv& csv, int run) {
  std::vector<size_t> rows;
  for (size_t i = 0; i < csv.rows.size(); ++i)
    if (csv.Value(i, "run") == run) rows.push_back(i);
  return rows;
}

TEST(Blocks, FinishStopsAFallingBodyAtTheGround) {
  Outcome o = RunCsmp("run tests/golden/finish_fall.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // The table's closing line names the condition (3 runs on H, the last on V).
  size_t h = 0, v = 0;
  for (size_t p = o.out.find("FINISH CONDITION  H=0.0"); p != std::string::npos;
       p = o.out.find("FINISH CONDITION  H=0.0", p + 1))
    ++h;
  for (size_t p = o.out.find("FINISH CONDITION  V=VS"); p != std::string::npos;
       p = o.out.find("FINISH CONDITION  V=VS", p + 1))
    ++v;
  EXPECT_EQ(h, 3u) << o.out;
  EXPECT_EQ(v, 1u) << o.out;

  Csv csv = RunCsv("tests/golden/finish_fall.csmp");
  const double g = 9.81, h0 = 100.0;
  const double t_ground = std::sqrt(2 * h0 / g);  // 4.5152...
  for (int run : {1, 2}) {                        // RKS, STIFF: the root is located inside the step
    std::vector<size_t> rows = RowsOfRun(csv, run);
    ASSERT_EQ(rows.size(), 11u) << "run " << run;  // 0, 0.5, ..., 4.5, then the stop
    size_t last = rows.back();
    double tol = run == 1 ? 1e-6 : 2e-4;  // STIFF is 2nd order: its H carries that error
    EXPECT_NEAR(csv.Value(last, "TIME"), t_ground, tol) << "run " << run;
    EXPECT_NEAR(csv.Value(last, "H"), 0.0, 1e-9) << "run " << run;
    EXPECT_NEAR(csv.Value(last, "V"), -g * t_ground, 100 * tol) << "run " << run;
    for (size_t k = 0; k + 1 < rows.size(); ++k) {
      double t = 0.5 * static_cast<double>(k);
      // RKS is exact on this quadratic; STIFF carries ABSERR-sized errors (default 1E-3).
      EXPECT_NEAR(csv.Value(rows[k], "H"), h0 - g * t * t / 2, run == 1 ? 1e-6 : 1e-2)
          << "run " << run;
    }
  }
  // RECT, DELT 0.1: V(n) = -g n h, H(n+1) = H(n) + h V(n), so H(n) = 100 - g h^2 n(n-1)/2.
  // The first n with H(n) <= 0: n(n-1) >= 200/(9.81*0.01) = 2038.7, n = 46 (46*45 = 2070),
  // so the run stops at the end of step 46, TIME 4.6, H = 100 - 0.04905*2070 = -1.5335.
  std::vector<size_t> rect = RowsOfRun(csv, 3);
  ASSERT_EQ(rect.size(), 11u);
  EXPECT_NEAR(csv.Value(rect.back(), "TIME"), 4.6, 1e-12);
  EXPECT_NEAR(csv.Value(rect.back(), "H"), 100 - 9.81 * 0.01 * 2070 / 2, 1e-9);
  EXPECT_NEAR(csv.Value(rect.back(), "V"), -9.81 * 4.6, 1e-9);
  // Run 4: RESET FINISH dropped H=0 (crossed at 4.52 without stopping); V = -50 at 50/g.
  std::vector<size_t> r4 = RowsOfRun(csv, 4);
  ASSERT_EQ(r4.size(), 12u);  // 0 .. 5.0, then 5.097
  EXPECT_NEAR(csv.Value(r4.back(), "TIME"), 50 / g, 1e-6);
  EXPECT_NEAR(csv.Value(r4.back(), "V"), -50.0, 1e-9);
}

TEST(Blocks, RealPoleStepResponse) {
  Csv csv = RunCsv("tests/golden/realpl_step.csmp");
  ASSERT_EQ(csv.rows.size(), 2u * 41u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    double t0 = csv.Value(i, "run") == 1 ? 1.0 : 0.0;
    double y = t > t0 ? 1.0 - std::exp(-(t - t0) / 0.5) : 0.0;
    // RKS with the default bounds (RELERR 1E-4, ABSERR 1E-3); RK4 with h = 0.01 is ~1E-9.
    double tol = csv.Value(i, "run") == 1 ? 2e-4 : 1e-8;
    EXPECT_NEAR(csv.Value(i, "Y"), y, tol) << "row " << i;
  }
}

TEST(Blocks, LeadLagStepResponse) {
  Csv csv = RunCsv("tests/golden/ledlag_step.csmp");
  ASSERT_EQ(csv.rows.size(), 2u * 41u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    const bool run1 = csv.Value(i, "run") == 1;
    const double t = csv.Value(i, "TIME");
    const double p1 = run1 ? 1.5 : 0.2, p2 = 0.5, t0 = run1 ? 1.0 : 0.0;
    // Laplace: (P1 s + 1)/(P2 s + 1) * 1/s -> 1 - (1 - P1/P2) exp(-t/P2) after the step;
    // the row at TIME T0 shows the value just after it, P1/P2.
    const double y = t >= t0 ? 1.0 - (1.0 - p1 / p2) * std::exp(-(t - t0) / p2) : 0.0;
    const double tol = run1 ? 1e-3 : 1e-8;  // RKS at the default bounds; RK4, h = 0.01
    EXPECT_NEAR(csv.Value(i, "Y"), y, tol) << "row " << i;
  }
  // The inner state is hidden: only U and Y (and TIME, run) are columns.
  EXPECT_EQ(csv.Column("LEDLAG state of Y"), -1);
}

TEST(Blocks, ComplexPoleStepAndFreeResponse) {
  Csv csv = RunCsv("tests/golden/cmpxpl_step.csmp", "--relerr 1e-8 --abserr 1e-10 ");
  ASSERT_EQ(csv.rows.size(), 2u * 61u);
  // Printed by default: Y, not the hidden state Y'.
  EXPECT_GE(csv.Column("Y"), 0);
  EXPECT_EQ(csv.Column("CMPXPL state of Y"), -1);
  const double zeta = 0.3, wn = 2.0;
  const double wd = wn * std::sqrt(1 - zeta * zeta), sigma = zeta * wn;
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    const double t = csv.Value(i, "TIME");
    double y;
    if (csv.Value(i, "run") == 1) {
      // Unit step at 0.5 from rest: 1 - e^(-sigma tau) (cos wd tau + sigma/wd sin wd tau).
      const double tau = t - 0.5;
      y = tau < 0 ? 0.0
                  : 1.0 - std::exp(-sigma * tau) *
                              (std::cos(wd * tau) + sigma / wd * std::sin(wd * tau));
    } else {
      // Free: e^(-sigma t) (A cos wd t + B sin wd t), A = Y(0) = 1, B = (Y'(0) + sigma A)/wd.
      const double a = 1.0, b = (0.5 + sigma * a) / wd;
      y = std::exp(-sigma * t) * (a * std::cos(wd * t) + b * std::sin(wd * t));
    }
    EXPECT_NEAR(csv.Value(i, "Y"), y, 1e-6) << "row " << i;
  }
}

TEST(Blocks, MemoryBlocksUnderRectAndRks) {
  Csv csv = RunCsv("tests/golden/memory_blocks.csmp");
  std::vector<size_t> rect = RowsOfRun(csv, 1), rks = RowsOfRun(csv, 2);
  ASSERT_EQ(rect.size(), 31u);
  ASSERT_EQ(rks.size(), 31u);
  for (size_t n = 0; n < rect.size(); ++n) {
    const size_t i = rect[n];
    const double t = csv.Value(i, "TIME");
    ASSERT_NEAR(t, 0.1 * static_cast<double>(n), 1e-12);
    // DELAY of a ramp is RAMP(0.5): linear interpolation is exact on it.
    EXPECT_NEAR(csv.Value(i, "D"), t > 0.5 ? t - 0.5 : 0.0, 1e-12) << "TIME " << t;
    // ZHOLD: 0 before H turns on at 1.0; TIME while H = 1 (rows 1.0 .. 1.9); from 2.0
    // on the value of the last accepted step with H = 1, TIME 1.9.
    const double z = n < 10 ? 0.0 : (n < 20 ? t : 1.9);
    EXPECT_NEAR(csv.Value(i, "Z"), z, 1e-12) << "TIME " << t;
    // RECT: I(n+1) = I(n) + 0.1*H(n), H = 1 at steps 10..19: I = 0.1*(n - 10) on 10..20.
    const double in = n <= 10 ? 0.0 : (n <= 20 ? 0.1 * static_cast<double>(n - 10) : 1.0);
    EXPECT_NEAR(csv.Value(i, "I"), in, 1e-12) << "TIME " << t;
    // DERIV: IC at TIME 0; then the slope of the chord (row 1) or of the parabola
    // through the last two accepted points and this one. The backward 3-point
    // formula's error is h^2/3 times the third derivative, <= 0.0034 for h = 0.1;
    // the first chord is off by about h/2 times the second, <= 0.005.
    const double tol = n == 0 ? 0.0 : (n == 1 ? 0.006 : 0.0035);
    EXPECT_NEAR(csv.Value(i, "C"), std::cos(t), tol) << "TIME " << t;
  }
  for (size_t i : rks) {
    const double t = csv.Value(i, "TIME");
    EXPECT_NEAR(csv.Value(i, "D"), t > 0.5 ? t - 0.5 : 0.0, 1e-9) << "TIME " << t;
    // Steps of at most PRDEL: the same bound as under RECT.
    EXPECT_NEAR(csv.Value(i, "C"), std::cos(t), 0.006) << "TIME " << t;
    EXPECT_NEAR(csv.Value(i, "I"), std::clamp(t - 1.0, 0.0, 1.0), 1e-6) << "TIME " << t;
  }
}

TEST(Blocks, NoiseIsReproducibleAndHasItsMoments) {
  Outcome first = RunCsmp("run --format csv tests/golden/random_blocks.csmp");
  Outcome again = RunCsmp("run --format csv tests/golden/random_blocks.csmp");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, again.out);  // the same numbers on every invocation
  Csv csv = ParseCsv(first.out);
  std::vector<size_t> r1 = RowsOfRun(csv, 1), r2 = RowsOfRun(csv, 2);
  ASSERT_EQ(r1.size(), 10001u);
  ASSERT_EQ(r2.size(), r1.size());
  double sum_r = 0, sum_r2 = 0, sum_g = 0, sum_g2 = 0;
  size_t changes = 0;
  for (size_t k = 0; k < r1.size(); ++k) {
    const double r = csv.Value(r1[k], "R"), g = csv.Value(r1[k], "G");
    EXPECT_EQ(r, csv.Value(r2[k], "R"));  // every run restarts from the seed
    EXPECT_EQ(g, csv.Value(r2[k], "G"));
    EXPECT_GE(r, 0.0);
    EXPECT_LT(r, 1.0);
    if (k > 0 && r != csv.Value(r1[k - 1], "R")) ++changes;
    sum_r += r;
    sum_r2 += r * r;
    sum_g += g;
    sum_g2 += g * g;
  }
  EXPECT_GE(changes, r1.size() - 3);  // a new number at every step (PRDEL = DELT)
  const double n = static_cast<double>(r1.size());
  const double mean_r = sum_r / n, var_r = sum_r2 / n - mean_r * mean_r;
  const double mean_g = sum_g / n, var_g = sum_g2 / n - mean_g * mean_g;
  // Bounds of 4 standard errors: uniform sd sqrt(1/12) = 0.2887 and its variance
  // estimate's variance (1/80 - 1/144)/n; normal sd 0.5, its variance's sd 0.25*sqrt(2/n).
  EXPECT_NEAR(mean_r, 0.5, 4 * 0.2887 / std::sqrt(n));
  EXPECT_NEAR(var_r, 1.0 / 12, 4 * std::sqrt((1.0 / 80 - 1.0 / 144) / n));
  EXPECT_NEAR(mean_g, 2.0, 4 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(var_g, 0.25, 4 * 0.25 * std::sqrt(2 / n));
}

}  // namespace
}  // namespace csmp::testing
