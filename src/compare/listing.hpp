// A printed table read back: the runs of a csmp PRINT listing, of an old CSMP
// listing typed or scanned into text, or of csmp's CSV.
//
// ReadListing decides the kind by content (a first non-blank line with a comma
// and a TIME field is CSV) and reports unreadable input into the sink with the
// line and column of the offending token. The layout rules it accepts are in
// docs/output.md, "Comparing tables: csmp compare".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/source.hpp"

namespace csmp::compare {

/// Digits assumed for a CSV number: CSV holds round-trip doubles, whose text
/// length says nothing about their accuracy (`1` is exactly one).
constexpr int kCsvDigits = 15;

struct Cell {
  double value = 0;
  int digits = 0;    ///< significant digits printed (0 for zero, NaN, INF)
  std::string text;  ///< as printed, for the report
  SourceLoc loc;
  /// `?` (or `??...`) in a typed listing: a value that could not be read from
  /// the paper. It holds its place in the row and is never compared.
  bool unreadable = false;
};

struct Row {
  Cell time;
  std::vector<Cell> values;  ///< one per Run::columns
};

struct Run {
  int number = 0;  ///< from a `RUN n` line or the CSV run column; 0 if not printed
  std::vector<std::string> columns;  ///< variable names (upper case), TIME excluded
  std::vector<Row> rows;
  SourceLoc loc;  ///< its (first) header
};

struct Listing {
  std::vector<Run> runs;
  bool csv = false;
};

/// Reads file `file` of `sources`. nullopt (and at least one error in diag)
/// if the text is not a readable table.
std::optional<Listing> ReadListing(const SourceSet& sources, uint32_t file, DiagnosticSink& diag);

}  // namespace csmp::compare
