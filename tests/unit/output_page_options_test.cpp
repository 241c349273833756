// PAGE SHADE, NTAB and CONTOUR in the plot layout (docs/output.md §2a-2b),
// compared character for character with pages written by hand: on a plot of
// 21 positions and 13 lines the grid columns are 0, 5, 10, 15, 20 and the grid
// lines 0, 3, 6, 9, 12; a value v on the scale lower..upper lands in column
// round((v - lower) / (upper - lower) * 20) and line 12 - round(... * 12).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "output/observer.hpp"
#include "output/plot_layout.hpp"
#include "output_test_support.hpp"

namespace csmp::out {
namespace {

// X on -2 .. 2 (step 1): zero in column 10. SHADE fills '.' from there to the
// point (the grid's 'I' stays); NTAB leaves out X's printed value.
TEST(PageOptions, ShadeAndNtabAgainstTime) {
  RunInfo run;
  run.title = "SHADE";
  run.sampled = {"X"};
  PlotInfo p;
  p.plotted = {0};
  p.width = 21;
  p.shade = true;
  p.ntab = true;
  run.plots = {p};
  Samples s = Sampled({0, 1, 2}, {{-2}, {1}, {2}});  // columns 0, 15, 20
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " SHADE\n"
            "\n"
            " '+' = X  SCALE -2.0000 TO 2.0000  MINIMUM -2.0000  MAXIMUM 2.0000\n"
            "\n"
            "          TIME  I----I----I----I----I\n"
            "            .0  +....I....I    I    I\n"
            "       1.00000  I    I    I....+    I\n"
            "       2.00000  I    I    I....I....+\n");
}

// Y on -1 .. 3 (step 1): zero on line 9. X on 0 .. 4: column 5 X. Each
// point's column is shaded from line 9 to the point on blank positions only.
// (1.4, 2): column 7, line 3; (2.6, 1): column 13, line 6; (4, 0): column 20,
// line 9; (0, -1): column 0, line 12.
TEST(PageOptions, ShadeOnAnXyPlot) {
  RunInfo run;
  run.title = "XY SHADE";
  run.sampled = {"X", "Y"};
  PlotInfo p;
  p.plotted = {0, 1};
  p.xy = true;
  p.shade = true;
  p.width = 21;
  p.height = 13;
  run.plots = {p};
  Samples s = Sampled({0, 1, 2, 3}, {{0, -1}, {1.4, 2}, {2.6, 1}, {4, 0}});
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " XY SHADE\n"
            "\n"
            " X AXIS = X  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"
            " '+' = Y  SCALE -1.0000 TO 3.0000  MINIMUM -1.0000  MAXIMUM 2.0000\n"
            "\n"
            "        3.0000  I----I----I----I----I\n"
            "                I    I    I    I    I\n"
            "                I    I    I    I    I\n"
            "        2.0000  I----I-+--I----I----I\n"
            "                I    I .  I    I    I\n"
            "                I    I .  I    I    I\n"
            "        1.0000  I----I----I--+-I----I\n"
            "                I    I .  I  . I    I\n"
            "                I    I .  I  . I    I\n"
            "            .0  I----I----I----I----+\n"
            "                I    I    I    I    I\n"
            "                I    I    I    I    I\n"
            "       -1.0000  +----I----I----I----I\n"
            "               .0    2.0000    4.0000\n");
}

// CONTOUR: X, Y on 0 .. 4 (column 5 X, line 12 - 3 Y), Z on 0 .. 10 in ten
// levels of 1: the digit is floor(Z), 10 itself is '9'.
TEST(PageOptions, ContourLevelDigits) {
  RunInfo run;
  run.title = "CONTOUR";
  run.sampled = {"X", "Y", "Z"};
  PlotInfo p;
  p.plotted = {0, 1, 2};
  p.contour = true;
  p.width = 21;
  p.height = 13;
  run.plots = {p};
  Samples s = Sampled({0, 1, 2, 3, 4}, {{0, 0, 0},      // column 0, line 12: '0'
                                        {1, 3, 3.5},    // 5, 3: '3'
                                        {2.4, 2, 7.2},  // 12, 6: '7'
                                        {4, 4, 10},     // 20, 0: '9'
                                        {3, 0.4, 5}});  // 15, 11 (12 - 1.2): '5'
  EXPECT_EQ(RenderPlots(run, s),
            "\n"
            " CONTOUR\n"
            "\n"
            " X AXIS = X  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"
            " Y AXIS = Y  SCALE .0 TO 4.0000  MINIMUM .0  MAXIMUM 4.0000\n"
            " '0' TO '9' = Z  SCALE .0 TO 10.000  MINIMUM .0  MAXIMUM 10.000  LEVEL STEP 1.0000\n"
            "\n"
            "        4.0000  I----I----I----I----9\n"
            "                I    I    I    I    I\n"
            "                I    I    I    I    I\n"
            "        3.0000  I----3----I----I----I\n"
            "                I    I    I    I    I\n"
            "                I    I    I    I    I\n"
            "        2.0000  I----I----I-7--I----I\n"
            "                I    I    I    I    I\n"
            "                I    I    I    I    I\n"
            "        1.0000  I----I----I----I----I\n"
            "                I    I    I    I    I\n"
            "                I    I    I    5    I\n"
            "            .0  0----I----I----I----I\n"
            "               .0    2.0000    4.0000\n");
}

}  // namespace
}  // namespace csmp::out
