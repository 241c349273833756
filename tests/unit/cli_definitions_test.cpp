// End to end: every block keeps its definition at every evaluation and every printed
// point, under every method (docs/methods.md §5-6): the decks' exact answers are worked
// out here from closed forms and from the blocks' definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

const char* const kAdaptive[] = {"rks", "rksdp", "milne", "stiff"};
const char* const kFixed[] = {"rksfx", "rect", "trapz", "simp", "adams"};

Csv RunCsv(const std::string& args, std::string* err = nullptr) {
  Outcome o = RunCsmp("run --format csv " + args);
  EXPECT_EQ(o.exit_code, 0) << args << "\n" << o.err;
  if (err != nullptr) *err = o.err;
  return ParseCsv(o.out);
}

// tests/golden/torricelli.csmp: sqrt(DH) = sqrt(2) - t until t = sqrt(2), then DH = 0.
struct Tanks {
  double h1, h2, dh, q;
};
Tanks TanksAt(double t) {
  const double r = std::sqrt(2.0), u = t < r ? r - t : 0.0;
  return {1 + u * u / 2, 1 - u * u / 2, u * u, u};
}

TEST(Definitions, TorricelliTanksUnderAdaptiveMethodsMatchTheClosedForm) {
  for (const char* method : kAdaptive) {
    Csv csv = RunCsv(std::string("--method ") + method + " tests/golden/torricelli.csmp");
    ASSERT_EQ(csv.rows.size(), 7u) << method;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = csv.Value(r, "TIME");
      const Tanks want = TanksAt(t);
      // Each state within its bound ABSERR + RELERR*|H| (1E-3 + 1E-4*2); Q = sqrt(DH)
      // then within sqrt of DH's error, |sqrt(a) - sqrt(b)| <= sqrt(|a - b|).
      EXPECT_NEAR(csv.Value(r, "H1"), want.h1, 1.2e-3) << method << " TIME " << t;
      EXPECT_NEAR(csv.Value(r, "H2"), want.h2, 1.2e-3) << method << " TIME " << t;
      EXPECT_NEAR(csv.Value(r, "Q"), want.q, std::sqrt(2.4e-3)) << method << " TIME " << t;
      // What flows out of one tank flows into the other, in every stage.
      EXPECT_NEAR(csv.Value(r, "H1") + csv.Value(r, "H2"), 2.0, 1e-12) << method;
    }
  }
}

// Under a fixed step h, Euler's map DH -> DH - 2h sign(DH) sqrt|DH| has the 2-cycle
// DH = +-h^2 (h^2 - 2h*h = -h^2), which attracts every start: once DH is small, RECT
// alternates between h^2 and -h^2, and Q between h and -h.
TEST(Definitions, TorricelliTanksUnderFixedStepMethodsRunAndSettle) {
  const double h = 0.5 / 16;  // DELT: PRDEL/16
  for (const char* method : kFixed) {
    Csv csv = RunCsv(std::string("--method ") + method + " tests/golden/torricelli.csmp");
    ASSERT_EQ(csv.rows.size(), 7u) << method;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = csv.Value(r, "TIME");
      const Tanks want = TanksAt(t);
      EXPECT_NEAR(csv.Value(r, "H1"), want.h1, h) << method << " TIME " << t;
      EXPECT_NEAR(csv.Value(r, "H1") + csv.Value(r, "H2"), 2.0, 1e-12) << method;
      if (t >= 2) {
        EXPECT_LE(std::fabs(csv.Value(r, "DH")), 4 * h * h * (1 + 1e-3)) << method << " " << t;
        EXPECT_LE(std::fabs(csv.Value(r, "Q")), 2 * h * (1 + 1e-3)) << method << " TIME " << t;
      }
      if (t >= 2 && std::string(method) == "rect") {
        EXPECT_NEAR(std::fabs(csv.Value(r, "DH")), h * h, 1e-12) << "TIME " << t;
        EXPECT_NEAR(std::fabs(csv.Value(r, "Q")), h, 1e-12) << "TIME " << t;
      }
    }
  }
}

// tests/golden/limit_sqrt.csmp: Z = 2/3 (1 - (1 - t)^1.5) up to t = 1, then 2/3.
TEST(Definitions, LimitFeedingSqrtAndAfgenStaysInRangeUnderEveryMethod) {
  std::vector<std::string> methods(std::begin(kAdaptive), std::end(kAdaptive));
  methods.insert(methods.end(), std::begin(kFixed), std::end(kFixed));
  for (const char* method : kAdaptive) methods.push_back(std::string(method) + " tight");
  for (const std::string& run : methods) {
    // Adaptive methods at the default RELERR/ABSERR (1E-4/1E-3; the global error of a
    // sqrt whose slope is infinite at TIME 1 is a few bounds) and at 1E-8, where the
    // answer must converge; a fixed step of 0.25/16 within a first-order h.
    const bool tight = run.find(" tight") != std::string::npos;
    const std::string method = run.substr(0, run.find(' '));
    std::string err;
    Csv csv = RunCsv("--method " + method + (tight ? " --relerr 1e-8 --abserr 1e-8" : "") +
                         " tests/golden/limit_sqrt.csmp",
                     &err);
    EXPECT_EQ(err, "") << run;  // no AFGEN range warning, no NaN
    ASSERT_EQ(csv.rows.size(), 9u) << run;
    const bool fixed = method == "rksfx" || method == "rect" || method == "trapz" ||
                       method == "simp" || method == "adams";
    const double tolerance = fixed ? 0.25 / 16 : (tight ? 1e-5 : 5e-3);
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = csv.Value(r, "TIME");
      const double z = t < 1 ? 2.0 / 3.0 * (1 - std::pow(1 - t, 1.5)) : 2.0 / 3.0;
      EXPECT_NEAR(csv.Value(r, "Z"), z, tolerance) << run << " TIME " << t;
      EXPECT_EQ(csv.Value(r, "A"), 0.0) << run << " TIME " << t;
      const double x = csv.Value(r, "X"), u = csv.Value(r, "U");
      EXPECT_EQ(csv.Value(r, "XL"), std::fmin(10.0, std::fmax(0.0, x))) << run;
      EXPECT_NEAR(csv.Value(r, "F"), 2 * std::fmin(1.0, std::fmax(0.0, u)), 1e-12) << run;
    }
  }
}

// tests/golden/switch_times.csmp: each block by its definition at the row's TIME, the
// equality included (TIME is the decimal output time exactly).
TEST(Definitions, SwitchesOnTimePrintTheirDefinitionAtTheSwitchingTime) {
  std::vector<std::string> methods(std::begin(kAdaptive), std::end(kAdaptive));
  methods.insert(methods.end(), std::begin(kFixed), std::end(kFixed));
  for (const std::string& method : methods) {
    Csv csv = RunCsv("--method " + method + " tests/golden/switch_times.csmp");
    ASSERT_EQ(csv.rows.size(), 21u) << method;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = csv.Value(r, "TIME");
      ASSERT_EQ(t, r / 10.0) << method;
      const std::string at = method + " TIME " + std::to_string(t);
      EXPECT_EQ(csv.Value(r, "YI"), t - 1.5 < 0 ? -2 : 2) << at;
      EXPECT_EQ(csv.Value(r, "FC"), t < 1.5 ? -1 : (t == 1.5 ? 0 : 1)) << at;
      EXPECT_EQ(csv.Value(r, "CO"), t < 1.5 ? 0 : 1) << at;
      EXPECT_EQ(csv.Value(r, "ST"), t >= 1.5 ? 1 : 0) << at;
      EXPECT_EQ(csv.Value(r, "SF"), t >= 2.0 ? 1 : 0) << at;
      EXPECT_EQ(csv.Value(r, "GE"), t >= 1.5 ? 1 : 0) << at;
      EXPECT_EQ(csv.Value(r, "LE"), t <= 1.5 ? 1 : 0) << at;
      EXPECT_EQ(csv.Value(r, "GT"), t > 1.5 ? 1 : 0) << at;
      EXPECT_EQ(csv.Value(r, "LT"), t < 1.5 ? 1 : 0) << at;
      // QNTZR(1, X): k with k - 1/2 < X <= k + 1/2 (docs/blocks.md).
      EXPECT_EQ(csv.Value(r, "QN"), std::ceil(t - 1.0 - 0.5)) << at;
      EXPECT_EQ(csv.Value(r, "SG"), t - 1.5 >= 0 ? 1 : -1) << at;
      // IMPULS(0, 0.5): 1 at 0, 0.5, 1, 1.5 and 2 = FINTIM.
      EXPECT_EQ(csv.Value(r, "IM"), r % 5 == 0 ? 1 : 0) << at;
    }
  }
}

// tests/golden/switch_states.csmp: X = t, V = 3 - t; the row at 1.5 is the switching
// event, where the argument is zero up to the root finder's tolerance.
TEST(Definitions, SwitchesOnStatesPrintTheEqualityBranchAtTheirEvent) {
  for (const char* method : kAdaptive) {
    Csv csv = RunCsv(std::string("--method ") + method + " tests/golden/switch_states.csmp");
    ASSERT_EQ(csv.rows.size(), 21u) << method;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = r / 10.0, x = t, v = 3 - t;
      const std::string at = std::string(method) + " TIME " + std::to_string(t);
      EXPECT_NEAR(csv.Value(r, "X"), x, 1e-9) << at;
      EXPECT_EQ(csv.Value(r, "YX"), x < 1.5 ? -2 : 2) << at;
      EXPECT_EQ(csv.Value(r, "YV"), v < 1.5 ? -2 : 2) << at;
      EXPECT_EQ(csv.Value(r, "FX"), x < 1.5 ? -1 : (r == 15 ? 0 : 1)) << at;
      EXPECT_EQ(csv.Value(r, "FV"), v < 1.5 ? -1 : (r == 15 ? 0 : 1)) << at;
      EXPECT_EQ(csv.Value(r, "CX"), 1.5 < x ? 0 : 1) << at;
      EXPECT_EQ(csv.Value(r, "GX"), x > 1.5 ? 1 : 0) << at;
      EXPECT_EQ(csv.Value(r, "LV"), v < 1.5 ? 1 : 0) << at;
      // QNTZR at 0.5 and 1.5 (rows 5 and 15, both events): the level below.
      EXPECT_EQ(csv.Value(r, "QX"), std::ceil(x - 1.0 - 0.5)) << at;
      EXPECT_EQ(csv.Value(r, "QV"), std::ceil(v - 1.0 - 0.5)) << at;
    }
  }
}

TEST(Definitions, ANonFiniteValueStopsTheRunAtTheOutputPointNamingIt) {
  const std::string deck = "tests/golden/nan_printed.csmp";
  const std::string want_err =
      deck + ":12:1: error: run 1: simulation failed at TIME = 0.6: 'Z' is NaN\n" +
      "   12 | END\n      | ^\n" + deck + ":8:4: note: 'Z' becomes NaN here\n" +
      "    8 |    Z = SQRT(Y-C)\n      |    ^\n" + deck +
      ":14:1: error: run 2: simulation failed at TIME = 0.3: 'W' is -Inf\n" +
      "   14 | END\n      | ^\n" + deck + ":9:4: note: 'W' becomes -Inf here\n" +
      "    9 |    W = ALOG(LIMIT(0.0, 1.0, Y-C2))\n      |    ^\n";
  for (const char* method : {"rks", "milne", "stiff", "rect", "rksfx"}) {
    Outcome o = RunCsmp(std::string("run --format csv --method ") + method + " " + deck);
    EXPECT_EQ(o.exit_code, 1) << method;
    EXPECT_EQ(o.err, want_err) << method;
    Csv csv = ParseCsv(o.out);
    // Run 1 keeps TIME 0 to 0.5 (6 rows), run 2 TIME 0 to 0.2 (3 rows); nothing else.
    ASSERT_EQ(csv.rows.size(), 9u) << method << o.out;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double t = csv.Value(r, "TIME");
      EXPECT_NEAR(csv.Value(r, "Y"), 1 - t, 1e-6) << method;
      EXPECT_TRUE(std::isfinite(csv.Value(r, "Z"))) << method;
    }
    EXPECT_EQ(o.out.find("nan"), std::string::npos) << method;
  }
  Outcome table = RunCsmp("run " + deck);
  EXPECT_NE(table.out.find(" $$$ SIMULATION HALTED FOR ERROR  'Z' is NaN  TIME  .60000\n"),
            std::string::npos)
      << table.out;
  EXPECT_EQ(table.out.find("NaN  "), table.out.find("NaN  TIME")) << table.out;
}

// TIME k*0.1 in every format is the decimal k/10, never 0.30000000000000004.
TEST(Definitions, OutputTimesAreTheDecimalValues) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("csmp_time_decimal_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string prep = (dir / "t.prep").string();
  Outcome csv = RunCsmp("run --format csv tests/golden/time_decimal.csmp --prepare '" + prep + "'");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  Csv table = ParseCsv(csv.out);
  ASSERT_EQ(table.rows.size(), 13u);
  for (size_t r = 0; r < 13; ++r) {
    const std::string text = table.rows[r][static_cast<size_t>(table.Column("TIME"))];
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), r / 10.0) << text;
    EXPECT_LE(text.size(), 3u) << text;  // "0", "0.1", ..., "1.2"
  }
  Outcome json =
      RunCsmp("run --format json tests/golden/time_decimal.csmp --prepare '" + prep + "'");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json doc = nlohmann::json::parse(json.out);
  const nlohmann::json& rows = doc["runs"][0]["rows"];
  ASSERT_EQ(rows.size(), 13u);
  for (size_t r = 0; r < 13; ++r) EXPECT_EQ(rows[r][0].get<double>(), r / 10.0);
  // The PREPARE file: its data lines start with TIME as written, "0.3".
  std::istringstream prepared(ReadFile(prep));
  std::string line;
  size_t k = 0;
  while (std::getline(prepared, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::string time = line.substr(0, line.find(' '));
    EXPECT_EQ(std::strtod(time.c_str(), nullptr), k / 10.0) << line;
    EXPECT_LE(time.size(), 3u) << line;
    ++k;
  }
  EXPECT_EQ(k, 13u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace csmp::testing
