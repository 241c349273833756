// Printer plots and RANGE (docs/output.md §2a), compared character for
// character with text written by hand from the documented layout: the plot is
// 41 columns (0..40), 'I' at every 10th, a value v lands in column
// round((v - lower) / (upper - lower) * 40). Values are exact (X = TIME, Y = 2X).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "output/observer.hpp"
#include "output/plot_layout.hpp"
#include "output_test_support.hpp"

namespace csmp::out {
namespace {

TEST(NiceScale, FourDivisionsOfARoundStep) {
  auto eq = [](Scale s, double lo, double hi) {
    EXPECT_DOUBLE_EQ(s.lower, lo);
    EXPECT_DOUBLE_EQ(s.upper, hi);
  };
  eq(NiceScale(0, 10), 0, 10);            // step 2.5 (S1 ex.4: 0 to 10)
  eq(NiceScale(1520, 2080), 1500, 2100);  // step 150 (S1 ex.7 X1: 1500 to 2100)
  eq(NiceScale(1450, 2150), 1400, 2200);  // 150 gives 1350..1950 < 2150; step 200
  eq(NiceScale(0, 2.3), 0, 2.4);          // step .6 (ex.7 S3)
  eq(NiceScale(0, 0.55), 0, 0.6);         // step .15 (ex.7 S4)
  eq(NiceScale(-3, 7), -3, 9);            // 2.5 gives -5..5 < 7; step 3 from -3
  eq(NiceScale(5, 5), 0, 6);              // a constant reaches to zero: 0..5, step 1.5
  eq(NiceScale(0, 0), 0, 1);
  eq(NiceScale(0, 4), 0, 4);  // step 1
}

TEST(PlotLayout, PrintPlotWithPrintedVariableAndBar) {
  RunInfo run;
  run.labels = {"RAMP PLOT"};
  run.sampled = {"X", "Y"};
  PlotInfo p;
  p.plotted = {0};
  p.printed = {1};
  run.plots = {p};
  // X on 0..4: scale .0 to 4.0000, columns 0, 5, 15, 40.
  Samples s = Sampled({0, 0.5, 1.5, 4}, {{0, 0}, {0.5, 1}, {1.5, 3}, {4, 8}});
  EXPECT_EQ(
      RenderPlots(run, s),
      "\n"
      " RAMP PLOT\n"
      "\n"
      " '+' = X  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"
      "\n"
      "          TIME            X  I---------I---------I---------I---------I            Y\n"
      "            .0           .0  +         I         I         I         I           .0\n"
      "       .500000       .50000  I----+    I         I         I         I       1.0000\n"
      "       1.50000       1.5000  I---------I----+    I         I         I       3.0000\n"
      "       4.00000       4.0000  I---------I---------I---------I---------+       8.0000\n");
}

TEST(PlotLayout, FixedUpperLimitAndOffScaleValue) {
  RunInfo run;
  run.title = "FIXED";
  run.sampled = {"X"};
  PlotInfo p;
  p.plotted = {0};
  p.upper = 2.0;  // PRTPLT X(,2.0): the lower limit is automatic (.0)
  run.plots = {p};
  Samples s = Sampled({0, 1, 4}, {{0}, {1}, {4}});
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " FIXED\n"
            "\n"
            " '+' = X  SCALE .0 TO 2.0000  MINIMUM .0  MAXIMUM 4.0000\n"
            "\n"
            "          TIME            X  I---------I---------I---------I---------I\n"
            "            .0           .0  +         I         I         I         I\n"
            "       1.00000       1.0000  I---------I---------+         I         I\n"
            "       4.00000       4.0000  I---------I---------I---------I--------->\n");
}

TEST(PlotLayout, ValuesBelowTheLowerLimitAndNotFinite) {
  RunInfo run;
  run.title = "BELOW";
  run.sampled = {"X"};
  PlotInfo p;
  p.plotted = {0};
  p.lower = 1.0;  // PRTPLT X(1.0, 3.0): .0 is below, '<' in the first column, no bar
  p.upper = 3.0;
  run.plots = {p};
  Samples s = Sampled({0, 1, 2}, {{0}, {std::nan("")}, {2}});
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " BELOW\n"
            "\n"
            " '+' = X  SCALE 1.0000 TO 3.0000  MINIMUM .0  MAXIMUM 2.0000\n"
            "\n"
            "          TIME            X  I---------I---------I---------I---------I\n"
            "            .0           .0  <         I         I         I         I\n"
            "       1.00000          NAN  I         I         I         I         I\n"
            "       2.00000       2.0000  I---------I---------+         I         I\n");
}

TEST(PlotLayout, PageWidthNarrowsThePlot) {
  RunInfo run;
  run.title = "NARROW";
  run.sampled = {"X"};
  PlotInfo p;
  p.plotted = {0};
  p.width = 21;  // PAGE WIDTH=21: columns 0..20, 'I' at 0, 5, 10, 15, 20
  run.plots = {p};
  // X on .0 .. 4.0000: column round(X / 4 * 20) = 0, 8 (1.6 -> 8), 20.
  Samples s = Sampled({0, 1, 2}, {{0}, {1.6}, {4}});
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " NARROW\n"
            "\n"
            " '+' = X  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"
            "\n"
            "          TIME            X  I----I----I----I----I\n"
            "            .0           .0  +    I    I    I    I\n"
            "       1.00000       1.6000  I----I--+ I    I    I\n"
            "       2.00000       4.0000  I----I----I----I----+\n");
}

// PAGE XYPLOT, WIDTH=21, HEIGHT=13: Y = SIN(T) against X = COS(T) at T = k*PI/4.
// Both scales are -1 .. 1 (step .5). Column round((X + 1) / 2 * 20), line from
// the top round((1 - Y) / 2 * 12); grid columns 0, 5, 10, 15, 20, grid lines
// 0, 3, 6, 9, 12. With R = .70710678: (1, 0) -> column 20, line 6;
// (R, R) -> 17, 2 (17.07, 1.76); (0, 1) -> 10, 0; (-R, R) -> 3, 2 (2.93);
// (-1, 0) -> 0, 6; (-R, -R) -> 3, 10 (10.24); (0, -1) -> 10, 12; (R, -R) -> 17, 10.
TEST(PlotLayout, XyPlotOfACircle) {
  const double r = 0.70710678;
  RunInfo run;
  run.title = "CIRCLE";
  run.sampled = {"X", "Y"};
  PlotInfo p;
  p.plotted = {0, 1};
  p.xy = true;
  p.width = 21;
  p.height = 13;
  run.plots = {p};
  Samples s = Sampled({0, 1, 2, 3, 4, 5, 6, 7},
                      {{1, 0}, {r, r}, {0, 1}, {-r, r}, {-1, 0}, {-r, -r}, {0, -1}, {r, -r}});
  EXPECT_EQ(RenderPlots(run, s),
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
            "          -1.0000        .0    1.0000\n");
}

// Two curves against X = TIME * 2 on the default 81 x 49 plot: Y1 = X and
// Y2 = -X share the vertical scale -8 .. 8 (step 4); X is on .0 .. 8.0000
// (step 2). Column round(X / 8 * 80) = 10 X; line round((8 - Y) / 16 * 48) = 24 - 3 Y.
TEST(PlotLayout, XyPlotTwoCurvesDefaultSize) {
  RunInfo run;
  run.sampled = {"X", "Y1", "Y2"};
  PlotInfo p;
  p.plotted = {0, 1, 2};
  p.xy = true;
  run.plots = {p};
  Samples s = Sampled({0, 2, 4}, {{0, 0, 0}, {4, 4, -4}, {8, 8, -8}});
  std::string text = RenderPlots(run, s);
  EXPECT_NE(text.find(" X AXIS = X  SCALE .0 TO 8.0000  MINIMUM .0  MAXIMUM 8.0000\n"
                      " '+' = Y1  SCALE -8.0000 TO 8.0000  MINIMUM .0  MAXIMUM 8.0000\n"
                      " '*' = Y2  SCALE -8.0000 TO 8.0000  MINIMUM -8.0000  MAXIMUM .0\n\n"),
            std::string::npos)
      << text;
  std::vector<std::string> lines;
  for (std::size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back(text.substr(at, nl - at));
  ASSERT_EQ(lines.size(), 7u + 49u + 1u) << text;  // page eject, heading, blank, 3 legends, blank
  const std::string grid =
      "I-------------------I-------------------I-------------------I"
      "-------------------I";
  std::string top = grid;
  top[80] = '+';                                  // (8, 8): column 80, line 0
  EXPECT_EQ(lines[7], "        8.0000  " + top);  // line 0
  std::string mid = "*";                          // (0, 0): Y2 drawn over Y1
  mid += grid.substr(1);
  EXPECT_EQ(lines[7 + 24], "            .0  " + mid);  // line 24: a grid line
  std::string bottom = grid;
  bottom[80] = '*';  // (8, -8): column 80, line 48
  EXPECT_EQ(lines[7 + 48], "       -8.0000  " + bottom);
  std::string at12 =
      "I                   I                   I                   I"
      "                   I";
  at12[40] = '+';  // (4, 4): column 40, line 12 (a grid line: dashes)
  EXPECT_EQ(lines[7 + 12], "        4.0000  " + std::string(grid).replace(40, 1, "+"));
  EXPECT_EQ(lines[7 + 36], "       -4.0000  " + std::string(grid).replace(40, 1, "*"));
  EXPECT_EQ(lines[7 + 1], "                " + std::string(at12).replace(40, 1, "I"));
  EXPECT_EQ(lines.back(),
            "               .0              2.0000              4.0000              6.0000"
            "              8.0000");
}

TEST(PlotLayout, OutputOfSixVariablesInColumns) {
  RunInfo run;
  run.sampled = {"A", "B", "C", "D", "E", "F"};
  PlotInfo p;
  p.plotted = {0, 1, 2, 3, 4, 5};
  run.plots = {p};
  Samples s = Sampled({0, 0.5}, {{1, 2, 3, 4, 5, 6}, {-1, -2, -3, -4, -5, -6}});
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " csmp CSMP III INTERPRETER PRINT-PLOT OUTPUT\n"
            "\n"
            "          TIME            A            B            C            D            E"
            "            F\n"
            "            .0       1.0000       2.0000       3.0000       4.0000       5.0000"
            "       6.0000\n"
            "       .500000      -1.0000      -2.0000      -3.0000      -4.0000      -5.0000"
            "      -6.0000\n");
}

// CSMP III prints an OUTPUT card of 10 to 55 variables in rows: blocks of 9
// output times, a TIME line and then one line per variable.
TEST(PlotLayout, OutputOfTenVariablesInRows) {
  RunInfo run;
  run.title = "ROWS";
  PlotInfo p;
  std::vector<double> row;
  for (int k = 1; k <= 10; ++k) {
    run.sampled.push_back("V" + std::to_string(k));
    p.plotted.push_back(static_cast<std::size_t>(k - 1));
    row.push_back(k);  // V_k = k at every time
  }
  run.plots = {p};
  Samples s = Sampled({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, std::vector<std::vector<double>>(10, row));
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " ROWS\n"
            "\n"
            " TIME                    .0      1.00000      2.00000      3.00000      4.00000      "
            "5.00000      6.00000      7.00000      8.00000\n"
            " V1                  1.0000       1.0000       1.0000       1.0000       1.0000       "
            "1.0000       1.0000       1.0000       1.0000\n"
            " V2                  2.0000       2.0000       2.0000       2.0000       2.0000       "
            "2.0000       2.0000       2.0000       2.0000\n"
            " V3                  3.0000       3.0000       3.0000       3.0000       3.0000       "
            "3.0000       3.0000       3.0000       3.0000\n"
            " V4                  4.0000       4.0000       4.0000       4.0000       4.0000       "
            "4.0000       4.0000       4.0000       4.0000\n"
            " V5                  5.0000       5.0000       5.0000       5.0000       5.0000       "
            "5.0000       5.0000       5.0000       5.0000\n"
            " V6                  6.0000       6.0000       6.0000       6.0000       6.0000       "
            "6.0000       6.0000       6.0000       6.0000\n"
            " V7                  7.0000       7.0000       7.0000       7.0000       7.0000       "
            "7.0000       7.0000       7.0000       7.0000\n"
            " V8                  8.0000       8.0000       8.0000       8.0000       8.0000       "
            "8.0000       8.0000       8.0000       8.0000\n"
            " V9                  9.0000       9.0000       9.0000       9.0000       9.0000       "
            "9.0000       9.0000       9.0000       9.0000\n"
            " V10                 10.000       10.000       10.000       10.000       10.000       "
            "10.000       10.000       10.000       10.000\n"
            "\n"
            " TIME               9.00000\n"
            " V1                  1.0000\n"
            " V2                  2.0000\n"
            " V3                  3.0000\n"
            " V4                  4.0000\n"
            " V5                  5.0000\n"
            " V6                  6.0000\n"
            " V7                  7.0000\n"
            " V8                  8.0000\n"
            " V9                  9.0000\n"
            " V10                 10.000\n");
}

TEST(PlotLayout, OutputGroupSharesOneScale) {
  RunInfo run;
  run.sampled = {"X", "Y"};
  PlotInfo p;
  p.plotted = {0, 1};
  p.group = true;  // one scale .0 to 8.0000 for both; Y is drawn over X where they meet
  run.plots = {p};
  Samples s = Sampled({0, 1, 2, 3, 4}, {{0, 0}, {1, 2}, {2, 4}, {3, 6}, {4, 8}});
  EXPECT_EQ(
      RenderPlots(run, s),
      "\n"
      " csmp CSMP III INTERPRETER PRINT-PLOT OUTPUT\n"
      "\n"
      " '+' = X  SCALE .0 TO 8.0000  MINIMUM .0  MAXIMUM 4.0000\n"
      " '*' = Y  SCALE .0 TO 8.0000  MINIMUM .0  MAXIMUM 8.0000\n"
      "\n"
      "          TIME            X            Y  I---------I---------I---------I---------I\n"
      "            .0           .0           .0  *         I         I         I         I\n"
      "       1.00000       1.0000       2.0000  I    +    *         I         I         I\n"
      "       2.00000       2.0000       4.0000  I         +         *         I         I\n"
      "       3.00000       3.0000       6.0000  I         I    +    I         *         I\n"
      "       4.00000       4.0000       8.0000  I         I         +         I         *\n");
}

TEST(PlotLayout, OutputWithoutGroupScalesEachVariable) {
  RunInfo run;
  run.sampled = {"X", "Y"};
  PlotInfo p;
  p.plotted = {0, 1};
  run.plots = {p};
  // X on .0..2.0000, Y on .0..4.0000 (steps .5 and 1): both end in column 40, Y over X.
  Samples s = Sampled({0, 2}, {{0, 0}, {2, 4}});
  std::string text = RenderPlots(run, s);
  EXPECT_NE(text.find(" '+' = X  SCALE .0 TO 2.0000  MINIMUM .0  MAXIMUM 2.0000\n"
                      " '*' = Y  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("       2.00000       2.0000       4.0000  I         I         I         "
                      "I         *\n"),
            std::string::npos)
      << text;
}

TEST(PlotLayout, RangeTableWithTimesOfFirstOccurrence) {
  RunInfo run;
  run.sampled = {"V"};
  run.range = {0};
  // V = (TIME - 2)**2: minimum .0 at 2, maximum 4 first at .0 (again at 4).
  Samples s = Sampled({0, 1, 2, 3, 4}, {{4}, {1}, {0}, {1}, {4}});
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " RANGE OF VARIABLES (SAMPLED EVERY OUTDEL)\n"
            "\n"
            "      VARIABLE      MINIMUM         TIME      MAXIMUM         TIME\n"
            "             V           .0      2.00000       4.0000           .0\n");
}

TEST(PlotLayout, TableWriterDrawsPlotsAfterTheHaltLine) {
  std::ostringstream os;
  auto w = MakeTableWriter(os);
  RunInfo run;
  run.method = "RECT";
  run.timer = TimerValues{1, 1e-7, 2, 2, 1, 1};
  run.columns = {"X"};
  run.sampled = {"X"};
  run.range = {0};
  w->Begin(run);
  w->Row(0, std::vector<double>{0});
  w->OutRow(0, std::vector<double>{0});
  w->OutRow(1, std::vector<double>{1});
  w->Row(2, std::vector<double>{2});
  w->OutRow(2, std::vector<double>{2});
  w->End(RunEnd{RunEnd::Reason::kFinTim, 2, ""});
  w->Finish();
  EXPECT_EQ(os.str(),
            " $$$ csmp CSMP III INTERPRETER EXECUTION OUTPUT $$$\n"
            " TIMER VARIABLES  RECT INTEGRATION  START TIME .0\n"
            " DELT 1.0000D+00  DELMIN 1.0000D-07  FINTIM 2.0000  PRDEL 2.0000  OUTDEL 1.0000  "
            "DELMAX 1.0000\n"
            "\n"
            " csmp CSMP III INTERPRETER SIMULATION OUTPUT\n"
            "\n"
            "          TIME            X\n"
            "            .0           .0\n"
            "       2.00000       2.0000\n"
            "\n"
            " $$$ SIMULATION HALTED FOR FINISH CONDITION  TIME  2.0000\n"
            "\n"
            " RANGE OF VARIABLES (SAMPLED EVERY OUTDEL)\n"
            "\n"
            "      VARIABLE      MINIMUM         TIME      MAXIMUM         TIME\n"
            "             X           .0           .0       2.0000      2.00000\n");
}

}  // namespace
}  // namespace csmp::out
