// SIGINT, SIGTERM and SIGHUP during `csmp run`: the temporary files are removed,
// the table on stdout is flushed up to its last complete row, one line says where
// the run was, and csmp exits 128 + the signal (130, 143, 129).
//
// The handler only notes the signal; the next output row (or the end of a run)
// acts on it, so that no row is cut in half. A run that gives no row within two
// seconds, or a second signal, is stopped at once from the handler, then without
// flushing stdout (the C++ streams are not safe to touch there).
#pragma once

#include <ostream>
#include <string>

#include "output/observer.hpp"

namespace csmp::cli {

/// Installs the handlers; `table` is the stream flushed before leaving (stdout).
void InstallInterruptHandlers(std::ostream* table);

/// A file to remove if a signal stops the run (at most four are kept).
void RemoveOnInterrupt(const std::string& path);

/// Forwards everything to `inner`, records the TIME reached and acts on a signal
/// noted by the handler after each complete row.
class InterruptObserver final : public out::Observer {
 public:
  explicit InterruptObserver(out::Observer& inner) : inner_(inner) {}
  void Begin(const out::RunInfo& run) override;
  void Row(double time, std::span<const double> values) override;
  void OutRow(double time, std::span<const double> values) override;
  void Debug(const out::DebugDump& dump) override { inner_.Debug(dump); }
  void Write(std::string_view record) override { inner_.Write(record); }
  void End(const out::RunEnd& end) override;
  void Finish() override { inner_.Finish(); }

 private:
  out::Observer& inner_;
};

}  // namespace csmp::cli
