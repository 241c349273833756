// Settings::stop: a flag set while the integration goes on (Ctrl-C in the Python module)
// ends it after the step in progress, with status kStopped, for every kind of method.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "solve/solver.hpp"
#include "solve_test_systems.hpp"

namespace csmp::solve {
namespace {

using testing::FnSystem;
using testing::MakeSettings;

// dy/dt = -y, raising the flag at the first accepted step at or after `at`.
class StopAt final : public OdeSystem {
 public:
  StopAt(std::atomic<bool>& flag, double at) : flag_(flag), at_(at) {}
  size_t size() const override { return 1; }
  bool Derivatives(double, const double* y, double* ydot) override {
    ydot[0] = -y[0];
    return true;
  }
  void SetInterval(double, double) override {}
  void AcceptStep(double t, const double*) override {
    if (t >= at_ && !flag_.load()) {
      flag_.store(true);
      raised_at = t;
    }
  }
  double raised_at = -1;

 private:
  std::atomic<bool>& flag_;
  double at_;
};

struct Case {
  Method method;
  bool s360;
};

class StopTest : public ::testing::TestWithParam<Case> {};

TEST_P(StopTest, EndsAfterTheStepInProgress) {
  std::atomic<bool> flag{false};
  StopAt sys(flag, 0.3);
  Settings s = MakeSettings(GetParam().method, 10, 0.01, 1, 1e-6, 1e-8, 0.1);
  s.s360 = GetParam().s360;
  s.stop = &flag;
  std::vector<double> y{1.0};
  std::vector<double> rows;
  Result r = Integrate(sys, s, y, [&](double t, const double*) {
    rows.push_back(t);
    return true;
  });
  ASSERT_EQ(r.status, Result::Status::kStopped) << r.message;
  ASSERT_GE(sys.raised_at, 0.3);
  EXPECT_EQ(r.t_end, sys.raised_at);  // no step after the one that raised it
  EXPECT_LT(r.t_end, 1.0);
  EXPECT_LE(rows.back(), r.t_end + 1e-12);      // a grid time and a step time: roundoff apart
  EXPECT_NEAR(y[0], std::exp(-r.t_end), 1e-4);  // the state where it stopped
}

TEST_P(StopTest, WithoutTheFlagTheRunFinishes) {
  std::atomic<bool> flag{false};
  Settings s = MakeSettings(GetParam().method, 1, 0.01, 1, 1e-6, 1e-8, 0.1);
  s.s360 = GetParam().s360;
  s.stop = &flag;
  FnSystem sys = testing::Decay();
  std::vector<double> y{1.0};
  Result r = Integrate(sys, s, y, [](double, const double*) { return true; });
  EXPECT_EQ(r.status, Result::Status::kFinished);
  EXPECT_EQ(r.t_end, 1.0);
}

const Case kCases[] = {
    {Method::kRks, false}, {Method::kMilne, false}, {Method::kRksfx, false}, {Method::kRks, true}};

std::string CaseName(const ::testing::TestParamInfo<Case>& param) {
  const char* names[] = {"Rks", "Milne", "Rksfx", "Rks360"};
  return names[param.index];
}

INSTANTIATE_TEST_SUITE_P(Methods, StopTest, ::testing::ValuesIn(kCases), CaseName);

}  // namespace
}  // namespace csmp::solve
