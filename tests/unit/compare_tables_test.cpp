// Comparing listings: the pairs in tests/compare, with the outcome stated by
// hand from what each file was made to differ in (see the comments).
#include <gtest/gtest.h>

#include <cmath>

#include "compare/compare.hpp"
#include "compare_support.hpp"

namespace csmp::compare {
namespace {

using testing::FromFile;
using testing::FromText;

Comparison Pair(const std::string& e, const std::string& a, Options o = {}) {
  auto le = FromFile(e);
  auto la = FromFile(a);
  EXPECT_TRUE(le->listing) << le->Rendered();
  EXPECT_TRUE(la->listing) << la->Rendered();
  if (!le->listing || !la->listing) return {};
  return Compare(*le->listing, *la->listing, o);
}

TEST(CompareTables, FormatOnlyDifferencesAreEqual) {
  // Same numbers; the old listing has carriage controls, D-format TIME, page
  // headers with repeated table headers, E-format values, no RUN lines.
  for (auto [e, a] : {std::pair{"two_runs.out", "two_runs_old.lst"},
                      std::pair{"two_runs_old.lst", "two_runs.out"}}) {
    Comparison c = Pair(e, a);
    EXPECT_TRUE(c.equal()) << Report(c, e, a);
    EXPECT_EQ(c.runs_compared, 2u);
    EXPECT_EQ(c.values_compared, 20u);  // 2 runs x 5 rows x 2 variables
  }
}

TEST(CompareTables, FifthDigitDiffers) {
  // digit5.out has .77881 where two_runs.out has .77880 (run 1, TIME .5, X).
  Comparison c = Pair("two_runs.out", "digit5.out");
  EXPECT_FALSE(c.equal());
  ASSERT_EQ(c.differences.size(), 1u);
  const ValueDiff& d = c.differences[0];
  EXPECT_EQ(d.run, 1);
  EXPECT_EQ(d.time, ".500000");
  EXPECT_EQ(d.column, "X");
  EXPECT_EQ(d.expected, ".77880");
  EXPECT_EQ(d.actual, ".77881");
  EXPECT_NEAR(d.deviation, 1e-5, 1e-12);
  EXPECT_NEAR(d.units, 1.0, 1e-6);  // one unit of the 5th digit (1e-5)
  EXPECT_EQ(d.digits, 5);
  EXPECT_EQ(Report(c, "two_runs.out", "digit5.out"),
            "run 1, TIME .500000, X: expected .77880, actual .77881 (deviation 1e-05, 1 unit "
            "of digit 5)\n"
            "largest deviation per variable:\n"
            "  X: 1e-05 (run 1, TIME .500000), 1 unit of digit 5 (run 1, TIME .500000); 1 of 10 "
            "values differ\n"
            "  XDOT: 0; 0 of 10 values differ\n"
            "different: 1 of 20 values differ\n");
}

TEST(CompareTables, FifthDigitIsEqualAtFour) {
  Options o;
  o.digits = 4;
  Comparison c = Pair("two_runs.out", "digit5.out", o);
  EXPECT_TRUE(c.equal());
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_NEAR(c.columns[0].max_units, 0.1, 1e-6);  // 1e-5 in units of 1e-4
  EXPECT_EQ(c.columns[0].max_units_digits, 4);
}

TEST(CompareTables, ToleranceMode) {
  Options o;
  o.rtol = 1e-5;  // 1e-5 x .7788 = 7.8e-6 < 1e-5: different
  EXPECT_FALSE(Pair("two_runs.out", "digit5.out", o).equal());
  o.rtol = 2e-5;  // 1.56e-5 > 1e-5: equal
  EXPECT_TRUE(Pair("two_runs.out", "digit5.out", o).equal());
  o.rtol = 0;
  o.atol = 1e-5;  // |.77881 - .77880| = 1e-5 (to within the binary error)
  o.atol *= 1.0000001;
  EXPECT_TRUE(Pair("two_runs.out", "digit5.out", o).equal());
}

TEST(CompareTables, MissingAndExtraRun) {
  Comparison c = Pair("two_runs.out", "one_run.out");
  ASSERT_EQ(c.mismatches.size(), 1u);
  EXPECT_EQ(c.mismatches[0].kind, Problem::kMissingRun);
  EXPECT_EQ(c.mismatches[0].run, 2);
  EXPECT_EQ(c.mismatches[0].line, 31u);  // run 2's header in two_runs.out
  EXPECT_TRUE(c.differences.empty());
  EXPECT_FALSE(c.equal());
  EXPECT_NE(Report(c, "E", "A").find("missing run 2: in E (line 31), not in A\n"),
            std::string::npos);
  Comparison r = Pair("one_run.out", "two_runs.out");
  ASSERT_EQ(r.mismatches.size(), 1u);
  EXPECT_EQ(r.mismatches[0].kind, Problem::kExtraRun);
  EXPECT_EQ(r.mismatches[0].run, 2);
}

TEST(CompareTables, MissingColumn) {
  // no_xdot.out prints X only, in both runs.
  Comparison c = Pair("two_runs.out", "no_xdot.out");
  ASSERT_EQ(c.mismatches.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(c.mismatches[k].kind, Problem::kMissingColumn);
    EXPECT_EQ(c.mismatches[k].name, "XDOT");
    EXPECT_EQ(c.mismatches[k].run, k + 1);
  }
  EXPECT_EQ(c.values_compared, 10u);  // X only
  EXPECT_NE(Report(c, "E", "A")
                .find("run 1: missing column XDOT: in E (header line 14), not "
                      "in A\n"),
            std::string::npos);
  Comparison r = Pair("no_xdot.out", "two_runs.out");
  ASSERT_EQ(r.mismatches.size(), 2u);
  EXPECT_EQ(r.mismatches[0].kind, Problem::kExtraColumn);
}

TEST(CompareTables, ExtraRow) {
  // extra_row.out adds TIME 1.25 after the last row of run 2 (its line 37).
  Comparison c = Pair("two_runs.out", "extra_row.out");
  ASSERT_EQ(c.mismatches.size(), 1u);
  EXPECT_EQ(c.mismatches[0].kind, Problem::kExtraRow);
  EXPECT_EQ(c.mismatches[0].run, 2);
  EXPECT_EQ(c.mismatches[0].name, "1.25000");
  EXPECT_EQ(c.mismatches[0].line, 37u);
  Comparison r = Pair("extra_row.out", "two_runs.out");
  ASSERT_EQ(r.mismatches.size(), 1u);
  EXPECT_EQ(r.mismatches[0].kind, Problem::kMissingRow);
  EXPECT_EQ(r.mismatches[0].name, "1.25000");
}

TEST(CompareTables, CsvAgainstTable) {
  // two_runs.csv holds exp(-K t) and -K exp(-K t) as exact doubles; the table
  // prints them to 5 digits, so the table as EXPECTED is equal...
  Comparison c = Pair("two_runs.out", "two_runs.csv");
  EXPECT_TRUE(c.equal()) << Report(c, "two_runs.out", "two_runs.csv");
  EXPECT_EQ(c.values_compared, 20u);
  // ...with the largest X deviation at run 2, TIME 1: .13534 vs 0.1353352832...,
  // 4.717e-6, that is 0.4717 units of the 5th digit (1e-5).
  EXPECT_EQ(c.columns[0].max_deviation_run, 2);
  EXPECT_EQ(c.columns[0].max_deviation_time, "1.00000");
  EXPECT_NEAR(c.columns[0].max_deviation, 0.13534 - 0.1353352832366127, 1e-12);
  // The CSV as EXPECTED holds 15 digits: the table is not equal to it, but is at 5.
  EXPECT_FALSE(Pair("two_runs.csv", "two_runs.out").equal());
  Options o;
  o.digits = 5;
  EXPECT_TRUE(Pair("two_runs.csv", "two_runs.out", o).equal());
}

TEST(CompareTables, TransposedAgainstRectangular) {
  EXPECT_TRUE(Pair("transposed.out", "transposed_rect.out").equal());
  EXPECT_TRUE(Pair("transposed_rect.out", "transposed.out").equal());
}

TEST(CompareTables, RunsMatchByNumberWhenAllHaveOne) {
  auto e = FromText("e", " RUN 1\n TIME X\n .0 1.0\n RUN 2\n TIME X\n .0 2.0\n");
  auto a = FromText("a", " RUN 2\n TIME X\n .0 2.0\n RUN 1\n TIME X\n .0 1.0\n");
  ASSERT_TRUE(e->listing && a->listing);
  EXPECT_TRUE(Compare(*e->listing, *a->listing, {}).equal());
  // Without numbers on one side the order decides: 1.0 vs 2.0, 2.0 vs 1.0.
  auto b = FromText("b", " TIME X\n .0 2.0\n $$$\n TIME X\n .0 1.0\n");
  ASSERT_TRUE(b->listing);
  EXPECT_EQ(Compare(*e->listing, *b->listing, {}).differences.size(), 2u);
}

TEST(CompareTables, ZerosNeedAnExactZeroOrAtol) {
  auto e = FromText("e", " TIME X\n .0 .0\n");
  auto a = FromText("a", " TIME X\n 0.0 1.0E-17\n");
  ASSERT_TRUE(e->listing && a->listing);
  Comparison c = Compare(*e->listing, *a->listing, {});
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_TRUE(std::isnan(c.differences[0].units));
  EXPECT_NE(Report(c, "e", "a").find("(deviation 1e-17, expected is zero)"), std::string::npos);
  Options o;
  o.atol = 1e-12;
  EXPECT_TRUE(Compare(*e->listing, *a->listing, o).equal());
}

}  // namespace
}  // namespace csmp::compare

namespace csmp::compare {
namespace {

TEST(CompareTables, UnreadableMarkIsNeverCompared) {
  // A typed listing with two values that could not be read off the paper: `?`
  // holds the place and is skipped; the readable .88250 is still compared.
  auto e =
      testing::FromText("typed.lst", "  TIME  X  XDOT\n  .0  ?  -.50000\n  .25  .88250  ???\n");
  auto a =
      testing::FromText("typed.lst", "  TIME  X  XDOT\n  .0  7.0  -.50000\n  .25  .88250  9.0\n");
  ASSERT_TRUE(e->listing) << e->Rendered();
  ASSERT_TRUE(a->listing) << a->Rendered();
  Comparison c = Compare(*e->listing, *a->listing, {});
  EXPECT_TRUE(c.equal()) << Report(c, "e", "a");
  EXPECT_EQ(c.values_compared, 2u);
  auto b =
      testing::FromText("typed.lst", "  TIME  X  XDOT\n  .0  1.0  -.50000\n  .25  .88251  9.0\n");
  ASSERT_TRUE(b->listing);
  EXPECT_EQ(Compare(*e->listing, *b->listing, {}).differences.size(), 1u);
  // In ACTUAL a mark is not a number of the run: it differs from a number.
  EXPECT_FALSE(Compare(*a->listing, *e->listing, {}).equal());
}

}  // namespace
}  // namespace csmp::compare
