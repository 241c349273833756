#include "cli/test_outcome.hpp"

#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cli/json_listing.hpp"
#include "cli/read_file.hpp"
#include "compare/number.hpp"

namespace csmp::cli {

namespace {

constexpr size_t kShownValues = 5;     // first differing values per deck
constexpr size_t kShownProblems = 10;  // missing or extra runs, columns, rows
constexpr int kShownErrLines = 12;     // of a failed run's stderr

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  if (from.empty()) return s;
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string FirstLines(const std::string& text, int n) {
  std::istringstream in(text);
  std::string out;
  int count = 0;
  for (std::string line; std::getline(in, line);)
    if (++count <= n) out += line + "\n";
  if (count > n) out += "(" + std::to_string(count - n) + " more lines)\n";
  return out;
}

std::string Seconds(double s) {
  std::ostringstream o;
  o.precision(3);
  o << s;
  return o.str();
}

// How many significant digits of the expected value the actual one has: the
// largest N at which compare's rule (half a unit of digit N) calls them equal.
int DigitsAgreeing(const compare::ValueDiff& d) {
  auto e = compare::ParseNumber(d.expected), a = compare::ParseNumber(d.actual);
  if (!e || !a) return 0;
  int n = 0;
  while (n < d.digits && compare::EqualAtDigits(e->value, a->value, n + 1)) ++n;
  return n;
}

std::string ValueLine(const compare::ValueDiff& d) {
  std::string s = "run " + std::to_string(d.run) + ", " + d.column + ", TIME " + d.time +
                  ": expected " + d.expected + ", actual " + d.actual;
  if (d.digits == 0) return s + " (expected is zero)";
  return s + " (" + std::to_string(DigitsAgreeing(d)) + " of " + std::to_string(d.digits) +
         " digits agree)";
}

std::string ProblemLine(const compare::Mismatch& m) {
  std::string run = "run " + std::to_string(m.run) + ": ";
  std::string where = " (line " + std::to_string(m.line) + ")";
  switch (m.kind) {
    case compare::Problem::kMissingRun:
      return run + "in the expected file" + where + ", not made by the deck";
    case compare::Problem::kExtraRun:
      return run + "made by the deck, not in the expected file";
    case compare::Problem::kMissingColumn:
      return run + "column " + m.name + " in the expected file" + where + ", not printed";
    case compare::Problem::kExtraColumn:
      return run + "column " + m.name + " printed, not in the expected file";
    case compare::Problem::kMissingRow:
      return run + "TIME " + m.name + " in the expected file" + where + ", not printed";
    case compare::Problem::kExtraRow:
      return run + "TIME " + m.name + " printed, not in the expected file";
  }
  return run;
}

std::string Differences(const compare::Comparison& c) {
  std::string out;
  for (size_t i = 0; i < c.differences.size() && i < kShownValues; ++i)
    out += ValueLine(c.differences[i]) + "\n";
  for (size_t i = 0; i < c.mismatches.size() && i < kShownProblems; ++i)
    out += ProblemLine(c.mismatches[i]) + "\n";
  size_t hidden = (c.differences.size() > kShownValues ? c.differences.size() - kShownValues : 0) +
                  (c.mismatches.size() > kShownProblems ? c.mismatches.size() - kShownProblems : 0);
  if (hidden > 0) out += "(" + std::to_string(hidden) + " more differences)\n";
  out += std::to_string(c.differences.size()) + " of " + std::to_string(c.values_compared) +
         " values differ\n";
  return out;
}

std::optional<compare::Listing> Read(const std::string& path, std::string text, ExpectedKind kind,
                                     std::string& errors) {
  SourceSet sources;
  DiagnosticSink diag;
  uint32_t id = sources.Add(SourceFile(path, text));
  std::optional<compare::Listing> l = kind == ExpectedKind::kJson
                                          ? ReadJsonListing(text, id, diag)
                                          : compare::ReadListing(sources, id, diag);
  for (const Diagnostic& d : diag.diagnostics()) errors += Render(d, sources);
  return l;
}

// --bless: the header lines stay, the rest is the run's output. Written only
// when it changes, through a temporary file, so a failed write keeps the old one.
CaseResult Bless(const TestCase& c, const std::string& old, const std::string& actual) {
  CaseResult r{Verdict::kOk, 0, "", false, false};
  std::string text = HeaderLines(old) + actual;
  if (text == old) return r;
  std::string tmp = c.expected + ".tmp";
  std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f || std::rename(tmp.c_str(), c.expected.c_str()) != 0) {
    std::remove(tmp.c_str());
    return {Verdict::kError, 0, "cannot write '" + c.expected + "'\n", true, false};
  }
  r.blessed = true;
  return r;
}

CaseResult CompareOutput(const TestCase& c, const std::string& actual, bool bless) {
  std::string why;
  std::optional<std::string> old = ReadWholeFile(c.expected, why);
  if (!old) return {Verdict::kError, 0, "cannot read '" + c.expected + "': " + why + "\n", true};
  if (bless) return Bless(c, *old, actual);
  std::string text = *old, errors;
  OptionWords(text, false, true);  // the header is not part of the table
  std::optional<compare::Listing> want = Read(c.expected, text, c.kind, errors);
  if (!want) return {Verdict::kError, 0, errors, true};
  std::optional<compare::Listing> got = Read("(output of csmp run)", actual, c.kind, errors);
  if (!got) return {Verdict::kFailed, 0, "the run's output is not a table:\n" + errors};
  compare::Comparison cmp = compare::Compare(*want, *got, c.options.compare);
  if (cmp.equal()) return {Verdict::kOk, 0, ""};
  return {Verdict::kDiffers, 0, Differences(cmp)};
}

CaseResult JudgeExit(const TestCase& c, const Child& child, double limit, const std::string& err,
                     const std::string& abs_deck) {
  const ChildResult& r = child.result();
  if (!r.started) return {Verdict::kError, 0, r.why + "\n"};
  if (r.timed_out)
    return {Verdict::kTimedOut, 0, "still running after " + Seconds(limit) + " s: killed\n"};
  std::string why;
  std::string messages = Replace(ReadWholeFile(err, why).value_or(""), abs_deck, c.deck);
  if (r.signal != 0)
    return {Verdict::kFailed, 0,
            "csmp ended by signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) +
                ")\n" + FirstLines(messages, kShownErrLines)};
  return {Verdict::kFailed, 0,
          "csmp run exited with " + std::to_string(r.exit_code) + "\n" +
              FirstLines(messages, kShownErrLines)};
}

}  // namespace

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kOk:
      return "ok";
    case Verdict::kDiffers:
      return "differs";
    case Verdict::kFailed:
      return "failed";
    case Verdict::kTimedOut:
      return "timed out";
    case Verdict::kError:
      return "error";
    case Verdict::kNoExpected:
      return "no expected output";
  }
  return "error";
}

CaseResult Unrunnable(const TestCase& c, bool strict) {
  if (!c.problem.empty()) return {Verdict::kError, 0, c.problem + "\n", true};
  CaseResult r{Verdict::kNoExpected, 0, ""};
  if (strict) r.details = "no expected file beside the deck (--strict)\n";
  return r;
}

CaseResult Judge(const TestCase& c, const Child& child, double limit, const std::string& out,
                 const std::string& err, const std::string& abs_deck, bool bless) {
  CaseResult r;
  const ChildResult& cr = child.result();
  if (!cr.started || cr.timed_out || cr.exit_code != 0) {
    r = JudgeExit(c, child, limit, err, abs_deck);
  } else {
    std::string why;
    std::optional<std::string> actual = ReadWholeFile(out, why);
    r = actual ? CompareOutput(c, *actual, bless)
               : CaseResult{Verdict::kError, 0, "cannot read the run's output: " + why + "\n"};
  }
  r.seconds = child.seconds();
  return r;
}

}  // namespace csmp::cli
