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
// returns where they start.
char* DigitsBackward(uint64_t n, char* end) {
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  while (n >= 100) {
    const unsigned pair = static_cast<unsigned>(n % 100);
    n /= 100;
    end -= 2;
    std::memcpy(end, kPairs + 2 * pair, 2);
  }
  if (n >= 10) {
    end -= 2;
    std::memcpy(end, kPairs + 2 * n, 2);
  } else {
    *--end = static_cast<char>('0' + n);
  }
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
  // Dragonbox: no trailing zeros; 0 gives significand 0, exponent 0).
  const auto dec = fmt::detail::dragonbox::to_decimal(v);
  char digits[24];
  char* const digits_end = digits + sizeof digits;
  const char* first = DigitsBackward(dec.significand, digits_end);
  const int n = static_cast<int>(digits_end - first);
  const int output_exp = dec.exponent + n - 1;  // of d.ddd x 10^output_exp
  if (output_exp < -4 || output_exp >= 16) {    // fmt's range for fixed notation
    *out++ = *first;
    if (n > 1) {
      *out++ = '.';
      std::memcpy(out, first + 1, static_cast<size_t>(n - 1));
      out += n - 1;
    }
    return WriteExponent(output_exp, out);
  }
  const int point = dec.exponent + n;  // digits before the decimal point
  if (dec.exponent >= 0) {             // 1234e2 -> 123400
    std::memcpy(out, first, static_cast<size_t>(n));
    out += n;
    std::memset(out, '0', static_cast<size_t>(dec.exponent));
    return out + dec.exponent;
  }
  if (point > 0) {  // 1234e-2 -> 12.34
    std::memcpy(out, first, static_cast<size_t>(point));
    out += point;
    *out++ = '.';
    std::memcpy(out, first + point, static_cast<size_t>(n - point));
    return out + (n - point);
  }
  *out++ = '0';  // 1234e-6 -> 0.001234
  *out++ = '.';
  std::memset(out, '0', static_cast<size_t>(-point));
  out += -point;
  std::memcpy(out, first, static_cast<size_t>(n));
  return out + n;
}

}  // namespace csmp::out
