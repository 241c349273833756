// What `csmp run` does before any run starts, shared with the Python module
// (python/csmp_module.cpp): the deck read, parsed and analyzed; the options checked with
// the command line's messages; --set applied; the sweep planned; the model compiled.
// Nothing here prints: the diagnostics go to the sink, RenderDiagnostics gives their text.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "cli/overrides.hpp"
#include "cli/plot_command.hpp"
#include "cli/sweep_options.hpp"
#include "driver/driver.hpp"
#include "driver/fortran_caller.hpp"
#include "eval/program.hpp"
#include "fortran/fortran.hpp"
#include "sema/model.hpp"
#include "sweep/sweep.hpp"

namespace csmp::cli {

struct CommonArgs {
  std::string deck;
  bool allow_unset = false;
  bool free_form = false;
};

struct RunArgs {
  std::string format = "table";
  std::string output;
  std::vector<std::string> sets;
  std::string method;
  std::string relerr, abserr;  ///< as given: read like a RELERR/ABSERR card's value
  std::string compat;          ///< --compat 360
  std::string jacobian;        ///< --jacobian auto|dense|sparse|dq
  bool jacobian_check = false;
  bool stats = false;
  bool dump_program = false;
  bool native = false;  ///< --native: DYNAMIC as machine code
  bool listing = false;
  std::string prepare;  ///< --prepare FILE
  PlotArgs plot;        ///< --plot DIR, --xy, --gnuplot
  SweepArgs sweep;      ///< --sweep, --zip, --samples, ..., --shard, --summary, --jobs
};

/// The diagnostics as the command line prints them on stderr: in deck order (those
/// without a place first), GCC format with the card and a caret, the first 50 errors;
/// those from index `from` on (the ones before were shown already).
std::string RenderDiagnostics(const DiagnosticSink& diag, const SourceSet& sources,
                              size_t from = 0);

/// Parses and analyzes the deck `text` (named `name` in messages) into `model`, its
/// FORTRAN subprograms into `library`. Returns an exit code (kExitDeckError after errors).
int LoadDeck(const std::string& name, std::string text, const CommonArgs& args, SourceSet& sources,
             DiagnosticSink& diag, std::optional<sema::Model>& model,
             std::unique_ptr<fortran::Library>* library = nullptr);

/// The checks that need no deck; usage errors are reported before the deck is read.
bool CheckOptions(const RunArgs& args, driver::Options& options, std::vector<SetValue>& sets,
                  sweep::Request& request, DiagnosticSink& diag);

/// The options checked against the deck: --set applied (and echoed), the TIMER values
/// and --compat 360's methods checked. Returns an exit code (64 for an option's fault,
/// 65 for the deck's).
int CheckModelOptions(sema::Model& model, const std::vector<SetValue>& sets,
                      driver::Options& options, DiagnosticSink& diag);

/// The sweep of `request` planned against the deck into `plan` (options.runs points at
/// it) and echoed in the run headers. Returns an exit code.
int PlanSweep(sema::Model& model, const sweep::Request& request, driver::Options& options,
              std::optional<sweep::Plan>& plan, DiagnosticSink& diag);

/// The model compiled for driver::RunAll, its FORTRAN subprograms bound (options.fortran).
struct Executable {
  eval::Program program;
  std::unique_ptr<driver::FortranCaller> fortran;
};
Executable Compile(const sema::Model& model, fortran::Library* library, driver::Options& options);

}  // namespace csmp::cli
