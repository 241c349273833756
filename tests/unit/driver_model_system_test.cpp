// ModelSystem::Derivatives: the states reach the slots and the rates come back in state
// order, for every count of states (the loops take four at a time and then the rest), and a
// rate without a value (NaN, or infinite: the test multiplies by zero) is seen wherever it
// stands; states in consecutive slots go in as whole runs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "driver/model_system.hpp"
#include "driver_test_support.hpp"

namespace csmp::driver {
namespace {

// n states X1..Xn with rates Rk = 2*Xk + k, written in reverse order so that the slots
// of the states and of the rates are not in state order.
std::string Deck(int n) {
  std::string text;
  for (int k = n; k >= 1; --k) {
    const std::string i = std::to_string(k);
    text += "   R" + i + " = 2.0*X" + i + " + " + i + ".0\n";
    text += "   X" + i + " = INTGRL(0.0, R" + i + ")\n";
  }
  return text + "TIMER FINTIM=1.0, PRDEL=0.5\nEND\nSTOP\n";
}

// Derivatives at states y_j = 0.25 (j + 1) - 1 of the loaded deck's n states: each state in
// its slot, and each rate 2 Xk + k for the Xk its slot names.
void ExpectStatesInAndRatesOut(CompiledDeck& l, int n) {
  ModelSystem system(l.prog, l.slots.data(), &l.rt);
  std::vector<double> y(n), ydot(n, -1.0);
  for (int j = 0; j < n; ++j) y[j] = 0.25 * (j + 1) - 1.0;
  ASSERT_TRUE(system.Derivatives(0.0, y.data(), ydot.data())) << n;
  for (int j = 0; j < n; ++j) {
    const std::string& name = l.model->symbols[l.prog.state_slots[j]].name;
    const double k = std::stod(name.substr(1));
    EXPECT_EQ(l.slots[l.prog.state_slots[j]], y[j]) << name << " of " << n;
    EXPECT_EQ(ydot[j], 2.0 * y[j] + k) << name << " of " << n;
  }
}

TEST(ModelSystemDerivatives, EveryStateInAndEveryRateOutForOneToNineStates) {
  for (int n = 1; n <= 9; ++n) {
    CompiledDeck l;
    l.Load(Deck(n));
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    ASSERT_EQ(l.prog.state_slots.size(), static_cast<size_t>(n));
    ExpectStatesInAndRatesOut(l, n);
  }
}

// The same system with X1..Xn in consecutive slots, in state order (their integrators come
// first, and a symbol's slot follows the order in which statements define it): the states
// then go in as copies of runs of slots.
std::string ConsecutiveDeck(int n) {
  std::string text;
  for (int k = 1; k <= n; ++k) {
    const std::string i = std::to_string(k);
    text += "   X" + i + " = INTGRL(0.0, R" + i + ")\n";
  }
  for (int k = 1; k <= n; ++k) {
    const std::string i = std::to_string(k);
    text += "   R" + i + " = 2.0*X" + i + " + " + i + ".0\n";
  }
  return text + "TIMER FINTIM=1.0, PRDEL=0.5\nEND\nSTOP\n";
}

TEST(ModelSystemDerivatives, StatesInConsecutiveSlotsGoInWhole) {
  for (int n = 1; n <= 20; ++n) {
    CompiledDeck l;
    l.Load(ConsecutiveDeck(n));
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    ASSERT_EQ(l.prog.state_slots.size(), static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {  // the layout this test is about: Xj+1 in state j's slot
      ASSERT_EQ(l.prog.state_slots[j], l.prog.state_slots[0] + j) << n;
      ASSERT_EQ(l.model->symbols[l.prog.state_slots[j]].name, "X" + std::to_string(j + 1));
    }
    ExpectStatesInAndRatesOut(l, n);
  }
}

TEST(ModelSystemDerivatives, ARateWithoutAValueFailsWhereverItStands) {
  for (int n = 1; n <= 9; ++n) {
    for (int bad = 0; bad < n; ++bad) {
      for (double v :
           {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        CompiledDeck l;
        l.Load(Deck(n));
        ASSERT_FALSE(::testing::Test::HasFatalFailure());
        ModelSystem system(l.prog, l.slots.data(), &l.rt);
        std::vector<double> y(n, 0.5), ydot(n);
        y[bad] = v;
        EXPECT_FALSE(system.Derivatives(0.0, y.data(), ydot.data()))
            << "state " << bad << " of " << n << " is " << v;
        EXPECT_TRUE(system.failed());
      }
    }
  }
}

}  // namespace
}  // namespace csmp::driver
