// DiagnosticSink counting, Render's exact text, ClosestName's choice.
//
// Expected texts are written out by hand from the format documented in
// base/diagnostics.hpp: "path:line:col: severity: message", then the card behind a
// five-wide line-number gutter and " | ", then a caret under the column.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/diagnostics.hpp"

namespace csmp {
namespace {

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    deck_ = sources_.Add(SourceFile("deck.csmp",
                                    "TITLE PENDULUM\n"
                                    "      THETA = INTGRL(THETA0, THETAD)\n"
                                    "      THETDT = -G/L*SIN(THETA)\n"));
  }
  SourceSet sources_;
  uint32_t deck_ = 0;
  DiagnosticSink sink_;
};

TEST_F(RenderTest, ErrorWithCardAndCaret) {
  // "      THETA = INTGRL(THETA0, THETAD)": 6 blanks, THETA 7-11, '=' 13,
  // INTGRL( 15-21, THETA0, 22-28, blank 29, THETAD from column 30.
  Diagnostic& d = sink_.Error({deck_, 2, 30}, "undefined variable 'THETAD'");
  EXPECT_EQ(Render(d, sources_),
            "deck.csmp:2:30: error: undefined variable 'THETAD'\n"
            "    2 |       THETA = INTGRL(THETA0, THETAD)\n"
            "      |                              ^\n");
}

TEST_F(RenderTest, NoteOnTheSameCardDoesNotRepeatTheCard) {
  Diagnostic& d = sink_.Error({deck_, 2, 30}, "undefined variable 'THETAD'");
  DiagnosticSink::AddNote(d, {deck_, 2, 30}, "did you mean 'THETDT'?");
  EXPECT_EQ(Render(d, sources_),
            "deck.csmp:2:30: error: undefined variable 'THETAD'\n"
            "    2 |       THETA = INTGRL(THETA0, THETAD)\n"
            "      |                              ^\n"
            "deck.csmp:2:30: note: did you mean 'THETDT'?\n");
}

TEST_F(RenderTest, NoteOnAnotherCardShowsThatCard) {
  Diagnostic& d = sink_.Error({deck_, 3, 7}, "'THETDT' is defined twice");
  DiagnosticSink::AddNote(d, {deck_, 1, 1}, "first defined here");
  EXPECT_EQ(Render(d, sources_),
            "deck.csmp:3:7: error: 'THETDT' is defined twice\n"
            "    3 |       THETDT = -G/L*SIN(THETA)\n"
            "      |       ^\n"
            "deck.csmp:1:1: note: first defined here\n"
            "    1 | TITLE PENDULUM\n"
            "      | ^\n");
}

TEST_F(RenderTest, WarningSeverityName) {
  Diagnostic& d = sink_.Warning({deck_, 1, 7}, "title is long");
  EXPECT_EQ(Render(d, sources_),
            "deck.csmp:1:7: warning: title is long\n"
            "    1 | TITLE PENDULUM\n"
            "      |       ^\n");
}

TEST_F(RenderTest, DiagnosticWithoutPosition) {
  Diagnostic& d = sink_.Error({}, "cannot open 'missing.csmp'");
  EXPECT_EQ(Render(d, sources_), "csmp: error: cannot open 'missing.csmp'\n");
  Diagnostic& w = sink_.Warning({}, "--fintim overrides the deck");
  EXPECT_EQ(Render(w, sources_), "csmp: warning: --fintim overrides the deck\n");
}

TEST_F(RenderTest, NoteWithoutPositionAfterAPositionedError) {
  Diagnostic& d = sink_.Error({deck_, 2, 7}, "bad statement");
  DiagnosticSink::AddNote(d, {}, "set on the command line");
  EXPECT_EQ(Render(d, sources_),
            "deck.csmp:2:7: error: bad statement\n"
            "    2 |       THETA = INTGRL(THETA0, THETAD)\n"
            "      |       ^\n"
            "csmp: note: set on the command line\n");
}

TEST_F(RenderTest, UnknownFileRendersWithoutPosition) {
  Diagnostic& d = sink_.Error({7, 2, 3}, "no such file id");
  EXPECT_EQ(Render(d, sources_), "csmp: error: no such file id\n");
}

TEST_F(RenderTest, LinePastTheEndShowsNoCard) {
  Diagnostic& d = sink_.Error({deck_, 9, 1}, "missing END card");
  EXPECT_EQ(Render(d, sources_), "deck.csmp:9:1: error: missing END card\n");
}

TEST_F(RenderTest, NoteInAnotherFileIsNotTakenForTheSameCard) {
  uint32_t other = sources_.Add(SourceFile("lib.csmp", "MACRO Y=LAG(X)\n"));
  Diagnostic& d = sink_.Error({deck_, 1, 1}, "bad macro call");
  DiagnosticSink::AddNote(d, {other, 1, 7}, "macro defined here");
  EXPECT_EQ(Render(d, sources_),
            "deck.csmp:1:1: error: bad macro call\n"
            "    1 | TITLE PENDULUM\n"
            "      | ^\n"
            "lib.csmp:1:7: note: macro defined here\n"
            "    1 | MACRO Y=LAG(X)\n"
            "      |       ^\n");
}

TEST(Render, NonPrintableBytesShowAsQuestionMarks) {
  SourceSet sources;
  uint32_t id = sources.Add(SourceFile("d.csmp", "X = \xC3\xA9 + 1\n"));
  Diagnostic d{Severity::kError, {id, 1, 5}, "invalid byte 0xC3", {}};
  EXPECT_EQ(Render(d, sources),
            "d.csmp:1:5: error: invalid byte 0xC3\n"
            "    1 | X = ?? + 1\n"
            "      |     ^\n");
}

TEST(Render, CaretFollowsExpandedTabs) {
  // "\tY = Z": the tab fills columns 1-8, so Z is at column 13 of the card image.
  SourceSet sources;
  uint32_t id = sources.Add(SourceFile("d.csmp", "\tY = Z\n"));
  Diagnostic d{Severity::kError, {id, 1, 13}, "undefined variable 'Z'", {}};
  EXPECT_EQ(Render(d, sources),
            "d.csmp:1:13: error: undefined variable 'Z'\n"
            "    1 |         Y = Z\n"
            "      |             ^\n");
}

TEST(Render, WideLineNumberKeepsTheBarsAligned) {
  std::string text;
  for (int i = 1; i < 123456; ++i) text += "\n";
  text += "X\n";
  SourceSet sources;
  uint32_t id = sources.Add(SourceFile("d.csmp", text));
  Diagnostic d{Severity::kError, {id, 123456, 1}, "m", {}};
  EXPECT_EQ(Render(d, sources),
            "d.csmp:123456:1: error: m\n"
            "123456 | X\n"
            "       | ^\n");
}

TEST(DiagnosticSink, CountsErrorsNotWarnings) {
  DiagnosticSink sink;
  EXPECT_FALSE(sink.has_errors());
  sink.Warning({0, 1, 1}, "w");
  EXPECT_FALSE(sink.has_errors());
  EXPECT_EQ(sink.error_count(), 0);
  Diagnostic& e = sink.Error({0, 2, 1}, "e");
  DiagnosticSink::AddNote(e, {0, 3, 1}, "n");
  sink.Error({0, 4, 1}, "e2");
  EXPECT_TRUE(sink.has_errors());
  EXPECT_EQ(sink.error_count(), 2);
  ASSERT_EQ(sink.diagnostics().size(), 3u);
  EXPECT_EQ(sink.diagnostics()[0].severity, Severity::kWarning);
  EXPECT_EQ(sink.diagnostics()[1].severity, Severity::kError);
  ASSERT_EQ(sink.diagnostics()[1].notes.size(), 1u);
  EXPECT_EQ(sink.diagnostics()[1].notes[0].severity, Severity::kNote);
  EXPECT_EQ(sink.diagnostics()[1].notes[0].message, "n");
  sink.Clear();
  EXPECT_FALSE(sink.has_errors());
  EXPECT_TRUE(sink.diagnostics().empty());
}

TEST(ClosestName, PicksTheNearestWithinOneEditPerThreeCharacters) {
  // THETAD -> THETA: delete D (1 edit). THETAD -> THETDT: replace A by D, D by T (2).
  EXPECT_EQ(ClosestName("THETAD", {"THETDT", "THETA", "OMEGA"}), "THETA");
  // Six characters allow 6/3 = 2 edits.
  EXPECT_EQ(ClosestName("THETAD", {"THETDT", "OMEGA"}), "THETDT");
  // THETAD -> OMEGA needs more than 2 edits.
  EXPECT_EQ(ClosestName("THETAD", {"OMEGA"}), "");
}

TEST(ClosestName, ShortNamesAllowOneEdit) {
  EXPECT_EQ(ClosestName("XD", {"XDOT", "X"}), "X");  // XD -> X: 1; XD -> XDOT: 2
  EXPECT_EQ(ClosestName("AB", {"CD"}), "");          // 2 substitutions
}

TEST(ClosestName, SwappedNeighboursAreOneEdit) {
  // A swap of two neighbouring letters is one edit (optimal string alignment):
  // PRDLE -> PRDEL is one edit, within the 5/3 = 1 allowed.
  EXPECT_EQ(ClosestName("PRDLE", {"PRDEL"}), "PRDEL");
  EXPECT_EQ(ClosestName("SQTR", {"SQRT", "SIN"}), "SQRT");
  // Two separate swaps are two edits: too many for 4/3 = 1.
  EXPECT_EQ(ClosestName("RPDLE", {"PRDEL"}), "");
  // A letter moved two places is not one swap: TMIE -> TIME is a swap (1),
  // but TEMI -> TIME needs two edits.
  EXPECT_EQ(ClosestName("TMIE", {"TIME"}), "TIME");
  EXPECT_EQ(ClosestName("TEMI", {"TIME"}), "");
}

TEST(ClosestName, LongNamesAreComparedInFull) {
  // Past 64 characters the rows are on the heap; the count is the same. 90 letters allow
  // 30 edits: 30 substitutions at the end are within it, 31 are not.
  const std::string a(90, 'A');
  EXPECT_EQ(ClosestName(a, {std::string(60, 'A') + std::string(30, 'B')}),
            std::string(60, 'A') + std::string(30, 'B'));
  EXPECT_EQ(ClosestName(a, {std::string(59, 'A') + std::string(31, 'B')}), "");
  // A length difference alone past the limit: 90 against 59 letters is 31 deletions.
  EXPECT_EQ(ClosestName(a, {std::string(59, 'A')}), "");
  EXPECT_EQ(ClosestName(a, {std::string(60, 'A')}), std::string(60, 'A'));
  // The nearer of two, whichever comes first; a swap past column 64 is still one edit.
  std::string swapped = a;
  swapped[70] = 'B';
  swapped[71] = 'C';
  std::string b = a;
  b[70] = 'C';
  b[71] = 'B';
  EXPECT_EQ(ClosestName(b, {std::string(80, 'A'), swapped}), swapped);
}

TEST(ClosestName, ExactMatchIsNoSuggestionAndTiesGoToTheFirst) {
  EXPECT_EQ(ClosestName("TIME", {"TIME"}), "");
  EXPECT_EQ(ClosestName("TIME", {"TIME", "TIMX"}), "TIMX");
  EXPECT_EQ(ClosestName("TIME", {"TIMX", "TIMY"}), "TIMX");
  EXPECT_EQ(ClosestName("TIME", {}), "");
}

}  // namespace
}  // namespace csmp

namespace csmp {
namespace {

TEST(RenderLongLine, CutsFarRightOfTheCaret) {
  SourceSet sources;
  std::string line(300, 'X');
  uint32_t f = sources.Add(SourceFile("long.csmp", line + "\n"));
  Diagnostic d{Severity::kError, {f, 1, 5}, "bad", {}};
  // 100 columns are kept (more than col + 20 = 25), then " ..." marks the cut.
  EXPECT_EQ(Render(d, sources),
            "long.csmp:1:5: error: bad\n"
            "    1 | " +
                std::string(100, 'X') +
                " ...\n"
                "      |     ^\n");
  d.loc.column = 150;  // the caret far right: 170 columns kept
  EXPECT_EQ(Render(d, sources),
            "long.csmp:1:150: error: bad\n"
            "    1 | " +
                std::string(170, 'X') +
                " ...\n"
                "      | " +
                std::string(149, ' ') + "^\n");
}

}  // namespace
}  // namespace csmp

namespace csmp {
namespace {

TEST(Expansion, DiagnosticInAMacroNamesEveryCallOutwards) {
  SourceSet sources;
  uint32_t f = sources.Add(SourceFile("m.csmp", "MACRO Y=F(X)\n   Y = Q\nENDMAC\n   Z = F(1.0)\n"));
  DiagnosticSink diag;
  uint32_t outer = diag.AddExpansion("G", SourceLoc{f, 4, 8});
  uint32_t inner = diag.AddExpansion("F", SourceLoc{f, 4, 8, outer});
  Diagnostic& d = diag.Error(SourceLoc{f, 2, 8, inner}, "undefined variable 'Q'");
  DiagnosticSink::AddNote(d, SourceLoc{f, 2, 8, inner}, "a note of the error's own");
  EXPECT_EQ(Render(d, sources),
            "m.csmp:2:8: error: undefined variable 'Q'\n"
            "    2 |    Y = Q\n"
            "      |        ^\n"
            "m.csmp:2:8: note: a note of the error's own\n"
            "m.csmp:4:8: note: in expansion of macro 'F' called here\n"
            "    4 |    Z = F(1.0)\n"
            "      |        ^\n"
            "m.csmp:4:8: note: in expansion of macro 'G' called here\n"
            "    4 |    Z = F(1.0)\n"
            "      |        ^\n");
  EXPECT_TRUE(diag.Warning(SourceLoc{f, 2, 8}, "w").expansion_notes.empty());
}

}  // namespace
}  // namespace csmp
