// Printed listings (csmp's PRINT table, old CSMP listings typed into text)
// -> Listing. ReadListing, which picks this reader or the CSV one, is here too.
//
// The reader walks the lines once with a little state: the run being filled,
// whether its rows are being read (a rectangular table) or a transposed block
// is open, and whether a run break (banner, RUN n, SIMULATION HALTED) was seen
// since its header. Everything that is not a header or a row is text and is
// skipped; a row that is damaged is an error at its bad token.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <string>

#include "compare/number.hpp"
#include "compare/readers.hpp"

namespace csmp::compare::detail {

std::vector<Token> Tokenize(std::string_view line, size_t from) {
  std::vector<Token> out;
  size_t i = from;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    if (i == line.size()) break;
    size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    out.push_back({line.substr(start, i - start), static_cast<uint32_t>(start + 1)});
  }
  return out;
}

std::optional<Cell> MakeCell(std::string_view text, SourceLoc loc) {
  if (!text.empty() && text.find_first_not_of('?') == std::string_view::npos)
    return Cell{std::numeric_limits<double>::quiet_NaN(), 0, std::string(text), loc, true};
  std::optional<ParsedNumber> n = ParseNumber(text);
  if (!n) return std::nullopt;
  return Cell{n->value, n->digits, std::string(text), loc};
}

namespace {

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

bool IsName(std::string_view s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool IsNumber(std::string_view s) { return ParseNumber(s).has_value(); }

bool IsCarriageControl(char c) { return c == '1' || c == '0' || c == '+'; }

class TextReader {
 public:
  TextReader(const SourceSet& sources, uint32_t file, DiagnosticSink& diag)
      : file_(sources.Get(file)), id_(file), diag_(diag) {}

  std::optional<Listing> Read() {
    int errors_before = diag_.error_count();
    for (uint32_t l = 1; l <= file_.line_count(); ++l) Line(l);
    EndBlock();
    DropEmptyRun();
    if (listing_.runs.empty() && diag_.error_count() == errors_before)
      diag_.Error(Loc(1, 1), "no table found: no header line 'TIME name...' with rows under it");
    if (diag_.error_count() > errors_before) return std::nullopt;
    return std::move(listing_);
  }

 private:
  SourceLoc Loc(uint32_t line, uint32_t col) const { return SourceLoc{id_, line, col}; }

  void Line(uint32_t l) {
    std::string_view line = file_.Line(l);
    line_ = l;
    // Column 1 is FORTRAN carriage control when it is 1, 0 or + before a blank,
    // a letter or '$'; a digit there followed by a blank may also be a value
    // typed from column 1, so that reading is kept as `alt`.
    size_t from = 0;
    bool ambiguous = false;
    if (!line.empty() && IsCarriageControl(line[0])) {
      char next = line.size() > 1 ? line[1] : ' ';
      if (next == ' ' || next == '$' || std::isalpha(static_cast<unsigned char>(next))) from = 1;
      ambiguous = next == ' ' && line[0] != '+';
    }
    std::vector<Token> toks = Tokenize(line, from);
    if (toks.empty()) return EndBlock();
    if (line.find("$$$") != std::string_view::npos ||
        Upper(line).find("SIMULATION HALTED") != std::string::npos)
      return Break(0);
    std::string first = Upper(toks[0].text);
    if (first == "RUN" && toks.size() >= 2) {
      std::optional<ParsedNumber> n = ParseNumber(toks[1].text);
      if (n && n->value >= 1 && n->value == static_cast<int>(n->value))
        return Break(static_cast<int>(n->value));
    }
    if (first == "TIME" && toks.size() >= 2) {
      if (IsNumber(toks[1].text)) return TransposedTime(toks);
      if (std::all_of(toks.begin() + 1, toks.end(), [](const Token& t) { return IsName(t.text); }))
        return Header(toks);
    }
    if (block_open_ && IsName(toks[0].text) && toks.size() >= 2 && IsNumber(toks[1].text))
      return TransposedVariable(toks);
    if (rows_open_) {
      size_t want = run().columns.size() + 1;
      if (ambiguous && toks.size() != want) {
        std::vector<Token> alt = Tokenize(line, 0);
        if (alt.size() == want) toks = alt;
      }
      if (IsNumber(toks[0].text)) return RectRow(toks);
    }
    // Text: a page header, an echoed card, a TIMER line. Rows stop until the
    // header is repeated.
    EndBlock();
    rows_open_ = false;
  }

  Run& run() { return listing_.runs.back(); }

  void Break(int number) {
    EndBlock();
    rows_open_ = false;
    break_pending_ = true;
    if (number > 0) pending_number_ = number;
  }

  void DropEmptyRun() {
    if (!listing_.runs.empty() && run().rows.empty()) {
      listing_.runs.pop_back();
      transposed_.pop_back();
    }
  }

  void NewRun(bool transposed, const Token& at) {
    // A header without rows (a title line starting with TIME) took the break
    // and the RUN number meant for the real header after it.
    if (!listing_.runs.empty() && run().rows.empty() && pending_number_ == 0)
      pending_number_ = run().number;
    DropEmptyRun();
    listing_.runs.push_back(Run{pending_number_, {}, {}, Loc(line_, at.column)});
    transposed_.push_back(transposed);
    pending_number_ = 0;
    break_pending_ = false;
  }

  void Header(const std::vector<Token>& toks) {
    EndBlock();
    std::vector<std::string> names;
    for (size_t i = 1; i < toks.size(); ++i) {
      std::string name = Upper(toks[i].text);
      if (std::find(names.begin(), names.end(), name) != names.end())
        diag_.Error(Loc(line_, toks[i].column), fmt::format("column '{}' appears twice", name));
      names.push_back(name);
    }
    bool same = !listing_.runs.empty() && !transposed_.back() && run().columns == names;
    if (break_pending_ || !same) {
      NewRun(false, toks[0]);
      run().columns = names;
      header_line_ = line_;
    }
    rows_open_ = true;
  }

  void RectRow(const std::vector<Token>& toks) {
    size_t want = run().columns.size() + 1;
    std::vector<Cell> cells;
    for (const Token& t : toks) {
      std::optional<Cell> c = MakeCell(t.text, Loc(line_, t.column));
      if (!c) {
        diag_.Error(Loc(line_, t.column), fmt::format("'{}' is not a number", t.text));
        return;
      }
      cells.push_back(*c);
    }
    if (cells.size() != want) {
      uint32_t col = cells.size() > want
                         ? toks[want].column
                         : static_cast<uint32_t>(file_.Line(line_).find_last_not_of(' ') + 2);
      diag_.Error(Loc(line_, col),
                  fmt::format("row has {} numbers, the header on line {} has {} (TIME and {} "
                              "variable{})",
                              cells.size(), header_line_, want, want - 1, want == 2 ? "" : "s"));
      return;
    }
    Row row{cells[0], std::vector<Cell>(cells.begin() + 1, cells.end())};
    run().rows.push_back(std::move(row));
  }

  void TransposedTime(const std::vector<Token>& toks) {
    EndBlock();
    rows_open_ = false;
    if (break_pending_ || listing_.runs.empty() || !transposed_.back()) NewRun(true, toks[0]);
    first_block_ = run().columns.empty();
    block_line_ = line_;
    block_col_ = toks[0].column;
    block_start_ = run().rows.size();
    for (size_t i = 1; i < toks.size(); ++i) {
      std::optional<Cell> c = MakeCell(toks[i].text, Loc(line_, toks[i].column));
      if (!c) {
        diag_.Error(Loc(line_, toks[i].column), fmt::format("'{}' is not a number", toks[i].text));
        run().rows.resize(block_start_);
        return;
      }
      run().rows.push_back(Row{*c, std::vector<Cell>(run().columns.size())});
    }
    filled_.assign(run().columns.size(), false);
    block_open_ = true;
  }

  void TransposedVariable(const std::vector<Token>& toks) {
    std::string name = Upper(toks[0].text);
    auto& cols = run().columns;
    size_t idx = std::find(cols.begin(), cols.end(), name) - cols.begin();
    SourceLoc at = Loc(line_, toks[0].column);
    if (idx < cols.size() && filled_[idx]) {
      diag_.Error(at, fmt::format("variable '{}' appears twice in this block", name));
      return;
    }
    if (idx == cols.size()) {
      if (!first_block_) {
        diag_.Error(at, fmt::format("variable '{}' is not in the run's first block (line {})", name,
                                    run().loc.line));
        return;
      }
      cols.push_back(name);
      filled_.push_back(false);
      for (Row& r : run().rows) r.values.emplace_back();
    }
    filled_[idx] = true;  // even if its values are bad: one error per line
    size_t count = run().rows.size() - block_start_;
    for (size_t i = 1; i < toks.size(); ++i) {
      std::optional<Cell> c = MakeCell(toks[i].text, Loc(line_, toks[i].column));
      if (!c) {
        diag_.Error(Loc(line_, toks[i].column), fmt::format("'{}' is not a number", toks[i].text));
        return;
      }
      if (i > count) {
        diag_.Error(Loc(line_, toks[i].column),
                    fmt::format("'{}' has more values than the TIME line {} has times ({})", name,
                                block_line_, count));
        return;
      }
      run().rows[block_start_ + i - 1].values[idx] = *c;
    }
    if (toks.size() - 1 < count) {
      uint32_t col = static_cast<uint32_t>(file_.Line(line_).find_last_not_of(' ') + 2);
      diag_.Error(Loc(line_, col), fmt::format("'{}' has {} values, the TIME line {} has {} times",
                                               name, toks.size() - 1, block_line_, count));
    }
  }

  // Closes a transposed block: every variable of the run must have been given.
  void EndBlock() {
    if (!block_open_) return;
    block_open_ = false;
    SourceLoc at = Loc(block_line_, block_col_);
    if (run().columns.empty()) {
      diag_.Error(at, "a TIME line of values must be followed by one line per variable");
      return;
    }
    for (size_t i = 0; i < filled_.size(); ++i)
      if (!filled_[i])
        diag_.Error(at, fmt::format("the block of TIME line {} has no line for '{}'", block_line_,
                                    run().columns[i]));
  }

  const SourceFile& file_;
  uint32_t id_;
  DiagnosticSink& diag_;
  Listing listing_;
  std::vector<bool> transposed_;  // per run
  uint32_t line_ = 0, header_line_ = 0, block_line_ = 0, block_col_ = 1;
  bool rows_open_ = false, block_open_ = false, first_block_ = false;
  bool break_pending_ = true;
  int pending_number_ = 0;
  size_t block_start_ = 0;
  std::vector<bool> filled_;  // per column, in the open block
};

}  // namespace

std::optional<Listing> ReadText(const SourceSet& sources, uint32_t file, DiagnosticSink& diag) {
  return TextReader(sources, file, diag).Read();
}

}  // namespace csmp::compare::detail

namespace csmp::compare {

std::optional<Listing> ReadListing(const SourceSet& sources, uint32_t file, DiagnosticSink& diag) {
  if (detail::LooksLikeCsv(sources.Get(file))) return detail::ReadCsv(sources, file, diag);
  return detail::ReadText(sources, file, diag);
}

}  // namespace csmp::compare
