// SourceFile: line splitting, line ends, tab expansion; SourceSet ids.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "base/source.hpp"

namespace csmp {
namespace {

TEST(SourceFile, SplitsOnNewlineAndDropsTheLastLineEnd) {
  SourceFile f("deck.csmp", "X = 1\nY = 2\n");
  EXPECT_EQ(f.path(), "deck.csmp");
  ASSERT_EQ(f.line_count(), 2u);
  EXPECT_EQ(f.Line(1), "X = 1");
  EXPECT_EQ(f.Line(2), "Y = 2");
}

TEST(SourceFile, LastLineWithoutLineEndIsKept) {
  SourceFile f("d", "A\nB");
  ASSERT_EQ(f.line_count(), 2u);
  EXPECT_EQ(f.Line(2), "B");
}

TEST(SourceFile, EmptyLinesAreCards) {
  SourceFile f("d", "A\n\n\nB\n");
  ASSERT_EQ(f.line_count(), 4u);
  EXPECT_EQ(f.Line(2), "");
  EXPECT_EQ(f.Line(3), "");
  EXPECT_EQ(f.Line(4), "B");
}

TEST(SourceFile, EmptyTextHasNoCards) {
  SourceFile f("d", "");
  EXPECT_EQ(f.line_count(), 0u);
  EXPECT_EQ(f.Line(1), "");
}

TEST(SourceFile, CrLfEndsAreRemoved) {
  SourceFile f("d", "TITLE A\r\nX = 1\r\n\r\nEND");
  ASSERT_EQ(f.line_count(), 4u);
  EXPECT_EQ(f.Line(1), "TITLE A");
  EXPECT_EQ(f.Line(2), "X = 1");
  EXPECT_EQ(f.Line(3), "");
  EXPECT_EQ(f.Line(4), "END");
}

TEST(SourceFile, MixedLineEnds) {
  SourceFile f("d", "A\r\nB\nC\r\n");
  ASSERT_EQ(f.line_count(), 3u);
  EXPECT_EQ(f.Line(1), "A");
  EXPECT_EQ(f.Line(2), "B");
  EXPECT_EQ(f.Line(3), "C");
}

TEST(SourceFile, CarriageReturnInsideALineIsKept) {
  // Only a CR right before LF is a line end; the card reader reports a stray one.
  SourceFile f("d", "A\rB\n");
  ASSERT_EQ(f.line_count(), 1u);
  EXPECT_EQ(f.Line(1), "A\rB");
}

TEST(SourceFile, TabsExpandToTheNextMultipleOfEight) {
  // Tab stops after columns 8, 16, 24 (1-based: the next character is at 9, 17, 25).
  SourceFile f("d", "\tX\nA\tB\nABCDEFG\tC\nABCDEFGH\tD\n\t\tE\nAB\tC\tD\n");
  ASSERT_EQ(f.line_count(), 6u);
  EXPECT_EQ(f.Line(1), std::string(8, ' ') + "X");               // X at column 9
  EXPECT_EQ(f.Line(2), "A" + std::string(7, ' ') + "B");         // B at column 9
  EXPECT_EQ(f.Line(3), "ABCDEFG C");                             // one blank reaches column 8
  EXPECT_EQ(f.Line(4), "ABCDEFGH" + std::string(8, ' ') + "D");  // D at column 17
  EXPECT_EQ(f.Line(5), std::string(16, ' ') + "E");
  EXPECT_EQ(f.Line(6), "AB" + std::string(6, ' ') + "C" + std::string(7, ' ') + "D");
  EXPECT_EQ(f.Line(6).find('D'), 16u);  // column 17
}

TEST(SourceFile, TabBeforeCrLf) {
  SourceFile f("d", "X\t\r\n");
  ASSERT_EQ(f.line_count(), 1u);
  EXPECT_EQ(f.Line(1), "X" + std::string(7, ' '));
}

TEST(SourceFile, LineOutOfRangeIsEmpty) {
  SourceFile f("d", "A\nB\n");
  EXPECT_EQ(f.Line(0), "");
  EXPECT_EQ(f.Line(3), "");
  EXPECT_EQ(f.Line(1000000), "");
}

TEST(SourceSet, AddReturnsConsecutiveIds) {
  SourceSet set;
  EXPECT_EQ(set.Add(SourceFile("a.csmp", "A\n")), 0u);
  EXPECT_EQ(set.Add(SourceFile("b.csmp", "B\n")), 1u);
  EXPECT_EQ(set.size(), 2u);
  EXPECT_EQ(set.Get(0).path(), "a.csmp");
  EXPECT_EQ(set.Get(1).Line(1), "B");
  EXPECT_THROW(set.Get(2), std::out_of_range);
}

TEST(SourceLoc, ValidMeansALine) {
  EXPECT_FALSE(SourceLoc{}.valid());
  EXPECT_FALSE((SourceLoc{3, 0, 5}.valid()));
  EXPECT_TRUE((SourceLoc{0, 1, 0}.valid()));
  EXPECT_EQ((SourceLoc{1, 2, 3}), (SourceLoc{1, 2, 3}));
  EXPECT_NE((SourceLoc{1, 2, 3}), (SourceLoc{1, 2, 4}));
}

TEST(PositionMap, ReadsBackEveryPositionPushed) {
  // Runs of columns, a repeated position, a jump back, another line, file and expansion:
  // whatever was pushed comes back, character by character.
  std::vector<SourceLoc> pushed;
  for (uint32_t c = 4; c < 20; ++c) pushed.push_back({0, 1, c});
  pushed.push_back({0, 1, 70});  // the '...' a joining blank stands for
  pushed.push_back({0, 1, 70});
  for (uint32_t c = 7; c < 9; ++c) pushed.push_back({0, 2, c});
  pushed.push_back({0, 2, 3});
  pushed.push_back({1, 2, 4});
  pushed.push_back({1, 2, 5, 9});
  std::mt19937 random(7);
  auto below = [&](uint32_t n) { return static_cast<uint32_t>(random() % n); };
  for (int i = 0; i < 2000; ++i) {
    const SourceLoc last = pushed.back();
    if (below(4) == 0)
      pushed.push_back({below(2), below(50) + 1, below(80) + 1, below(2)});
    else
      pushed.push_back({last.file, last.line, last.column + 1, last.expansion});
  }
  PositionMap map;
  for (const SourceLoc& loc : pushed) map.push_back(loc);
  ASSERT_EQ(map.size(), pushed.size());
  EXPECT_EQ(map.ToVector(), pushed);
  EXPECT_EQ(map.front(), pushed.front());
  EXPECT_EQ(map.back(), pushed.back());
  PositionMap part;
  part.Append(map, 10, 30);
  EXPECT_EQ(part.ToVector(), std::vector<SourceLoc>(pushed.begin() + 10, pushed.begin() + 30));
}

TEST(PositionMap, ACardIsOneColumnRun) {
  PositionMap map;
  map.AppendColumns({0, 3, 5}, 60);
  map.push_back({0, 3, 65});  // the end, one past the last character: the same run
  EXPECT_EQ(map.size(), 61u);
  EXPECT_EQ(map[0], (SourceLoc{0, 3, 5}));
  EXPECT_EQ(map[59], (SourceLoc{0, 3, 64}));
  EXPECT_EQ(map[60], (SourceLoc{0, 3, 65}));
  map.AppendColumns({0, 4, 1}, 0);  // nothing
  EXPECT_EQ(map.size(), 61u);
}

}  // namespace
}  // namespace csmp
