// FORTRAN constants as the scanner reads them (grammar/common.hpp, ScanNumber): the same
// double as the C library's strtod on the text with D read as E, for edge cases and for
// random constants; the overflow and underflow flags the data checks use.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "grammar/common.hpp"

namespace csmp::grammar {
namespace {

double Strtod(std::string text) {
  for (char& c : text)
    if (c == 'D') c = 'E';
  return std::strtod(text.c_str(), nullptr);
}

void ExpectSameAsStrtod(const std::string& text) {
  ScannedNumber n = ScanNumber(text);
  EXPECT_EQ(n.length, text.size()) << text;
  const double want = Strtod(text);
  EXPECT_EQ(std::memcmp(&n.value, &want, sizeof want), 0)
      << text << ": " << n.value << " vs " << want;
}

TEST(ParseNumber, EdgeCasesAreReadAsStrtodReadsThem) {
  for (const char* t :
       {"1.", ".5", "1.E-3", "2.5D0", "0.1", "1E400", "1E-400", "1E-310", "4.9E-324",
        "2.4703282292062328E-324", "1.7976931348623157E308", "1.7976931348623159E308",
        "123456789012345678901234567890", "0.000000000000000000000000000000000000001",
        "1.00000000000000011102230246251565404236316680908203125"})
    ExpectSameAsStrtod(t);
}

TEST(ParseNumber, RandomConstantsAreReadAsStrtodReadsThem) {
  std::mt19937_64 gen(1973);
  std::uniform_int_distribution<int> digit(0, 9), length(1, 20), exponent(-330, 330), kind(0, 3);
  for (int i = 0; i < 20000; ++i) {
    std::string t;
    for (int k = length(gen); k > 0; --k) t += static_cast<char>('0' + digit(gen));
    t += '.';
    for (int k = length(gen) - 1; k > 0; --k) t += static_cast<char>('0' + digit(gen));
    if (int e = kind(gen); e > 0) t += (e == 3 ? "D" : "E") + std::to_string(exponent(gen));
    ExpectSameAsStrtod(t);
  }
}

// The constants decks are made of, which the scanner reads without the C library when
// their digits and exponent allow an exact computation (ExactDecimal): short, with
// leading and trailing zeros, exponents around the fast path's limit of 22.
TEST(ParseNumber, ShortConstantsAreReadAsStrtodReadsThem) {
  std::mt19937_64 gen(20261218);
  std::uniform_int_distribution<int> digit(0, 9), length(0, 9), zeros(0, 3), exponent(-40, 40),
      kind(0, 3);
  for (int i = 0; i < 200000; ++i) {
    std::string t(static_cast<size_t>(zeros(gen)), '0');
    for (int k = length(gen); k > 0; --k) t += static_cast<char>('0' + digit(gen));
    if (kind(gen) > 0) {
      t += '.';
      for (int k = length(gen); k > 0; --k) t += static_cast<char>('0' + digit(gen));
      t += std::string(static_cast<size_t>(zeros(gen)), '0');
    }
    if (t.empty() || t == ".") t = "0" + t;
    if (int e = kind(gen); e > 1) t += (e == 3 ? "D" : "E") + std::to_string(exponent(gen));
    ExpectSameAsStrtod(t);
  }
  for (const char* t : {"9007199254740992", "9007199254740993", "9007199254740993.0E0", "1E22",
                        "1E23", "123.456E-20", "0.000000000000000000000001", "1.5D-22",
                        "4503599627370497.5", "0.1E-21", "00000.00001"})
    ExpectSameAsStrtod(t);
}

TEST(ParseNumber, OverflowAndUnderflowAreFlagged) {
  EXPECT_TRUE(ScanNumber("1.0E400").overflow);
  EXPECT_FALSE(ScanNumber("1.0E400").underflow);
  EXPECT_TRUE(ScanNumber("1.0D-400").underflow);
  EXPECT_FALSE(ScanNumber("0.0E-400").underflow);  // zero written as zero
  EXPECT_FALSE(ScanNumber("1.0E-310").underflow);  // a subnormal is a value
  EXPECT_TRUE(ScanNumber("17").integer);
  EXPECT_FALSE(ScanNumber("17.").integer);
  EXPECT_EQ(ScanNumber("1.EQ.2").length, 1u);  // the '.' opens .EQ.
}

}  // namespace
}  // namespace csmp::grammar
