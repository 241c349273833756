// End to end: printed PRINT tables and full diagnostic texts of the real binary.
//
// tests/golden/NAME.expected.txt is the table `csmp run tests/golden/NAME.csmp` must
// print, character for character, written by hand from the layout rules in
// docs/output.md with values that are exact (see each deck's comment cards).
// tests/errors/NAME.err is the exact stderr of `csmp run tests/errors/NAME.csmp`;
// its first line is "exit: N", the exit code expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

namespace fs = std::filesystem;

// The NAME of every dir/NAME<ext> (ext may have two dots: ".expected.txt").
std::vector<std::string> Cases(const std::string& dir, const std::string& ext) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(CSMP_SOURCE_DIR) / dir)) {
    std::string file = e.path().filename().string();
    if (file.size() > ext.size() && file.ends_with(ext))
      names.push_back(file.substr(0, file.size() - ext.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The first differing line, for a readable failure message.
std::string FirstDifference(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ea = !std::getline(a, la), eb = !std::getline(b, lb);
    if (ea && eb) return "identical";
    if (ea != eb || la != lb)
      return "line " + std::to_string(line) + ":\n  expected: " + (ea ? "<end>" : la) +
             "\n  actual:   " + (eb ? "<end>" : lb);
  }
}

TEST(Golden, PrintedTables) {
  // The hand-written tables, which `csmp test tests/golden` also checks (numbers only).
  std::vector<std::string> cases = Cases("tests/golden", ".expected.txt");
  ASSERT_GE(cases.size(), 2u);
  for (const std::string& name : cases) {
    std::string want =
        ReadFile(std::string(CSMP_SOURCE_DIR) + "/tests/golden/" + name + ".expected.txt");
    Outcome o = RunCsmp("run tests/golden/" + name + ".csmp");
    EXPECT_EQ(o.exit_code, 0) << name << ": " << o.err;
    EXPECT_EQ(o.err, "") << name;
    EXPECT_EQ(o.out, want) << name << ": " << FirstDifference(want, o.out);
  }
}

TEST(Golden, DiagnosticsOfBadDecks) {
  std::vector<std::string> cases = Cases("tests/errors", ".csmp");
  ASSERT_GE(cases.size(), 20u);
  for (const std::string& name : cases) {
    std::string expected =
        ReadFile(std::string(CSMP_SOURCE_DIR) + "/tests/errors/" + name + ".err");
    ASSERT_FALSE(expected.empty()) << name << ": no .err file";
    size_t nl = expected.find('\n');
    int exit_code = std::stoi(expected.substr(expected.find(':') + 1, nl));
    std::string want = expected.substr(nl + 1);
    Outcome o = RunCsmp("run tests/errors/" + name + ".csmp");
    EXPECT_EQ(o.exit_code, exit_code) << name;
    // A deck error (65) prints no table; a run that fails (1) prints it up to there.
    if (exit_code == 65) {
      EXPECT_EQ(o.out, "") << name << ": a bad deck prints no table";
    }
    EXPECT_EQ(o.err, want) << name << ": " << FirstDifference(want, o.err);
  }
}

// tests/errors/cli/NAME.args holds the arguments of one csmp command line (run from the
// source folder); NAME.err its exact stderr after an "exit: N" line. A command line
// refused before any run prints nothing on stdout and leaves no file in /tmp/csmp-cli.
TEST(Golden, CommandLineErrors) {
  std::vector<std::string> cases = Cases("tests/errors/cli", ".args");
  ASSERT_GE(cases.size(), 10u);
  const std::string dir = std::string(CSMP_SOURCE_DIR) + "/tests/errors/cli/";
  for (const std::string& name : cases) {
    std::string args = ReadFile(dir + name + ".args");
    while (!args.empty() && args.back() == '\n') args.pop_back();
    std::string expected = ReadFile(dir + name + ".err");
    ASSERT_FALSE(expected.empty()) << name << ": no .err file";
    size_t nl = expected.find('\n');
    int exit_code = std::stoi(expected.substr(expected.find(':') + 1, nl));
    std::string want = expected.substr(nl + 1);
    fs::remove_all("/tmp/csmp-cli");
    Outcome o = RunCsmp(args);
    EXPECT_EQ(o.exit_code, exit_code) << name;
    if (exit_code >= 64) {
      EXPECT_EQ(o.out, "") << name << ": a refused command line prints no table";
      EXPECT_FALSE(fs::exists("/tmp/csmp-cli")) << name << ": wrote a file";
    }
    EXPECT_EQ(o.err, want) << name << ": " << FirstDifference(want, o.err);
  }
}

TEST(Cli, UsageErrorsExit64) {
  Outcome o = RunCsmp("run tests/golden/decay.csmp --bogus");
  EXPECT_EQ(o.exit_code, 64);
  o = RunCsmp("run tests/golden/decay.csmp --set KK=2");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_EQ(o.err,
            "csmp: error: --set KK: 'KK' is not a name of this deck\n"
            "csmp: note: did you mean 'K'?\n");
  o = RunCsmp("run tests/golden/decay.csmp --set K");
  EXPECT_EQ(o.exit_code, 64);
  o = RunCsmp("run tests/golden/decay.csmp --format xml");
  EXPECT_EQ(o.exit_code, 64);
  o = RunCsmp("");
  EXPECT_EQ(o.exit_code, 64);
}

TEST(Cli, MissingDeckExits74) {
  Outcome o = RunCsmp("run tests/golden/no_such_deck.csmp");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_EQ(o.err,
            "csmp: error: cannot read deck 'tests/golden/no_such_deck.csmp': No such file or "
            "directory\n");
}

TEST(Cli, SetOverridesDataInEveryRun) {
  // Y = 2*EXP(-K*TIME) with K set to 1 on the command line.
  Outcome o = RunCsmp("run --format csv --set K=1.0 tests/golden/decay.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 21u);
  EXPECT_EQ(csv.Value(0, "K"), 1.0);
  EXPECT_NEAR(csv.Value(20, "Y"), 2.0 * std::exp(-10.0), 1e-9);
}

TEST(Cli, OutputFileIsWholeOrAbsent) {
  std::string path = ::testing::TempDir() + "csmp_cli_out.csv";
  std::remove(path.c_str());
  Outcome o = RunCsmp("run --format csv -o '" + path + "' tests/golden/decay.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, "");
  Csv csv = ParseCsv(ReadFile(path));
  EXPECT_EQ(csv.rows.size(), 21u);
  std::remove(path.c_str());
  // A deck with errors writes nothing at all.
  o = RunCsmp("run --format csv -o '" + path + "' tests/errors/undefined_name.csmp");
  EXPECT_EQ(o.exit_code, 65);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(Cli, JsonHasEveryRun) {
  Outcome o = RunCsmp("run --format json tests/golden/sweep.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  nlohmann::json doc = nlohmann::json::parse(o.out);
  ASSERT_EQ(doc["runs"].size(), 3u);
  const double k[] = {0.5, 1.0, 1.5};
  for (size_t r = 0; r < 3; ++r) {
    const auto& run = doc["runs"][r];
    EXPECT_EQ(run["varied"]["K"].get<double>(), k[r]);
    ASSERT_EQ(run["rows"].size(), 7u);
    const auto& last = run["rows"][6];
    EXPECT_EQ(last[0].get<double>(), 3.0);  // TIME
    EXPECT_NEAR(last[1].get<double>(), std::exp(-k[r] * 3.0), 1e-8);
  }
}

TEST(Cli, CheckPrintsTheSortedOrder) {
  Outcome o = RunCsmp("check tests/golden/euler.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("DYNAMIC: RATE"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("INTEGRATORS: Y"), std::string::npos) << o.out;
}

}  // namespace
}  // namespace csmp::testing

namespace csmp::testing {
namespace {

TEST(Cli, NumericalFailureNamesRunTimeAndStatement) {
  Outcome o = RunCsmp("run tests/golden/fails.csmp");
  EXPECT_EQ(o.exit_code, 1);
  // Y = 1 + (2/3)(1 - (1-t)^1.5) while t <= 1; rows up to TIME .75 are printed.
  EXPECT_NE(o.out.find("       .750000       1.5833       .50000"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("       1.00000 "), std::string::npos) << o.out;
  const std::string head =
      "tests/golden/fails.csmp:8:1: error: run 1: simulation failed at TIME = ";
  ASSERT_EQ(o.err.rfind(head, 0), 0u) << o.err;
  double t = std::strtod(o.err.c_str() + head.size(), nullptr);
  // The square root fails only past TIME 1: the trial points beyond it are stepped
  // around until the step cannot get closer, within DELMIN (1E-7 here) of TIME 1.
  EXPECT_GE(t, 1.0);
  EXPECT_LE(t, 1.0 + 1e-6);
  EXPECT_NE(o.err.find(": 'R' is NaN\n"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("tests/golden/fails.csmp:4:4: note: 'R' becomes NaN here\n"
                       "    4 |    R = SQRT(1.0 - TIME)\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.out.find("$$$ SIMULATION HALTED FOR ERROR  'R' is NaN  TIME  1.0"), std::string::npos)
      << o.out;
}

}  // namespace
}  // namespace csmp::testing

namespace csmp::testing {
namespace {

TEST(Cli, ProgressOnlyOnATerminal) {
  // Not a terminal (the golden tests check that stderr stays empty): nothing.
  Outcome plain = RunCsmp("run -o /dev/null tests/golden/sweep.csmp");
  EXPECT_EQ(plain.err, "");
  // On a pseudo-terminal made by script(1), with the table going to a file.
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  std::string cmd = std::string("cd '") + CSMP_SOURCE_DIR + "' && TERM=xterm script -qec \"'" +
                    CSMP_BINARY + "' run -o /dev/null tests/golden/sweep.csmp\" /dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string seen;
  char buf[256];
  while (size_t n = fread(buf, 1, sizeof buf, p)) seen.append(buf, n);
  EXPECT_EQ(pclose(p), 0);
  EXPECT_NE(seen.find("csmp: run 1 of 3, TIME 0 of 3"), std::string::npos) << seen;
  EXPECT_NE(seen.find("csmp: run 3 of 3"), std::string::npos) << seen;
  EXPECT_NE(seen.find("\r\033[K"), std::string::npos) << "the line is erased at the end";
}

}  // namespace
}  // namespace csmp::testing

namespace csmp::testing {
namespace {

TEST(Cli, ListingShowsTheDeckAndTheSortedOrder) {
  Outcome o = RunCsmp("run --listing tests/golden/listing.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // Written by hand: the deck echoed one column right, then the sorted order.
  const std::string want =
      " $$$ csmp CSMP III INTERPRETER TRANSLATOR OUTPUT $$$\n"
      "\n"
      " * Statements out of order: sorted, E comes before B before A.\n"
      "    A = B + 1.0\n"
      "    B = 2.0*E\n"
      "    E = 3.0*TIME\n"
      "    Y = INTGRL(0.0, A)\n"
      " TIMER FINTIM=1.0\n"
      " PRINT Y\n"
      " END\n"
      " STOP\n"
      "\n"
      " OUTPUT VARIABLE SEQUENCE\n"
      " INITIAL     (none)\n"
      " DYNAMIC     E        B        A\n"
      " INTEGRATORS Y\n"
      " TERMINAL    (none)\n"
      "\n"
      " $$$ TRANSLATION TABLE CONTENTS $$$\n"
      " INTEGRATORS                                  1\n"
      " INITIAL STATEMENTS                           0\n"
      " DYNAMIC STATEMENTS                           3\n"
      " TERMINAL STATEMENTS                          0\n"
      " PARAMETERS, CONSTANTS AND INCONS             0\n"
      " RUNS                                         1\n"
      " $$$ END OF TRANSLATOR OUTPUT $$$\n"
      "\n";
  EXPECT_EQ(o.out.substr(0, want.size()), want);
  EXPECT_NE(o.out.find(" $$$ csmp CSMP III INTERPRETER EXECUTION OUTPUT $$$", want.size()),
            std::string::npos);
  EXPECT_EQ(RunCsmp("run --listing --format csv tests/golden/listing.csmp").exit_code, 64);
}

}  // namespace
}  // namespace csmp::testing

namespace csmp::testing {
namespace {

TEST(Cli, MethodOptionOverridesTheDeck) {
  // decay.csmp under --method rect at DELT 0.1: Euler's y(n+1) = y(n)*(1 - 0.5*0.1),
  // so at TIME 0.5*k (5k steps) Y = 2*0.95**(5k).
  Outcome o = RunCsmp("run --format csv --method rect --set DELT=0.1 tests/golden/decay.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 21u);
  for (size_t k = 0; k < csv.rows.size(); ++k)
    EXPECT_NEAR(csv.Value(k, "Y"), 2.0 * std::pow(0.95, 5.0 * static_cast<double>(k)), 1e-13);
  o = RunCsmp("run --method RKZ tests/golden/decay.csmp");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_EQ(o.err,
            "csmp: error: unknown --method 'RKZ' (RKS RKSDP MILNE STIFF RKSFX RECT TRAPZ SIMP "
            "ADAMS)\ncsmp: note: did you mean 'RKS'?\n");
}

}  // namespace
}  // namespace csmp::testing
