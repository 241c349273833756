// End to end: the error RKS achieves at CSMP's default RELERR/ABSERR is no larger than the
// error CSMP III's own RKS shows in a published listing (docs/methods.md §1): the five
// CSTRs of tests/golden/five_cstrs.csmp against the closed form
// Cn(t) = 10 (1 - e^-t sum_{k<n} t^k/k!) and against the printed table
// tests/golden/five_cstrs.published.txt (Stenstrom 1974, example problem 4).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

double Exact(int n, double t) {
  double sum = 0, term = 1;
  for (int k = 0; k < n; ++k) {
    sum += term;
    term *= t / (k + 1);
  }
  return 10 * (1 - std::exp(-t) * sum);
}

// TIME (in quarters) -> the printed C1..C5 of the published table.
std::map<long, std::vector<double>> Published() {
  std::ifstream in(std::string(CSMP_SOURCE_DIR) + "/tests/golden/five_cstrs.published.txt");
  std::map<long, std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("CSMP", 0) == 0 || line.rfind("TIME", 0) == 0)
      continue;
    std::istringstream fields(line);
    double t = 0, v = 0;
    fields >> t;
    std::vector<double> c;
    for (int i = 0; fields >> v; ++i)
      if (i % 2 == 0) c.push_back(v);  // C1, C1DOT, C2, ...: every other value
    rows[std::lround(4 * t)] = c;
  }
  return rows;
}

TEST(Accuracy, RksAtTheDefaultBoundsIsNoLessAccurateThanCsmpIiisPublishedListing) {
  const std::map<long, std::vector<double>> published = Published();
  ASSERT_EQ(published.size(), 61u);
  for (const char* method : {"rks", "rksdp"}) {
    Outcome o = RunCsmp(std::string("run --format csv --method ") + method +
                        " tests/golden/five_cstrs.csmp");
    ASSERT_EQ(o.exit_code, 0) << o.err;
    Csv csv = ParseCsv(o.out);
    ASSERT_EQ(csv.rows.size(), 61u);
    std::vector<double> ours(5, 0.0), csmp(5, 0.0);
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = csv.Value(r, "TIME");
      const std::vector<double>& printed = published.at(std::lround(4 * t));
      ASSERT_EQ(printed.size(), 5u);
      for (int n = 1; n <= 5; ++n) {
        const double exact = Exact(n, t);
        const double mine = std::fabs(csv.Value(r, "C" + std::to_string(n)) - exact);
        const double theirs = std::fabs(printed[static_cast<size_t>(n - 1)] - exact);
        ours[static_cast<size_t>(n - 1)] = std::fmax(ours[static_cast<size_t>(n - 1)], mine);
        csmp[static_cast<size_t>(n - 1)] = std::fmax(csmp[static_cast<size_t>(n - 1)], theirs);
        // Every value: no further from the exact one than CSMP's printed value, or than
        // half a unit of the 5th digit CSMP printed (below that the listing cannot tell).
        const double half_unit =
            exact == 0 ? 0 : 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(exact))) - 4);
        EXPECT_LE(mine, std::fmax(theirs, half_unit)) << method << " C" << n << " TIME " << t;
      }
    }
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_LE(ours[i], csmp[i]) << method << " largest error of C" << i + 1;
    }
    // The start-up, where CSMP's short steps were most accurate (the published C5 at
    // TIME 0.25 is 6.6035E-05, the exact value 6.6117E-05).
    EXPECT_LE(std::fabs(csv.Value(1, "C5") - Exact(5, 0.25)),
              std::fabs(6.6035e-05 - Exact(5, 0.25)));
  }
}

}  // namespace
}  // namespace csmp::testing
