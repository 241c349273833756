// Driver: runs every run of a compiled model and feeds the output writers.
//
// For each RunSpec: data values are set, INITIAL and the integrator ICs are
// executed, STEP/RAMP switching times become solver breakpoints, the solver
// integrates to FINTIM, PRINT rows go to the observer at every PRDEL, TERMINAL
// runs at the end. Problems are reported to the DiagnosticSink.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"
#include "eval/program.hpp"
#include "output/observer.hpp"
#include "sema/model.hpp"
#include "solve/solver.hpp"

namespace csmp::driver {

struct Override {
  std::string name;  ///< a data name or a TIMER name
  double value = 0;
};

class FortranCaller;

/// The runs of a job, numbered 1 .. size() and made one at a time, so that a sweep of
/// 10^5 runs is never held whole: by default the deck's own (sema::Model::runs); a
/// command-line sweep is another (src/sweep).
class RunSource {
 public:
  virtual ~RunSource() = default;
  virtual size_t size() const = 0;
  /// Whether run `index` is executed (--runs, --shard); the others are skipped.
  virtual bool Selected(size_t index) const = 0;
  /// Whether run `index` continues run index - 1 (CONTINUE): it starts where that stopped.
  virtual bool ContinuesPrevious(size_t index) const = 0;
  virtual sema::RunSpec Run(size_t index) const = 0;
  /// The names shown as varied in every run's header, CSV columns and JSON keys.
  virtual std::vector<sema::SymbolId> VariedNames() const = 0;
};

struct Options {
  /// --set NAME=VALUE, applied to every run (the CLI has checked the names and also
  /// written the values into the model's runs: cli/overrides.hpp).
  std::vector<Override> overrides;
  /// The command-line settings that replace the deck's values ("--set FINTIM=1.0"),
  /// echoed after the deck's cards in every run's header (table and JSON).
  std::vector<std::string> echo;
  /// The deck's FORTRAN subprograms, bound to the program (eval::BindExternal);
  /// their runtime errors stop the run and are reported with their position.
  FortranCaller* fortran = nullptr;
  std::optional<sema::Method> method;    ///< --method, overrides METHOD cards
  std::optional<double> relerr, abserr;  ///< --relerr / --abserr for every state
  /// --jobs: runs executed at once on a pool of threads, each run's output and
  /// diagnostics recorded and passed on whole in run order, so that the observer and
  /// the sink see exactly what one thread gives them. A run that CONTINUEs another
  /// runs after it on the same thread; a deck with FORTRAN subprograms runs on one
  /// thread (their local and COMMON values carry from run to run, as on the 360).
  int jobs = 1;
  /// The runs to execute; null: every run of the deck.
  const RunSource* runs = nullptr;
  /// Whether JobResult::stats is filled (--stats); without it the memory a job holds
  /// does not grow with its runs.
  bool keep_stats = true;
  /// `--compat 360` (docs/compat.md): IBM System/360 short hexadecimal arithmetic for the
  /// model, its FORTRAN, TIME and the integration; CSMP's own RKS step schedule.
  bool s360 = false;
  /// Set from another thread to stop the job: the run in progress ends after its
  /// current step (RunEnd kFailed, "interrupted") and no further run starts.
  const std::atomic<bool>* stop = nullptr;
  /// --jacobian: METHOD STIFF's Newton matrix (docs/methods.md, "Jacobian").
  solve::JacobianMode jacobian = solve::JacobianMode::kAuto;
  /// --jacobian-check: the exact Jacobian compared with central differences (Stats).
  bool jacobian_check = false;
};

/// Under --compat 360: an error (located at the run's END card) for each run whose method
/// has no S/360 form (MILNE, STIFF, RKSDP); false if there was one.
bool CheckCompatMethods(const std::vector<sema::RunSpec>& runs, std::optional<sema::Method> method,
                        DiagnosticSink& diag);

/// Under --compat 360: an error for each value the deck gives (data, TIMER values, FUNCTION
/// table points, constants in its statements) beyond the largest System/360 short float
/// (about 7.2E+75), which the arithmetic could only make infinite; false if there was one.
/// Located at the value's card; a --set value (a name in `overrides`) has no place.
bool CheckCompatRange(const sema::Model& model, const std::vector<Override>& overrides,
                      DiagnosticSink& diag);

struct JobResult {
  int runs = 0;
  int failed_runs = 0;
  std::vector<solve::Stats> stats;  ///< per run executed, in order
  std::vector<size_t> indices;      ///< the number of each run executed (RunSource)
  bool stopped = false;             ///< Options::stop ended the job early
};

JobResult RunAll(const sema::Model& model, const eval::Program& program, const SourceSet& sources,
                 const Options& options, out::Observer& observer, DiagnosticSink& diag);

}  // namespace csmp::driver
