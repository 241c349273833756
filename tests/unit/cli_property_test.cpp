// Property test over generated decks (docs/methods.md §5): random compositions of the
// limiting blocks (continuous, with a kink) and the switching blocks (discontinuous) on
// two driven states, with SQRT, ALOG and AFGEN downstream, run under every method. At
// every printed point each block's value must be its definition applied to the printed
// arguments (so never outside its range), nothing is NaN or warned about, and the
// adaptive methods agree with a fine fixed-step reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace csmp::testing {
namespace {

namespace fs = std::filesystem;

/// A printed row: TIME and the driven states, by name.
struct Row {
  double t, s1, s2;
};

/// One generated statement: its text and its definition. `near` is the distance of its
/// argument to the switching point (a row that close may show either side).
struct Block {
  std::string text;
  std::function<double(const Row&)> value;
  std::function<double(const Row&)> near = [](const Row&) { return 1.0; };
};

/// Portable draws: std::mt19937's sequence is fixed by the standard, its distributions
/// are not. Constants are multiples of 1/16, exact in every decimal reader.
class Draw {
 public:
  explicit Draw(uint32_t seed) : gen_(seed) {}
  int Int(int n) { return static_cast<int>(gen_() % static_cast<uint32_t>(n)); }
  double Sixteenths(int lo, int hi) { return (lo + Int(hi - lo + 1)) / 16.0; }

 private:
  std::mt19937 gen_;
};

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", v);
  return text;
}

double Pick(const Row& r, int which) { return which == 0 ? r.s1 : r.s2; }

Block KinkBlock(Draw& d, bool nonnegative) {
  const int e = d.Int(2);
  const std::string x = e == 0 ? "S1" : "S2";
  double lo = d.Sixteenths(-16, 8), hi = lo + d.Sixteenths(4, 24), p = d.Sixteenths(-12, 12);
  switch (d.Int(nonnegative ? 4 : 7)) {
    case 0:
      return {"ABS(" + x + "-(" + Num(p) + "))",
              [=](const Row& r) { return std::fabs(Pick(r, e) - p); }};
    case 1:
      return {"DIM(" + x + ", " + Num(p) + ")", [=](const Row& r) {
                const double a = Pick(r, e);
                return a > p ? a - p : 0.0;
              }};
    case 2:
      lo = std::fabs(lo);
      hi = lo + 1.0;
      return {"LIMIT(" + Num(lo) + ", " + Num(hi) + ", " + x + ")",
              [=](const Row& r) { return std::fmin(hi, std::fmax(lo, Pick(r, e))); }};
    case 3:
      return {"RAMP(" + x + ")", [=](const Row& r) { return std::fmax(0.0, r.t - Pick(r, e)); }};
    case 4:
      return {"DEADSP(" + Num(lo) + ", " + Num(hi) + ", " + x + ")", [=](const Row& r) {
                const double a = Pick(r, e);
                return a > hi ? a - hi : (a < lo ? a - lo : 0.0);
              }};
    case 5:
      return {"AMIN1(" + x + ", " + Num(p) + ")",
              [=](const Row& r) { return std::fmin(Pick(r, e), p); }};
    default:
      return {"LIMIT(" + Num(lo) + ", " + Num(hi) + ", " + x + ")",
              [=](const Row& r) { return std::fmin(hi, std::fmax(lo, Pick(r, e))); }};
  }
}

Block SwitchBlock(Draw& d) {
  const int e = d.Int(2);
  const std::string x = e == 0 ? "S1" : "S2";
  const double p = d.Sixteenths(-12, 12), u = d.Sixteenths(-32, 32), v = d.Sixteenths(-32, 32);
  const double w = d.Sixteenths(-32, 32), q = d.Sixteenths(4, 16);
  auto arg = [=](const Row& r) { return Pick(r, e) - p; };
  auto near = [=](const Row& r) { return std::fabs(Pick(r, e) - p); };
  const std::string shifted = x + "-(" + Num(p) + ")";
  switch (d.Int(8)) {
    case 0:
      return {"INSW(" + shifted + ", " + Num(u) + ", " + Num(v) + ")",
              [=](const Row& r) { return arg(r) < 0 ? u : v; }, near};
    case 1:
      return {"FCNSW(" + shifted + ", " + Num(u) + ", " + Num(v) + ", " + Num(w) + ")",
              [=](const Row& r) { return arg(r) < 0 ? u : (arg(r) == 0 ? v : w); }, near};
    case 2:
      return {"COMPAR(S1, S2)", [](const Row& r) { return r.s1 < r.s2 ? 0.0 : 1.0; },
              [](const Row& r) { return std::fabs(r.s1 - r.s2); }};
    case 3:
      return {"SIGN(" + Num(u) + ", " + shifted + ")",
              [=](const Row& r) { return arg(r) >= 0 ? std::fabs(u) : -std::fabs(u); }, near};
    case 4:  // (k - 1/2)q < X <= (k + 1/2)q
      return {"QNTZR(" + Num(q) + ", " + x + ")",
              [=](const Row& r) { return q * std::ceil(Pick(r, e) / q - 0.5); },
              [=](const Row& r) {
                const double k = Pick(r, e) / q - 0.5;
                return std::fabs(k - std::round(k)) * q;
              }};
    case 5:
      return {"STEP(" + x + ")", [=](const Row& r) { return r.t >= Pick(r, e) ? 1.0 : 0.0; },
              [=](const Row& r) { return std::fabs(r.t - Pick(r, e)); }};
    case 6:
      return {x + " .GT. " + Num(p), [=](const Row& r) { return Pick(r, e) > p ? 1.0 : 0.0; },
              near};
    default:
      return {"NOT(" + shifted + ")", [=](const Row& r) { return arg(r) > 0 ? 0.0 : 1.0; }, near};
  }
}

struct Deck {
  std::string path;
  std::vector<std::pair<std::string, Block>> blocks;  // printed name -> definition
  double y1, y2;                                      // AFGEN table values at 0.5 and 1
};

Deck Generate(uint32_t seed, const fs::path& dir) {
  Draw d(seed);
  Deck deck;
  deck.path = (dir / ("property_" + std::to_string(seed) + ".csmp")).string();
  deck.y1 = d.Sixteenths(-16, 16);
  deck.y2 = d.Sixteenths(-16, 16);
  const double c1 = d.Sixteenths(-8, 8), a1 = d.Sixteenths(8, 32), w1 = d.Sixteenths(16, 64);
  const double c2 = d.Sixteenths(-8, 8), a2 = d.Sixteenths(8, 32), w2 = d.Sixteenths(16, 64);
  deck.blocks = {{"K1", KinkBlock(d, false)},
                 {"K2", KinkBlock(d, true)},
                 {"D1", SwitchBlock(d)},
                 {"D2", SwitchBlock(d)}};
  std::ofstream out(deck.path);
  out << "TITLE PROPERTY DECK " << seed << "\n"
      << "FUNCTION TAB = 0.0, 0.0, 0.5, " << Num(deck.y1) << ", 1.0, " << Num(deck.y2) << "\n"
      << "   S1 = INTGRL(" << Num(c1) << ", " << Num(a1) << "*SIN(" << Num(w1) << "*TIME))\n"
      << "   S2 = INTGRL(" << Num(c2) << ", " << Num(a2) << "*COS(" << Num(w2)
      << "*TIME) - 0.5*S2)\n";
  for (const auto& [name, b] : deck.blocks) out << "   " << name << " = " << b.text << "\n";
  out << "   G1 = SQRT(K2)\n"
      << "   G2 = ALOG(1.0 + K2)\n"
      << "   G3 = AFGEN(TAB, LIMIT(0.0, 1.0, S1))\n"
      << "   Y1 = INTGRL(0.0, G1 + D1 + D2)\n"
      << "   Y2 = INTGRL(0.0, K1 - LIMIT(-1.0, 1.0, Y2))\n"
      << "TIMER FINTIM=4.0, PRDEL=0.1\n"
      << "PRINT S1, S2, K1, K2, D1, D2, G1, G2, G3, Y1, Y2\n"
      << "END\nSTOP\n";
  return deck;
}

double Afgen(const Deck& deck, double x) {
  x = std::fmin(1.0, std::fmax(0.0, x));
  return x <= 0.5 ? x / 0.5 * deck.y1 : deck.y1 + (x - 0.5) / 0.5 * (deck.y2 - deck.y1);
}

Csv RunDeck(const Deck& deck, const std::string& options) {
  Outcome o = RunCsmp("run --format csv " + options + " '" + deck.path + "'");
  EXPECT_EQ(o.exit_code, 0) << deck.path << " " << options << "\n" << o.err;
  EXPECT_EQ(o.err, "") << deck.path << " " << options;
  return ParseCsv(o.out);
}

/// Every printed value finite and every block its definition at the printed point.
void ExpectDefinitions(const Deck& deck, const Csv& csv, const std::string& what) {
  ASSERT_EQ(csv.rows.size(), 41u) << what;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const Row row{csv.Value(r, "TIME"), csv.Value(r, "S1"), csv.Value(r, "S2")};
    const std::string at = what + " TIME " + std::to_string(row.t);
    for (const std::string& name : csv.header) {
      if (name == "run") continue;
      EXPECT_TRUE(std::isfinite(csv.Value(r, name))) << name << " " << at;
    }
    for (const auto& [name, b] : deck.blocks) {
      if (b.near(row) < 1e-9) continue;  // at its switching point: either side
      EXPECT_NEAR(csv.Value(r, name), b.value(row), 1e-12) << name << " = " << b.text << " " << at;
    }
    const double k2 = csv.Value(r, "K2");
    EXPECT_GE(k2, 0.0) << at;
    EXPECT_NEAR(csv.Value(r, "G1"), std::sqrt(k2), 1e-12 * (1 + k2)) << at;
    EXPECT_NEAR(csv.Value(r, "G2"), std::log(1.0 + k2), 1e-12 * (1 + k2)) << at;
    EXPECT_NEAR(csv.Value(r, "G3"), Afgen(deck, row.s1), 1e-12) << at;
  }
}

/// The largest error of the states against the reference, over their error bound.
double WorstRatio(const Csv& csv, const Csv& ref, double relerr, double abserr) {
  double worst = 0;
  for (size_t r = 0; r < csv.rows.size() && r < ref.rows.size(); ++r) {
    for (const char* s : {"S1", "S2", "Y1", "Y2"}) {
      const double want = ref.Value(r, s);
      const double bound = abserr + relerr * std::fabs(want);
      worst = std::fmax(worst, std::fabs(csv.Value(r, s) - want) / bound);
    }
  }
  return worst;
}

TEST(Property, GeneratedSwitchDecksKeepEveryDefinitionUnderEveryMethod) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("csmp_property_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  constexpr uint32_t kDecks = 16;
  std::map<std::string, double> worst_default;
  double worst_tight = 0;
  for (uint32_t seed = 1; seed <= kDecks; ++seed) {
    const Deck deck = Generate(seed, dir);
    // The reference: classical Runge-Kutta with DELT = PRDEL/10000; a switch inside a
    // step costs it at most DELT times the jump (|u - v| <= 4) per crossing.
    const Csv ref = RunDeck(deck, "--method rksfx --set DELT=1.0E-5");
    ExpectDefinitions(deck, ref, deck.path + " reference");
    for (const char* method : {"rks", "rksdp", "milne", "stiff"}) {
      const Csv loose = RunDeck(deck, std::string("--method ") + method);
      ExpectDefinitions(deck, loose, deck.path + " " + method);
      double& worst = worst_default[method];
      worst = std::fmax(worst, WorstRatio(loose, ref, 1e-4, 1e-3));
      const Csv tight =
          RunDeck(deck, std::string("--method ") + method + " --relerr 1e-9 --abserr 1e-9");
      ExpectDefinitions(deck, tight, deck.path + " " + method + " tight");
      // Tight tolerances: within the reference's own error (a few crossings of 4e-5).
      const double ratio = WorstRatio(tight, ref, 0.0, 1e-3);
      worst_tight = std::fmax(worst_tight, ratio);
      EXPECT_LE(ratio, 1.0) << deck.path << " " << method;
    }
    for (const char* method : {"rksfx", "rect", "trapz", "simp", "adams"})
      ExpectDefinitions(deck, RunDeck(deck, std::string("--method ") + method),
                        deck.path + " " + method);
  }
  // At the default RELERR/ABSERR (1E-4/1E-3, a bound on each step's error, not on the
  // global error, which sums the steps' errors and the switching events' location
  // errors) the states stay within a few bounds of the reference; the multistep
  // methods' global error grows further at so loose a tolerance (BDF at low order most).
  // A regression guard, not CSMP's promise; the measured values are in docs/methods.md §5.
  EXPECT_LE(worst_default["rks"], 2.0);
  EXPECT_LE(worst_default["rksdp"], 2.0);
  EXPECT_LE(worst_default["milne"], 10.0);
  EXPECT_LE(worst_default["stiff"], 30.0);
  std::printf(
      "property: %u decks x 14 runs; worst state error / bound at the default "
      "tolerances: RKS %.3g, MILNE %.3g, STIFF %.3g; tight: %.3g of 1E-3\n",
      kDecks, worst_default["rks"], worst_default["milne"], worst_default["stiff"], worst_tight);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace csmp::testing
