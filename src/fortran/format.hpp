// FORMAT statements: parsed edit descriptors and formatted output.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.hpp"

namespace csmp::fortran {

/// One element of a FORMAT list; a group holds its own elements.
struct FormatItem {
  enum class Kind { kInt, kFixed, kExp, kSkip, kText, kSlash, kGroup };
  Kind kind = Kind::kText;
  int repeat = 1;
  int width = 0;
  int digits = 0;
  std::string text;  ///< kText
  std::vector<FormatItem> group;
};

struct Format {
  std::vector<FormatItem> items;
};

/// Parses the text after the keyword FORMAT: "(...)" with blanks as written
/// (Hollerith and quoted text keep them). locs[i] is the position of text[i].
bool ParseFormat(std::string_view text, const std::vector<SourceLoc>& locs, Format& out,
                 DiagnosticSink& diag);

/// A value to edit: INTEGER or REAL.
struct IoValue {
  double value = 0;
  bool is_integer = false;
};

/// Edits values under format into records (F77 rules for reversion and for
/// the text after the last item). Returns false if items remain but the
/// format has no data descriptor.
bool FormatRecords(const Format& format, std::span<const IoValue> values,
                   std::vector<std::string>& records);

/// The index of the first value that `format` would edit with a descriptor of the other
/// type (an I edit for a REAL value, an F or E edit for an INTEGER one), or -1. FORTRAN IV
/// does not convert: such a WRITE prints nonsense, so it is an error.
long FirstTypeMismatch(const Format& format, std::span<const IoValue> values);

/// The edited fields, exposed for tests: Iw, Fw.d, Ew.d (asterisks when the
/// value does not fit).
std::string EditInteger(double v, int w);
std::string EditFixed(double v, int w, int d);
std::string EditExp(double v, int w, int d);

}  // namespace csmp::fortran
