#include "cli/test_command.hpp"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <thread>

#include "base/cpus.hpp"
#include "cli/child_process.hpp"
#include "cli/junit.hpp"
#include "cli/output_file.hpp"
#include "cli/test_cases.hpp"
#include "cli/test_outcome.hpp"
#include "cli/usage_errors.hpp"

namespace csmp::cli {

namespace fs = std::filesystem;

namespace {

// A file that cannot be read is 74, as in every subcommand (docs/user-guide.md).
constexpr int kAllPassed = 0, kSomeFailed = 1, kUnreadable = 74;

// The children have process groups of their own (so that a deadline kills all
// they started), which also keeps a terminal's Ctrl-C from reaching them: on
// SIGINT or SIGTERM the suite kills them itself before it ends.
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void OnInterrupt(int sig) { g_interrupted = sig; }

void CatchInterrupts() {
  struct sigaction sa {};
  sa.sa_handler = OnInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string DisplayName(const TestCase& c) {
  if (c.kind == ExpectedKind::kCsv) return c.deck + " (csv)";
  if (c.kind == ExpectedKind::kJson) return c.deck + " (json)";
  return c.deck;
}

std::string Format(ExpectedKind k) {
  return k == ExpectedKind::kCsv ? "csv" : k == ExpectedKind::kJson ? "json" : "table";
}

bool Fails(const CaseResult& r) {
  return r.verdict != Verdict::kOk && (r.verdict != Verdict::kNoExpected || !r.details.empty());
}

// One deck's child: its folder (the working folder, where PREPARE files and
// plots land), its output files, the process.
struct Running {
  size_t index;
  std::string dir, abs_deck;
  double limit;
  std::unique_ptr<Child> child;
};

Running Start(const TestCase& c, size_t index, const std::string& root, const std::string& self,
              double timeout) {
  Running r{index, root + "/" + std::to_string(index), fs::absolute(c.deck).string(),
            c.options.timeout > 0 ? c.options.timeout : timeout, nullptr};
  std::error_code ec;
  fs::create_directories(r.dir, ec);
  ChildSpec spec{
      self, {"run", r.abs_deck, "--format", Format(c.kind)}, r.dir, r.dir + "/out", r.dir + "/err"};
  spec.args.insert(spec.args.end(), c.options.run_args.begin(), c.options.run_args.end());
  r.child = std::make_unique<Child>(spec, std::chrono::duration<double>(r.limit));
  return r;
}

void PrintLine(const TestCase& c, const CaseResult& r) {
  char took[32];
  std::snprintf(took, sizeof took, "%.2f s", r.seconds);
  std::cout << DisplayName(c) << ": " << (r.blessed ? "blessed" : VerdictName(r.verdict));
  if (r.verdict != Verdict::kNoExpected && r.verdict != Verdict::kError)
    std::cout << " (" << took << ")";
  if (r.blessed) std::cout << ", rewrote " << c.expected;
  std::cout << "\n" << std::flush;
}

// Runs the cases, at most `jobs` children at a time; prints each line in the
// cases' order as soon as it and all before it are known.
std::vector<CaseResult> RunAll(const std::vector<TestCase>& cases, const TestArgs& args,
                               const std::string& self, const std::string& root) {
  std::vector<CaseResult> results(cases.size());
  std::vector<bool> known(cases.size(), false);
  std::vector<Running> running;
  size_t next = 0, printed = 0;
  int jobs = args.jobs > 0 ? args.jobs : UsableCpus();
  while (printed < cases.size()) {
    if (g_interrupted) {
      for (Running& r : running) r.child->Kill();
      return {};
    }
    while (next < cases.size() && static_cast<int>(running.size()) < jobs) {
      const TestCase& c = cases[next];
      if (!c.problem.empty() || c.kind == ExpectedKind::kNone) {
        results[next] = Unrunnable(c, args.strict);
        known[next] = true;
      } else {
        running.push_back(Start(c, next, root, self, args.timeout));
      }
      ++next;
    }
    for (size_t k = 0; k < running.size();) {
      Running& r = running[k];
      if (!r.child->Poll()) {
        ++k;
        continue;
      }
      results[r.index] = Judge(cases[r.index], *r.child, r.limit, r.dir + "/out", r.dir + "/err",
                               r.abs_deck, args.bless);
      known[r.index] = true;
      running.erase(running.begin() + static_cast<long>(k));
    }
    for (; printed < cases.size() && known[printed]; ++printed)
      PrintLine(cases[printed], results[printed]);
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return results;
}

void PrintSummary(const std::vector<TestCase>& cases, const std::vector<CaseResult>& results,
                  double seconds) {
  size_t passed = 0, failed = 0, none = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const CaseResult& r = results[i];
    if (r.verdict == Verdict::kNoExpected && !Fails(r)) ++none;
    if (Fails(r)) {
      ++failed;
      std::cout << "\n" << DisplayName(cases[i]) << ": " << VerdictName(r.verdict) << "\n";
      std::istringstream in(r.details);
      for (std::string line; std::getline(in, line);) std::cout << "  " << line << "\n";
    } else if (r.verdict == Verdict::kOk) {
      ++passed;
    }
  }
  char took[32];
  std::snprintf(took, sizeof took, "%.2f s", seconds);
  std::cout << "\n" << passed << " passed, " << failed << " failed";
  if (none > 0) std::cout << ", " << none << " without expected output";
  std::cout << " (" << took << ")\n";
}

void List(const std::vector<TestCase>& cases) {
  for (const TestCase& c : cases) {
    std::cout << DisplayName(c) << ": ";
    if (!c.problem.empty())
      std::cout << "error: " << c.problem;
    else if (c.expected.empty())
      std::cout << "no expected output";
    else
      std::cout << c.expected;
    for (const std::string& w : c.options.run_args) std::cout << " " << w;
    if (c.options.compare.digits > 0) std::cout << " --digits " << c.options.compare.digits;
    if (c.options.compare.rtol > 0) std::cout << " --rtol " << c.options.compare.rtol;
    if (c.options.compare.atol > 0) std::cout << " --atol " << c.options.compare.atol;
    if (c.options.timeout > 0) std::cout << " --timeout " << c.options.timeout;
    std::cout << "\n";
  }
}

bool WriteJunit(const std::string& path, const std::vector<TestCase>& cases,
                const std::vector<CaseResult>& results, double seconds) {
  std::vector<JunitCase> jc;
  for (size_t i = 0; i < cases.size(); ++i) {
    std::string folder = fs::path(cases[i].deck).parent_path().string();
    std::replace(folder.begin(), folder.end(), '/', '.');
    jc.push_back({DisplayName(cases[i]), folder.empty() ? "csmp" : folder, &results[i]});
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << JunitReport(jc, seconds);
  f.close();
  return static_cast<bool>(f);
}

// The children's folders live under one temporary folder, removed at the end.
std::string MakeRoot() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/csmp-test-XXXXXX";
  return mkdtemp(pattern.data()) ? pattern : "";
}

}  // namespace

CLI::App* AddTestCommand(CLI::App& app, TestArgs& args, bool with_options) {
  CLI::App* cmd = app.add_subcommand(
      "test",
      "run every deck that has an expected output beside it and compare; exit 0 all "
      "passed, 1 any failed, 74 unreadable input");
  if (!with_options) return cmd;
  cmd->add_option("paths", args.paths, "decks or folders (default: the current folder)");
  cmd->add_option("-j,--jobs", args.jobs,
                  "decks run at once (default: one per processor csmp may use)")
      ->check(WholeNumber(1, 256));
  cmd->add_option("--timeout", args.timeout, "seconds a deck may run (default 60)")
      ->check(PositiveValue());
  cmd->add_option("--junit", args.junit, "also write a JUnit XML report to FILE");
  cmd->add_option("--filter", args.filter, "only the decks whose path matches REGEX");
  cmd->add_flag("--bless", args.bless, "rewrite the expected files from the current output");
  cmd->add_flag("--list", args.list, "show the decks, expected files and options; run nothing");
  cmd->add_flag("--strict", args.strict, "a deck without an expected output fails");
  return cmd;
}

int RunTests(const TestArgs& args, const char* argv0) {
  std::vector<std::string> errors;
  std::vector<std::string> paths = args.paths.empty() ? std::vector<std::string>{"."} : args.paths;
  std::vector<TestCase> cases = FindCases(paths, errors);
  for (const std::string& e : errors) std::cerr << "csmp: error: " << e << "\n";
  if (!args.filter.empty()) {
    std::regex re;
    try {
      re = std::regex(args.filter);
    } catch (const std::regex_error& e) {
      std::cerr << "csmp: error: --filter '" << args.filter << "': " << e.what() << "\n";
      return 64;
    }
    std::erase_if(cases, [&](const TestCase& c) { return !std::regex_search(c.deck, re); });
  }
  if (args.list) {
    List(cases);
    return errors.empty() ? kAllPassed : kUnreadable;
  }
  // A path that cannot be read, or a report that cannot be written, is answered before
  // any deck runs.
  if (!errors.empty()) return kUnreadable;
  std::string why;
  if (!args.junit.empty() && (fs::is_directory(args.junit) || !CanCreateBeside(args.junit, why))) {
    std::cerr << "csmp: error: cannot write '" << args.junit
              << "': " << (why.empty() ? "it is a directory" : why) << "\n";
    return kUnreadable;
  }
  std::string root = MakeRoot();
  if (root.empty()) {
    std::cerr << "csmp: error: cannot make a temporary folder for the runs\n";
    return kUnreadable;
  }
  auto start = std::chrono::steady_clock::now();
  CatchInterrupts();
  std::vector<CaseResult> results = RunAll(cases, args, SelfExecutable(argv0), root);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  fs::remove_all(root, ec);
  if (g_interrupted) {
    std::cerr << "csmp: interrupted; the running decks were killed\n";
    return 128 + g_interrupted;
  }
  PrintSummary(cases, results, seconds);
  bool unreadable = !errors.empty();
  bool failed = false;
  for (const CaseResult& r : results) unreadable |= r.unreadable, failed |= Fails(r);
  if (!args.junit.empty() && !WriteJunit(args.junit, cases, results, seconds)) {
    std::cerr << "csmp: error: cannot write '" << args.junit << "'\n";
    return kUnreadable;
  }
  return unreadable ? kUnreadable : failed ? kSomeFailed : kAllPassed;
}

}  // namespace csmp::cli
