// csmp command line: `csmp run DECK`, `csmp check DECK` (see docs/user-guide.md).
//
// The only place that prints: tables to stdout (or -o FILE), diagnostics to stderr.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>

#include "cli/exit_codes.hpp"
#include "cli/heap_reserve.hpp"
#include "cli/interrupt.hpp"
#include "cli/listing.hpp"
#include "cli/merge_command.hpp"
#include "cli/native_option.hpp"
#include "cli/output_file.hpp"
#include "cli/overrides.hpp"
#include "cli/plot_command.hpp"
#include "cli/progress.hpp"
#include "cli/read_file.hpp"
#include "cli/run_setup.hpp"
#include "cli/sweep_options.hpp"
#include "cli/test_command.hpp"
#include "cli/text.hpp"
#include "cli/usage_errors.hpp"
#include "compare/compare.hpp"
#include "driver/driver.hpp"
#include "driver/fortran_caller.hpp"
#include "driver/timer.hpp"
#include "eval/program.hpp"
#include "fortran/fortran.hpp"
#include "output/observer.hpp"
#include "output/prepare_writer.hpp"
#include "output/summary_writer.hpp"
#include "parse/parse_deck.hpp"
#include "sema/analyze.hpp"
#include "sweep/sweep.hpp"

namespace csmp::cli {

namespace {

/// The diagnostics from index `from` on (those before were printed already).
void PrintDiagnostics(const DiagnosticSink& diag, const SourceSet& sources, size_t from = 0) {
  std::cerr << RenderDiagnostics(diag, sources, from);
}

// Freeing the model of a large deck node by node costs about a fortieth of reading it
// (chain-10000: 28 M of 1.09 G instructions), and the process is about to end: the
// model a command still holds at its end is left to the exit, as compilers leave their
// syntax trees. It stays reachable from this pointer, so LeakSanitizer does not count it.
sema::Model* model_left_to_exit = nullptr;

struct ModelLeftToExit {
  std::optional<sema::Model>& model;
  ~ModelLeftToExit() {
    if (model && model_left_to_exit == nullptr)
      model_left_to_exit = new sema::Model(std::move(*model));
  }
};

// Reads, parses and analyzes a deck. Returns the exit code on failure.
int LoadModel(const CommonArgs& args, SourceSet& sources, DiagnosticSink& diag,
              std::optional<sema::Model>& model,
              std::unique_ptr<fortran::Library>* library = nullptr) {
  std::string why;
  std::optional<std::string> text = ReadWholeFile(args.deck, why);
  if (!text) {
    std::cerr << "csmp: error: cannot read deck '" << args.deck << "': " << why << "\n";
    return kExitIoError;
  }
  const std::string name = args.deck == "-" ? "<stdin>" : args.deck;
  // The front end needs up to 1.5 KiB of heap a card of 40-odd characters, about 36
  // bytes a byte of deck (docs/performance.md); twice that is reserved, of which only
  // what is touched becomes resident. The program's own, not LoadDeck's: the Python
  // module must leave its interpreter's heap as it finds it.
  ReserveHeap(text->size() * 64);
  return LoadDeck(name, std::move(*text), args, sources, diag, model, library);
}

/// The model's WRITE lines alone, for a stream beside a CSV or JSON table (which
/// they would corrupt), as the FORTRAN subprograms' records go there too.
class WriteLines final : public out::Observer {
 public:
  explicit WriteLines(std::ostream& os) : os_(os) {}
  void Begin(const out::RunInfo&) override {}
  void Row(double, std::span<const double>) override {}
  void End(const out::RunEnd&) override {}
  void Write(std::string_view record) override { os_ << record << '\n'; }

 private:
  std::ostream& os_;
};

// --xy X,Y: both names must be among the PREPARE (else PRINT) variables of one run.
bool CheckXyNames(const sema::Model& model, const std::vector<plot::XYRequest>& xy,
                  DiagnosticSink& diag) {
  bool ok = true;
  for (const plot::XYRequest& q : xy) {
    bool found = std::any_of(model.runs.begin(), model.runs.end(), [&](const sema::RunSpec& r) {
      const std::vector<sema::SymbolId>& vars =
          r.output.prepare.empty() ? r.print : r.output.prepare;
      auto has = [&](const std::string& n) {
        return n == model.symbols[model.System(sema::SystemVariable::kTime)].name ||
               std::any_of(vars.begin(), vars.end(),
                           [&](sema::SymbolId id) { return model.symbols[id].name == n; });
      };
      return has(q.x) && has(q.y);
    });
    if (!found) {
      diag.Error({}, fmt::format("--xy {},{}: no run has both '{}' and '{}' among its PREPARE or "
                                 "PRINT variables",
                                 q.x, q.y, q.x, q.y));
      ok = false;
    }
  }
  return ok;
}

// An output that is the deck itself (by inode, whatever the spelling) would replace it.
// Two spellings of one file, whether or not it exists yet.
bool SamePath(const std::string& a, const std::string& b) {
  std::error_code ec, ea, eb;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  const std::filesystem::path pa = std::filesystem::weakly_canonical(a, ea);
  const std::filesystem::path pb = std::filesystem::weakly_canonical(b, eb);
  return !ea && !eb && pa == pb;
}

bool NotTheDeck(const char* what, const std::string& path, const std::string& deck,
                DiagnosticSink& diag) {
  std::error_code ec;
  if (path.empty() || deck == "-" || !std::filesystem::equivalent(path, deck, ec)) return true;
  diag.Error({}, fmt::format("{} '{}' is the deck itself: csmp will not write over its input", what,
                             path));
  return false;
}

// Everything about the command line that needs the deck, before any run starts.
int CheckAgainstDeck(const CommonArgs& common, const RunArgs& args, sema::Model& model,
                     const std::vector<SetValue>& sets, driver::Options& options,
                     DiagnosticSink& diag) {
  if (int rc = CheckModelOptions(model, sets, options, diag)) return rc;
  std::optional<std::vector<plot::XYRequest>> xy = ParseXy(args.plot.xy);
  if (!xy) return kExitUsage;
  bool ok = CheckXyNames(model, *xy, diag);
  ok = NotTheDeck("-o", args.output, common.deck, diag) && ok;
  bool has_prepare = std::any_of(model.runs.begin(), model.runs.end(),
                                 [](const sema::RunSpec& r) { return !r.output.prepare.empty(); });
  std::string prepare = PreparePath(args.prepare, args.output, common.deck);
  if (has_prepare) ok = NotTheDeck("the PREPARE file", prepare, common.deck, diag) && ok;
  if (has_prepare && !args.output.empty() && SamePath(prepare, args.output)) {
    diag.Error({}, fmt::format("-o and --prepare name the same file '{}': the table and the "
                               "PREPARE file need one each",
                               args.output));
    ok = false;
  }
  if (!ok) return kExitUsage;
  std::string why;
  if (has_prepare && std::filesystem::is_directory(prepare)) {
    diag.Error({}, fmt::format("cannot write '{}': it is a directory", prepare));
    return kExitIoError;
  }
  if (has_prepare && !CanCreateBeside(prepare, why)) {
    diag.Error({}, fmt::format("cannot write '{}': {}", prepare, why));
    return kExitIoError;
  }
  return kExitOk;
}

// The output files must differ from each other and from the deck.
int CheckOutputPaths(const CommonArgs& common, const RunArgs& args, DiagnosticSink& diag) {
  const std::string& summary = args.sweep.summary;
  if (summary.empty()) return kExitOk;
  bool ok = NotTheDeck("--summary", summary, common.deck, diag);
  std::error_code ec;
  if (!args.output.empty() &&
      (summary == args.output || std::filesystem::equivalent(summary, args.output, ec))) {
    diag.Error({}, fmt::format("--summary '{}' is also the -o file", summary));
    ok = false;
  }
  return ok ? kExitOk : kExitUsage;
}

// What makes two shards' outputs belong to one sweep: the deck's text and every option
// that shapes the output (not the file names, --shard or --jobs).
std::string ShardFingerprint(const SourceFile& deck, const RunArgs& args,
                             const CommonArgs& common) {
  std::string text;
  for (uint32_t line = 1; line <= deck.line_count(); ++line) {
    text += deck.Line(line);
    text += '\n';
  }
  std::string o = fmt::format(
      "format={};method={};relerr={};abserr={};listing={};"
      "allow-unset={};free-form={};summary-only={};samples={};seed={};"
      "design={};runs={}",
      args.format, args.method, args.relerr, args.abserr, args.listing, common.allow_unset,
      common.free_form, args.sweep.summary_only, args.sweep.samples, args.sweep.seed,
      args.sweep.design, args.sweep.runs);
  for (const std::string& s : args.sets) o += ";set=" + s;
  for (const std::string& s : args.sweep.sweeps) o += ";sweep=" + s;
  for (const std::string& s : args.sweep.zips) o += ";zip=" + s;
  for (const std::string& s : args.sweep.dists) o += ";dist=" + s;
  return sweep::Fingerprint(text, o);
}

// FILE.shard beside every file a shard wrote, for csmp merge.
int WriteManifests(const std::vector<std::pair<std::string, std::string>>& written,
                   const SourceFile& deck, const CommonArgs& common, const RunArgs& args,
                   const sweep::Request& request, const sweep::Plan& plan,
                   const driver::JobResult& result) {
  sweep::Manifest m;
  m.fingerprint = ShardFingerprint(deck, args, common);
  m.shard = *request.shard;
  m.runs = plan.size();
  m.selection = request.runs;
  m.executed = result.indices;
  for (const auto& [path, format] : written) {
    m.format = format;
    OutputFile out;
    std::string why;
    const std::string mpath = ManifestPath(path);
    if (!out.Open(mpath, why)) {
      std::cerr << "csmp: error: cannot write '" << mpath << "': " << why << "\n";
      return kExitIoError;
    }
    out.stream() << sweep::WriteManifest(m);
    if (!out.Commit(why)) {
      std::cerr << "csmp: error: cannot write '" << mpath << "': " << why << "\n";
      return kExitIoError;
    }
  }
  return kExitOk;
}

int Run(const CommonArgs& common, const RunArgs& args) {
  SourceSet sources;
  DiagnosticSink diag;
  std::optional<sema::Model> model;
  ModelLeftToExit keep{model};
  driver::Options options;
  std::vector<SetValue> sets;
  sweep::Request request;
  if (!CheckOptions(args, options, sets, request, diag)) {
    PrintDiagnostics(diag, sources);
    return kExitUsage;
  }
  std::unique_ptr<fortran::Library> library;
  int rc = LoadModel(common, sources, diag, model, &library);
  if (rc == kExitOk) rc = CheckAgainstDeck(common, args, *model, sets, options, diag);
  std::optional<sweep::Plan> plan;
  if (rc == kExitOk && args.sweep.any()) rc = PlanSweep(*model, request, options, plan, diag);
  if (rc == kExitOk) rc = CheckOutputPaths(common, args, diag);
  if (rc != kExitOk) {
    PrintDiagnostics(diag, sources);
    return rc;
  }
  Executable compiled = Compile(*model, library.get(), options);
  const eval::Program& program = compiled.program;
  if (args.dump_program) std::cerr << eval::Disassemble(program, *model);
  std::unique_ptr<native::Code> native_code;
  if (args.native)
    native_code = UseNativeCode(compiled.program, options.s360, args.stats, std::cerr);

  InstallInterruptHandlers(&std::cout);
  OutputFile file;
  if (!args.output.empty()) {
    std::string why;
    if (!file.Open(args.output, why)) {
      std::cerr << "csmp: error: cannot write '" << args.output << "': " << why << "\n";
      return kExitIoError;
    }
    if (file.temporary() != args.output) RemoveOnInterrupt(file.temporary());
  }
  std::ostream& os = args.output.empty() ? std::cout : file.stream();
  const bool tables = !args.sweep.summary_only;
  if (args.listing && tables) os << TranslatorListing(sources.Get(0), *model);
  std::unique_ptr<out::Observer> writer = !tables                 ? nullptr
                                          : args.format == "csv"  ? out::MakeCsvWriter(os)
                                          : args.format == "json" ? out::MakeJsonWriter(os)
                                                                  : out::MakeTableWriter(os);
  // PREPARE variables go to their own file; --plot keeps the rows for gnuplot.
  std::vector<out::Observer*> observers;
  if (writer) observers.push_back(writer.get());
  WriteLines write_lines(std::cerr);
  if (args.format != "table" && tables) observers.push_back(&write_lines);
  OutputFile summary_file;
  std::unique_ptr<out::Observer> summary;
  if (!args.sweep.summary.empty()) {
    std::string why;
    if (!summary_file.Open(args.sweep.summary, why)) {
      std::cerr << "csmp: error: cannot write '" << args.sweep.summary << "': " << why << "\n";
      return kExitIoError;
    }
    if (summary_file.temporary() != args.sweep.summary) RemoveOnInterrupt(summary_file.temporary());
    summary = SummaryIsJson(args.sweep.summary) ? out::MakeSummaryJsonWriter(summary_file.stream())
                                                : out::MakeSummaryCsvWriter(summary_file.stream());
    observers.push_back(summary.get());
  }
  std::unique_ptr<out::PrepareWriter> prepare;
  bool has_prepare = std::any_of(model->runs.begin(), model->runs.end(),
                                 [](const sema::RunSpec& r) { return !r.output.prepare.empty(); });
  if (has_prepare) {
    std::string path = PreparePath(args.prepare, args.output, common.deck);
    prepare = std::make_unique<out::PrepareWriter>(path, common.deck);
    RemoveOnInterrupt(fmt::format("{}.{}.tmp", path, ::getpid()));  // PrepareWriter's name
    observers.push_back(prepare.get());
  }
  std::unique_ptr<plot::Collector> collector;
  if (!args.plot.dir.empty()) {
    collector = std::make_unique<plot::Collector>(DeckStem(common.deck));
    observers.push_back(collector.get());
  }
  out::TeeObserver tee(observers);
  // The progress line goes to stderr only when it is a terminal; the table is unaffected.
  std::unique_ptr<ProgressObserver> progress;
  if (ProgressWanted(args.output.empty()))
    progress = std::make_unique<ProgressObserver>(tee, stderr);
  out::Observer& shown = progress ? static_cast<out::Observer&>(*progress) : tee;
  InterruptObserver observer(shown);
  // What was found before the runs (warnings: they passed) is said before they start.
  PrintDiagnostics(diag, sources);
  const size_t said = diag.diagnostics().size();
  driver::JobResult result = driver::RunAll(*model, program, sources, options, observer, diag);
  os.flush();
  PrintDiagnostics(diag, sources, said);
  if (args.stats) {
    for (size_t i = 0; i < result.stats.size(); ++i) {
      const solve::Stats& s = result.stats[i];
      std::cerr << "run " << result.indices[i] << ": steps " << s.steps << ", rhs evaluations "
                << s.rhs_evals << ", failed steps " << s.failed_steps << ", restarts " << s.restarts
                << ", switching events " << s.events;
      if (s.failed_evals > 0) std::cerr << ", failed trial evaluations " << s.failed_evals;
      if (!s.jacobian.empty())
        std::cerr << ", jacobian evaluations " << s.jac_evals << " (" << s.jacobian << ")";
      if (s.check_deviation >= 0)
        std::cerr << fmt::format(
            ", jacobian check: largest deviation {:.3g} at row {} column {}, TIME {:.6g} "
            "({} entries at a kink skipped)",
            s.check_deviation, s.check_row + 1, s.check_column + 1, s.check_time, s.check_skipped);
      std::cerr << "\n";
    }
  }
  if (!args.output.empty()) {
    std::string why;
    if (!file.Commit(why)) {
      std::cerr << "csmp: error: cannot write '" << args.output << "': " << why << "\n";
      return kExitIoError;
    }
  }
  if (summary) {
    std::string why;
    if (!summary_file.Commit(why)) {
      std::cerr << "csmp: error: cannot write '" << args.sweep.summary << "': " << why << "\n";
      return kExitIoError;
    }
  }
  if (prepare && !prepare->error().empty()) {
    std::cerr << "csmp: error: " << prepare->error() << "\n";
    return kExitIoError;
  }
  if (request.shard) {
    std::vector<std::pair<std::string, std::string>> written;  // file, format
    if (!args.output.empty() && tables) written.emplace_back(args.output, args.format);
    if (summary)
      written.emplace_back(args.sweep.summary,
                           SummaryIsJson(args.sweep.summary) ? "summary-json" : "summary-csv");
    if (prepare && prepare->written())
      written.emplace_back(PreparePath(args.prepare, args.output, common.deck), "prepare");
    if (int mrc = WriteManifests(written, sources.Get(0), common, args, request, *plan, result))
      return mrc;
  }
  if (collector) {
    if (int plot_rc = DrawPlots(collector->data(), args.plot)) return plot_rc;
  }
  return result.failed_runs > 0 ? kExitSolverFailed : kExitOk;
}

int Check(const CommonArgs& common) {
  SourceSet sources;
  DiagnosticSink diag;
  std::optional<sema::Model> model;
  ModelLeftToExit keep{model};
  int rc = LoadModel(common, sources, diag, model);
  // What `run` refuses before any run, `check` refuses too.
  if (rc == kExitOk && !driver::CheckTimers(*model, {}, diag)) rc = kExitDeckError;
  PrintDiagnostics(diag, sources);
  if (rc != kExitOk) return rc;
  auto list = [&](const char* title, const std::vector<sema::Equation>& eqs) {
    std::cout << title << ":";
    for (const std::string& name : ComputedNames(*model, eqs)) std::cout << " " << name;
    std::cout << "\n";
  };
  std::cout << (common.deck == "-" ? "<stdin>" : common.deck) << ": ok, " << model->runs.size()
            << " run" << (model->runs.size() == 1 ? "" : "s") << ", " << model->integrators.size()
            << " integrator" << (model->integrators.size() == 1 ? "" : "s") << "\n";
  list("INITIAL", model->initial);
  list("DYNAMIC", model->dynamic);
  std::cout << "INTEGRATORS:";
  for (const sema::Integrator& in : model->integrators)
    std::cout << " " << model->symbols[in.state].name;
  std::cout << "\n";
  list("TERMINAL", model->terminal);
  return kExitOk;
}

struct CompareArgs {
  std::string expected, actual;
  compare::Options options;
};

// `csmp compare EXPECTED ACTUAL`: exit 0 equal, 1 different; a file that cannot be
// read is 74 and one that is not a table 65, as for a deck, so that every subcommand
// shares one table of exit codes (docs/user-guide.md). A script still tells a
// difference (1) from a broken input (>= 64).
int Compare(const CompareArgs& args) {
  constexpr int kSame = 0, kDifferent = 1;
  SourceSet sources;
  DiagnosticSink diag;
  std::optional<compare::Listing> listings[2];
  const std::string* paths[2] = {&args.expected, &args.actual};
  for (int k = 0; k < 2; ++k) {
    std::string why;
    std::optional<std::string> text = ReadWholeFile(*paths[k], why);
    if (!text) {
      std::cerr << "csmp: error: cannot read '" << *paths[k] << "': " << why << "\n";
      return kExitIoError;
    }
    uint32_t id = sources.Add(SourceFile(*paths[k], std::move(*text)));
    listings[k] = compare::ReadListing(sources, id, diag);
  }
  PrintDiagnostics(diag, sources);
  if (!listings[0] || !listings[1]) return kExitDeckError;
  compare::Comparison result = compare::Compare(*listings[0], *listings[1], args.options);
  std::cout << compare::Report(result, args.expected, args.actual);
  return result.equal() ? kSame : kDifferent;
}

}  // namespace

// CLI11 says "A subcommand is required" for `csmp frob`: name the word instead.
bool UnknownSubcommand(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '\0') return false;
  const std::string first = argv[1];
  if (first[0] == '-') {  // before any subcommand only --help and --version are known
    if (first == "--help" || first == "-h" || first == "--version") return false;
    std::cerr << "csmp: error: unknown option '" << first.substr(0, first.find('='))
              << "' for 'csmp': a subcommand comes first (run, check, compare, plot, test, "
                 "merge)\n";
    return true;
  }
  const std::vector<std::string> known = {"run", "check", "compare", "plot", "test", "merge"};
  const std::string word = argv[1];
  if (std::find(known.begin(), known.end(), word) != known.end()) return false;
  std::cerr << "csmp: error: unknown subcommand '" << word
            << "' (run, check, compare, plot, test, merge)\n";
  std::string near = ClosestName(word, known);
  if (!near.empty()) std::cerr << "csmp: note: did you mean '" << near << "'?\n";
  return true;
}

constexpr const char* kExitCodes =
    "exit codes (every subcommand): 0 ok; 1 a run failed numerically (compare: the tables "
    "differ); 64 bad command line; 65 the input has errors (deck, PREPARE file, table); 69 "
    "gnuplot missing or failed; 74 a file could not be read or written; 129, 130, 143 stopped "
    "by SIGHUP, SIGINT, SIGTERM (docs/user-guide.md)";

constexpr const char* kVersion = "csmp 0.1.0";

// The subcommands' option tables. Only the table of the subcommand named on the command
// line is built (the others are listed by name for --help): CLI11's options cost about
// 15 000 machine instructions each to make, and a small deck's whole run is a few
// milliseconds (docs/performance.md).
void AddCommonOptions(CLI::App* cmd, CommonArgs& common) {
  cmd->add_option("deck", common.deck, "the CSMP deck")->required();
  cmd->add_flag("--allow-unset", common.allow_unset,
                "CSMP's rule: a name never given a value is zero (warning, not error)");
  cmd->add_flag("--free-form", common.free_form, "read whole cards, not only columns 1-72");
}

void AddRunOptions(CLI::App* cmd, RunArgs& args) {
  cmd->add_option("--format", args.format, "table (CSMP's PRINT layout), csv or json")
      ->check(OneOf({"table", "csv", "json"}));
  cmd->add_option("-o,--output", args.output, "write the output to FILE instead of stdout");
  cmd->add_option("--set", args.sets, "NAME=VALUE: override a data or TIMER value in every run");
  cmd->add_option("--method", args.method, "integration method for every run (overrides METHOD)")
      ->check(NotEmpty());
  cmd->add_option("--relerr", args.relerr, "relative error bound for every state")
      ->check(NotEmpty());
  cmd->add_option("--abserr", args.abserr, "absolute error bound for every state")
      ->check(NotEmpty());
  cmd->add_option("--compat", args.compat,
                  "360: reproduce an old listing digit for digit (IBM System/360 short "
                  "hexadecimal arithmetic, CSMP's own RKS; docs/compat.md)");
  cmd->add_option("--jacobian", args.jacobian,
                  "METHOD STIFF's Jacobian: auto (default: exact, dense or sparse by size), "
                  "dense, sparse (KLU) or dq (CVODE's difference quotients)");
  cmd->add_flag("--jacobian-check", args.jacobian_check,
                "compare every exact Jacobian with central differences (--stats shows "
                "the largest disagreement)");
  cmd->add_flag("--stats", args.stats, "print solver statistics per run on stderr");
  cmd->add_flag("--dump-program", args.dump_program, "print the compiled program on stderr");
  cmd->add_flag("--native", args.native,
                "run DYNAMIC as machine code made by the system's C compiler (CSMP_CC, else "
                "cc), cached in CSMP_CACHE_DIR, else ~/.cache/csmp; same results");
  cmd->add_flag("--listing", args.listing,
                "print the translator listing (deck echo, output variable sequence) first");
  cmd->add_option("--prepare", args.prepare,
                  "write the PREPARE file to FILE (default: OUTPUT.prep, else DECK.prep "
                  "in the current folder)");
  cmd->add_option("--plot", args.plot.dir,
                  "draw the PREPARE'd (else PRINTed) variables as SVG and PNG into DIR "
                  "(gnuplot)");
  cmd->add_option("--xy", args.plot.xy,
                  "X,Y: also plot Y against X (with --plot); X,Y,EQUAL: same scale on both");
  cmd->add_option("--gnuplot", args.plot.gnuplot, "the gnuplot program (default: on PATH)");
  SweepArgs& sw = args.sweep;
  cmd->add_option("--sweep", sw.sweeps,
                  "NAME=v1,v2,... or NAME=LO:HI:N[:log]: run the deck for every value (several "
                  "--sweep: every combination)");
  cmd->add_option("--zip", sw.zips,
                  "NAME=LIST as for --sweep; all --zip lists are paired value by value");
  cmd->add_option("--samples", sw.samples, "N: run the deck at N points drawn from the --dist");
  cmd->add_option("--seed", sw.seed, "S: the seed of the --samples (default 0)");
  cmd->add_option("--dist", sw.dists,
                  "NAME=uniform(A,B), normal(MU,SD), lognormal(MU,SD) or triangular(A,M,B)");
  cmd->add_option("--design", sw.design, "random (default) or lhs (Latin hypercube)");
  cmd->add_option("--runs", sw.runs, "LIST: execute only these runs of the sweep (5,7-9)");
  cmd->add_option("--shard", sw.shard,
                  "I/N: execute the runs with (run - 1) mod N = I - 1; 'slurm': I and N of "
                  "the Slurm array task");
  cmd->add_option("--summary", sw.summary,
                  "FILE: one row per run (end, min, max of every PRINT variable); JSON if "
                  "FILE ends in .json, else CSV");
  cmd->add_flag("--summary-only", sw.summary_only, "write the --summary only, no tables");
  cmd->add_option("--jobs", sw.jobs,
                  "N: runs executed at once (default: every processor csmp may use)");
}

void AddCompareOptions(CLI::App* cmd, CompareArgs& args) {
  cmd->add_option("expected", args.expected, "the expected table")->required();
  cmd->add_option("actual", args.actual, "the table to check")->required();
  CLI::Option* digits =
      cmd->add_option("--digits", args.options.digits,
                      "significant digits to compare (default: those printed in EXPECTED)")
          ->check(WholeNumber(1, 17));
  cmd->add_option("--rtol", args.options.rtol, "relative tolerance instead of digits")
      ->check(PositiveValue())
      ->excludes(digits);
  cmd->add_option("--atol", args.options.atol, "absolute tolerance (also for zeros)")
      ->check(PositiveValue());
  cmd->add_flag("--exact", args.options.exact,
                "the printed digits must agree exactly: ACTUAL rounded to the digits compared "
                "is EXPECTED's number (no half-unit slack)")
      ->excludes("--rtol")
      ->excludes("--atol");
}

int Main(int argc, char** argv) {
  // `csmp --version` alone needs none of the command line's tables: building them costs
  // as much as the rest of the start-up (docs/performance.md).
  if (argc == 2 && std::string_view(argv[1]) == "--version") {
    std::cout << kVersion << "\n";
    return kExitOk;
  }
  if (UnknownSubcommand(argc, argv)) return kExitUsage;
  // UnknownSubcommand has made sure that argv[1], if anything, is a subcommand or --help.
  const std::string_view chosen = argc > 1 ? argv[1] : "";
  CLI::App app{"csmp: runs IBM CSMP (S/360 CSMP, CSMP III) simulation decks"};
  app.footer(kExitCodes);
  app.require_subcommand(1);
  app.set_version_flag("--version", kVersion);
  CommonArgs common;
  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "translate and run a deck, print its output");
  if (chosen == "run") {
    AddCommonOptions(run_cmd, common);
    AddRunOptions(run_cmd, run);
  }
  PlotArgs plot_args;
  std::string plot_file;
  CLI::App* plot_cmd = app.add_subcommand("plot", "draw the runs of a PREPARE file as SVG and PNG");
  if (chosen == "plot") {
    plot_cmd->add_option("file", plot_file, "the PREPARE file (csmp run writes DECK.prep)")
        ->required();
    plot_cmd->add_option("dir", plot_args.dir, "the folder for the images")->required();
    plot_cmd->add_option("--xy", plot_args.xy,
                         "X,Y: also plot Y against X; X,Y,EQUAL: same scale on both axes");
    plot_cmd->add_option("--gnuplot", plot_args.gnuplot, "the gnuplot program (default: on PATH)");
  }
  CLI::App* check_cmd = app.add_subcommand("check", "parse, check and sort a deck; run nothing");
  if (chosen == "check") AddCommonOptions(check_cmd, common);
  CompareArgs cmp;
  CLI::App* compare_cmd =
      app.add_subcommand("compare",
                         "compare two printed tables (listing or CSV); exit 0 equal, "
                         "1 different, 65 not a table, 74 unreadable");
  if (chosen == "compare") AddCompareOptions(compare_cmd, cmp);
  std::string merge_output;
  std::vector<std::string> merge_shards;
  CLI::App* merge_cmd = app.add_subcommand(
      "merge", "join the outputs of csmp run --shard into what one unsharded run writes");
  if (chosen == "merge") {
    merge_cmd->add_option("output", merge_output, "the merged file")->required();
    merge_cmd
        ->add_option("shards", merge_shards, "the shards' files (each with FILE.shard beside it)")
        ->required();
  }
  TestArgs test_args;
  CLI::App* test_cmd = AddTestCommand(app, test_args, chosen == "test");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that CLI11 prints itself; the others are
    // usage errors in csmp's words, exit 64 (CLI11's own codes are 105-109).
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? kExitOk : kExitUsage;
    const CLI::App* sub = nullptr;
    for (const CLI::App* s : {run_cmd, plot_cmd, check_cmd, compare_cmd, test_cmd, merge_cmd})
      if (argc > 1 && s->get_name() == argv[1]) sub = s;
    std::cerr << UsageErrorText(e, sub);
    return kExitUsage;
  }
  if (*run_cmd) return Run(common, run);
  if (*compare_cmd) return Compare(cmp);
  if (*plot_cmd) return PlotFile(plot_file, plot_args);
  if (*merge_cmd) return MergeShards(merge_output, merge_shards);
  if (*test_cmd) return RunTests(test_args, argv[0]);
  return Check(common);
}

}  // namespace csmp::cli

int main(int argc, char** argv) { return csmp::cli::Main(argc, argv); }
