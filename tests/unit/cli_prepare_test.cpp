// PREPARE and --plot end to end. The deck is exact: RECT integration of the
// constant rate K gives X = K*TIME at every step of 0.5, Y = K*TIME + 1 and
// Z = TIME**2 are computed at the OUTDEL times 0, 0.5, ..., 2 (all binary
// fractions), so every number of the expected file is written by hand below.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_support.hpp"
#include "scratch_folder.hpp"

namespace csmp::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDeck =
    "TITLE PREPARE TEST\n"
    "PARAM K=(1.0,2.0)\n"
    "X = INTGRL(0.0, K)\n"
    "Y = K*TIME + 1.0\n"
    "Z = TIME*TIME\n"
    "METHOD RECT\n"
    "TIMER FINTIM=2.0, DELT=0.5, PRDEL=1.0, OUTDEL=0.5\n"
    "PRINT X\n"
    "PREPARE X,Y\n"
    "PREPARE Z\n"
    "END\n"
    "STOP\n";

// K=1: X = t, Y = t + 1, Z = t^2; K=2: X = 2t, Y = 2t + 1.
std::string Expected(const std::string& deck) {
  return "# csmp PREPARE file: TIME and the PREPARE variables every OUTDEL, one block per run\n"
         "# deck: " +
         deck +
         "\n# blocks are separated by two blank lines (gnuplot: index 0, 1, ...)\n"
         "# run 1 of 2: K=1\n# varied: K=1\n# columns: TIME X Y Z\n"
         "0 0 1 0\n0.5 0.5 1.5 0.25\n1 1 2 1\n1.5 1.5 2.5 2.25\n2 2 3 4\n"
         "# end: FINTIM at TIME 2\n\n\n"
         "# run 2 of 2: K=2\n# varied: K=2\n# columns: TIME X Y Z\n"
         "0 0 1 0\n0.5 1 2 0.25\n1 2 3 1\n1.5 3 4 2.25\n2 4 5 4\n"
         "# end: FINTIM at TIME 2\n";
}

// A scratch folder holding the sweep deck as sweep.csmp.
struct Folder : ScratchFolder {
  explicit Folder(const std::string& name) : ScratchFolder("csmp_cli_prepare", name) {
    std::ofstream(*this / "sweep.csmp") << kDeck;
  }
};

TEST(CliPrepare, WrittenNextToTheOutputFile) {
  const Folder dir("output");
  std::string deck = (dir / "sweep.csmp").string();
  Outcome o = RunCsmp("run '" + deck + "' -o '" + (dir / "table.txt").string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(ReadFile((dir / "table.txt.prep").string()), Expected(deck));
  // The table keeps its PRINT rows at PRDEL only.
  std::string table = ReadFile((dir / "table.txt").string());
  EXPECT_NE(table.find("       1.00000       1.0000\n       2.00000       2.0000\n"),
            std::string::npos)
      << table;
  EXPECT_EQ(table.find("  .500000 "), std::string::npos) << table;
}

TEST(CliPrepare, DefaultIsTheDeckNameInTheCurrentFolderAndPrepareNamesAFile) {
  const Folder dir("default");
  std::string cmd = "cd '" + dir.string() + "' && '" + CSMP_BINARY +
                    "' run sweep.csmp >/dev/null 2>&1 && '" + CSMP_BINARY +
                    "' run sweep.csmp --prepare named.prep >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(ReadFile((dir / "sweep.prep").string()), Expected("sweep.csmp"));
  EXPECT_EQ(ReadFile((dir / "named.prep").string()), Expected("sweep.csmp"));
}

TEST(CliPrepare, AnUnwritablePrepareFileIsAnIoError) {
  const Folder dir("unwritable");
  Outcome o = RunCsmp("run '" + (dir / "sweep.csmp").string() + "' --prepare '" +
                      (dir / "no" / "x.prep").string() + "'");
  EXPECT_EQ(o.exit_code, 74);
  EXPECT_NE(o.err.find("csmp: error: cannot write '" + (dir / "no" / "x.prep").string() + "'"),
            std::string::npos)
      << o.err;
}

bool IsPng(const std::string& bytes) {
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// The first element after the XML prolog, comments and the doctype is <svg ...>.
bool IsSvg(const std::string& text) {
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      ++i;
      continue;
    }
    return text.compare(i, 5, "<svg ") == 0 && text.find("</svg>") != std::string::npos;
  }
  return false;
}

TEST(CliPlot, SweepOnOneSetOfAxesWithLegendsNamedByK) {
  // scripts/setup.sh installs gnuplot-nox, so CI always draws; elsewhere say why not.
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)";
  const Folder dir("plot");
  fs::path plots = dir / "figures";
  Outcome o = RunCsmp("run '" + (dir / "sweep.csmp").string() + "' --prepare '" +
                      (dir / "s.prep").string() + "' --plot '" + plots.string() + "' --xy time,x");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // The data: the PREPARE rows every OUTDEL and the PRINT rows every PRDEL.
  std::string dat = ReadFile((plots / "sweep.dat").string());
  EXPECT_NE(dat.find("# run 2 of 2, PREPARE every OUTDEL (K=2): TIME X Y Z\n"
                     "0 0 1 0\n0.5 1 2 0.25\n1 2 3 1\n1.5 3 4 2.25\n2 4 5 4\n"),
            std::string::npos)
      << dat;
  EXPECT_NE(dat.find("# run 1 of 2, PRINT every PRDEL (K=1): TIME X\n0 0\n1 1\n2 2\n"),
            std::string::npos)
      << dat;
  // Y and Z against X (the first PREPARE variable), K=1 in blocks 0/1, K=2 in 2/3.
  std::string gp = ReadFile((plots / "sweep.gp").string());
  EXPECT_NE(gp.find("plot 'sweep.dat' index 0 using 2:3 linecolor 1 dashtype 1 linewidth 2 "
                    "title 'Y K=1', \\\n"
                    "     'sweep.dat' index 0 using 2:4 linecolor 1 dashtype 2 linewidth 2 "
                    "title 'Z K=1', \\\n"
                    "     'sweep.dat' index 2 using 2:3 linecolor 2 dashtype 1 linewidth 2 "
                    "title 'Y K=2', \\\n"
                    "     'sweep.dat' index 2 using 2:4 linecolor 2 dashtype 2 linewidth 2 "
                    "title 'Z K=2'\n"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("set output 'sweep_Y_Z_vs_X.svg'"), std::string::npos);
  // --xy TIME,X is the TIME plot of X, already drawn: no second copy.
  EXPECT_EQ(gp.find("set output 'sweep_X.svg'"), gp.rfind("set output 'sweep_X.svg'"));
  for (const char* f : {"sweep_X", "sweep_Y", "sweep_Z", "sweep_Y_Z_vs_X"}) {
    std::string png = ReadFile((plots / (std::string(f) + ".png")).string());
    std::string svg = ReadFile((plots / (std::string(f) + ".svg")).string());
    EXPECT_TRUE(IsPng(png)) << f;
    EXPECT_TRUE(IsSvg(svg)) << f;
    EXPECT_NE(svg.find("K=2"), std::string::npos) << f;
  }
  // `csmp plot` draws the same figures again from the PREPARE file.
  fs::path again = dir / "again";
  Outcome p = RunCsmp("plot '" + (dir / "s.prep").string() + "' '" + again.string() + "'");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_TRUE(IsPng(ReadFile((again / "s_Y_Z_vs_X.png").string())));
  EXPECT_NE(ReadFile((again / "s.dat").string()).find("0.5 1 2 0.25\n"), std::string::npos);
}

TEST(CliPlot, MissingGnuplotIsAClearErrorAndKeepsTheScript) {
  const Folder dir("nognuplot");
  fs::path plots = dir / "p";
  Outcome o =
      RunCsmp("run '" + (dir / "sweep.csmp").string() + "' -o '" + (dir / "t.txt").string() +
              "' --plot '" + plots.string() + "' --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(o.exit_code, 69);
  // Said before the runs start, then again, as the error, once the script is written.
  const size_t early = o.err.find(
      "csmp: warning: gnuplot not found ('/nonexistent/gnuplot'): the "
      "runs go ahead and the plots' data and script are written to '" +
      plots.string() + "', but not drawn\n");
  const size_t late =
      o.err.find("csmp: error: gnuplot not found ('/nonexistent/gnuplot'): install it");
  EXPECT_NE(early, std::string::npos) << o.err;
  EXPECT_NE(late, std::string::npos) << o.err;
  EXPECT_LT(early, late) << o.err;
  EXPECT_TRUE(fs::exists(plots / "sweep.gp"));
  EXPECT_TRUE(fs::exists(plots / "sweep.dat"));
  EXPECT_TRUE(fs::exists(dir / "t.txt"));  // the table is still written
}

TEST(CliPlot, BadXyRequestsAreUsageErrors) {
  const Folder dir("badxy");
  std::string deck = (dir / "sweep.csmp").string();
  std::string prep = " --prepare '" + (dir / "s.prep").string() + "'";
  Outcome o =
      RunCsmp("run '" + deck + "'" + prep + " --plot '" + (dir / "p").string() + "' --xy X");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_NE(o.err.find("--xy expects X,Y (two variable names) or X,Y,EQUAL (the same scale on "
                       "both axes), got 'X'"),
            std::string::npos)
      << o.err;
  o = RunCsmp("run '" + deck + "'" + prep + " --plot '" + (dir / "p").string() +
              "' --xy X,Y,SQUARE");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_NE(o.err.find("got 'X,Y,SQUARE'"), std::string::npos) << o.err;
  o = RunCsmp("run '" + deck + "'" + prep + " --plot '" + (dir / "p").string() + "' --xy X,W");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_NE(o.err.find("--xy X,W: no run has both 'X' and 'W'"), std::string::npos) << o.err;
  o = RunCsmp("run '" + deck + "'" + prep + " --xy X,Y");
  EXPECT_EQ(o.exit_code, 64);
  EXPECT_NE(o.err.find("--xy goes with --plot DIR"), std::string::npos);
}

}  // namespace
}  // namespace csmp::testing
