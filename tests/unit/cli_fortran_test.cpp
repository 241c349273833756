// End to end: user FORTRAN FUNCTIONs after STOP called from the model, with
// storage association, WRITE output and runtime errors (decks in tests/golden).
#include <gtest/gtest.h>

#include <cmath>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

TEST(Fortran, FunctionsWithStorageAssociation) {
  Outcome o = RunCsmp("run --format csv tests/golden/fortran_calls.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 5u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    double t = csv.Value(i, "TIME");
    EXPECT_EQ(csv.Value(i, "DET"), 25.0);  // the hand-computed determinant (deck comment)
    EXPECT_NEAR(csv.Value(i, "Y"), std::exp(-0.5 * t), 1e-8);
  }
  // With CSV on stdout the FORTRAN WRITE record goes to stderr.
  EXPECT_EQ(o.err, " DET3 =  25.000\n");
}

TEST(Fortran, WriteRecordsJoinThePrintedListing) {
  Outcome o = RunCsmp("run tests/golden/fortran_calls.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // F8.3 of 25: "  25.000". The call is in INITIAL, so the record stands after the run's
  // header, as a WRITE of INITIAL's own code does, just before the first row.
  EXPECT_NE(o.out.find("          TIME            Y          DET\n"
                       " DET3 =  25.000\n"
                       "            .0       1.0000       25.000\n"),
            std::string::npos)
      << o.out;
  EXPECT_EQ(o.err, "");
}

TEST(Fortran, TheSortSeesTheWholeArray) {
  // DET = DET3(B11) stands before B11..B33 in INITIAL; sorted, it comes last.
  Outcome o = RunCsmp("check tests/golden/fortran_calls.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("INITIAL: B11 B21 B31 B12 B22 B32 B13 B23 B33 DET\n"), std::string::npos)
      << o.out;
}

TEST(Fortran, RuntimeErrorNamesTheFortranStatement) {
  Outcome o = RunCsmp("run tests/golden/fortran_error.csmp");
  EXPECT_EQ(o.exit_code, 1);
  // A(I) leaves A(3) once I = 1 + INT(2*TIME) reaches 4, at TIME 1.5.
  const std::string head =
      "tests/golden/fortran_error.csmp:8:1: error: run 1: simulation failed at TIME = ";
  ASSERT_EQ(o.err.rfind(head, 0), 0u) << o.err;
  double t = std::strtod(o.err.c_str() + head.size(), nullptr);
  EXPECT_GE(t, 1.5);
  EXPECT_LT(t, 1.75);
  // The headline is the subprogram's own error; the notes show where it failed and which
  // statement called it.
  EXPECT_NE(o.err.find(": in PICK: array subscript out of bounds: subscript 1 of A is 4, the "
                       "bounds are 1:3\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("tests/golden/fortran_error.csmp:16:14: note: the subprogram fails here\n"
                       "   16 |       PICK = A(I)\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("tests/golden/fortran_error.csmp:4:4: note: 'X' is computed here\n"),
            std::string::npos)
      << o.err;
  // The rows before it stay: Y = INTGRL(X) = 0.5 + 1.0 + 0.75 = 2.25 at TIME 1.25 by hand,
  // within the error bounds of the three steps over the jumps of X that no root locates
  // (each ABSERR + RELERR*|Y| = 1.2E-3), and X = A(3) = 3.
  const size_t row = o.out.find("       1.25000 ");
  ASSERT_NE(row, std::string::npos) << o.out;
  char* end = nullptr;
  const double y = std::strtod(o.out.c_str() + row + 14, &end);
  EXPECT_NEAR(y, 2.25, 3.6e-3) << o.out;
  EXPECT_EQ(std::strtod(end, nullptr), 3.0) << o.out;
}

TEST(Fortran, StorageFollowsTheOrderOfDefinition) {
  // The deck's comment works out S = 1253 and Y = S*TIME by hand.
  Outcome o = RunCsmp("run --format csv tests/golden/storage_order.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  Csv csv = ParseCsv(o.out);
  ASSERT_EQ(csv.rows.size(), 3u);
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.Value(i, "S"), 1253.0);
    EXPECT_EQ(csv.Value(i, "Q"), 7.0);
    EXPECT_NEAR(csv.Value(i, "Y"), 1253.0 * csv.Value(i, "TIME"), 1e-6);
  }
}

TEST(Fortran, CallArityIsChecked) {
  Outcome o = RunCsmp("run tests/errors/fortran_arity.csmp");
  EXPECT_EQ(o.exit_code, 65);
}

TEST(CliFortran, SubprogramWritesComeInOrderWithTheRows) {
  Outcome o = RunCsmp("run tests/golden/fortran_write_order.csmp");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // By hand: F6.2 of -1, 0, .5 and 1; the INITIAL call's line after the header (the
  // column heading), each DYNAMIC line before its row, and none from trial evaluations.
  const std::string expected =
      "          TIME            Y\n"
      " SHOW AT -1.00\n"
      " SHOW AT  0.00\n"
      "            .0           .0\n"
      " SHOW AT  0.50\n"
      "       .500000       .50000\n"
      " SHOW AT  1.00\n"
      "       1.00000       1.0000\n";
  EXPECT_NE(o.out.find(expected), std::string::npos) << o.out;
  size_t count = 0;
  for (size_t p = o.out.find(" SHOW AT"); p != std::string::npos; p = o.out.find(" SHOW AT", p + 1))
    ++count;
  EXPECT_EQ(count, 4u) << o.out;
}

}  // namespace
}  // namespace csmp::testing
