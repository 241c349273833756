// FlatMap (base/flat_map.hpp) against std::map on the same writes: keys in order, out of
// order, repeated (the value written last wins), and the reader after Normalize.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <stdexcept>

#include "base/flat_map.hpp"

namespace csmp {
namespace {

TEST(FlatMap, KeepsTheLastValueOfEachKeyInKeyOrder) {
  FlatMap<int, double> m;
  m.Set(5, 1.0);
  m.Set(7, 2.0);
  EXPECT_TRUE(m.normalized());  // increasing keys: appended in order
  m.Set(5, 3.0);                // an existing key while sorted: assigned in place
  EXPECT_TRUE(m.normalized());
  m.Set(2, 4.0);  // before the last: sorted in later
  m.Set(2, 5.0);
  EXPECT_FALSE(m.normalized());
  m.Normalize();
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.begin()->first, 2);
  EXPECT_EQ(m.at(2), 5.0);
  EXPECT_EQ(m.at(5), 3.0);
  EXPECT_EQ(m.at(7), 2.0);
  EXPECT_EQ(m.find(6), m.end());
  EXPECT_THROW(m.at(6), std::out_of_range);
}

TEST(FlatMap, AgreesWithStdMapOnRandomWrites) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    FlatMap<int, int> flat;
    std::map<int, int> want;
    const int keys = 1 + static_cast<int>(rng() % 200);
    for (int i = 0; i < 500; ++i) {
      // Mostly increasing keys with some going back, as a deck's RELERR items do.
      const int k = rng() % 4 == 0 ? static_cast<int>(rng() % keys) : i % keys;
      flat.Set(k, i);
      want[k] = i;
      if (rng() % 50 == 0) flat.Normalize();
    }
    flat.Normalize();
    ASSERT_EQ(flat.size(), want.size());
    auto it = flat.begin();
    for (const auto& [k, v] : want) {
      EXPECT_EQ(it->first, k);
      EXPECT_EQ(it->second, v);
      EXPECT_EQ(flat.find(k), it);
      ++it;
    }
  }
}

}  // namespace
}  // namespace csmp
