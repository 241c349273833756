// One csmp child process for `csmp test`: started with fork/exec, its stdout
// and stderr in files, waited for without blocking and killed at a deadline.
//
// A deck that hangs or crashes the interpreter takes only its child with it;
// the suite goes on (docs/regression.md).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace csmp::cli {

struct ChildSpec {
  std::string program;             ///< the executable (csmp itself)
  std::vector<std::string> args;   ///< argv[1..]
  std::string dir;                 ///< working folder of the child
  std::string out_path, err_path;  ///< where stdout and stderr go
};

struct ChildResult {
  bool started = false;
  bool timed_out = false;
  int exit_code = -1;  ///< when it exited
  int signal = 0;      ///< when a signal ended it (other than our kill at the deadline)
  std::string why;     ///< why it did not start
};

class Child {
 public:
  /// Forks and execs; on failure result().started is false and why says why.
  Child(const ChildSpec& spec, std::chrono::duration<double> limit);
  /// True once the child has ended (or was killed at its deadline); never blocks.
  bool Poll();
  /// Kills the child's process group now and reaps it (an interrupted suite).
  void Kill();
  const ChildResult& result() const { return result_; }
  double seconds() const;

 private:
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point start_, deadline_, end_;
  bool done_ = false;
  ChildResult result_;
};

/// The path of the running executable (/proc/self/exe, else argv0).
std::string SelfExecutable(const char* argv0);

}  // namespace csmp::cli
