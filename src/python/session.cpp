// The Python module's runs, without Python (see session.hpp).
#include "python/session.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/exit_codes.hpp"
#include "cli/native_option.hpp"
#include "driver/timer.hpp"
#include "output/prepare_writer.hpp"
#include "output/summary_writer.hpp"

namespace csmp::python {

std::shared_ptr<LoadedDeck> LoadDeck(std::string name, std::string text, bool allow_unset,
                                     bool free_form) {
  auto deck = std::make_shared<LoadedDeck>();
  deck->name = std::move(name);
  deck->text = std::move(text);
  deck->common = {deck->name, allow_unset, free_form};
  deck->rc =
      cli::LoadDeck(deck->name, deck->text, deck->common, deck->sources, deck->diag, deck->model);
  // What `csmp run` refuses before any run (a TIMER fault), loading refuses too, as
  // `csmp check` does.
  if (deck->rc == cli::kExitOk && !driver::CheckTimers(*deck->model, {}, deck->diag))
    deck->rc = cli::kExitDeckError;
  return deck;
}

void Collector::Begin(const out::RunInfo& run) {
  runs_.emplace_back();
  runs_.back().info = run;
  runs_.back().writes = std::move(pending_);
  pending_.clear();
}

void Collector::Row(double time, std::span<const double> values) {
  if (!keep_rows_) return;
  RunData& r = runs_.back();
  r.times.push_back(time);
  r.values.insert(r.values.end(), values.begin(), values.end());
}

void Collector::Write(std::string_view record) {
  (runs_.empty() || runs_.back().ended ? pending_ : runs_.back().writes).emplace_back(record);
}

void Collector::End(const out::RunEnd& end) {
  runs_.back().end = end;
  runs_.back().ended = true;
}

namespace {

// Runs RunAll on a thread of its own while the caller's thread polls for an interrupt.
driver::JobResult RunPolled(const sema::Model& model, const eval::Program& program,
                            const SourceSet& sources, driver::Options& options,
                            out::Observer& observer, DiagnosticSink& diag,
                            const std::function<bool()>& poll, bool& interrupted) {
  std::atomic<bool> stop{false};
  options.stop = &stop;
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  driver::JobResult result;
  std::thread worker([&] {
    try {
      result = driver::RunAll(model, program, sources, options, observer, diag);
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard lock(mu);
    done = true;
    cv.notify_one();
  });
  for (;;) {
    std::unique_lock lock(mu);
    if (cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) break;
    lock.unlock();
    if (!stop.load() && poll()) {
      stop.store(true);
      interrupted = true;
    }
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  return result;
}

}  // namespace

void RunDeck(const LoadedDeck& deck, const cli::RunArgs& args, bool keep_rows,
             const std::function<bool()>& poll, JobOutput& out) {
  driver::Options options;
  std::vector<cli::SetValue> sets;
  sweep::Request request;
  if (!cli::CheckOptions(args, options, sets, request, out.diag)) {
    out.rc = cli::kExitUsage;
    return;
  }
  std::optional<sema::Model> model;
  std::unique_ptr<fortran::Library> library;
  out.load_begin = out.diag.diagnostics().size();
  out.rc = cli::LoadDeck(deck.name, deck.text, deck.common, out.sources, out.diag, model, &library);
  out.load_end = out.diag.diagnostics().size();
  if (out.rc == cli::kExitOk) out.rc = cli::CheckModelOptions(*model, sets, options, out.diag);
  std::optional<sweep::Plan> plan;
  if (out.rc == cli::kExitOk && args.sweep.any())
    out.rc = cli::PlanSweep(*model, request, options, plan, out.diag);
  if (out.rc != cli::kExitOk) return;
  cli::Executable compiled = cli::Compile(*model, library.get(), options);
  std::unique_ptr<native::Code> native_code;
  if (args.native) {
    std::ostringstream note;
    native_code = cli::UseNativeCode(compiled.program, options.s360, false, note);
    out.native_note = note.str();
  }

  Collector collector(keep_rows);
  std::ostringstream summary_text;
  std::unique_ptr<out::Observer> summary = out::MakeSummaryCsvWriter(summary_text);
  std::vector<out::Observer*> observers{&collector, summary.get()};
  if (keep_rows) {
    out.recorder = std::make_shared<driver::RunRecorder>();
    observers.push_back(out.recorder.get());
  }
  out::TeeObserver tee(observers);
  driver::JobResult job = RunPolled(*model, compiled.program, out.sources, options, tee, out.diag,
                                    poll, out.interrupted);
  out.summary_csv = std::move(summary_text).str();
  out.runs = std::move(collector.runs());
  for (size_t i = 0; i < job.stats.size() && i < job.indices.size(); ++i) {
    for (RunData& r : out.runs)
      if (static_cast<size_t>(r.info.index) == job.indices[i]) r.stats = job.stats[i];
  }
  out.rc = job.failed_runs > 0 ? cli::kExitSolverFailed : cli::kExitOk;
}

std::string Replay(const driver::RunRecorder& recorder, const std::string& format) {
  std::ostringstream os;
  std::unique_ptr<out::Observer> writer = format == "csv"    ? out::MakeCsvWriter(os)
                                          : format == "json" ? out::MakeJsonWriter(os)
                                                             : out::MakeTableWriter(os);
  recorder.Replay(*writer);
  writer->Finish();
  return std::move(os).str();
}

}  // namespace csmp::python
