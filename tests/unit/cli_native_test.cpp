// End to end: `csmp run --native` prints what the interpreter prints, byte for byte, on
// decks whose values are checked elsewhere against analytic solutions and published
// tables (the thesis, five CSTRs, the oscillator, FINISH, reruns, a failing run) and on
// every golden and model deck; a deck it does not cover runs interpreted after a note; the
// second run uses the cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

class Native : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = ::testing::TempDir() + "csmp-native-cache-" + std::to_string(::getpid());
    std::filesystem::remove_all(cache_);
    ::setenv("CSMP_CACHE_DIR", cache_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("CSMP_CACHE_DIR");
    std::filesystem::remove_all(cache_);
  }
  std::string cache_;
};

TEST_F(Native, PrintsWhatTheInterpreterPrints) {
  for (std::string deck : {"models/thesis/program1.csmp", "tests/golden/five_cstrs.csmp",
                           "tests/golden/oscillator.csmp", "tests/golden/finish_fall.csmp",
                           "tests/golden/reruns.csmp", "tests/golden/heat_chain.csmp",
                           "tests/golden/fails.csmp", "tests/golden/trial_domain.csmp"}) {
    for (std::string format : {"table", "csv"}) {
      Outcome interpreted = RunCsmp("run --format " + format + " " + deck);
      Outcome native = RunCsmp("run --native --format " + format + " " + deck);
      EXPECT_EQ(native.exit_code, interpreted.exit_code) << deck;
      EXPECT_EQ(native.out, interpreted.out) << deck << " " << format;
      EXPECT_EQ(native.err, interpreted.err) << deck;
    }
  }
}

// Every deck of tests/golden and models: the same bytes out, the same exit code and, but for
// the note that DYNAMIC stays interpreted, the same messages, as a table and as CSV. Seven of
// them have runs of repeated statements that native code makes loops of.
TEST_F(Native, EveryGoldenAndModelDeckPrintsWhatTheInterpreterPrints) {
  namespace fs = std::filesystem;
  std::vector<std::string> decks;
  for (const char* dir : {"tests/golden", "models"})
    for (const auto& f : fs::recursive_directory_iterator(fs::path(CSMP_SOURCE_DIR) / dir))
      if (f.path().extension() == ".csmp")
        decks.push_back(fs::relative(f.path(), CSMP_SOURCE_DIR).string());
  std::sort(decks.begin(), decks.end());
  ASSERT_GE(decks.size(), 80u);
  auto without_note = [](const std::string& err) {
    std::string kept;
    size_t at = 0;
    while (at < err.size()) {
      size_t end = err.find('\n', at);
      end = end == std::string::npos ? err.size() : end + 1;
      if (err.compare(at, 21, "csmp: note: --native:") != 0) kept += err.substr(at, end - at);
      at = end;
    }
    return kept;
  };
  for (const std::string& deck : decks)
    for (std::string format : {"table", "csv"}) {
      Outcome interpreted = RunCsmp("run --format " + format + " " + deck);
      Outcome native = RunCsmp("run --native --format " + format + " " + deck);
      EXPECT_EQ(native.exit_code, interpreted.exit_code) << deck;
      EXPECT_EQ(native.out, interpreted.out) << deck << " " << format;
      EXPECT_EQ(without_note(native.err), interpreted.err) << deck;
    }
}

TEST_F(Native, EveryMethodGivesTheInterpretersNumbers) {
  for (std::string method : {"RKS", "RKSDP", "MILNE", "STIFF", "RKSFX", "SIMP", "TRAPZ", "RECT"}) {
    Outcome interpreted =
        RunCsmp("run --format csv --method " + method + " tests/golden/trial_domain.csmp");
    Outcome native =
        RunCsmp("run --native --format csv --method " + method + " tests/golden/trial_domain.csmp");
    EXPECT_EQ(interpreted.exit_code, 0) << method << interpreted.err;
    EXPECT_EQ(native.exit_code, 0) << method << native.err;
    EXPECT_EQ(native.out, interpreted.out) << method;
  }
}

TEST_F(Native, SwitchesMemoryBlocksTablesAndFortranAreHandedBackToTheInterpreter) {
  for (std::string deck : {"tests/golden/switch_blocks.csmp", "tests/golden/step_lag.csmp",
                           "tests/golden/memory_blocks.csmp", "tests/golden/function_tables.csmp",
                           "tests/golden/fortran_calls.csmp", "tests/golden/chatter.csmp",
                           "tests/golden/random_blocks.csmp", "tests/golden/delay_loop.csmp",
                           "tests/golden/impuls_adaptive.csmp", "tests/golden/modint_modes.csmp",
                           "tests/golden/subscript_runtime.csmp", "models/ship_turn.csmp"}) {
    Outcome interpreted = RunCsmp("run --format csv " + deck);
    Outcome native = RunCsmp("run --native --format csv " + deck);
    EXPECT_EQ(native.exit_code, interpreted.exit_code) << deck;
    EXPECT_EQ(native.out, interpreted.out) << deck;
    EXPECT_EQ(native.err, interpreted.err) << deck;
  }
}

TEST_F(Native, ADeckWithJumpsRunsInterpretedAfterANote) {
  Outcome interpreted = RunCsmp("run --format csv tests/golden/implicit_loops.csmp");
  Outcome native = RunCsmp("run --native --format csv tests/golden/implicit_loops.csmp");
  EXPECT_EQ(native.exit_code, 0);
  EXPECT_EQ(native.out, interpreted.out);
  EXPECT_EQ(native.err,
            "csmp: note: --native: DYNAMIC is interpreted: it uses an implicit loop (IMPL) (in "
            "'X', line 6)\n" +
                interpreted.err);
  Outcome nosort = RunCsmp("run --native --format csv tests/golden/nosort_bang_bang.csmp");
  EXPECT_EQ(nosort.err.rfind("csmp: note: --native: DYNAMIC is interpreted: it has procedural "
                             "code (a PROCEDURE or NOSORT section)\n",
                             0),
            0u)
      << nosort.err;
  Outcome hex = RunCsmp("run --native --compat 360 --format csv tests/golden/decay.csmp");
  EXPECT_NE(hex.err.find("csmp: note: --native: DYNAMIC is interpreted: --compat 360 computes "
                         "in System/360 arithmetic\n"),
            std::string::npos)
      << hex.err;
}

TEST_F(Native, TheSecondRunTakesTheCodeFromTheCache) {
  Outcome first = RunCsmp("run --native --stats --format csv tests/golden/decay.csmp");
  Outcome second = RunCsmp("run --native --stats --format csv tests/golden/decay.csmp");
  EXPECT_NE(first.err.find(".so (compiled in "), std::string::npos) << first.err;
  EXPECT_NE(second.err.find(".so (from the cache)"), std::string::npos) << second.err;
  EXPECT_EQ(first.out, second.out);
  // A compiler that is not there does not matter once the code is made: the cache is
  // keyed by the compiler's name, so another name compiles again, and says it cannot.
  ::setenv("CSMP_CC", "/nonexistent/cc", 1);
  Outcome missing = RunCsmp("run --native --format csv tests/golden/decay.csmp");
  ::unsetenv("CSMP_CC");
  EXPECT_EQ(missing.exit_code, 0);
  EXPECT_EQ(missing.out, first.out);
  EXPECT_NE(missing.err.find("csmp: note: --native: DYNAMIC is interpreted: cannot run the C "
                             "compiler '/nonexistent/cc'"),
            std::string::npos)
      << missing.err;
}

}  // namespace
}  // namespace csmp::testing
