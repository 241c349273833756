// WriteShortest against fmt::format("{}"), whose layout it reproduces: the edge cases of
// each branch written out by hand, then doubles from random bit patterns and random
// decimals of every magnitude, each also read back to the same double.
#include <fmt/compile.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "output/observer.hpp"

namespace csmp::out {
namespace {

std::string Shortest(double v) {
  char buf[kShortestMax];
  return std::string(buf, WriteShortest(v, buf));
}

TEST(WriteShortest, EachBranchByHand) {
  EXPECT_EQ(Shortest(0.0), "0");
  EXPECT_EQ(Shortest(-0.0), "-0");
  EXPECT_EQ(Shortest(1.0), "1");
  EXPECT_EQ(Shortest(-2.5), "-2.5");
  EXPECT_EQ(Shortest(100.0), "100");            // significand 1, exponent 2
  EXPECT_EQ(Shortest(1234.5678), "1234.5678");  // point inside the digits
  EXPECT_EQ(Shortest(0.0001), "0.0001");        // exponent -4: still fixed
  EXPECT_EQ(Shortest(0.00012), "0.00012");
  EXPECT_EQ(Shortest(0.00001), "1e-05");  // -5: exponent notation
  EXPECT_EQ(Shortest(1.5e-7), "1.5e-07");
  EXPECT_EQ(Shortest(1e15), "1000000000000000");  // exponent 15: fixed
  EXPECT_EQ(Shortest(1e16), "1e+16");             // 16: exponent notation
  EXPECT_EQ(Shortest(1.25e16), "1.25e+16");
  EXPECT_EQ(Shortest(0.1 + 0.2), "0.30000000000000004");  // 17 digits
  EXPECT_EQ(Shortest(5e-324), "5e-324");                  // the least subnormal
  EXPECT_EQ(Shortest(DBL_MAX), "1.7976931348623157e+308");
  EXPECT_EQ(Shortest(-DBL_MIN), "-2.2250738585072014e-308");
  EXPECT_EQ(Shortest(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(Shortest(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(Shortest(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(Shortest(-std::numeric_limits<double>::quiet_NaN()), "-nan");
}

void ExpectAsFmt(double v) {
  const std::string got = Shortest(v);
  ASSERT_EQ(got, fmt::format("{}", v)) << "bits " << std::bit_cast<uint64_t>(v);
  ASSERT_EQ(got, fmt::format(FMT_COMPILE("{}"), v));
  if (std::isfinite(v)) {
    double back = 0;
    std::from_chars(got.data(), got.data() + got.size(), back);
    ASSERT_EQ(std::bit_cast<uint64_t>(back), std::bit_cast<uint64_t>(v)) << got;
  }
}

TEST(WriteShortest, SameAsFmtOnRandomBitPatterns) {
  std::mt19937_64 rng(20261218);
  for (int i = 0; i < 300000; ++i) ExpectAsFmt(std::bit_cast<double>(rng()));
}

TEST(WriteShortest, SameAsFmtOnShortDecimalsOfEveryMagnitude) {
  // Numbers people print: few digits, every decimal exponent, and their neighbours.
  std::mt19937_64 rng(7);
  for (int e = -325; e <= 308; ++e) {
    for (int k = 0; k < 40; ++k) {
      const double v = static_cast<double>(rng() % 100000) * std::pow(10.0, e);
      ExpectAsFmt(v);
      ExpectAsFmt(-v);
      ExpectAsFmt(std::nextafter(v, 0.0));
      ExpectAsFmt(std::nextafter(v, HUGE_VAL));
    }
  }
}

}  // namespace
}  // namespace csmp::out
