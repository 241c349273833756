// PRTPLT, OUTPUT and RANGE end to end: the driver samples every OUTDEL between
// the PRDEL rows, the table writer draws the plots after the run. The deck is
// exact: RECT integration of the constant rate 1 gives X = TIME at every step,
// and Y = 2*TIME, so every plotted column is computed by hand below.
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

constexpr const char* kDeck =
    "LABEL RAMP\n"
    "   X = INTGRL(0.0, 1.0)\n"
    "   Y = 2.0*TIME\n"
    "METHOD RECT\n"
    "TIMER FINTIM=2.0, PRDEL=2.0, OUTDEL=0.5, DELT=0.5\n"
    "PRINT X\n"
    "PRTPLT X(Y)\n"
    "RANGE Y\n"
    "END\n"
    "STOP\n";

TEST(CliPlots, PrintPlotSampledEveryOutdel) {
  Outcome o = RunCsmp("run '" + WriteTempDeck("plots_ramp.csmp", kDeck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // X on .0 .. 2.0000 (step .5): column X/2*40 = 0, 10, 20, 30, 40.
  const std::string want =
      " $$$ SIMULATION HALTED FOR FINISH CONDITION  TIME  2.0000\n"
      "\n"
      " RAMP\n"
      "\n"
      " '+' = X  SCALE .0 TO 2.0000  MINIMUM .0  MAXIMUM 2.0000\n"
      "\n"
      "          TIME            X  I---------I---------I---------I---------I            Y\n"
      "            .0           .0  +         I         I         I         I           .0\n"
      "       .500000       .50000  I---------+         I         I         I       1.0000\n"
      "       1.00000       1.0000  I---------I---------+         I         I       2.0000\n"
      "       1.50000       1.5000  I---------I---------I---------+         I       3.0000\n"
      "       2.00000       2.0000  I---------I---------I---------I---------+       4.0000\n"
      "\n"
      " RANGE OF VARIABLES (SAMPLED EVERY OUTDEL)\n"
      "\n"
      "      VARIABLE      MINIMUM         TIME      MAXIMUM         TIME\n"
      "             Y           .0           .0       4.0000      2.00000\n";
  ASSERT_GE(o.out.size(), want.size());
  EXPECT_EQ(o.out.substr(o.out.size() - want.size()), want) << o.out;
  // The PRINT table still has only the PRDEL rows.
  EXPECT_NE(o.out.find("          TIME            X\n            .0           .0\n"
                       "       2.00000       2.0000\n\n"),
            std::string::npos)
      << o.out;
}

// PRTPLT of array elements: C(1) = TIME and C(2) = 2*TIME (RECT on constant rates,
// exact), plotted and printed as X and Y are above, on the same hand-computed columns.
TEST(CliPlots, PrintPlotOfAnArrayElement) {
  const char* deck =
      "LABEL RAMP\n"
      "TABLE IC(1-2)=0.0, 0.0, R(1-2)=1.0, 2.0\n"
      "   C = INTGRL(IC, R, 2)\n"
      "METHOD RECT\n"
      "TIMER FINTIM=2.0, PRDEL=2.0, OUTDEL=0.5, DELT=0.5\n"
      "PRINT C(1)\n"
      "PRTPLT C(1, C(2))\n"
      "END\n"
      "STOP\n";
  Outcome o = RunCsmp("run '" + WriteTempDeck("plots_array.csmp", deck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string want =
      " '+' = C(1)  SCALE .0 TO 2.0000  MINIMUM .0  MAXIMUM 2.0000\n"
      "\n"
      "          TIME         C(1)  I---------I---------I---------I---------I         C(2)\n"
      "            .0           .0  +         I         I         I         I           .0\n"
      "       .500000       .50000  I---------+         I         I         I       1.0000\n"
      "       1.00000       1.0000  I---------I---------+         I         I       2.0000\n"
      "       1.50000       1.5000  I---------I---------I---------+         I       3.0000\n"
      "       2.00000       2.0000  I---------I---------I---------I---------+       4.0000\n";
  ASSERT_GE(o.out.size(), want.size());
  EXPECT_EQ(o.out.substr(o.out.size() - want.size()), want) << o.out;
}

TEST(CliPlots, CsvHasOnlyThePrintRows) {
  Outcome o = RunCsmp("run --format csv '" + WriteTempDeck("plots_ramp_csv.csmp", kDeck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, "run,TIME,X\n1,0,0\n1,2,2\n");
}

// PAGE XYPLOT: Y = SIN(TIME) against X = COS(TIME), sampled every PI/4. The
// marked positions are computed by hand in output_plot_test.cpp (XyPlotOfACircle):
// with R = SIN(PI/4) = .7071, column round((X + 1) * 10), line round((1 - Y) * 6).
TEST(CliPlots, XyPlotOfACircle) {
  const char* deck =
      "LABEL CIRCLE\n"
      "   X = COS(TIME)\n"
      "   Y = SIN(TIME)\n"
      "TIMER FINTIM=6.2831853, PRDEL=6.2831853, OUTDEL=0.78539816\n"
      "PRINT X\n"
      "OUTPUT X, Y\n"
      "PAGE XYPLOT, WIDTH=21, HEIGHT=13\n"
      "END\n"
      "STOP\n";
  Outcome o = RunCsmp("run '" + WriteTempDeck("plots_circle.csmp", deck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string want =
      "\n"
      " CIRCLE\n"
      "\n"
      " X AXIS = X  SCALE -1.0000 TO 1.0000  MINIMUM -1.0000  MAXIMUM 1.0000\n"
      " '+' = Y  SCALE -1.0000 TO 1.0000  MINIMUM -1.0000  MAXIMUM 1.0000\n"
      "\n"
      "        1.0000  I----I----+----I----I\n"
      "                I    I    I    I    I\n"
      "                I  + I    I    I +  I\n"
      "        .50000  I----I----I----I----I\n"
      "                I    I    I    I    I\n"
      "                I    I    I    I    I\n"
      "            .0  +----I----I----I----+\n"
      "                I    I    I    I    I\n"
      "                I    I    I    I    I\n"
      "       -.50000  I----I----I----I----I\n"
      "                I  + I    I    I +  I\n"
      "                I    I    I    I    I\n"
      "       -1.0000  I----I----+----I----I\n"
      "          -1.0000        .0    1.0000\n";
  ASSERT_GE(o.out.size(), want.size());
  EXPECT_EQ(o.out.substr(o.out.size() - want.size()), want) << o.out;
}

// CALL DEBUG(2, 0.5) with RECT, DELT .25: X = INTGRL(0, R) = 2 TIME exactly
// and Y = X + TIME. The dumps come at the steps TIME .5 (a PRINT time: OUTPUT
// 1) and .75 (OUTPUT 0), after the row of that time; the step is .25 (KEEP 1).
TEST(CliPlots, CallDebugDumpsIntoTheListing) {
  const char* deck =
      "PARAM R=2.0\n"
      "   X = INTGRL(0.0, R)\n"
      "   Y = X + TIME\n"
      "   CALL DEBUG(2, 0.5)\n"
      "METHOD RECT\n"
      "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.25\n"
      "PRINT X, Y\n"
      "END\n"
      "STOP\n";
  Outcome o = RunCsmp("run '" + WriteTempDeck("debug_ramp.csmp", deck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string want =
      "          TIME            X            Y\n"
      "            .0           .0           .0\n"
      "       .500000       1.0000       1.5000\n"
      "\n"
      " DEBUG 1  OUTPUT 1  KEEP 1  DELT 2.5000D-01  TIME .500000\n"
      " PARAMETERS\n"
      "             R       2.0000\n"
      "    INTEGRATOR       OUTPUT   DERIVATIVE      INITIAL\n"
      "             X       1.0000       2.0000           .0\n"
      " OUTPUT VARIABLES\n"
      "             Y       1.5000\n"
      "\n"
      "\n"
      " DEBUG 2  OUTPUT 0  KEEP 1  DELT 2.5000D-01  TIME .750000\n"
      " PARAMETERS\n"
      "             R       2.0000\n"
      "    INTEGRATOR       OUTPUT   DERIVATIVE      INITIAL\n"
      "             X       1.5000       2.0000           .0\n"
      " OUTPUT VARIABLES\n"
      "             Y       2.2500\n"
      "\n"
      "       1.00000       2.0000       3.0000\n"
      "\n"
      " $$$ SIMULATION HALTED FOR FINISH CONDITION  TIME  1.0000\n";
  EXPECT_NE(o.out.find(want), std::string::npos) << o.out;
}

// CALL DEBUG(1, 0.0): the start of the run is the first point (KEEP 0, the
// run's DELT), before any step.
TEST(CliPlots, CallDebugAtTheStartOfTheRun) {
  const char* deck =
      "   X = INTGRL(1.0, -X)\n"
      "   CALL DEBUG(1, 0.0)\n"
      "METHOD RECT\n"
      "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.25\n"
      "END\n"
      "STOP\n";
  Outcome o = RunCsmp("run '" + WriteTempDeck("debug_start.csmp", deck) + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string want =
      "            .0       1.0000\n"
      "\n"
      " DEBUG 1  OUTPUT 1  KEEP 0  DELT 2.5000D-01  TIME .0\n"
      "    INTEGRATOR       OUTPUT   DERIVATIVE      INITIAL\n"
      "             X       1.0000      -1.0000       1.0000\n"
      "\n"
      "       .500000       .56250\n";  // RECT: (1 - .25)**2
  EXPECT_NE(o.out.find(want), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("DEBUG 2"), std::string::npos) << o.out;
}

}  // namespace
}  // namespace csmp::testing
