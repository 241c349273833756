// The PREPARE file writer: one block per run with the PREPARE variables of the
// samples (not the other sampled ones), written whole or not at all.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "output/prepare_writer.hpp"
#include "scratch_folder.hpp"

namespace csmp::out {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TempFolder : testing::ScratchFolder {
  explicit TempFolder(const std::string& name) : ScratchFolder("csmp_prepare", name) {}
};

// A run samples A, B, C for other output cards; PREPARE names C then A.
RunInfo SampleRun(int index, double k) {
  RunInfo r;
  r.index = index;
  r.count = 2;
  r.varied = {{"K", k}};
  r.sampled = {"A", "B", "C"};
  r.prepare = {2, 0};
  return r;
}

TEST(PrepareWriter, OneBlockPerRunWithTimeAndThePrepareVariables) {
  const TempFolder dir("blocks");
  fs::path file = dir / "deck.prep";
  PrepareWriter w(file.string(), "decks/deck.csmp");
  w.Begin(SampleRun(1, 0.5));
  const double row0[] = {1.0, 2.0, 3.0}, row1[] = {-0.25, 7.0, 1e-20};
  w.OutRow(0.0, row0);
  w.Row(0.0, row0);  // PRINT rows do not belong to the file
  w.OutRow(0.5, row1);
  w.End({RunEnd::Reason::kFinTim, 0.5, ""});
  w.Begin(SampleRun(2, 2.0));
  w.OutRow(0.0, row1);
  w.End({RunEnd::Reason::kFailed, 0.125, "step size below DELMIN"});
  EXPECT_FALSE(fs::exists(file)) << "the file appears only at Finish";
  w.Finish();
  EXPECT_TRUE(w.written());
  EXPECT_EQ(w.error(), "");
  EXPECT_EQ(Slurp(file),
            "# csmp PREPARE file: TIME and the PREPARE variables every OUTDEL, one block per "
            "run\n"
            "# deck: decks/deck.csmp\n"
            "# blocks are separated by two blank lines (gnuplot: index 0, 1, ...)\n"
            "# run 1 of 2: K=0.5\n"
            "# varied: K=0.5\n"
            "# columns: TIME C A\n"
            "0 3 1\n"
            "0.5 1e-20 -0.25\n"
            "# end: FINTIM at TIME 0.5\n"
            "\n\n"
            "# run 2 of 2: K=2\n"
            "# varied: K=2\n"
            "# columns: TIME C A\n"
            "0 1e-20 -0.25\n"
            "# end: failed at TIME 0.125: step size below DELMIN\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "no tmp file is left";
}

TEST(PrepareWriter, RunsWithoutPrepareWriteNothing) {
  const TempFolder dir("none");
  PrepareWriter w((dir / "x.prep").string(), "x.csmp");
  RunInfo r = SampleRun(1, 1.0);
  r.prepare.clear();
  w.Begin(r);
  const double row[] = {1.0, 2.0, 3.0};
  w.OutRow(0.0, row);
  w.End({RunEnd::Reason::kFinish, 0.0, "A=1.0"});
  w.Finish();
  EXPECT_FALSE(w.written());
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PrepareWriter, FinishConditionNamedOnTheEndLine) {
  const TempFolder dir("finish");
  PrepareWriter w((dir / "f.prep").string(), "f.csmp");
  RunInfo r = SampleRun(1, 1.0);
  r.count = 1;
  r.varied.clear();
  w.Begin(r);
  w.End({RunEnd::Reason::kFinish, 3.5, "X=0.0"});
  w.Finish();
  std::string text = Slurp(dir / "f.prep");
  EXPECT_NE(text.find("# run 1 of 1\n# varied:\n# columns: TIME C A\n# end: FINISH X=0.0 at "
                      "TIME 3.5\n"),
            std::string::npos)
      << text;
}

TEST(PrepareWriter, AnUnwritableFolderIsAnErrorAndLeavesNoFile) {
  const TempFolder dir("bad");
  fs::path file = dir / "missing" / "x.prep";
  PrepareWriter w(file.string(), "x.csmp");
  w.Begin(SampleRun(1, 1.0));
  const double row[] = {1.0, 2.0, 3.0};
  w.OutRow(0.0, row);
  w.End({RunEnd::Reason::kFinTim, 0.0, ""});
  w.Finish();
  EXPECT_FALSE(w.written());
  EXPECT_EQ(w.error().rfind("cannot write '" + file.string() + "': ", 0), 0u) << w.error();
  EXPECT_FALSE(fs::exists(file));
}

TEST(PrepareWriter, AnUnfinishedJobLeavesNoFile) {
  const TempFolder dir("unfinished");
  {
    PrepareWriter w((dir / "u.prep").string(), "u.csmp");
    w.Begin(SampleRun(1, 1.0));
    const double row[] = {1.0, 2.0, 3.0};
    w.OutRow(0.0, row);
  }  // destroyed without Finish, as when the job is abandoned
  EXPECT_TRUE(fs::is_empty(dir));
}

// A pipe or device (as /dev/null) is written in place: a tmp file renamed onto
// it would replace it. A FIFO stands in for the device, with a reader thread.
TEST(PrepareWriter, APipeIsWrittenInPlaceNotReplaced) {
  const TempFolder dir("fifo");
  fs::path fifo = dir / "pipe.prep";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    got = s.str();
  });
  {
    PrepareWriter w(fifo.string(), "p.csmp");
    w.Begin(SampleRun(1, 1.0));
    const double row[] = {1.0, 2.0, 3.0};
    w.OutRow(0.0, row);
    w.End({RunEnd::Reason::kFinTim, 0.0, ""});
    w.Finish();
    EXPECT_TRUE(w.written());
  }
  reader.join();
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_NE(got.find("# columns: TIME C A\n0 3 1\n"), std::string::npos) << got;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(TeeObserver, EveryObserverSeesEveryCall) {
  const TempFolder dir("tee");
  PrepareWriter a((dir / "a.prep").string(), "d"), b((dir / "b.prep").string(), "d");
  TeeObserver tee({&a, &b});
  tee.Begin(SampleRun(1, 1.0));
  const double row[] = {1.0, 2.0, 3.0};
  tee.OutRow(0.0, row);
  tee.End({RunEnd::Reason::kFinTim, 0.0, ""});
  tee.Finish();
  EXPECT_EQ(Slurp(dir / "a.prep"), Slurp(dir / "b.prep"));
  EXPECT_NE(Slurp(dir / "a.prep").find("\n0 3 1\n"), std::string::npos);
}

}  // namespace
}  // namespace csmp::out
