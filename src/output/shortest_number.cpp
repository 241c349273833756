// The shortest text of a double that reads back as the same double, laid out exactly
// as fmt's "{}" lays it out (CSV, JSON and the summaries print every number so).
// fmt's general writer costs about 580 machine instructions a number, most of it in
// the layout's generic machinery; the digits themselves (Dragonbox) about 160. CSV
// output of a small deck is a tenth to a quarter of its run, so the layout is done
// here: the same digits, the same rules, about a third of the cost. The unit tests
// compare it with fmt::format("{}") on the edge cases and on random doubles.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "output/observer.hpp"

namespace csmp::out {
namespace {

// Writes the decimal digits of n (n > 0 or a lone 0) ending just before `end`;
// returns where they start. Above 10^8 the low eight digits are split off first, so that
// the pairs come from 32-bit arithmetic (a 64-bit division by 100 costs twice as much).
char* DigitsBackward(uint64_t n, char* end) {
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  auto pair = [&](uint32_t two) {
    end -= 2;
    std::memcpy(end, kPairs + 2 * two, 2);
  };
  while (n >= 100000000) {
    uint32_t low = static_cast<uint32_t>(n % 100000000);
    n /= 100000000;
    for (int k = 0; k < 4; ++k, low /= 100) pair(low % 100);
  }
  uint32_t m = static_cast<uint32_t>(n);
  for (; m >= 100; m /= 100) pair(m % 100);
  if (m >= 10)
    pair(m);
  else
    *--end = static_cast<char>('0' + m);
  return end;
}

// fmt's exponent: a sign and at least two digits ("e+20", "e-05", "e-308").
char* WriteExponent(int e, char* out) {
  *out++ = 'e';
  *out++ = e < 0 ? '-' : '+';
  const unsigned a = static_cast<unsigned>(e < 0 ? -e : e);
  if (a >= 100) *out++ = static_cast<char>('0' + a / 100);
  *out++ = static_cast<char>('0' + a / 10 % 10);
  *out++ = static_cast<char>('0' + a % 10);
  return out;
}

}  // namespace

char* WriteShortest(double v, char* out) {
  if (std::signbit(v)) {
    *out++ = '-';
    v = -v;
  }
  if (!std::isfinite(v)) {
    std::memcpy(out, std::isnan(v) ? "nan" : "inf", 3);
    return out + 3;
  }
  // The shortest correctly rounded digits, as fmt's own writer takes them (fmt 9's
  // Dragonbox: no trailing zeros; 0 gives significand 0, exponent 0). They are moved
  // with copies of a fixed 24 bytes (what follows the digits is overwritten or lies
  // past the returned end): no library call for a length known only at run time. The
  // digits end at digits + 24, so a copy from the first of them reads at most to
  // digits + 48 (one digit; zeros, so that what it reads is defined), and writes within
  // the room kShortestMax asks for.
  const auto dec = fmt::detail::dragonbox::to_decimal(v);
  char digits[48] = {};
  const char* first = DigitsBackward(dec.significand, digits + 24);
  const int n = static_cast<int>(digits + 24 - first);
  const int output_exp = dec.exponent + n - 1;  // of d.ddd x 10^output_exp
  if (output_exp < -4 || output_exp >= 16) {    // fmt's range for fixed notation
    out[0] = first[0];
    if (n == 1) return WriteExponent(output_exp, out + 1);
    out[1] = '.';
    std::memcpy(out + 2, first + 1, 24);
    return WriteExponent(output_exp, out + 1 + n);
  }
  const int point = dec.exponent + n;  // digits before the decimal point
  if (dec.exponent >= 0) {             // 1234e2 -> 123400 (at most 16 digits)
    std::memcpy(out, first, 24);
    std::memset(out + n, '0', 16);
    return out + point;
  }
  if (point > 0) {  // 1234e-2 -> 12.34
    std::memcpy(out, first, 24);
    out[point] = '.';
    std::memcpy(out + point + 1, first + point, 24);
    return out + n + 1;
  }
  std::memset(out, '0', 8);  // 1234e-6 -> 0.001234 (at most four zeros after the point)
  out[1] = '.';
  std::memcpy(out + 2 - point, first, 24);
  return out + 2 - point + n;
}

}  // namespace csmp::out
