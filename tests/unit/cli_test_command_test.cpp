// End to end: `csmp test` on small decks written into a temporary folder, one
// test per outcome (ok, differs, failed run, timed out, unreadable expected
// file, bless) and per rule of docs/regression.md.
//
// The deck integrates a constant rate with RECT, which is exact: X = 2*TIME
// and Y = 1 + 2*TIME, so the expected tables below are worked by hand.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

namespace fs = std::filesystem;

const char* const kDeck =
    "PARAM A=2.0\n"
    "   X = A*TIME\n"
    "   Y = INTGRL(1.0, A)\n"
    "TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.5\n"
    "METHOD RECT\n"
    "PRINT X, Y\n"
    "END\n"
    "STOP\n";

const char* const kTable =
    "          TIME            X            Y\n"
    "            .0           .0       1.0000\n"
    "            .5       1.0000       2.0000\n"
    "           1.0       2.0000       3.0000\n";

class CsmpTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("csmp_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  std::string Read(const std::string& name) { return ReadFile((dir_ / name).string()); }

  // `csmp test ARGS` run inside the folder, so the decks are named relatively.
  Outcome Test(const std::string& args) {
    std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    std::string cmd = "cd '" + dir_.string() + "' && '" + CSMP_BINARY + "' test " + args + " >'" +
                      out + "' 2>'" + err + "' </dev/null";
    int status = std::system(cmd.c_str());
    Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(out), ReadFile(err)};
    fs::remove(out), fs::remove(err);
    return o;
  }

  fs::path dir_;
};

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CsmpTest, HandWorkedTablePasses) {
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt", kTable);
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_TRUE(o.out.rfind("ramp.csmp: ok (", 0) == 0) << o.out;
  EXPECT_TRUE(Has(o.out, "\n1 passed, 0 failed (")) << o.out;
}

TEST_F(CsmpTest, DifferenceNamesRunVariableTimeAndDigits) {
  Write("ramp.csmp", kDeck);
  std::string table = kTable;
  table.replace(table.find("2.0000\n"), 7, "2.0001\n");  // Y at TIME .5
  Write("ramp.expected.txt", table);
  Outcome o = Test(".");
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_TRUE(o.out.rfind("ramp.csmp: differs (", 0) == 0) << o.out;
  EXPECT_TRUE(Has(o.out,
                  "\nramp.csmp: differs\n  run 1, Y, TIME .5: expected 2.0001, actual "
                  "2.0000 (4 of 5 digits agree)\n  1 of 6 values differ\n"))
      << o.out;
  EXPECT_TRUE(Has(o.out, "\n0 passed, 1 failed (")) << o.out;
  // At 4 digits, from the expected file's header, they are equal.
  Write("ramp.expected.txt", "# csmp-test: --digits 4\n" + table);
  EXPECT_EQ(Test("").exit_code, 0);
}

TEST_F(CsmpTest, FailedRunShowsItsMessagesWithTheDeckAsNamed) {
  Write("bad.csmp", "   Y = INTGRL(0.0, RATE)\nTIMER FINTIM=1.0\nPRINT Y\nEND\nSTOP\n");
  Write("bad.expected.txt", kTable);
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_TRUE(o.out.rfind("bad.csmp: failed (", 0) == 0) << o.out;
  EXPECT_TRUE(Has(o.out, "  csmp run exited with 65\n  bad.csmp:1:")) << o.out;
  EXPECT_TRUE(Has(o.out, "'RATE'")) << o.out;
  EXPECT_FALSE(Has(o.out, dir_.string())) << "the child's absolute path is not shown";
}

TEST_F(CsmpTest, HangingDeckTimesOutAndTheSuiteGoesOn) {
  // A billion RECT steps: far longer than the limit.
  Write("slow.csmp",
        "   Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=1.0E9, DELT=1.0, PRDEL=1.0E9\nMETHOD RECT\n"
        "PRINT Y\nEND\nSTOP\n");
  Write("slow.expected.txt", kTable);
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt", kTable);
  auto start = std::chrono::steady_clock::now();
  Outcome o = Test("--timeout 0.5 --jobs 2");
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_LT(took, 20.0);
  EXPECT_TRUE(Has(o.out, "ramp.csmp: ok (")) << o.out;
  EXPECT_TRUE(Has(o.out, "slow.csmp: timed out (")) << o.out;
  EXPECT_TRUE(Has(o.out, "  still running after 0.5 s: killed\n")) << o.out;
  EXPECT_TRUE(Has(o.out, "\n1 passed, 1 failed (")) << o.out;
  // The deck's own limit, from its comment card, wins over --timeout.
  Write("slow.csmp", "* csmp-test: --timeout 0.2\n" + Read("slow.csmp"));
  EXPECT_TRUE(Has(Test("--timeout 600").out, "still running after 0.2 s")) << "own limit";
}

// True if some process has `part` in its command line.
bool ProcessRunning(const std::string& part) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::string cmdline = ReadFile((e.path() / "cmdline").string());
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(part) != std::string::npos && cmdline.find(" run ") != std::string::npos)
      return true;
  }
  return false;
}

TEST_F(CsmpTest, TerminatedSuiteKillsItsRunningDecks) {
  Write("slow.csmp",
        "   Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=1.0E9, DELT=1.0, PRDEL=1.0E9\nMETHOD RECT\n"
        "PRINT Y\nEND\nSTOP\n");
  Write("slow.expected.txt", kTable);
  std::string deck = (dir_ / "slow.csmp").string();
  std::string cmd = "cd '" + dir_.string() + "' && { '" + CSMP_BINARY +
                    "' test --timeout 600 >/dev/null 2>&1 & p=$!; sleep 0.5; kill -TERM $p; "
                    "wait $p; echo $? >rc; }";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Read("rc"), "143\n");  // 128 + SIGTERM
  EXPECT_FALSE(ProcessRunning(deck)) << "the deck's child outlived the suite";
}

TEST_F(CsmpTest, UnreadableExpectedFileIsALocatedErrorAndExitsTwo) {
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt", "# csmp-test: --digits 5\n  TIME  X  Y\n  .0  .0  1.OOOO\n");
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 74) << o.out << o.err;
  EXPECT_TRUE(Has(o.out, "ramp.csmp: error\n")) << o.out;
  EXPECT_TRUE(Has(o.out, "  ramp.expected.txt:3:11: error: '1.OOOO' is not a number\n")) << o.out;
  // A deck that cannot be read at all, named on the command line.
  o = Test("no_such.csmp");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_EQ(o.err, "csmp: error: cannot read 'no_such.csmp': No such file or directory\n");
}

TEST_F(CsmpTest, BlessRewritesOnlyDecksThatRunAndKeepsTheHeader) {
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt",
        "# worked by hand\n# csmp-test: --digits 3\n  TIME X Y\n  .0 .0 7.0\n");
  Write("bad.csmp", "   Y = INTGRL(0.0, RATE)\nTIMER FINTIM=1.0\nPRINT Y\nEND\nSTOP\n");
  Write("bad.expected.txt", "old\n");
  Outcome o = Test("--bless");
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;  // bad.csmp still fails
  EXPECT_TRUE(Has(o.out, "ramp.csmp: blessed (")) << o.out;
  EXPECT_TRUE(Has(o.out, ", rewrote ramp.expected.txt\n")) << o.out;
  EXPECT_TRUE(Has(o.out, "bad.csmp: failed (")) << o.out;
  EXPECT_EQ(Read("bad.expected.txt"), "old\n");
  std::string blessed = Read("ramp.expected.txt");
  EXPECT_EQ(blessed.rfind("# worked by hand\n# csmp-test: --digits 3\n $$$ csmp", 0), 0u)
      << blessed;
  EXPECT_TRUE(Has(blessed, "       1.00000       2.0000       3.0000\n")) << blessed;
  // Blessed again: nothing changes, and the suite passes without --bless.
  fs::remove(dir_ / "bad.csmp");
  EXPECT_TRUE(Has(Test("--bless").out, "ramp.csmp: ok ("));
  EXPECT_EQ(Test("").exit_code, 0);
}

TEST_F(CsmpTest, DeckCardOptionsSetTheRun) {
  // With A = 3: X = 3*TIME, Y = 1 + 3*TIME.
  Write("ramp.csmp", std::string("* csmp-test: --set A=3.0\n") + kDeck);
  Write("ramp.expected.txt", "  TIME  X  Y\n  .0  .0  1.0\n  .5  1.5  2.5\n  1.0  3.0  4.0\n");
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  Write("ramp.csmp", std::string("* csmp-test: --colour red\n") + kDeck);
  o = Test("");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_TRUE(Has(o.out, "  csmp-test options: '--colour red' is not an option")) << o.out;
}

TEST_F(CsmpTest, CsvAndJsonExpectedFiles) {
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.csv", "TIME,X,Y\n0,0,1\n0.5,1,2\n1,2,3\n");
  Write("ramp.expected.json",
        "{\"runs\":[{\"index\":1,\"count\":1,\"columns\":[\"TIME\",\"X\",\"Y\"],\n"
        "\"rows\":[[0,0,1],[0.5,1,2],[1,2,3]]}]}\n");
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_TRUE(Has(o.out, "ramp.csmp (csv): ok (")) << o.out;
  EXPECT_TRUE(Has(o.out, "ramp.csmp (json): ok (")) << o.out;
  Write("ramp.expected.json", "{\"runs\":[{\"columns\":[\"TIME\",\"X\"],\n  \"rows\":[[0,]]}]}");
  o = Test("");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_TRUE(Has(o.out, "  ramp.expected.json:2:14: error: not csmp's JSON output")) << o.out;
}

TEST_F(CsmpTest, ExpectedRunsTheDeckDoesNotMake) {
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt", std::string(kTable) + " $$$ SIMULATION HALTED\n" + kTable);
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 1) << o.out;
  EXPECT_TRUE(Has(o.out, "  run 2: in the expected file (line 6), not made by the deck\n"))
      << o.out;
}

TEST_F(CsmpTest, TwoDecksClaimingOneExpectedFile) {
  Write("ramp.csmp", kDeck);
  Write("ramp.csm", kDeck);
  Write("ramp.expected.txt", kTable);
  Outcome o = Test("");
  EXPECT_EQ(o.exit_code, 74) << o.out;
  EXPECT_TRUE(Has(o.out, "ramp.csm: error\n")) << o.out;
  EXPECT_TRUE(Has(o.out, "ramp.csmp: error\n")) << o.out;
  EXPECT_TRUE(Has(o.out,
                  "  expected file 'ramp.expected.txt' is claimed by several decks: "
                  "ramp.csm, ramp.csmp\n"))
      << o.out;
}

TEST_F(CsmpTest, NoExpectedOutputListFilterStrictAndDatByContent) {
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt", kTable);
  Write("other.dat", kDeck);                   // a deck: TIMER and END cards
  Write("numbers.dat", "1.0 2.0\n3.0 4.0\n");  // data, not a deck
  Outcome o = Test("--list");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.out, "other.dat: no expected output\nramp.csmp: ramp.expected.txt\n");
  o = Test("");
  EXPECT_EQ(o.exit_code, 0) << o.out;
  EXPECT_TRUE(Has(o.out, "other.dat: no expected output\n")) << o.out;
  EXPECT_TRUE(Has(o.out, "1 passed, 0 failed, 1 without expected output (")) << o.out;
  EXPECT_EQ(Test("--strict").exit_code, 1);
  o = Test("--filter '^ramp' --strict");
  EXPECT_EQ(o.exit_code, 0) << o.out;
  EXPECT_FALSE(Has(o.out, "other.dat")) << o.out;
}

TEST_F(CsmpTest, JunitReportValidatesAgainstTheSchema) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no xmllint (scripts/setup.sh installs libxml2-utils)";
  Write("ramp.csmp", kDeck);
  Write("ramp.expected.txt", kTable);
  Write("diff.csmp", kDeck);
  std::string table = kTable;
  Write("diff.expected.txt", table.replace(table.find("2.0000\n"), 7, "2.0001\n"));
  Write("garbled.csmp", kDeck);
  Write("garbled.expected.txt", "  TIME X Y\n  .0 .0 <1&0>\n");
  Write("bad.csmp", "   Y = INTGRL(0.0, RATE)\nTIMER FINTIM=1.0\nPRINT Y\nEND\nSTOP\n");
  Write("bad.expected.txt", kTable);
  Write("none.csmp", kDeck);
  Outcome o = Test("--junit report.xml");
  EXPECT_EQ(o.exit_code, 74) << o.out;
  std::string xml = Read("report.xml");
  EXPECT_TRUE(Has(xml,
                  "<testsuite name=\"csmp test\" tests=\"5\" failures=\"2\" errors=\"1\" "
                  "skipped=\"1\""))
      << xml;
  EXPECT_TRUE(Has(xml, "&apos;&lt;1&amp;0&gt;&apos; is not a number")) << xml;
  EXPECT_TRUE(Has(xml, "<failure message=\"csmp run exited with 65\" type=\"failed\">")) << xml;
  EXPECT_TRUE(Has(xml,
                  "<testcase name=\"none.csmp\" classname=\"csmp\" time=\"0.000\">\n"
                  "      <skipped message=\"no expected output\"/>"))
      << xml;
  std::string cmd = "xmllint --noout --schema '" + std::string(CSMP_SOURCE_DIR) +
                    "/tests/junit.xsd' '" + (dir_ / "report.xml").string() + "' 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << xml;
  // And the schema is not a formality: a testcase without its classname fails it.
  Write("broken.xml",
        "<testsuites><testsuite name=\"s\" tests=\"1\"><testcase name=\"t\"/>"
        "</testsuite></testsuites>\n");
  cmd = "xmllint --noout --schema '" + std::string(CSMP_SOURCE_DIR) + "/tests/junit.xsd' '" +
        (dir_ / "broken.xml").string() + "' 2>/dev/null";
  EXPECT_NE(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace csmp::testing
