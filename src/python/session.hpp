// The Python module's C++ side, free of Python: a deck loaded as `csmp run` loads it, and
// a job run as `csmp run` runs it (cli/run_setup.hpp), with every run's rows collected
// for NumPy and every observer call recorded for the listing, CSV and JSON texts.
// module.cpp binds these to Python (docs/python.md).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "cli/run_setup.hpp"
#include "driver/driver.hpp"
#include "driver/run_recorder.hpp"
#include "output/observer.hpp"
#include "sema/model.hpp"

namespace csmp::python {

/// A deck read, parsed and analyzed once, for its names and values; every run reads its
/// text again, so that a run sees exactly what `csmp run` would (and the deck stays as
/// loaded whatever a run's --set or sweep does to its copy).
struct LoadedDeck {
  std::string name, text;
  cli::CommonArgs common;
  SourceSet sources;
  DiagnosticSink diag;
  std::optional<sema::Model> model;
  int rc = 0;  ///< cli exit code: kExitOk or kExitDeckError
};
std::shared_ptr<LoadedDeck> LoadDeck(std::string name, std::string text, bool allow_unset,
                                     bool free_form);

/// One run as the observer saw it: its header, rows (TIME and the PRINT values) and end.
struct RunData {
  out::RunInfo info;
  std::vector<double> times;
  std::vector<double> values;  ///< row-major: times.size() x info.columns.size()
  std::vector<std::string> writes;
  out::RunEnd end;
  bool ended = false;
  std::optional<solve::Stats> stats;
};

/// Keeps every run's rows (unless told not to: --summary-only).
class Collector final : public out::Observer {
 public:
  explicit Collector(bool keep_rows) : keep_rows_(keep_rows) {}
  void Begin(const out::RunInfo& run) override;
  void Row(double time, std::span<const double> values) override;
  void Write(std::string_view record) override;
  void End(const out::RunEnd& end) override;
  std::vector<RunData>& runs() { return runs_; }

 private:
  bool keep_rows_;
  std::vector<RunData> runs_;
  std::vector<std::string> pending_;  ///< records before a run's Begin (they belong to it)
};

/// What a job left: the exit code `csmp run` would give, the diagnostics, the runs.
struct JobOutput {
  int rc = 0;
  SourceSet sources;
  DiagnosticSink diag;
  std::vector<RunData> runs;
  /// Every observer call, replayed into the table, CSV and JSON writers on demand.
  std::shared_ptr<driver::RunRecorder> recorder;
  std::string summary_csv;  ///< what --summary FILE.csv holds
  bool interrupted = false;
  /// The diagnostics of reading the deck again, diag.diagnostics()[load_begin, load_end):
  /// the same as when it was loaded.
  size_t load_begin = 0, load_end = 0;
  /// native=True that could not be honoured: why DYNAMIC was interpreted.
  std::string native_note;
};

/// Runs the deck with `args` as `csmp run` would. The runs go on another thread while
/// this one calls `poll` every 20 ms; when it returns true the runs stop after their
/// current step (out.interrupted). C++ exceptions of the runs are rethrown here.
void RunDeck(const LoadedDeck& deck, const cli::RunArgs& args, bool keep_rows,
             const std::function<bool()>& poll, JobOutput& out);

/// The recorded job through one of the command line's writers: "table", "csv", "json".
std::string Replay(const driver::RunRecorder& recorder, const std::string& format);

}  // namespace csmp::python
