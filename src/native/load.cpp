// The cache of compiled blocks: a shared object per distinct C source, named by the hash
// of the source and the compiler's command, made once with the system's C compiler and
// loaded with dlopen on every later run. A new object is written under a temporary name
// and renamed into place, so concurrent runs of the same deck and a compiler stopped
// half-way never leave a truncated object under the final name.
#include <dlfcn.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "native/native.hpp"

extern char** environ;

namespace csmp::native {

namespace {

// Part of every key: a change to what the generated code means (its entry point, the
// slot layout it assumes) makes the old objects unreachable instead of wrong.
constexpr const char* kAbi = "csmp-native-2";

uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// No -march: the code must give the interpreter's values on any machine that reads the
// cache; -ffp-contract=off: no fused multiply-add where the interpreter rounds twice. -O1:
// on this straight-line code it runs as fast as -O2 (chain-1000 under MILNE: the same
// instruction count within 0.01 %) and compiles in half the time.
const std::vector<std::string>& Flags() {
  static const std::vector<std::string> flags{
      "-O1", "-fPIC", "-shared", "-ffp-contract=off", "-fno-fast-math", "-w"};
  return flags;
}

std::string Compiler() {
  const char* cc = std::getenv("CSMP_CC");
  return cc != nullptr && *cc != '\0' ? cc : "cc";
}

/// The compiler's first line that says "error", else its first line.
std::string FirstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, first;
  while (std::getline(in, line)) {
    if (line.find("error") != std::string::npos) return line;
    if (first.empty()) first = line;
  }
  return first;
}

/// Runs the compiler on `c_file` into `so_file`, its messages into `log`. "" or the reason.
std::string RunCompiler(const std::string& cc, const std::string& c_file,
                        const std::string& so_file, const std::string& log) {
  std::vector<std::string> args{cc};
  args.insert(args.end(), Flags().begin(), Flags().end());
  args.insert(args.end(), {"-o", so_file, c_file, "-lm"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, cc.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return fmt::format("cannot run the C compiler '{}': {}", cc, std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      return fmt::format("lost the C compiler '{}': {}", cc, std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    return fmt::format("cannot run the C compiler '{}'", cc);
  std::string first = FirstLine(log);
  return fmt::format("the C compiler '{}' failed{}{}", cc, first.empty() ? "" : ": ", first);
}

}  // namespace

Code::~Code() {
  if (handle_ != nullptr) dlclose(handle_);
}

std::string CacheDirectory() {
  if (const char* d = std::getenv("CSMP_CACHE_DIR"); d != nullptr && *d != '\0') return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d != nullptr && *d != '\0')
    return std::string(d) + "/csmp";
  if (const char* d = std::getenv("HOME"); d != nullptr && *d != '\0')
    return std::string(d) + "/.cache/csmp";
  return "";
}

std::unique_ptr<Code> Load(const std::string& source, const std::string& cache_dir,
                           std::string& why) {
  namespace fs = std::filesystem;
  if (cache_dir.empty()) {
    why = "no cache directory (set CSMP_CACHE_DIR or HOME)";
    return nullptr;
  }
  const std::string cc = Compiler();
  std::string command = cc;
  for (const std::string& f : Flags()) command += " " + f;
  const uint64_t key = Fnv1a(fmt::format("{}\n{}\n{}", kAbi, command, source));
  const std::string path = fmt::format("{}/block-{:016x}.so", cache_dir, key);
  std::unique_ptr<Code> code(new Code);
  code->path_ = path;
  std::error_code ec;
  code->from_cache_ = fs::exists(path, ec);
  if (!code->from_cache_) {
    fs::create_directories(cache_dir, ec);
    if (ec) {
      why = fmt::format("cannot make the cache directory '{}': {}", cache_dir, ec.message());
      return nullptr;
    }
    // The source stays beside its object (block-KEY.c), for whoever wants to read it.
    const std::string tmp = fmt::format("{}.{}.tmp", path, ::getpid());
    const std::string c_file = path.substr(0, path.size() - 3) + ".c";
    {
      std::ofstream c(tmp + ".c");
      c << source;
      if (!c.flush()) {
        why = fmt::format("cannot write in the cache directory '{}'", cache_dir);
        fs::remove(tmp + ".c", ec);
        return nullptr;
      }
    }
    why = RunCompiler(cc, tmp + ".c", tmp + ".so", tmp + ".log");
    fs::remove(tmp + ".log", ec);
    if (why.empty()) fs::rename(tmp + ".c", c_file, ec);
    if (why.empty() && !ec) fs::rename(tmp + ".so", path, ec);
    if (why.empty() && ec) why = fmt::format("cannot write '{}': {}", path, ec.message());
    if (!why.empty()) {
      fs::remove(tmp + ".c", ec);
      fs::remove(tmp + ".so", ec);
      return nullptr;
    }
  }
  code->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (code->handle_ == nullptr) {
    const char* e = dlerror();
    why = fmt::format("cannot load '{}': {}", path, e != nullptr ? e : "?");
    return nullptr;
  }
  code->entry_ = reinterpret_cast<eval::NativeFn>(dlsym(code->handle_, "csmp_block"));
  if (code->entry_ == nullptr) {
    why = fmt::format("'{}' has no csmp_block", path);
    return nullptr;
  }
  return code;
}

}  // namespace csmp::native
