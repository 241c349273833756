// `--jacobian` and METHOD STIFF's exact Jacobian end to end: the option's values and
// errors, the same solution as CVODE's difference quotients, the central-difference
// check over every golden deck run as STIFF, and the fallback for FORTRAN functions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace csmp {
namespace {

using testing::Outcome;
using testing::RunCsmp;

/// The numbers of one --stats line field ("rhs evaluations 123" -> 123), per run.
std::vector<double> StatField(const std::string& err, const std::string& field) {
  std::vector<double> out;
  std::regex re(field + " ([-+0-9.eE]+)");
  for (std::sregex_iterator it(err.begin(), err.end(), re), end; it != end; ++it)
    out.push_back(std::stod((*it)[1].str()));
  return out;
}

/// Every number of a CSV table (rows after the header), in order.
std::vector<double> CsvNumbers(const std::string& csv) {
  std::vector<double> out;
  const testing::Csv table = testing::ParseCsv(csv);
  for (const auto& row : table.rows)
    for (const std::string& cell : row) out.push_back(std::strtod(cell.c_str(), nullptr));
  return out;
}

TEST(CliJacobian, AnUnknownValueIsAUsageError) {
  Outcome o = RunCsmp("run models/vanderpol.csmp --jacobian sparce");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_NE(o.err.find("error: unknown --jacobian 'sparce' (auto, dense, sparse or dq"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("did you mean 'sparse'?"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty());
}

// Van der Pol, mu = 1000: the exact Jacobian gives the solution CVODE's difference
// quotients give (to the run's tolerances), with fewer evaluations of the model.
TEST(CliJacobian, VanDerPolExactAgreesWithDifferenceQuotients) {
  Outcome exact = RunCsmp("run models/vanderpol.csmp --format csv --stats");
  Outcome dq = RunCsmp("run models/vanderpol.csmp --format csv --stats --jacobian dq");
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  ASSERT_EQ(dq.exit_code, 0) << dq.err;
  EXPECT_NE(exact.err.find("(exact, dense, 4 nonzeros of 2x2"), std::string::npos) << exact.err;
  EXPECT_NE(dq.err.find("(difference quotients (CVODE, dense): --jacobian dq)"), std::string::npos)
      << dq.err;
  const std::vector<double> a = CsvNumbers(exact.out), b = CsvNumbers(dq.out);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  // Rows away from the fast jumps: X1 near +-2 changes slowly, so a tiny phase difference
  // between the two runs moves it little (RELERR 1E-6 per step, 3000 time units).
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 2e-3 * (1 + std::fabs(b[i])));
  const double rhs_exact = StatField(exact.err, "rhs evaluations").at(0);
  const double rhs_dq = StatField(dq.err, "rhs evaluations").at(0);
  EXPECT_LT(rhs_exact, rhs_dq);
  EXPECT_GT(StatField(exact.err, "jacobian evaluations").at(0), 0);
}

/// A stiff chain of 80 cells (bench/gen_stiff_chain.py's model); `extra` is added to R40.
std::string ChainDeck(const std::string& extra) {
  std::string deck = "CONSTANT D=1.0E4, R=1.0\n   R1 = D*(1.0 - 2.0*C1 + C2) - R*C1**3\n";
  const int n = 80;
  for (int i = 2; i < n; ++i)
    deck += "   R" + std::to_string(i) + " = D*(C" + std::to_string(i - 1) + " - 2.0*C" +
            std::to_string(i) + " + C" + std::to_string(i + 1) + ") - R*C" + std::to_string(i) +
            "**3" + (i == 40 ? extra : "") + "\n";
  deck += "   R80 = D*(C79 - C80) - R*C80**3\n";
  for (int i = 1; i <= n; ++i)
    deck += "   C" + std::to_string(i) + " = INTGRL(0.0, R" + std::to_string(i) + ")\n";
  deck += "TIMER FINTIM=0.5, PRDEL=0.1\nMETHOD STIFF\nPRINT C1, C40, C80\nEND\nSTOP\n";
  return deck;
}

// A DELAY of C10 feeding cell 40: C10's column by difference quotients inside the sparse
// exact matrix, the same solution as CVODE's difference quotients throughout.
TEST(CliJacobian, MemoryBlockColumnsAreDifferenceQuotientsInTheSparseMatrix) {
  const std::string path =
      testing::WriteTempDeck("jacobian_delay.csmp", ChainDeck(" + 5.0*DELAY(20, 0.01, C10)"));
  const std::string common = "run '" + path + "' --format csv --stats --relerr 1e-7 --abserr 1e-10";
  Outcome mixed = RunCsmp(common);
  Outcome dq = RunCsmp(common + " --jacobian dq");
  ASSERT_EQ(mixed.exit_code, 0) << mixed.err;
  ASSERT_EQ(dq.exit_code, 0) << dq.err;
  EXPECT_NE(mixed.err.find("exact, sparse (KLU), 239 nonzeros of 80x80, 3 colours (1 tangent "
                           "sweeps), 1 columns by difference quotients"),
            std::string::npos)
      << mixed.err;
  const std::vector<double> a = CsvNumbers(mixed.out), b = CsvNumbers(dq.out);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-5 + 1e-5 * std::fabs(b[i]));
}

// A stiff chain: auto takes the sparse (KLU) matrix; dense and sparse give one solution.
TEST(CliJacobian, ChainSparseAndDenseGiveOneSolution) {
  const std::string path = testing::WriteTempDeck("jacobian_chain.csmp", ChainDeck(""));
  Outcome sparse = RunCsmp("run '" + path + "' --format csv --stats --relerr 1e-7 --abserr 1e-10");
  Outcome dense = RunCsmp("run '" + path +
                          "' --format csv --stats --relerr 1e-7 --abserr 1e-10 --jacobian dense");
  Outcome dq =
      RunCsmp("run '" + path + "' --format csv --stats --relerr 1e-7 --abserr 1e-10 --jacobian dq");
  ASSERT_EQ(sparse.exit_code, 0) << sparse.err;
  ASSERT_EQ(dense.exit_code, 0) << dense.err;
  ASSERT_EQ(dq.exit_code, 0) << dq.err;
  EXPECT_NE(sparse.err.find("exact, sparse (KLU), 238 nonzeros of 80x80, 3 colours"),
            std::string::npos)
      << sparse.err;
  EXPECT_NE(dense.err.find("exact, dense"), std::string::npos) << dense.err;
  const std::vector<double> s = CsvNumbers(sparse.out), d = CsvNumbers(dense.out),
                            q = CsvNumbers(dq.out);
  ASSERT_EQ(s.size(), d.size());
  ASSERT_EQ(s.size(), q.size());
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s[i], d[i], 1e-9 + 1e-9 * std::fabs(d[i]));  // the same matrix, two solvers
    EXPECT_NEAR(s[i], q[i], 1e-5 + 1e-5 * std::fabs(q[i]));
  }
}

// Every golden deck, example model and thesis deck whose runs integrate, run as METHOD
// STIFF: at every Jacobian evaluation the exact Jacobian agrees with central difference
// quotients (where the model is smooth across their stencil).
TEST(CliJacobian, DecksAgreeWithCentralDifferences) {
  int checked = 0;
  for (const char* folder : {"tests/golden", "models", "models/thesis"}) {
    const std::filesystem::path dir = std::filesystem::path(CSMP_SOURCE_DIR) / folder;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".csmp") continue;
      const std::string deck = std::string(folder) + "/" + entry.path().filename().string();
      Outcome o =
          RunCsmp("run '" + deck + "' --method stiff --jacobian-check --stats -o /dev/null");
      for (double dev : StatField(o.err, "largest deviation")) {
        EXPECT_LT(dev, 1e-4) << deck << "\n" << o.err;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

// A FORTRAN FUNCTION in DYNAMIC: CVODE's difference quotients for the whole model.
TEST(CliJacobian, FortranFunctionsFallBackToDifferenceQuotients) {
  Outcome o = RunCsmp("run tests/golden/fortran_calls.csmp --method stiff --stats -o /dev/null");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("(difference quotients (CVODE, dense): a FORTRAN FUNCTION in DYNAMIC"),
            std::string::npos)
      << o.err;
}

}  // namespace
}  // namespace csmp
