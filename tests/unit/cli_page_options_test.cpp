// PAGE options of CSMP III decks end to end: MERGE puts the OUTPUT cards on one
// plot, NTAB leaves out the printed values, sizes are read in inches, and the
// names after XYPLOT are drawn once. RECT on constant rates makes every value
// exact, so each mark is computed by hand.
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// X = TIME on .0 .. 2.0000 and Y = 4 - 2 TIME on .0 .. 4.0000, each its own
// scale. WIDTH=4.1 inches is 41 positions: X in column 20 TIME, Y in 40 - 20
// TIME; at TIME 1 both are in column 20 and Y, drawn later, is seen.
TEST(CliPageOptions, MergeAndNtabWithWidthInInches) {
  const char* deck =
      "LABEL MERGED\n"
      "   X = INTGRL(0.0, 1.0)\n"
      "   Y = 4.0 - 2.0*TIME\n"
      "METHOD RECT\n"
      "TIMER FINTIM=2.0, PRDEL=2.0, OUTDEL=0.5, DELT=0.5\n"
      "PRINT X\n"
      "OUTPUT X\n"
      "OUTPUT Y\n"
      "PAGE MERGE, NTAB, WIDTH=4.1\n"
      "END\n"
      "STOP\n";
  Outcome o = RunCsmp("run '" + WriteTempDeck("page_merge.csmp", deck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  const std::string want =
      " $$$ SIMULATION HALTED FOR FINISH CONDITION  TIME  2.0000\n"
      "\n"
      " MERGED\n"
      "\n"
      " '+' = X  SCALE .0 TO 2.0000  MINIMUM .0  MAXIMUM 2.0000\n"
      " '*' = Y  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"
      "\n"
      "          TIME  I---------I---------I---------I---------I\n"
      "            .0  +         I         I         I         *\n"
      "       .500000  I         +         I         *         I\n"
      "       1.00000  I         I         *         I         I\n"
      "       1.50000  I         *         I         +         I\n"
      "       2.00000  *         I         I         I         +\n";
  ASSERT_GE(o.out.size(), want.size());
  EXPECT_EQ(o.out.substr(o.out.size() - want.size()), want) << o.out;
}

// PAGE XYPLOT,X,Y with OUTPUT X,Y as well: one XY plot, not two. Without
// MERGE two OUTPUT cards against TIME are two plot pages.
TEST(CliPageOptions, XyplotNamesEqualToAnOutputCardAreDrawnOnce) {
  const char* deck =
      "   X = INTGRL(0.0, 1.0)\n"
      "   Y = 2.0*TIME\n"
      "METHOD RECT\n"
      "TIMER FINTIM=2.0, PRDEL=2.0, OUTDEL=0.5, DELT=0.5\n"
      "PRINT X\n"
      "OUTPUT X, Y\n"
      "PAGE XYPLOT,X,Y,HEIGHT=2.0,WIDTH=3.0\n"
      "END\n"
      "OUTPUT X\n"
      "OUTPUT Y\n"
      "PAGE NTAB\n"
      "END\n"
      "STOP\n";
  Outcome o = RunCsmp("run '" + WriteTempDeck("page_names_once.csmp", deck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(Count(o.out, " X AXIS = X "), 1u) << o.out;
  // WIDTH=3.0 is 30 positions, grid columns 0, 7 (7.25), 15 (14.5), 22 (21.75), 29;
  // HEIGHT=2.0 is 12 lines. (2, 4) is top right, (0, 0) bottom left.
  EXPECT_NE(o.out.find("        4.0000  I------I-------I------I------+\n"), std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("            .0  +------I-------I------I------I\n"), std::string::npos)
      << o.out;
  EXPECT_EQ(Count(o.out, "          TIME  I---------I"), 2u) << o.out;  // run 2: two pages
}

}  // namespace
}  // namespace csmp::testing
