// DiagnosticSink and the GCC-style renderer.
#include "base/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace csmp {

Diagnostic& DiagnosticSink::Error(SourceLoc loc, std::string message) {
  ++error_count_;
  return Add(Severity::kError, loc, std::move(message));
}

Diagnostic& DiagnosticSink::Warning(SourceLoc loc, std::string message) {
  return Add(Severity::kWarning, loc, std::move(message));
}

Diagnostic& DiagnosticSink::Add(Severity severity, SourceLoc loc, std::string message) {
  if (loc.expansion != 0 &&
      !in_expansions_.emplace(severity, loc.file, loc.line, loc.column, message).second) {
    repeat_ = Diagnostic{severity, loc, std::move(message), {}, {}};
    return repeat_;
  }
  Diagnostic d{severity, loc, std::move(message), {}, {}};
  // Each step outwards: the call that made this expansion, which may lie in another.
  for (uint32_t id = loc.expansion; id != 0 && id <= expansions_.size();) {
    const Expansion& e = expansions_[id - 1];
    d.expansion_notes.push_back({Severity::kNote,
                                 e.call,
                                 fmt::format("in expansion of macro '{}' called here", e.name),
                                 {},
                                 {}});
    if (e.call.expansion >= id) break;  // an outer call always has a smaller id
    id = e.call.expansion;
  }
  diagnostics_.push_back(std::move(d));
  return diagnostics_.back();
}

uint32_t DiagnosticSink::AddExpansion(std::string name, SourceLoc call) {
  expansions_.push_back({std::move(name), call});
  return static_cast<uint32_t>(expansions_.size());
}

void DiagnosticSink::AddNote(Diagnostic& d, SourceLoc loc, std::string message) {
  d.notes.push_back({Severity::kNote, loc, std::move(message), {}, {}});
}

void DiagnosticSink::Clear() {
  diagnostics_.clear();
  in_expansions_.clear();
  error_count_ = 0;
}

std::vector<Diagnostic> DiagnosticSink::Take() {
  std::vector<Diagnostic> out = std::move(diagnostics_);
  Clear();
  return out;
}

void DiagnosticSink::Append(Diagnostic d) {
  if (d.severity == Severity::kError) ++error_count_;
  diagnostics_.push_back(std::move(d));
}

namespace {

const char* SeverityName(Severity s) {
  switch (s) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

void RenderOne(const Diagnostic& d, const SourceSet& sources, std::string& out) {
  if (!d.loc.valid() || d.loc.file >= sources.size()) {
    out += fmt::format("{}: {}: {}\n", d.subject.empty() ? "csmp" : d.subject,
                       SeverityName(d.severity), d.message);
    return;
  }
  const SourceFile& file = sources.Get(d.loc.file);
  out += fmt::format("{}:{}:{}: {}: {}\n", file.path(), d.loc.line, d.loc.column,
                     SeverityName(d.severity), d.message);
  std::string_view card = file.Line(d.loc.line);
  if (card.empty()) return;
  // Non-printable bytes are shown as '?' so that the caret line stays aligned.
  std::string shown(card);
  // A card is 80 columns; a much longer line (a binary file, say) is cut, far
  // enough right of the caret to show its context.
  const size_t keep = std::max<size_t>(100, d.loc.column + 20);
  if (shown.size() > keep) shown = shown.substr(0, keep) + " ...";
  for (char& c : shown) {
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) c = '?';
  }
  std::string gutter = fmt::format("{:>5}", d.loc.line);
  out += fmt::format("{} | {}\n", gutter, shown);
  size_t col = d.loc.column > 0 ? d.loc.column - 1 : 0;
  out += fmt::format("{} | {}^\n", std::string(gutter.size(), ' '), std::string(col, ' '));
}

}  // namespace

std::string Render(const Diagnostic& d, const SourceSet& sources) {
  std::string out;
  RenderOne(d, sources, out);
  std::vector<const Diagnostic*> notes;
  for (const Diagnostic& n : d.notes) notes.push_back(&n);
  for (const Diagnostic& n : d.expansion_notes) notes.push_back(&n);
  for (const Diagnostic* np : notes) {
    const Diagnostic& n = *np;
    if (n.loc.valid() && n.loc.file < sources.size()) {
      const SourceFile& file = sources.Get(n.loc.file);
      // A note at the same card as its error does not repeat the card.
      if (n.loc.line == d.loc.line && n.loc.file == d.loc.file) {
        out +=
            fmt::format("{}:{}:{}: note: {}\n", file.path(), n.loc.line, n.loc.column, n.message);
        continue;
      }
    }
    RenderOne(n, sources, out);
  }
  return out;
}

namespace {
// Edit distance where swapping two neighbouring letters is one edit (SQTR ->
// SQRT), the commonest typing error in names; any distance past `limit` is
// limit + 1. Three rolling rows (the swap looks two back), no allocation for
// names of ordinary length, and a stop as soon as a whole row is past the limit:
// an unknown word of a garbled card is compared with every keyword.
size_t EditDistance(const std::string& a, const std::string& b, size_t limit) {
  const size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  constexpr size_t kShort = 64;
  size_t fixed[3][kShort + 1];
  std::vector<size_t> heap;
  size_t* rows[3] = {fixed[0], fixed[1], fixed[2]};
  if (m > kShort) {
    heap.resize(3 * (m + 1));
    for (int r = 0; r < 3; ++r) rows[r] = heap.data() + r * (m + 1);
  }
  size_t* older = rows[0];  // row i-2
  size_t* prev = rows[1];   // row i-1
  size_t* cur = rows[2];
  for (size_t j = 0; j <= m; ++j) prev[j] = j;
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    size_t row_min = i;
    for (size_t j = 1; j <= m; ++j) {
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      size_t d = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d = std::min(d, older[j - 2] + 1);
      cur[j] = d;
      row_min = std::min(row_min, d);
    }
    if (row_min > limit) return limit + 1;
    size_t* t = older;
    older = prev;
    prev = cur;
    cur = t;
  }
  return std::min(prev[m], limit + 1);
}
}  // namespace

std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates) {
  // Names are at most a few characters: allow one edit per three characters, at least one.
  size_t limit = std::max<size_t>(1, name.size() / 3);
  std::string best;
  size_t best_d = limit + 1;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    size_t d = EditDistance(name, c, best_d - 1);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace csmp
