// The run command's preparation (see run_setup.hpp), moved out of main.cpp so that the
// Python module runs a deck exactly as `csmp run` does.
#include "cli/run_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <tuple>

#include "cli/exit_codes.hpp"
#include "cli/text.hpp"
#include "driver/timer.hpp"
#include "parse/parse_deck.hpp"
#include "plot/plot.hpp"
#include "sema/analyze.hpp"

namespace csmp::cli {

namespace {

// A deck that is not a deck at all (a binary file, say) would give thousands of
// errors: like a compiler, csmp shows the first ones and counts the rest.
constexpr int kMaxShownErrors = 50;

// The subprograms sema may resolve calls to, from the compiled library.
std::vector<sema::UserSubprogram> Subprograms(const fortran::Library& lib) {
  std::vector<sema::UserSubprogram> out;
  for (size_t id = 0; id < lib.size(); ++id) {
    const fortran::UnitInfo& u = lib.Info(id);
    sema::UserSubprogram s;
    s.name = u.name;
    s.is_function = u.kind == fortran::UnitKind::kFunction;
    s.loc = u.loc;
    for (const fortran::DummyInfo& d : u.dummies)
      s.array_sizes.push_back(!d.is_array           ? 0
                              : d.declared_size > 0 ? d.declared_size
                                                    : std::numeric_limits<size_t>::max());
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<sema::Method> ParseMethod(const std::string& name) {
  std::string upper = name;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  // The spellings are sema's, so the METHOD card and --method accept the same names.
  for (int m = static_cast<int>(sema::Method::kRks); m <= static_cast<int>(sema::Method::kAdams);
       ++m) {
    if (upper == sema::MethodName(static_cast<sema::Method>(m)))
      return static_cast<sema::Method>(m);
  }
  return std::nullopt;
}

// --relerr/--abserr X: a RELERR/ABSERR card's value, for every state. Zero is a value
// (pure absolute or pure relative control), as on the card.
bool ReadBound(const char* option, const std::string& text, std::optional<double>& into,
               DiagnosticSink& diag) {
  if (text.empty()) return true;
  double v = 0;
  std::string why;
  if (!ReadCardNumber(text, v, why)) {
    diag.Error({}, fmt::format("{} {}: {}", option, text, why));
    return false;
  }
  if (!why.empty()) diag.Warning({}, fmt::format("{} {}: {}", option, text, why));
  if (v < 0) {
    diag.Error({}, fmt::format("{} {}: an error bound must not be negative", option, text));
    return false;
  }
  into = v;
  return true;
}

}  // namespace

std::string RenderDiagnostics(const DiagnosticSink& diag, const SourceSet& sources, size_t from) {
  // In deck order, whichever stage found them (the card reader, the parser and
  // sema each report in turn); those without a place (the command line) first.
  std::vector<const Diagnostic*> sorted;
  for (size_t i = from; i < diag.diagnostics().size(); ++i)
    sorted.push_back(&diag.diagnostics()[i]);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    auto key = [](const Diagnostic* d) {
      return d->loc.valid() ? std::make_tuple(1u, d->loc.file, d->loc.line, d->loc.column)
                            : std::make_tuple(0u, 0u, 0u, 0u);
    };
    return key(a) < key(b);
  });
  std::string text;
  int errors = 0;
  for (const Diagnostic* p : sorted) {
    const Diagnostic& d = *p;
    if (d.severity == Severity::kError && ++errors > kMaxShownErrors) continue;
    if (errors > kMaxShownErrors) continue;  // and the warnings after them
    text += Render(d, sources);
  }
  if (errors > kMaxShownErrors)
    text += fmt::format("csmp: note: {} more error{} not shown\n", errors - kMaxShownErrors,
                        errors - kMaxShownErrors == 1 ? "" : "s");
  return text;
}

int LoadDeck(const std::string& name, std::string text, const CommonArgs& args, SourceSet& sources,
             DiagnosticSink& diag, std::optional<sema::Model>& model,
             std::unique_ptr<fortran::Library>* library) {
  uint32_t file = sources.Add(SourceFile(name, std::move(text)));
  deck::ReaderOptions reader;
  if (args.free_form) reader.last_column = 0;
  deck::CardDeck cards = deck::ReadCards(sources, file, diag, reader);
  if (cards.statements.empty() && cards.fortran.empty() && !diag.has_errors()) {
    // Nothing to check: "FINTIM is not set" would be true but beside the point.
    diag.Error({}, "the deck has no statements").subject = name;
    return kExitDeckError;
  }
  ast::Deck ast = parse::ParseDeck(cards, diag);
  // The statements' text and positions live on in the AST: the card images go
  // before sema, which needs as much memory again.
  std::vector<deck::LogicalStatement>().swap(cards.statements);
  sema::Options so;
  so.unset_is_zero = args.allow_unset;
  std::unique_ptr<fortran::Library> lib;
  if (!cards.fortran.empty()) {
    // The FORTRAN subprograms after STOP: compiled first, so that the model's
    // calls of them resolve (a subprogram with errors leaves its calls unknown).
    lib = fortran::Library::Compile(cards.fortran, diag);
    so.subprograms = lib ? Subprograms(*lib) : std::vector<sema::UserSubprogram>{};
    so.subprograms_failed = lib == nullptr;
  }
  // Analysis runs even after syntax errors, so that all independent errors show at once.
  model = sema::Analyze(std::move(ast), diag, so);
  if (library) *library = std::move(lib);
  if (diag.has_errors() || !model) return kExitDeckError;
  return kExitOk;
}

bool CheckOptions(const RunArgs& args, driver::Options& options, std::vector<SetValue>& sets,
                  sweep::Request& request, DiagnosticSink& diag) {
  bool ok = ParseSetValues(args.sets, sets, diag);
  ok = ReadSweepArgs(args.sweep, request, options.jobs, diag) && ok;
  options.keep_stats = args.stats;
  if (args.sweep.summary_only && !args.output.empty()) {
    diag.Error({}, "-o goes with the tables, which --summary-only leaves out");
    ok = false;
  }
  for (const SetValue& s : sets) {
    for (const std::vector<sweep::Axis>* axes : {&request.sweeps, &request.zips}) {
      for (const sweep::Axis& a : *axes) {
        if (a.name == s.name) {
          diag.Error({}, fmt::format("--set {} and a sweep of {} ({}) give {} two values", s.text,
                                     a.name, a.text, a.name));
          ok = false;
        }
      }
    }
    for (const sweep::Distribution& d : request.dists) {
      if (d.name == s.name) {
        diag.Error(
            {}, fmt::format("--set {} and --dist {} give {} two values", s.text, d.text, d.name));
        ok = false;
      }
    }
  }
  if (!args.method.empty()) {
    options.method = ParseMethod(args.method);
    if (!options.method) {
      Diagnostic& d =
          diag.Error({}, fmt::format("unknown --method '{}' (RKS RKSDP MILNE STIFF RKSFX RECT "
                                     "TRAPZ SIMP ADAMS)",
                                     args.method));
      std::string near = ClosestName(Upper(args.method), {"RKS", "RKSDP", "MILNE", "STIFF", "RKSFX",
                                                          "RECT", "TRAPZ", "SIMP", "ADAMS"});
      if (!near.empty()) DiagnosticSink::AddNote(d, {}, fmt::format("did you mean '{}'?", near));
      ok = false;
    }
  }
  if (!args.compat.empty()) {
    options.s360 = args.compat == "360";
    if (!options.s360) {
      diag.Error({}, fmt::format("unknown --compat '{}' (the one arithmetic reproduced is 360: "
                                 "IBM System/360 single precision, docs/compat.md)",
                                 args.compat));
      ok = false;
    }
  }
  if (!args.jacobian.empty()) {
    static const std::vector<std::pair<std::string, solve::JacobianMode>> kModes = {
        {"auto", solve::JacobianMode::kAuto},
        {"dense", solve::JacobianMode::kDense},
        {"sparse", solve::JacobianMode::kSparse},
        {"dq", solve::JacobianMode::kDq}};
    auto it = std::find_if(kModes.begin(), kModes.end(),
                           [&](const auto& m) { return m.first == args.jacobian; });
    if (it != kModes.end()) {
      options.jacobian = it->second;
    } else {
      Diagnostic& d = diag.Error(
          {}, fmt::format("unknown --jacobian '{}' (auto, dense, sparse or dq: METHOD STIFF's "
                          "Jacobian, docs/methods.md)",
                          args.jacobian));
      std::string near = ClosestName(Upper(args.jacobian), {"AUTO", "DENSE", "SPARSE", "DQ"});
      std::transform(near.begin(), near.end(), near.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (!near.empty()) DiagnosticSink::AddNote(d, {}, fmt::format("did you mean '{}'?", near));
      ok = false;
    }
  }
  options.jacobian_check = args.jacobian_check;
  if (args.listing && args.format != "table") {
    diag.Error({},
               fmt::format("--listing goes with the printed table, not --format {}", args.format));
    ok = false;
  }
  if (!args.plot.xy.empty() && args.plot.dir.empty()) {
    diag.Error({}, "--xy goes with --plot DIR");
    ok = false;
  }
  if (args.plot.gnuplot != PlotArgs{}.gnuplot && args.plot.dir.empty()) {
    diag.Error({}, "--gnuplot goes with --plot DIR");
    ok = false;
  }
  // Said before the runs, which may be long; the data and script are still written, and
  // the run ends with gnuplot's error (69) once they are.
  if (!args.plot.dir.empty() && !plot::GnuplotFound(args.plot.gnuplot))
    diag.Warning({}, fmt::format("gnuplot not found ('{}'{}): the runs go ahead and the plots' "
                                 "data and script are written to '{}', but not drawn",
                                 args.plot.gnuplot,
                                 args.plot.gnuplot.find('/') == std::string::npos ? " on PATH" : "",
                                 args.plot.dir));
  ok = ReadBound("--relerr", args.relerr, options.relerr, diag) && ok;
  ok = ReadBound("--abserr", args.abserr, options.abserr, diag) && ok;
  if (options.relerr && options.abserr && *options.relerr == 0 && *options.abserr == 0) {
    diag.Error({},
               "--relerr 0 with --abserr 0 leaves no error bound at all; give one of them "
               "a positive value");
    ok = false;
  }
  return ok;
}

int CheckModelOptions(sema::Model& model, const std::vector<SetValue>& sets,
                      driver::Options& options, DiagnosticSink& diag) {
  if (!ApplySetValues(model, sets, options.overrides, diag)) return kExitUsage;
  for (const SetValue& s : sets)
    options.echo.push_back("--set " + s.text + "  (in place of the deck's value)");
  // A located error is the deck's; one without a place comes from a --set value.
  auto deck_or_usage = [&] {
    bool from_deck = std::any_of(
        diag.diagnostics().begin(), diag.diagnostics().end(),
        [](const Diagnostic& d) { return d.severity == Severity::kError && d.loc.valid(); });
    return from_deck ? kExitDeckError : kExitUsage;
  };
  if (!driver::CheckTimers(model, {options.method, options.relerr, options.abserr}, diag))
    return deck_or_usage();
  if (options.s360 && !driver::CheckCompatMethods(model.runs, options.method, diag))
    return options.method ? kExitUsage : kExitDeckError;
  if (options.s360 && !driver::CheckCompatRange(model, options.overrides, diag))
    return deck_or_usage();
  return kExitOk;
}

int PlanSweep(sema::Model& model, const sweep::Request& request, driver::Options& options,
              std::optional<sweep::Plan>& plan, DiagnosticSink& diag) {
  plan = sweep::Plan::Make(model, request, diag);
  if (!plan) return kExitUsage;
  options.runs = &*plan;
  // Echoed after the deck's cards, as --set is: the header says what the run used.
  for (const sweep::Axis& a : request.sweeps) options.echo.push_back("--sweep " + a.text);
  for (const sweep::Axis& a : request.zips) options.echo.push_back("--zip " + a.text);
  for (const sweep::Distribution& d : request.dists) options.echo.push_back("--dist " + d.text);
  if (request.samples > 0)
    options.echo.push_back(fmt::format("--samples {} --seed {} --design {}", request.samples,
                                       request.seed,
                                       request.design == sweep::Design::kLhs ? "lhs" : "random"));
  return kExitOk;
}

Executable Compile(const sema::Model& model, fortran::Library* library, driver::Options& options) {
  Executable e{eval::Compile(model), nullptr};
  if (library) {
    e.fortran = std::make_unique<driver::FortranCaller>(*library, model);
    eval::BindExternal(e.program, e.fortran.get());
    options.fortran = e.fortran.get();
  }
  return e;
}

}  // namespace csmp::cli
