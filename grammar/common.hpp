// Lexical pieces shared by the expression and statement grammars: ASCII
// character tests, FORTRAN identifiers and numbers, whole-word keywords and the
// "rest of the statement" parsers.
//
// The token parsers are small hand-written X3 primitives rather than
// compositions of X3 character classes: FORTRAN numbers need one token of
// look-ahead ('1.EQ.2' is 1 .EQ. 2, '1.E2' is 100), and a classifier that never
// calls into X3's encodings cannot assert on a byte >= 0x80.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "grammar/ast.hpp"
#include "grammar/config.hpp"

namespace csmp::grammar {

constexpr bool IsUpper(char c) { return c >= 'A' && c <= 'Z'; }
constexpr bool IsLower(char c) { return c >= 'a' && c <= 'z'; }
constexpr bool IsDigit(char c) { return c >= '0' && c <= '9'; }
constexpr bool IsAlpha(char c) { return IsUpper(c) || IsLower(c); }
constexpr bool IsAlnum(char c) { return IsAlpha(c) || IsDigit(c); }

/// True if [p, e) starts with a dotted operator word after its leading '.'
/// (p points just past the '.'): EQ. NE. LT. LE. GT. GE. AND. OR. NOT.
inline bool DottedOperatorFollows(std::string_view rest) {
  static constexpr std::string_view kWords[] = {"EQ.", "NE.",  "LT.", "LE.", "GT.",
                                                "GE.", "AND.", "OR.", "NOT."};
  if (rest.empty() || !IsUpper(rest[0])) return false;  // 1.5, 1.E3: no word to compare
  for (std::string_view w : kWords)
    if (rest.substr(0, w.size()) == w) return true;
  return false;
}

struct ScannedNumber {
  size_t length = 0;  ///< characters taken; 0 if no number starts here
  double value = 0;
  bool integer = false;
  bool overflow = false;   ///< too large for a double: value is infinite
  bool underflow = false;  ///< a nonzero literal too small for a double: value is 0
};

/// A character a FORTRAN constant can start with (a digit, or the '.' of .5).
constexpr bool CanStartNumber(char c) { return IsDigit(c) || c == '.'; }

/// Clinger's fast path: a constant whose significant digits make an integer m below 2^53
/// and whose decimal exponent e is within 22 of zero is m * 10^e or m / 10^-e, both
/// operands exact in double, so the one rounding of * or / is the correctly rounded
/// value (what std::from_chars gives, at a small part of its cost: most constants of a
/// deck are such). `s` is a scanned constant (digits, '.', E or D exponent); false when
/// it is out of the fast path's reach.
inline bool ExactDecimal(std::string_view s, double& out) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  uint64_t m = 0;
  int digits = 0, exp10 = 0;
  size_t k = 0;
  bool fraction = false;
  for (; k < s.size(); ++k) {
    const char c = s[k];
    if (c == '.' && !fraction) {
      fraction = true;
      continue;
    }
    if (!IsDigit(c)) break;
    if (fraction) --exp10;
    if (m == 0 && c == '0') continue;  // leading zeros are not significant
    if (++digits > 19) return false;
    m = m * 10 + static_cast<uint64_t>(c - '0');
  }
  if (k < s.size()) {  // the exponent: E or D, a sign, digits (ScanNumber checked them)
    ++k;
    const bool negative = k < s.size() && s[k] == '-';
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    int e = 0;
    for (; k < s.size(); ++k) {
      e = e * 10 + (s[k] - '0');
      if (e > 400) return false;
    }
    exp10 += negative ? -e : e;
  }
  if (m == 0) {
    out = 0;
    return true;
  }
  if (m > (uint64_t{1} << 53) || exp10 < -22 || exp10 > 22) return false;
  const double mantissa = static_cast<double>(m);
  out = exp10 >= 0 ? mantissa * kPow10[exp10] : mantissa / kPow10[-exp10];
  return true;
}

/// A FORTRAN real or integer constant at the start of s: 3  1.  .5  1.E-3  1E5
/// 2.5D0. A '.' that opens a dotted operator is left alone, so '1.EQ.2' scans '1'.
inline ScannedNumber ScanNumber(std::string_view s) {
  // Most calls are at a name, a blank or an operator: answered before any scanning.
  if (s.empty() || !CanStartNumber(s[0])) return {};
  size_t i = 0, digits = 0;
  while (i < s.size() && IsDigit(s[i])) ++i, ++digits;
  bool dot = false;
  if (i < s.size() && s[i] == '.' && !DottedOperatorFollows(s.substr(i + 1))) {
    dot = true;
    ++i;
    while (i < s.size() && IsDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return {};
  bool exponent = false;
  if (i < s.size() && (s[i] == 'E' || s[i] == 'D')) {
    size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (j < s.size() && IsDigit(s[j])) {
      while (j < s.size() && IsDigit(s[j])) ++j;
      exponent = true;
      i = j;
    }
  }
  // Most constants: exact, in range, neither overflow nor underflow.
  if (double exact = 0; ExactDecimal(s.substr(0, i), exact)) return {i, exact, !dot && !exponent};
  // A nonzero digit before the exponent: a literal that reads as 0 underflowed.
  bool nonzero = false;
  for (size_t k = 0; k < i && s[k] != 'E' && s[k] != 'D'; ++k)
    nonzero = nonzero || (s[k] >= '1' && s[k] <= '9');
  // The text with FORTRAN's double-precision exponent letter D read as E (a scanned
  // constant has at most one letter), on the stack.
  char text[64];
  const bool small = i < sizeof text;
  for (size_t k = 0; k < i && small; ++k) text[k] = s[k] == 'D' ? 'E' : s[k];
  // std::from_chars reads the same correctly rounded double as strtod without the locale and
  // the string; a number out of range (or too long for the buffer) takes strtod's path, which
  // gives HUGE_VAL or 0 for the checks below.
  double value = 0;
  auto [end, ec] = small ? std::from_chars(text, text + i, value) : std::from_chars_result{};
  if (!small || ec != std::errc() || end != text + i) {
    std::string copy(s.substr(0, i));
    for (char& c : copy) c = c == 'D' ? 'E' : c;
    value = std::strtod(copy.c_str(), nullptr);
  }
  ScannedNumber n{i, value, !dot && !exponent};
  n.overflow = n.value == HUGE_VAL;
  n.underflow = nonzero && n.value == 0;
  return n;
}

template <typename Attribute, typename Value>
void Assign(Attribute& attr, Value&& value) {
  if constexpr (std::is_same_v<Attribute, std::decay_t<Value>>)
    attr = std::forward<Value>(value);
  else
    x3::traits::move_to(std::forward<Value>(value), attr);
}

inline std::string_view Rest(iterator_type first, iterator_type last) {
  return {&*first, static_cast<size_t>(last - first)};
}

/// NAME: a letter, then letters and digits (no length limit here; sema checks).
struct identifier_parser : x3::parser<identifier_parser> {
  using attribute_type = ast::Identifier;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    if (first == last || !IsAlpha(*first)) return false;
    It it = first;
    ast::Identifier id;
    while (it != last && IsAlnum(*it)) id.name.push_back(*it++);
    first = it;
    Assign(attr, std::move(id));
    return true;
  }
};

/// An unsigned FORTRAN constant as an ast::Number.
struct number_parser : x3::parser<number_parser> {
  using attribute_type = ast::Number;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    if (first == last) return false;
    ScannedNumber n = ScanNumber(Rest(first, last));
    if (n.length == 0) return false;
    first += static_cast<std::ptrdiff_t>(n.length);
    ast::Number num;
    num.value = n.value;
    num.integer = n.integer;
    Assign(attr, std::move(num));
    return true;
  }
};

/// A signed constant as a double (data values): [+|-] number, blanks allowed
/// after the sign.
struct real_parser : x3::parser<real_parser> {
  using attribute_type = double;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    It it = first;
    double sign = 1;
    if (it != last && (*it == '+' || *it == '-')) {
      sign = *it == '-' ? -1 : 1;
      ++it;
      x3::skip_over(it, last, ctx);
    }
    if (it == last) return false;
    ScannedNumber n = ScanNumber(Rest(it, last));
    if (n.length == 0) return false;
    first = it + static_cast<std::ptrdiff_t>(n.length);
    Assign(attr, sign * n.value);
    return true;
  }
};

/// An omitted argument, as in PRTPLT Z(,4.0): matches nothing, before ',' or ')'.
struct nil_argument_parser : x3::parser<nil_argument_parser> {
  using attribute_type = ast::Expression;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    if (first == last || (*first != ',' && *first != ')')) return false;
    Assign(attr, ast::Expression{});
    return true;
  }
};

/// The rest of the statement as text: upper-cased (FORTRAN statements) or in
/// its original case from LogicalStatement::raw (TITLE, LABEL). Leading blanks
/// are dropped; the card reader has already dropped trailing ones.
template <bool kOriginalCase>
struct rest_parser : x3::parser<rest_parser<kOriginalCase>> {
  using attribute_type = std::string;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    std::string text;
    const ParseState& state = x3::get<parse_state_tag>(ctx);
    if (kOriginalCase && state.raw != nullptr) {
      size_t begin = state.Offset(first);
      size_t end = state.Offset(last);
      if (end <= state.raw->size()) text = state.raw->substr(begin, end - begin);
    } else {
      text.assign(first, last);
    }
    first = last;
    Assign(attr, std::move(text));
    return true;
  }
};

/// A keyword as a whole word: 'END' does not match 'ENDPRO' or 'ENDX'.
struct word_end_parser : x3::parser<word_end_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr&) const {
    return first == last || !IsAlnum(*first);
  }
};

/// Looks ahead, consuming nothing: a name followed (blanks allowed) by '(' starts here.
/// The expression grammar asks before it tries a call, so that a plain name is not
/// read twice (once as a call that fails at its missing '(', once as a name).
struct call_ahead_parser : x3::parser<call_ahead_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr&) const {
    It it = first;
    x3::skip_over(it, last, ctx);
    if (it == last || !IsAlpha(*it)) return false;
    while (it != last && IsAlnum(*it)) ++it;
    x3::skip_over(it, last, ctx);
    return it != last && *it == '(';
  }
};

inline constexpr identifier_parser identifier_token{};
inline constexpr call_ahead_parser call_ahead{};
inline constexpr number_parser number_token{};
inline constexpr real_parser real_token{};
inline constexpr nil_argument_parser nil_argument{};
inline constexpr rest_parser<false> rest_text{};
inline constexpr rest_parser<true> rest_raw_text{};
inline constexpr word_end_parser word_end{};

/// Keyword spelled `s` as a whole word (no attribute).
inline auto Word(char const* s) { return x3::lexeme[x3::ascii::lit(s) >> word_end]; }

}  // namespace csmp::grammar
