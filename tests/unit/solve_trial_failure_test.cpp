// A trial evaluation without a value (a stage or predicted state where the model is
// undefined, though the solution never goes there) is stepped around: the adaptive
// methods retry the step smaller, and only a failure at the solution itself, or one
// the step cannot get below, ends the run, reported at the latest failing point.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solve/solver.hpp"
#include "solve_test_systems.hpp"

namespace csmp::solve {
namespace {

using testing::MakeSettings;
using testing::Recorder;
using testing::Sample;

// dy/dt = -y, y(0) = 1, with no value at any point farther than `reach` from the last
// accepted state: a step that is too long fails in its trial points only.
class ShortReach final : public OdeSystem {
 public:
  explicit ShortReach(double reach) : reach_(reach) {}
  size_t size() const override { return 1; }
  bool Derivatives(double, const double* y, double* ydot) override {
    if (std::fabs(y[0] - accepted_) > reach_) {
      ++failed;
      return false;
    }
    ydot[0] = -y[0];
    return true;
  }
  void SetInterval(double, double) override {}
  void AcceptStep(double, const double* y) override { accepted_ = y[0]; }
  long failed = 0;

 private:
  double reach_;
  double accepted_ = 1.0;
};

// dy/dt = -1, y(0) = 1: no value below y = 0.25, which the solution reaches at t = 0.75.
class Edge final : public OdeSystem {
 public:
  size_t size() const override { return 1; }
  bool Derivatives(double, const double* y, double* ydot) override {
    ydot[0] = -1.0;
    return y[0] >= 0.25;
  }
  void SetInterval(double, double) override {}
};

class TrialFailure : public ::testing::TestWithParam<Method> {};

TEST_P(TrialFailure, TrialPointsWithoutAValueAreSteppedAround) {
  ShortReach sys(0.02);
  Settings s = MakeSettings(GetParam(), 4.0, 0.0, 1, 1e-6, 1e-8, 0.5);
  s.delmin = 1e-9;
  std::vector<double> y{1.0};
  std::vector<Sample> rows;
  Result r = Integrate(sys, s, y, Recorder(rows, 1));
  ASSERT_EQ(r.status, Result::Status::kFinished) << r.message;
  EXPECT_GT(sys.failed, 0);  // the solver did try the longer steps
  EXPECT_EQ(r.stats.failed_evals, sys.failed);
  ASSERT_EQ(rows.size(), 9u);
  for (const Sample& row : rows) EXPECT_NEAR(row.y[0], std::exp(-row.t), 1e-5) << "TIME " << row.t;
}

TEST_P(TrialFailure, AFailureTheStepCannotGetBelowEndsTheRunThere) {
  Edge sys;
  Settings s = MakeSettings(GetParam(), 2.0, 0.0, 1, 1e-6, 1e-8, 0.25);
  s.delmin = 1e-7;
  std::vector<double> y{1.0};
  std::vector<Sample> rows;
  Result r = Integrate(sys, s, y, Recorder(rows, 1));
  ASSERT_EQ(r.status, Result::Status::kFailed);
  // Reported at the latest failing point, just past the edge at t = 0.75, and the
  // solution rows stop before it.
  EXPECT_NE(r.message.find("the model's derivatives could not be evaluated"), std::string::npos)
      << r.message;
  const double at = std::strtod(r.message.c_str() + r.message.find('=') + 1, nullptr);
  EXPECT_GT(at, 0.75);
  EXPECT_LT(at, 0.75 + 1e-4) << r.message;
  EXPECT_LT(r.t_end, 0.75 + 1e-12);
  EXPECT_GT(r.t_end, 0.75 - 1e-4);
  ASSERT_FALSE(rows.empty());
  EXPECT_DOUBLE_EQ(rows.back().t, 0.5);  // 0.75 itself is not reached
}

// CSMP's own RKS (--compat 360) halves the step as for its error test.
TEST(TrialFailureS360, RksHalvesTheStepAroundTrialPointsWithoutAValue) {
  ShortReach sys(0.02);
  Settings s = MakeSettings(Method::kRks, 4.0, 0.0625, 1, 1e-4, 1e-4, 0.5);
  s.s360 = true;
  s.delmin = 1e-6;
  std::vector<double> y{1.0};
  std::vector<Sample> rows;
  Result r = Integrate(sys, s, y, Recorder(rows, 1));
  ASSERT_EQ(r.status, Result::Status::kFinished) << r.message;
  EXPECT_GT(sys.failed, 0);
  EXPECT_GT(r.stats.failed_evals, 0);
  ASSERT_EQ(rows.size(), 9u);
  for (const Sample& row : rows) EXPECT_NEAR(row.y[0], std::exp(-row.t), 1e-4) << "TIME " << row.t;
}

INSTANTIATE_TEST_SUITE_P(Methods, TrialFailure,
                         ::testing::Values(Method::kRks, Method::kRksdp, Method::kMilne,
                                           Method::kStiff));

}  // namespace
}  // namespace csmp::solve
