// Source text of a deck and positions in it.
//
// A deck is read once into a SourceFile: its cards (lines) with tabs expanded to
// the next multiple of 8 columns and the line end removed, so that a column
// number means the same thing to the card reader, the parser and the diagnostic
// renderer. Every later stage points into the deck with a SourceLoc.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace csmp {

/// A position in a deck: 1-based line and column of the card image. line == 0
/// means "no position" (a command-line setting, a generated statement).
/// `expansion` is nonzero for a position inside a MACRO definition as one call
/// expanded it: DiagnosticSink::AddExpansion's id, which says where the call is.
struct SourceLoc {
  uint32_t file = 0;
  uint32_t line = 0;
  uint32_t column = 0;
  uint32_t expansion = 0;
  bool valid() const { return line != 0; }
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

/// The deck position of each character of a text (a logical statement: cards joined),
/// kept as runs of consecutive columns on one line: a card's characters are one run, so
/// a statement costs about 20 bytes a card instead of 16 a character. Reads back exactly
/// the positions pushed.
class PositionMap {
 public:
  void push_back(SourceLoc loc) {
    if (!runs_.empty()) {
      SourceLoc next = runs_.back().loc;
      next.column += static_cast<uint32_t>(size_ - runs_.back().offset);
      if (next == loc) {
        ++size_;
        return;
      }
    }
    runs_.push_back({static_cast<uint32_t>(size_), loc});
    ++size_;
  }
  /// n positions in consecutive columns from `first` on, as a card's characters are.
  void AppendColumns(SourceLoc first, size_t n) {
    if (n == 0) return;
    push_back(first);
    size_ += n - 1;
  }
  /// The positions [begin, end) of `from`.
  void Append(const PositionMap& from, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) push_back(from[i]);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// The position of character i (i < size()).
  SourceLoc operator[](size_t i) const {
    size_t r = runs_.size() - 1;
    if (runs_[r].offset > i) {  // not in the last run: the run that starts at or before i
      size_t lo = 0, hi = r;    // runs_[lo].offset <= i < runs_[hi].offset
      while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        (runs_[mid].offset <= i ? lo : hi) = mid;
      }
      r = lo;
    }
    SourceLoc loc = runs_[r].loc;
    loc.column += static_cast<uint32_t>(i - runs_[r].offset);
    return loc;
  }
  SourceLoc front() const { return (*this)[0]; }
  SourceLoc back() const { return (*this)[size_ - 1]; }
  /// Every position, one per character (for tests and small texts).
  std::vector<SourceLoc> ToVector() const {
    std::vector<SourceLoc> out;
    out.reserve(size_);
    for (size_t i = 0; i < size_; ++i) out.push_back((*this)[i]);
    return out;
  }

 private:
  struct Run {
    uint32_t offset;  ///< the first character of the run
    SourceLoc loc;    ///< its position; the next characters follow in the next columns
  };
  std::vector<Run> runs_;
  size_t size_ = 0;
};

class SourceFile {
 public:
  /// Splits text into card images (tabs expanded, "\r\n" and "\n" ends).
  SourceFile(std::string path, std::string_view text);

  const std::string& path() const { return path_; }
  size_t line_count() const { return starts_.size() - 1; }
  /// Card image of a 1-based line; empty for a line out of range.
  std::string_view Line(uint32_t line) const;

 private:
  std::string path_;
  /// Every card image, one after another: a deck of 10^5 cards is one allocation,
  /// not 10^5 strings. Card i (0-based) is [starts_[i], starts_[i + 1]).
  std::string text_;
  std::vector<size_t> starts_{0};
};

/// All files of one invocation (a deck; later, included decks). SourceLoc::file
/// indexes it.
class SourceSet {
 public:
  uint32_t Add(SourceFile file);
  const SourceFile& Get(uint32_t id) const { return files_.at(id); }
  size_t size() const { return files_.size(); }

 private:
  std::vector<SourceFile> files_;
};

}  // namespace csmp
