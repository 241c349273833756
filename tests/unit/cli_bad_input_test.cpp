// Inputs that used to be taken wrongly and now run as documented (docs/user-guide.md,
// "Bad input"); the refused ones are the catalogue in tests/errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

namespace fs = std::filesystem;

std::string WriteDeck(const std::string& name, const std::string& text) {
  return WriteTempDeck(name + std::to_string(::getpid()) + ".csmp", text);
}

TEST(BadInput, SetReplacesAMultiValuedList) {
  Outcome o = RunCsmp("run tests/golden/sweep.csmp --set K=2 --format csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 7u);  // one run, TIME 0 to 3 by 0.5
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    EXPECT_EQ(csv.Value(r, "run"), 1.0);
    EXPECT_EQ(csv.Value(r, "K"), 2.0);
  }
  EXPECT_NEAR(csv.Value(6, "Y"), std::exp(-6.0), 1e-8);
}

// The echoed cards show what the run used: each --set after the deck's cards.
TEST(BadInput, SetValuesAreEchoedAfterTheCards) {
  Outcome t = RunCsmp("run tests/golden/decay.csmp --set FINTIM=1 --set K=0.25");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find(" PRINT Y\n --set FINTIM=1  (in place of the deck's value)\n"
                       " --set K=0.25  (in place of the deck's value)\n"),
            std::string::npos)
      << t.out;
  Outcome j = RunCsmp("run tests/golden/decay.csmp --set FINTIM=1 --format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"PRINT Y\",\"--set FINTIM=1  (in place of the deck's value)\"]"),
            std::string::npos)
      << j.out;
}

TEST(BadInput, SetOnARenamedTimerName) {
  Outcome o = RunCsmp("run tests/errors/cli/renamed.csmp --set FIN=2 --format csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.Value(csv.rows.size() - 1, "TIME"), 2.0);
}

TEST(BadInput, ZeroRelerrIsAValue) {
  Outcome o = RunCsmp("run tests/golden/decay.csmp --relerr 0 --abserr 1e-12 --format csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 21u);
  EXPECT_NEAR(csv.Value(20, "Y"), 2 * std::exp(-5.0), 1e-8);
}

TEST(BadInput, DeckFromStandardInput) {
  Outcome o = RunCsmp("run - --format csv < tests/golden/decay.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(ParseCsv(o.out).rows.size(), 21u);
  Outcome c = RunCsmp("check - < tests/golden/decay.csmp");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out.rfind("<stdin>: ok, 1 run", 0), 0u) << c.out;
}

TEST(BadInput, ByteOrderMarkAndUtf8TitleAccepted) {
  std::string deck = WriteDeck("utf8",
                               "\xEF\xBB\xBFTITLE D\xC3\xA9"
                               "croissance\n"
                               "TITLE SECOND LINE\n"
                               "*  Un commentaire accentu\xC3\xA9.\n"
                               "   Y = INTGRL(1.0, -Y)\n"
                               "TIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n");
  Outcome o = RunCsmp("run '" + deck + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  size_t first = o.out.find(
      "D\xC3\xA9"
      "croissance");
  ASSERT_NE(first, std::string::npos) << o.out;
  EXPECT_NE(o.out.find("SECOND LINE", first), std::string::npos) << "every TITLE line, in order";
  fs::remove(deck);
}

TEST(BadInput, UnderflowWarnsAndRuns) {
  Outcome o = RunCsmp("run tests/golden/decay.csmp --set K=1.0E-400 --format csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err,
            "csmp: warning: --set K=1.0E-400: number 1.0E-400 is smaller than the smallest "
            "double, about 4.9E-324, and reads as 0\n");
}

}  // namespace
}  // namespace csmp::testing
