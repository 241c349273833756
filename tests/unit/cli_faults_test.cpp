// Fault injection for -o FILE: a full device, a read-only folder, a run stopped by
// SIGTERM or SIGKILL. FILE is written whole or not at all.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  fs::path dir =
      fs::path(::testing::TempDir()) / ("csmp_faults_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

size_t Entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// A run of several seconds: five million output rows.
const char* const kLongRun =
    "run tests/golden/decay.csmp --format csv --set FINTIM=1.0E4 "
    "--set PRDEL=2.0E-3";

TEST(Faults, FullDeviceIsAnIoError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  Outcome o = RunCsmp("run tests/golden/decay.csmp -o /dev/full");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_NE(o.err.find("cannot write '/dev/full'"), std::string::npos) << o.err;
}

TEST(Faults, ReadOnlyFolderLeavesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a read-only folder";
  fs::path dir = FreshDir("ro");
  ::chmod(dir.c_str(), 0555);
  Outcome o = RunCsmp("run tests/golden/decay.csmp -o '" + (dir / "out.txt").string() + "'");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_EQ(Entries(dir), 0u);
  ::chmod(dir.c_str(), 0755);
  fs::remove_all(dir);
}

// Shell words that wait (up to 20 s) until the run has written rows into its temporary
// file beside dir/out.csv, so that the signal comes during the run, whatever the load.
std::string WaitForRows(const fs::path& dir) {
  return "for i in $(seq 200); do [ -n \"$(find '" + dir.string() +
         "' -name '.out.csv.*' -size +0 2>/dev/null)\" ] && break; sleep 0.1; done; ";
}

// Starts a long run into dir/out.csv, sends `sig` once it is writing rows; returns the
// exit status.
int StopLongRun(const fs::path& dir, const char* sig, std::string& err) {
  std::string errfile = (dir.parent_path() / (dir.filename().string() + ".err")).string();
  std::string cmd = std::string("cd '") + CSMP_SOURCE_DIR + "' && ('" + CSMP_BINARY + "' " +
                    kLongRun + " -o '" + (dir / "out.csv").string() + "' 2>'" + errfile +
                    "' & pid=$!; " + WaitForRows(dir) + "kill -" + sig + " $pid; wait $pid)";
  int status = std::system(cmd.c_str());
  err = ReadFile(errfile);
  std::remove(errfile.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Faults, SigtermRemovesTheTemporaryFile) {
  fs::path dir = FreshDir("term");
  std::string err;
  EXPECT_EQ(StopLongRun(dir, "TERM", err), 143);
  EXPECT_EQ(err.rfind("csmp: interrupted at TIME ", 0), 0u) << err;
  EXPECT_EQ(Entries(dir), 0u) << "no FILE, no temporary file";
  fs::remove_all(dir);
}

TEST(Faults, SigkillNeverLeavesAPartialFile) {
  fs::path dir = FreshDir("kill");
  std::string err;
  StopLongRun(dir, "KILL", err);
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace csmp::testing
