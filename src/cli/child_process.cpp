#include "cli/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace csmp::cli {

namespace {

// In the child, between fork and exec: only async-signal-safe calls. Its own
// process group, so that the kill at the deadline reaches anything it started.
[[noreturn]] void ExecChild(const ChildSpec& spec, char* const* argv) {
  setpgid(0, 0);
  int out = open(spec.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int err = open(spec.err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int in = open("/dev/null", O_RDONLY);
  if (out < 0 || err < 0 || in < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 || dup2(in, 0) < 0 ||
      chdir(spec.dir.c_str()) != 0)
    _exit(127);
  execv(spec.program.c_str(), argv);
  _exit(127);
}

}  // namespace

Child::Child(const ChildSpec& spec, std::chrono::duration<double> limit) {
  std::vector<std::string> words{spec.program};
  words.insert(words.end(), spec.args.begin(), spec.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  start_ = std::chrono::steady_clock::now();
  deadline_ = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(limit);
  pid_ = fork();
  if (pid_ < 0) {
    result_.why = std::string("cannot start a process: ") + std::strerror(errno);
    done_ = true;
    end_ = start_;
    return;
  }
  if (pid_ == 0) ExecChild(spec, argv.data());
  setpgid(pid_, pid_);  // also here, so that the group exists before any kill
  result_.started = true;
}

bool Child::Poll() {
  if (done_) return true;
  int status = 0;
  pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0 && std::chrono::steady_clock::now() >= deadline_) {
    kill(-pid_, SIGKILL);
    r = waitpid(pid_, &status, 0);
    result_.timed_out = true;
  }
  if (r == 0) return false;
  end_ = std::chrono::steady_clock::now();
  done_ = true;
  if (r < 0) {
    result_.why = std::string("cannot wait for the process: ") + std::strerror(errno);
  } else if (!result_.timed_out && WIFEXITED(status)) {
    result_.exit_code = WEXITSTATUS(status);
  } else if (!result_.timed_out && WIFSIGNALED(status)) {
    result_.signal = WTERMSIG(status);
  }
  return true;
}

void Child::Kill() {
  if (done_) return;
  kill(-pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  done_ = true;
  end_ = std::chrono::steady_clock::now();
}

double Child::seconds() const {
  auto until = done_ ? end_ : std::chrono::steady_clock::now();
  return std::chrono::duration<double>(until - start_).count();
}

std::string SelfExecutable(const char* argv0) {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) return self.string();
  return std::filesystem::absolute(argv0, ec).string();
}

}  // namespace csmp::cli
