// FORMAT: the text after the keyword -> Format (edit descriptors), and values
// -> records under a Format, with the F77 rules for running out of items and
// for format reversion (see docs/fortran.md).
#include "fortran/format.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace csmp::fortran {

namespace {

class FormatParser {
 public:
  FormatParser(std::string_view text, const std::vector<SourceLoc>& locs, DiagnosticSink& diag)
      : text_(text), locs_(locs), diag_(diag) {}

  bool ParseAll(Format& out) {
    SkipBlanks();
    if (Peek() != '(') return Fail("FORMAT needs a '(' list");
    ++pos_;
    if (!ParseList(out.items)) return false;
    SkipBlanks();
    if (pos_ != text_.size()) return Fail("unexpected text after the FORMAT list");
    return true;
  }

 private:
  char Peek() const { return pos_ < text_.size() ? Upper(text_[pos_]) : '\0'; }
  static char Upper(char c) {
    return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  void SkipBlanks() {
    while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
  }
  bool Fail(const std::string& message) {
    diag_.Error(locs_[pos_ < locs_.size() ? pos_ : locs_.size() - 1], message);
    return false;
  }
  int Number() {
    int n = 0;
    while (std::isdigit(static_cast<unsigned char>(Peek()))) {
      n = n * 10 + (Peek() - '0');
      ++pos_;
      if (n > 10000) return n;
      SkipBlanks();
    }
    return n;
  }
  bool HasDigit() { return std::isdigit(static_cast<unsigned char>(Peek())) != 0; }

  // Elements up to the closing ')', which is consumed.
  bool ParseList(std::vector<FormatItem>& items) {
    for (;;) {
      SkipBlanks();
      char c = Peek();
      if (c == ')') {
        ++pos_;
        return true;
      }
      if (c == ',') {
        ++pos_;
        continue;
      }
      if (c == '\0') return Fail("FORMAT list is not closed with ')'");
      if (!ParseItem(items)) return false;
    }
  }

  bool ParseItem(std::vector<FormatItem>& items) {
    FormatItem it;
    bool counted = HasDigit();
    int n = counted ? Number() : 1;
    if (counted && n == 0) return Fail("a repeat count must be at least 1");
    char c = Peek();
    size_t at = pos_;
    ++pos_;
    switch (c) {
      case '/':
        it.kind = FormatItem::Kind::kSlash;
        break;
      case '(':
        it.kind = FormatItem::Kind::kGroup;
        if (!ParseList(it.group)) return false;
        break;
      case 'X':
        it.kind = FormatItem::Kind::kSkip;
        break;
      case 'H':
        if (!counted) return Fail("an H edit needs its count (nH)");
        if (at + 1 + static_cast<size_t>(n) > text_.size())
          return Fail("the Hollerith text runs past the end of the statement");
        it.kind = FormatItem::Kind::kText;
        it.text = std::string(text_.substr(at + 1, static_cast<size_t>(n)));
        pos_ = at + 1 + static_cast<size_t>(n);
        items.push_back(std::move(it));
        return true;
      case '\'':
        if (counted) return Fail("a quoted text takes no repeat count");
        it.kind = FormatItem::Kind::kText;
        return ParseQuoted(it, items);
      case 'I':
      case 'F':
      case 'E':
        it.kind = c == 'I' ? FormatItem::Kind::kInt
                           : (c == 'F' ? FormatItem::Kind::kFixed : FormatItem::Kind::kExp);
        return ParseWidth(it, n, items);
      default:
        pos_ = at;
        return Fail(std::string("unknown or unsupported edit descriptor '") + c + "'");
    }
    it.repeat = n;
    items.push_back(std::move(it));
    return true;
  }

  bool ParseQuoted(FormatItem& it, std::vector<FormatItem>& items) {
    for (;;) {
      if (pos_ >= text_.size()) return Fail("quoted text is not closed");
      char ch = text_[pos_++];
      if (ch == '\'') {
        if (pos_ < text_.size() && text_[pos_] == '\'') {
          it.text.push_back('\'');
          ++pos_;
          continue;
        }
        break;
      }
      it.text.push_back(ch);
    }
    items.push_back(std::move(it));
    return true;
  }

  bool ParseWidth(FormatItem& it, int n, std::vector<FormatItem>& items) {
    SkipBlanks();
    if (!HasDigit()) return Fail("the edit descriptor needs a field width");
    it.width = Number();
    if (it.width == 0) return Fail("a field width must be at least 1");
    if (it.kind != FormatItem::Kind::kInt) {
      if (Peek() != '.') return Fail("F and E edits need a digit count (Fw.d, Ew.d)");
      ++pos_;
      SkipBlanks();
      if (!HasDigit()) return Fail("F and E edits need a digit count (Fw.d, Ew.d)");
      it.digits = Number();
      if (it.kind == FormatItem::Kind::kExp && it.digits == 0)
        return Fail("an E edit needs at least one digit (Ew.d, d >= 1)");
    }
    it.repeat = n;
    items.push_back(std::move(it));
    return true;
  }

  std::string_view text_;
  const std::vector<SourceLoc>& locs_;
  DiagnosticSink& diag_;
  size_t pos_ = 0;
};

bool HasData(const std::vector<FormatItem>& items, size_t from = 0) {
  for (size_t i = from; i < items.size(); ++i) {
    const auto& it = items[i];
    if (it.kind == FormatItem::Kind::kInt || it.kind == FormatItem::Kind::kFixed ||
        it.kind == FormatItem::Kind::kExp)
      return true;
    if (it.kind == FormatItem::Kind::kGroup && HasData(it.group)) return true;
  }
  return false;
}

std::string Fit(std::string s, int w) {
  size_t width = static_cast<size_t>(w);
  if (s.size() > width) return std::string(width, '*');
  return std::string(width - s.size(), ' ') + s;
}

// "-0.xx" -> "-.xx" and "0.xx" -> ".xx", FORTRAN's optional leading zero.
std::string DropLeadingZero(const std::string& s) {
  size_t z = s[0] == '-' ? 1 : 0;
  if (s.size() > z + 1 && s[z] == '0' && s[z + 1] == '.') return s.substr(0, z) + s.substr(z + 1);
  return s;
}

bool AllZero(const std::string& s) {
  for (char c : s)
    if (c >= '1' && c <= '9') return false;
  return true;
}

struct Runner {
  std::span<const IoValue> values;
  std::vector<std::string>& out;
  size_t next = 0;
  std::string rec;

  long mismatch = -1;  ///< the first value edited by a descriptor of the other type

  std::string Edit(const FormatItem& it, const IoValue& v) {
    if (mismatch < 0 && (it.kind == FormatItem::Kind::kInt) != v.is_integer)
      mismatch = static_cast<long>(next) - 1;
    switch (it.kind) {
      case FormatItem::Kind::kInt:
        return EditInteger(v.value, it.width);
      case FormatItem::Kind::kFixed:
        return EditFixed(v.value, it.width, it.digits);
      default:
        return EditExp(v.value, it.width, it.digits);
    }
  }

  // false: a data edit was reached with no value left (the WRITE is done).
  bool RunList(const std::vector<FormatItem>& items, size_t from = 0) {
    for (size_t i = from; i < items.size(); ++i)
      if (!RunItem(items[i])) return false;
    return true;
  }

  bool RunItem(const FormatItem& it) {
    switch (it.kind) {
      case FormatItem::Kind::kSkip:
        rec.append(static_cast<size_t>(it.repeat), ' ');
        return true;
      case FormatItem::Kind::kText:
        rec += it.text;
        return true;
      case FormatItem::Kind::kSlash:
        for (int r = 0; r < it.repeat; ++r) {
          out.push_back(rec);
          rec.clear();
        }
        return true;
      case FormatItem::Kind::kGroup:
        for (int r = 0; r < it.repeat; ++r)
          if (!RunList(it.group)) return false;
        return true;
      default:
        for (int r = 0; r < it.repeat; ++r) {
          if (next == values.size()) return false;
          rec += Edit(it, values[next++]);
        }
        return true;
    }
  }
};

}  // namespace

bool ParseFormat(std::string_view text, const std::vector<SourceLoc>& locs, Format& out,
                 DiagnosticSink& diag) {
  FormatParser parser(text, locs, diag);
  return parser.ParseAll(out);
}

std::string EditInteger(double v, int w) {
  double t = std::trunc(v);
  if (!(std::fabs(t) < 1e18)) return std::string(static_cast<size_t>(w), '*');
  return Fit(std::to_string(static_cast<long long>(t)), w);
}

std::string EditFixed(double v, int w, int d) {
  if (!std::isfinite(v)) return std::string(static_cast<size_t>(w), '*');
  std::vector<char> buf(static_cast<size_t>(d) + 320);
  std::snprintf(buf.data(), buf.size(), "%.*f", d, v);
  std::string s(buf.data());
  if (s[0] == '-' && AllZero(s)) s.erase(0, 1);
  if (s.size() > static_cast<size_t>(w)) s = DropLeadingZero(s);
  return Fit(s, w);
}

std::string EditExp(double v, int w, int d) {
  if (!std::isfinite(v)) return std::string(static_cast<size_t>(w), '*');
  std::string digits;
  int exponent = 0;
  if (v != 0) {
    std::vector<char> buf(static_cast<size_t>(d) + 32);
    std::snprintf(buf.data(), buf.size(), "%.*e", d - 1, std::fabs(v));
    std::string s(buf.data());  // d.ddde+xx
    size_t e = s.find('e');
    for (size_t i = 0; i < e; ++i)
      if (s[i] != '.') digits.push_back(s[i]);
    exponent = std::atoi(s.c_str() + e + 1) + 1;
  } else {
    digits.assign(static_cast<size_t>(d), '0');
  }
  std::string s = v < 0 ? "-0." : "0.";
  s += digits;
  int a = exponent < 0 ? -exponent : exponent;
  char sign = exponent < 0 ? '-' : '+';
  char buf[16];
  if (a <= 99)
    std::snprintf(buf, sizeof buf, "E%c%02d", sign, a);
  else
    std::snprintf(buf, sizeof buf, "%c%03d", sign, a);
  s += buf;
  if (s.size() > static_cast<size_t>(w)) s = DropLeadingZero(s);
  return Fit(s, w);
}

namespace {

bool Run(Runner& run, const Format& format, std::vector<std::string>& records) {
  const std::span<const IoValue> values = run.values;
  const auto& items = format.items;
  if (!run.RunList(items) || run.next == values.size()) {
    records.push_back(run.rec);
    return true;
  }
  // Reversion: to the last top-level group (with its repeat count), else to
  // the start of the format; each reversion begins a new record.
  size_t from = 0;
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].kind == FormatItem::Kind::kGroup) from = i;
  if (!HasData(items, from)) return false;
  for (;;) {
    records.push_back(run.rec);
    run.rec.clear();
    if (!run.RunList(items, from) || run.next == values.size()) {
      records.push_back(run.rec);
      return true;
    }
  }
}

}  // namespace

bool FormatRecords(const Format& format, std::span<const IoValue> values,
                   std::vector<std::string>& records) {
  Runner run{values, records, 0, {}, -1};
  return Run(run, format, records);
}

long FirstTypeMismatch(const Format& format, std::span<const IoValue> values) {
  std::vector<std::string> records;
  Runner run{values, records, 0, {}, -1};
  Run(run, format, records);
  return run.mismatch;
}

}  // namespace csmp::fortran
