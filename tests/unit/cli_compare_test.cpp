// End to end: `csmp compare` on files under tests/compare and on csmp's own
// output for the golden decks, with exit codes 0 equal, 1 different, 65 not a table, 74 unreadable
// (the exit codes every subcommand shares, docs/user-guide.md).
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

TEST(CliCompare, EqualListingsExitZero) {
  Outcome o = RunCsmp("compare tests/compare/two_runs_old.lst tests/compare/two_runs.out");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_NE(o.out.find("equal: 2 runs, 20 values compared\n"), std::string::npos) << o.out;
}

TEST(CliCompare, DifferenceExitsOneAndDigitsOption) {
  Outcome o = RunCsmp("compare tests/compare/two_runs.out tests/compare/digit5.out");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.out.substr(0, o.out.find('\n') + 1),
            "run 1, TIME .500000, X: expected .77880, actual .77881 (deviation 1e-05, 1 unit of "
            "digit 5)\n");
  EXPECT_EQ(
      RunCsmp("compare tests/compare/two_runs.out tests/compare/digit5.out --digits 4").exit_code,
      0);
  EXPECT_EQ(
      RunCsmp("compare tests/compare/two_runs.out tests/compare/digit5.out --rtol 2e-5").exit_code,
      0);
}

TEST(CliCompare, UnreadableInputExitsWithLocatedMessage) {
  Outcome o = RunCsmp("compare tests/compare/two_runs.out tests/compare/bad_number.out");
  EXPECT_EQ(o.exit_code, 65);
  EXPECT_EQ(o.out, "");
  EXPECT_EQ(o.err,
            "tests/compare/bad_number.out:5:22: error: '.8825O' is not a number\n"
            "    5 |        .250000       .8825O      -.44125\n"
            "      |                      ^\n");
  Outcome m = RunCsmp("compare tests/compare/no_such_file tests/compare/two_runs.out");
  EXPECT_EQ(m.exit_code, 74);
  EXPECT_EQ(m.err,
            "csmp: error: cannot read 'tests/compare/no_such_file': No such file or "
            "directory\n");
}

TEST(CliCompare, UsageErrors) {
  EXPECT_EQ(RunCsmp("compare tests/compare/two_runs.out").exit_code, 64);
  EXPECT_EQ(RunCsmp("compare a b --digits 4 --rtol 1e-3").exit_code, 64);
  EXPECT_EQ(RunCsmp("compare a b --digits 0").exit_code, 64);
}

// The hand-written golden tables against csmp's run of their decks, as a table
// and as CSV: the CSV is read back and compared at the table's printed digits.
TEST(CliCompare, GoldenTablesAgainstFreshRuns) {
  for (const char* name : {"table_rect", "reruns"}) {
    std::string csv = ::testing::TempDir() + "cli_compare_" + name + ".csv";
    std::string lst = ::testing::TempDir() + "cli_compare_" + name + ".out";
    std::string deck = std::string("tests/golden/") + name + ".csmp";
    ASSERT_EQ(RunCsmp("run " + deck + " --format csv -o '" + csv + "'").exit_code, 0) << name;
    ASSERT_EQ(RunCsmp("run " + deck + " -o '" + lst + "'").exit_code, 0) << name;
    std::string golden = std::string("tests/golden/") + name + ".expected.txt";
    Outcome t = RunCsmp("compare " + golden + " '" + lst + "'");
    EXPECT_EQ(t.exit_code, 0) << name << "\n" << t.out << t.err;
    Outcome c = RunCsmp("compare " + golden + " '" + csv + "'");
    EXPECT_EQ(c.exit_code, 0) << name << "\n" << c.out << c.err;
    std::remove(csv.c_str());
    std::remove(lst.c_str());
  }
  // reruns: 3 runs of 5 rows, X and Y.
  Outcome r = RunCsmp("compare tests/golden/reruns.expected.txt tests/golden/reruns.expected.txt");
  EXPECT_NE(r.out.find("equal: 3 runs, 30 values compared\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace csmp::testing
