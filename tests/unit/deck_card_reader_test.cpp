// Card reader: columns, comments, blank cards, continuation, case, ';' splitting,
// bad bytes, FORTRAN cards after STOP. Columns in the expectations are counted by
// hand on the card texts written in each test.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "deck/card_reader.hpp"

namespace csmp::deck {
namespace {

class CardReaderTest : public ::testing::Test {
 protected:
  CardDeck Read(const std::string& text, const ReaderOptions& options = {}) {
    id_ = sources_.Add(SourceFile("deck.csmp", text));
    return ReadCards(sources_, id_, sink_, options);
  }
  // Every diagnostic, rendered and concatenated.
  std::string Rendered() const {
    std::string out;
    for (const Diagnostic& d : sink_.diagnostics()) out += Render(d, sources_);
    return out;
  }
  std::vector<std::string> Texts(const CardDeck& deck) const {
    std::vector<std::string> out;
    for (const LogicalStatement& s : deck.statements) out.push_back(s.text);
    return out;
  }
  SourceLoc Loc(uint32_t line, uint32_t column) const { return {id_, line, column}; }

  SourceSet sources_;
  DiagnosticSink sink_;
  uint32_t id_ = 0;
};

// A card of exactly 80 columns: text in 1-72, the sequence field in 73-80.
std::string Card(const std::string& text, const std::string& sequence) {
  std::string card = text;
  card.resize(72, ' ');
  return card + sequence;
}

TEST_F(CardReaderTest, OneStatementPerCard) {
  CardDeck deck = Read("      X = 1\nY = X\n");
  EXPECT_EQ(deck.file, id_);
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = X"}));
  EXPECT_TRUE(sink_.diagnostics().empty());
  const LogicalStatement& s = deck.statements[0];
  // "X = 1" from column 7 to 11, plus the end position after the last character.
  ASSERT_EQ(s.locs.size(), s.text.size() + 1);
  EXPECT_EQ(s.loc(), Loc(1, 7));
  EXPECT_EQ(s.At(4), Loc(1, 11));
  EXPECT_EQ(s.locs.back(), Loc(1, 12));
  EXPECT_EQ(s.At(99), Loc(1, 12));
}

TEST_F(CardReaderTest, SequenceFieldInColumns73To80IsIgnored) {
  CardDeck deck = Read(Card("      X = 1", "SEQ00010") + "\n" + Card("Y = 2", "...00020") + "\n" +
                       Card("Z = 3", "ABCD;E=F") + "\n");
  // The "..." and ';' in the sequence field neither continue nor split; as they are no
  // sequence number (letters and digits), each such field is a warning at column 73.
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = 2", "Z = 3"}));
  ASSERT_EQ(sink_.diagnostics().size(), 2u) << Rendered();
  EXPECT_EQ(sink_.diagnostics()[0].severity, Severity::kWarning);
  EXPECT_EQ(sink_.diagnostics()[0].loc, Loc(2, 73));
  EXPECT_EQ(sink_.diagnostics()[1].loc, Loc(3, 73));
  EXPECT_FALSE(sink_.has_errors());
}

TEST_F(CardReaderTest, StatementIsCutAtColumn72) {
  // "Y = A + B" placed so that B falls in column 73: the statement ends at '+'.
  std::string card = std::string(64, ' ') + "Y = A + B";  // Y at 65, '+' at 71, B at 73
  ASSERT_EQ(card.find('B'), 72u);
  CardDeck deck = Read(card + "\n");
  ASSERT_EQ(deck.statements.size(), 1u);
  EXPECT_EQ(deck.statements[0].text, "Y = A +");
  EXPECT_EQ(deck.statements[0].loc(), Loc(1, 65));
  EXPECT_EQ(deck.statements[0].At(6), Loc(1, 71));
}

TEST_F(CardReaderTest, FreeFormReadsTheWholeCard) {
  std::string card = std::string(64, ' ') + "Y = A + B";
  CardDeck deck = Read(card + "\n", ReaderOptions{0});
  ASSERT_EQ(deck.statements.size(), 1u);
  EXPECT_EQ(deck.statements[0].text, "Y = A + B");
  EXPECT_EQ(deck.statements[0].At(8), Loc(1, 73));
}

TEST_F(CardReaderTest, TextBeyondColumn80IsIgnoredWithAWarning) {
  std::string card = Card("X = 1", "00000010") + "+ 2";
  CardDeck deck = Read(card + "\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1"}));
  EXPECT_FALSE(sink_.has_errors());
  std::string want =
      "deck.csmp:1:81: warning: text beyond column 80 is ignored (CSMP reads columns 1-72)\n";
  want += "    1 | " + card + "\n";
  want += "      | " + std::string(80, ' ') + "^\n";  // caret under column 81
  EXPECT_EQ(Rendered(), want);
}

TEST_F(CardReaderTest, BlanksBeyondColumn80AreNoWarning) {
  CardDeck deck = Read(Card("X = 1", "00000010") + "     \n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1"}));
  EXPECT_TRUE(sink_.diagnostics().empty()) << Rendered();
}

TEST_F(CardReaderTest, CommentCardsAreSkipped) {
  CardDeck deck = Read("* A PENDULUM\n*\nX = 1\n*Y = 2\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1"}));
  EXPECT_EQ(deck.statements[0].loc(), Loc(3, 1));
}

TEST_F(CardReaderTest, CommentMayHoldAnyText) {
  // A comment is not read: accented letters and long lines in it are fine.
  CardDeck deck = Read("* M\xC3\xBCller's model" + std::string(90, '-') + "\nX = 1\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1"}));
  EXPECT_TRUE(sink_.diagnostics().empty()) << Rendered();
}

TEST_F(CardReaderTest, StarOutsideColumn1IsNoComment) {
  CardDeck deck = Read(" * X\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"* X"}));
  EXPECT_EQ(deck.statements[0].loc(), Loc(1, 2));
}

TEST_F(CardReaderTest, BlankCardsAreSkipped) {
  // An empty line, a line of blanks, a tab, and a card with only a sequence field.
  CardDeck deck = Read("\n      \nX = 1\n\t\n" + Card("", "00000040") + "\nY = 2\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = 2"}));
  EXPECT_EQ(deck.statements[1].loc(), Loc(6, 1));
  EXPECT_TRUE(sink_.diagnostics().empty()) << Rendered();
}

TEST_F(CardReaderTest, ContinuationAcrossThreeCards) {
  CardDeck deck = Read(
      "      Y = A + ...\n"  // Y 7, '=' 9, A 11, '+' 13, "..." 15-17
      "   B + ...\n"         // B 4, '+' 6, "..." 8-10
      "  C\n");              // C 3
  ASSERT_EQ(deck.statements.size(), 1u);
  const LogicalStatement& s = deck.statements[0];
  // Cards are joined by one blank, which takes the position of the "..." it stands for.
  EXPECT_EQ(s.text, "Y = A + B + C");
  EXPECT_EQ(s.original(), "Y = A + B + C");
  EXPECT_TRUE(s.raw.empty());  // no lower case: text is the original
  std::vector<SourceLoc> want = {
      Loc(1, 7),  Loc(1, 8),  Loc(1, 9),  Loc(1, 10),
      Loc(1, 11), Loc(1, 12), Loc(1, 13), Loc(1, 15),  // joining blank: card 1's "..."
      Loc(2, 4),  Loc(2, 5),  Loc(2, 6),  Loc(2, 8),   // joining blank: card 2's "..."
      Loc(3, 3),  Loc(3, 4),                           // end
  };
  EXPECT_EQ(s.locs.ToVector(), want);
  EXPECT_TRUE(sink_.diagnostics().empty()) << Rendered();
}

TEST_F(CardReaderTest, ContinuationSkipsCommentAndBlankCards) {
  CardDeck deck = Read("PRINT X, ...\n* the rest\n\n   Y\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"PRINT X, Y"}));
  EXPECT_EQ(deck.statements[0].At(9), Loc(4, 4));
}

TEST_F(CardReaderTest, ContinuationMarkWithoutBlankBeforeIt) {
  CardDeck deck = Read("Y = A+...\nB\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"Y = A+ B"}));
}

TEST_F(CardReaderTest, UpperCasesOutsideApostropheStrings) {
  CardDeck deck = Read("  theta = intgrl(th0, 'Abc'//x) + y\n");
  ASSERT_EQ(deck.statements.size(), 1u);
  EXPECT_EQ(deck.statements[0].text, "THETA = INTGRL(TH0, 'Abc'//X) + Y");
  EXPECT_EQ(deck.statements[0].original(), "theta = intgrl(th0, 'Abc'//x) + y");
  EXPECT_EQ(deck.statements[0].text.size(), deck.statements[0].raw.size());
}

TEST_F(CardReaderTest, RawTextKeepsCaseAcrossContinuation) {
  CardDeck deck = Read("label Run One ...\n  of Two\n");
  ASSERT_EQ(deck.statements.size(), 1u);
  EXPECT_EQ(deck.statements[0].text, "LABEL RUN ONE OF TWO");
  EXPECT_EQ(deck.statements[0].original(), "label Run One of Two");
}

TEST_F(CardReaderTest, SemicolonSplitsStatements) {
  CardDeck deck = Read("X = 1; Y = 2;Z=3\n");  // Y at 8, Z at 14
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = 2", "Z=3"}));
  EXPECT_EQ(deck.statements[0].locs.back(), Loc(1, 6));  // after '1' at 5
  EXPECT_EQ(deck.statements[1].loc(), Loc(1, 8));
  EXPECT_EQ(deck.statements[2].loc(), Loc(1, 14));
  EXPECT_EQ(deck.statements[2].locs.back(), Loc(1, 17));
}

TEST_F(CardReaderTest, EmptyPiecesBetweenSemicolonsAreDropped) {
  CardDeck deck = Read("X = 1;; ;Y = 2;\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = 2"}));
}

TEST_F(CardReaderTest, SemicolonInsideApostrophesDoesNotSplit) {
  CardDeck deck = Read("X = 'A;B'; Y = 2\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 'A;B'", "Y = 2"}));
}

TEST_F(CardReaderTest, ListKeywordIsRepeatedAfterSemicolon) {
  // FST's "TIMER FINTIM=1.; PRDEL=.1": T1 I2 M3 E4 R5, FINTIM 7-12, '=' 13, "1." 14-15,
  // ';' 16, PRDEL 18-22, '=' 23, ".1" 24-25.
  CardDeck deck = Read("TIMER FINTIM=1.; PRDEL=.1\n");
  ASSERT_EQ(deck.statements.size(), 2u);
  EXPECT_EQ(deck.statements[0].text, "TIMER FINTIM=1.");
  const LogicalStatement& s = deck.statements[1];
  EXPECT_EQ(s.text, "TIMER PRDEL=.1");
  EXPECT_EQ(s.original(), "TIMER PRDEL=.1");
  ASSERT_EQ(s.locs.size(), s.text.size() + 1);
  // The inserted keyword and its blank point at the item they were added for.
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(s.locs[i], Loc(1, 18)) << i;
  EXPECT_EQ(s.At(6), Loc(1, 18));   // P
  EXPECT_EQ(s.At(11), Loc(1, 23));  // '='
  EXPECT_EQ(s.At(13), Loc(1, 25));  // '1'
  EXPECT_EQ(s.locs.back(), Loc(1, 26));
}

TEST_F(CardReaderTest, ListKeywordIsNotRepeatedBeforeAnotherKeyword) {
  CardDeck deck = Read("param a=1, b=2; PARAM c=3; incon x0=0.\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"PARAM A=1, B=2", "PARAM C=3", "INCON X0=0."}));
  EXPECT_EQ(deck.statements[2].original(), "incon x0=0.");
}

TEST_F(CardReaderTest, OtherStatementsAreNotGivenAKeyword) {
  CardDeck deck = Read("Y = 1; Z = 2\nPRINT X; Y = 3\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"Y = 1", "Z = 2", "PRINT X", "Y = 3"}));
}

TEST_F(CardReaderTest, TitleAndLabelAreNotSplit) {
  CardDeck deck = Read("title Run 1; k=2\nLABEL a;b\n");
  ASSERT_EQ(deck.statements.size(), 2u);
  EXPECT_EQ(deck.statements[0].text, "TITLE RUN 1; K=2");
  EXPECT_EQ(deck.statements[0].original(), "title Run 1; k=2");
  EXPECT_EQ(deck.statements[1].text, "LABEL A;B");
}

TEST_F(CardReaderTest, NonAsciiByteIsAnError) {
  // "      Y = 2*X" then U+00E9 as C3 A9 in columns 14-15: one error, at its first byte.
  CardDeck deck = Read("X = 1\n      Y = 2*X\xC3\xA9\n");
  EXPECT_EQ(sink_.error_count(), 1);
  EXPECT_EQ(Rendered(),
            "deck.csmp:2:14: error: invalid byte 0xC3 in card: CSMP decks are ASCII text\n"
            "    2 |       Y = 2*X??\n"
            "      |              ^\n");
  // The bad bytes read as blanks, so the rest of the deck can still be checked.
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = 2*X"}));
}

TEST_F(CardReaderTest, EachRunOfBadBytesIsReported) {
  // Control bytes count too: 0x01 0x02 at columns 3-4 are one run, 0xFF at 10 another,
  // DEL (0x7F) at 12 a third.
  CardDeck deck = Read("A=\x01\x02 + B \xFF \x7F\n");
  EXPECT_EQ(sink_.error_count(), 3);
  ASSERT_EQ(sink_.diagnostics().size(), 3u);
  EXPECT_EQ(sink_.diagnostics()[0].loc, Loc(1, 3));
  EXPECT_EQ(sink_.diagnostics()[0].message, "invalid byte 0x01 in card: CSMP decks are ASCII text");
  EXPECT_EQ(sink_.diagnostics()[1].loc, Loc(1, 10));
  EXPECT_EQ(sink_.diagnostics()[1].message, "invalid byte 0xFF in card: CSMP decks are ASCII text");
  EXPECT_EQ(sink_.diagnostics()[2].loc, Loc(1, 12));
  EXPECT_EQ(sink_.diagnostics()[2].message, "invalid byte 0x7F in card: CSMP decks are ASCII text");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"A=   + B"}));
}

TEST_F(CardReaderTest, StrayCarriageReturnIsReported) {
  CardDeck deck = Read("X = 1\rY\n");
  ASSERT_EQ(sink_.diagnostics().size(), 1u);
  EXPECT_EQ(sink_.diagnostics()[0].loc, Loc(1, 6));
  EXPECT_EQ(sink_.diagnostics()[0].message, "invalid byte 0x0D in card: CSMP decks are ASCII text");
}

TEST_F(CardReaderTest, CardsAfterStopAreFortranUpToEndjob) {
  CardDeck deck = Read(
      "X = F(1.0)\n"
      "END\n"
      "STOP\n"
      "      FUNCTION F(a)\n"
      "* a FORTRAN comment; not split\n"
      "\n"
      "      F = 2.*a\n"
      "      RETURN\n"
      "      END\n"
      "ENDJOB\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = F(1.0)", "END", "STOP", "ENDJOB"}));
  EXPECT_EQ(deck.statements[3].loc(), Loc(10, 1));
  std::vector<std::string> want = {"      FUNCTION F(a)",
                                   "* a FORTRAN comment; not split",
                                   "",
                                   "      F = 2.*a",
                                   "      RETURN",
                                   "      END"};
  ASSERT_EQ(deck.fortran.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(deck.fortran[i].text, want[i]) << i;
    EXPECT_EQ(deck.fortran[i].loc, Loc(static_cast<uint32_t>(4 + i), 1)) << i;
  }
  EXPECT_TRUE(sink_.diagnostics().empty()) << Rendered();
}

TEST_F(CardReaderTest, FortranCardsAreCutAtColumn72) {
  CardDeck deck = Read("STOP\n" + Card("      X = 1", "SEQ00020") + "\nENDJOB\n");
  ASSERT_EQ(deck.fortran.size(), 1u);
  EXPECT_EQ(deck.fortran[0].text, Card("      X = 1", ""));
}

TEST_F(CardReaderTest, StopOnlyAsAWholeStatement) {
  // "STOPX = 1" is an assignment to STOPX, not a STOP card.
  CardDeck deck = Read("STOPX = 1\nY = 2\n");
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"STOPX = 1", "Y = 2"}));
  EXPECT_TRUE(deck.fortran.empty());
}

TEST_F(CardReaderTest, DeckEndingInAContinuation) {
  CardDeck deck = Read("X = 1\nY = A + ...\n");  // "..." at columns 9-11
  EXPECT_EQ(Texts(deck), (std::vector<std::string>{"X = 1", "Y = A +"}));
  EXPECT_FALSE(sink_.has_errors());
  EXPECT_EQ(Rendered(),
            "deck.csmp:2:9: warning: deck ends inside a continued statement ('...')\n"
            "    2 | Y = A + ...\n"
            "      |         ^\n");
}

TEST_F(CardReaderTest, EmptyDeckHasNoStatements) {
  CardDeck deck = Read("");
  EXPECT_TRUE(deck.statements.empty());
  EXPECT_TRUE(deck.fortran.empty());
  EXPECT_TRUE(sink_.diagnostics().empty());
}

TEST_F(CardReaderTest, TabsCountAsExpandedColumns) {
  // "\tX = 1": X at column 9 after the tab is expanded.
  CardDeck deck = Read("\tX = 1\n");
  ASSERT_EQ(deck.statements.size(), 1u);
  EXPECT_EQ(deck.statements[0].loc(), Loc(1, 9));
}

}  // namespace
}  // namespace csmp::deck
