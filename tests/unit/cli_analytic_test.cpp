// End to end: decks under tests/golden run by the real binary; every printed
// value is compared with the analytic solution or the hand recurrence written here.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

Csv RunCsv(const std::string& deck) {
  Outcome o = RunCsmp("run --format csv " + deck);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  return ParseCsv(o.out);
}

// The trial points of a step may lie where the model has no value (here ALOG of an
// overshooting negative Y) although the solution never goes there: every adaptive
// method steps around them. Y = EXP(-10*TIME) near ABSERR; X = -5*TIME**2, whose error
// is Y's relative one integrated (1 % allowed at these tolerances).
TEST(Analytic, TrialPointsOutsideTheModelsDomainAreSteppedAround) {
  for (const char* method : {"RKS", "RKSDP", "MILNE", "STIFF"}) {
    Outcome o = RunCsmp(std::string("run --format csv --method ") + method +
                        " tests/golden/trial_domain.csmp");
    ASSERT_EQ(o.exit_code, 0) << method << "\n" << o.err;
    Csv csv = ParseCsv(o.out);
    ASSERT_EQ(csv.rows.size(), 9u) << method;
    for (size_t i = 0; i < csv.rows.size(); ++i) {
      const double t = csv.Value(i, "TIME");
      // ABSERR bounds the local error; the global one of BDF here is up to 1.6 times it.
      EXPECT_NEAR(csv.Value(i, "Y"), std::exp(-10 * t), 2.5e-4) << method << " TIME " << t;
      EXPECT_NEAR(csv.Value(i, "X"), -5 * t * t, 0.01 * 5 * t * t + 1e-6)
          << method << " TIME " << t;
    }
  }
}

TEST(Analytic, ExponentialDecay) {
  Csv csv = RunCsv("tests/golden/decay.csmp");
  ASSERT_EQ(csv.rows.size(), 21u);  // TIME 0, 0.5, ..., 10
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    EXPECT_DOUBLE_EQ(t, 0.5 * static_cast<double>(i));  // exactly k*PRDEL, not a sum
    EXPECT_NEAR(csv.Value(i, "Y"), 2.0 * std::exp(-0.5 * t), 1e-7) << "TIME " << t;
  }
}

TEST(Analytic, HarmonicOscillatorUnderThreeMethods) {
  Csv csv = RunCsv("tests/golden/oscillator.csmp");
  ASSERT_EQ(csv.rows.size(), 3u * 25u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    EXPECT_NEAR(csv.Value(i, "X"), std::cos(2 * t), 2e-6) << "row " << i;
    EXPECT_NEAR(csv.Value(i, "XDOT"), -2 * std::sin(2 * t), 4e-6) << "row " << i;
  }
  EXPECT_EQ(csv.Value(0, "run"), 1);
  EXPECT_EQ(csv.Value(74, "run"), 3);
}

TEST(Analytic, RectIsEulersRecurrence) {
  Csv csv = RunCsv("tests/golden/euler.csmp");
  ASSERT_EQ(csv.rows.size(), 11u);  // PRDEL 0.2 over 2.0
  // Y(n+1) = Y(n) + h*(-t(n)*Y(n)), h = 0.1, t(n) = n*h; printed every second step.
  double y = 1.0;
  const double h = 0.1;
  for (int n = 0; n <= 20; ++n) {
    if (n % 2 == 0) {
      size_t row = static_cast<size_t>(n / 2);
      EXPECT_NEAR(csv.Value(row, "Y"), y, 1e-14) << "step " << n;
      EXPECT_NEAR(csv.Value(row, "RATE"), -n * h * y, 1e-14) << "step " << n;
    }
    y = y + h * (-n * h * y);
  }
}

TEST(Analytic, StepResponseSwitchesExactlyAtItsTime) {
  Csv csv = RunCsv("tests/golden/step_lag.csmp");
  ASSERT_EQ(csv.rows.size(), 41u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    double u = t >= 1.0 - 1e-12 ? 1.0 : 0.0;  // STEP(1.0) is 1 from TIME 1 on
    double y = t > 1.0 ? 1.0 - std::exp(-(t - 1.0) / 0.5) : 0.0;
    EXPECT_EQ(csv.Value(i, "U"), u) << "TIME " << t;
    EXPECT_NEAR(csv.Value(i, "Y"), y, 2e-5) << "TIME " << t;
  }
}

TEST(Analytic, RampAndItsIntegral) {
  Csv csv = RunCsv("tests/golden/ramp.csmp");
  ASSERT_EQ(csv.rows.size(), 21u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    double r = t > 2 ? t - 2 : 0;
    EXPECT_NEAR(csv.Value(i, "R"), r, 1e-12) << "TIME " << t;
    EXPECT_NEAR(csv.Value(i, "Q"), r * r / 2, 1e-8) << "TIME " << t;
  }
}

TEST(Analytic, ParamListIsAThreeRunSweep) {
  Csv csv = RunCsv("tests/golden/sweep.csmp");
  ASSERT_EQ(csv.rows.size(), 3u * 7u);
  const double k[] = {0.5, 1.0, 1.5};
  ASSERT_GE(csv.Column("K"), 0) << "the swept parameter is a CSV column";
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    size_t run = i / 7;
    EXPECT_EQ(csv.Value(i, "run"), static_cast<double>(run + 1));
    EXPECT_EQ(csv.Value(i, "K"), k[run]);
    double t = csv.Value(i, "TIME");
    EXPECT_NEAR(csv.Value(i, "Y"), std::exp(-k[run] * t), 1e-8);
  }
}

TEST(Analytic, EndBlocksKeepDataAndTimerInForce) {
  Csv csv = RunCsv("tests/golden/reruns.csmp");
  // Run 1: FINTIM 2, PRDEL .5 (5 rows), A = 1. Run 2: same timer, A = 3.
  // Run 3: FINTIM 1, PRDEL .25 (5 rows), A = 3 still.
  ASSERT_EQ(csv.rows.size(), 15u);
  const double a[] = {1, 3, 3};
  const double last_time[] = {2.0, 2.0, 1.0};
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    size_t run = i / 5;
    double t = csv.Value(i, "TIME");
    EXPECT_DOUBLE_EQ(csv.Value(i, "X"), a[run] * t * t);
    EXPECT_NEAR(csv.Value(i, "Y"), a[run] * t * t, 1e-9);
    if (i % 5 == 4) {
      EXPECT_DOUBLE_EQ(t, last_time[run]);
    }
  }
}

}  // namespace
}  // namespace csmp::testing

namespace csmp::testing {
namespace {

TEST(Analytic, StepIsExactUnderVeryLooseTolerances) {
  // Y = INTGRL(0, STEP(1)) = max(0, TIME - 1), under RKS, MILNE and STIFF with
  // RELERR = ABSERR = 0.1: exact only because TIME 1 is a breakpoint.
  Outcome o = RunCsmp("run --format csv --stats tests/golden/step_loose.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 3u * 21u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    EXPECT_EQ(csv.Value(i, "U"), t >= 1.0 ? 1.0 : 0.0) << "row " << i;
    EXPECT_NEAR(csv.Value(i, "Y"), t > 1.0 ? t - 1.0 : 0.0, 1e-12) << "row " << i;
  }
  // The solver really took long steps (so a smeared switch would show): each run
  // needs only a few dozen steps over TIME 0..10, and restarts once, at 1.0.
  for (int run = 1; run <= 3; ++run) {
    std::string key = "run " + std::to_string(run) + ": steps ";
    size_t p = o.err.find(key);
    ASSERT_NE(p, std::string::npos) << o.err;
    long steps = std::strtol(o.err.c_str() + p + key.size(), nullptr, 10);
    EXPECT_LT(steps, 40) << o.err;
    EXPECT_NE(o.err.find("restarts 1", p), std::string::npos) << o.err;
  }
}

}  // namespace
}  // namespace csmp::testing
