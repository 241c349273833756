// Drawing: takes the plot data and figures and gives, in a folder, the gnuplot
// data file and script (written whole: tmp + rename) and the images gnuplot
// draws from them. gnuplot runs as a child process in that folder.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plot/plot.hpp"

namespace csmp::plot {

namespace {

namespace fs = std::filesystem;

bool WriteWhole(const fs::path& path, const std::string& text, DiagnosticSink& diag) {
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (f) {
      std::error_code ec;
      fs::rename(tmp, path, ec);
      if (!ec) return true;
    }
  }
  std::error_code ignored;
  fs::remove(tmp, ignored);
  diag.Error(SourceLoc{},
             fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
  return false;
}

/// The program to run: a path as given, or the first executable on PATH.
std::optional<std::string> FindProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    if (::access(name.c_str(), X_OK) == 0) return name;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return std::nullopt;
}

/// Runs `program script` in `dir` with stdin from /dev/null and stdout and
/// stderr into `log`; returns the exit status (-1: could not start or killed).
int RunIn(const std::string& dir, const std::string& program, const std::string& script,
          const std::string& log) {
  pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    int in = ::open("/dev/null", O_RDONLY);
    int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || ::chdir(dir.c_str()) != 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execl(program.c_str(), program.c_str(), script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Tail(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

bool GnuplotFound(const std::string& gnuplot) { return FindProgram(gnuplot).has_value(); }

std::optional<WriteResult> WritePlots(const PlotData& data, const std::vector<Figure>& figures,
                                      const std::string& dir, const std::string& gnuplot,
                                      DiagnosticSink& diag) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    diag.Error(SourceLoc{},
               fmt::format("cannot create the plot folder '{}': {}", dir, ec.message()));
    return std::nullopt;
  }
  if (figures.empty()) {
    diag.Error(SourceLoc{}, "nothing to plot: no run has PREPARE or PRINT rows");
    return std::nullopt;
  }
  const fs::path folder(dir);
  const std::string dat = data.name + ".dat", gp = data.name + ".gp";
  DataFile file = MakeDataFile(data);
  if (!WriteWhole(folder / dat, file.text, diag) ||
      !WriteWhole(folder / gp, MakeScript(data, file, dat, figures), diag))
    return std::nullopt;
  std::optional<std::string> program = FindProgram(gnuplot);
  if (!program) {
    diag.Error(
        SourceLoc{},
        fmt::format("gnuplot not found ('{}'{}): install it (Debian: "
                    "apt-get install gnuplot-nox; scripts/setup.sh does), "
                    "then run 'gnuplot {}' in '{}'",
                    gnuplot, gnuplot.find('/') == std::string::npos ? " on PATH" : "", gp, dir));
    return std::nullopt;
  }
  const fs::path log = folder / (data.name + ".gnuplot.log");
  int rc = RunIn(dir, *program, gp, fs::absolute(log).string());
  if (rc != 0) {
    diag.Error(SourceLoc{}, fmt::format("gnuplot failed on '{}' (exit status {}): {}",
                                        (folder / gp).string(), rc, Tail(log)));
    return std::nullopt;
  }
  WriteResult result;
  for (const Figure& f : figures) {
    for (const char* ext : {".svg", ".png"}) {
      fs::path image = folder / (f.file + ext);
      if (!fs::exists(image) || fs::file_size(image) == 0) {
        diag.Error(SourceLoc{}, fmt::format("gnuplot did not draw '{}'", image.string()));
        return std::nullopt;
      }
      result.images.push_back(image.string());
    }
  }
  fs::remove(log, ec);
  return result;
}

}  // namespace csmp::plot
