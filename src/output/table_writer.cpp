// The CSMP III PRINT table: takes the runs of a deck (Begin/Row/End) and gives
// the printed listing, a run header with the echoed cards and the TIMER line,
// then the table in columns (up to 9 variables) or transposed into blocks of 9
// output times (10 or more), with any CALL DEBUG dumps and the model's WRITE
// lines where they fall, then
// the SIMULATION HALTED line and the plots. The layout and
// the reasons for it are in docs/output.md.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "output/debug_layout.hpp"
#include "output/observer.hpp"
#include "output/plot_layout.hpp"

namespace csmp::out {
namespace {

// A line printer line: 1 carriage-control column and 10 fields of 13 = 131.
constexpr int kField = 13;
constexpr std::size_t kMaxColumns = 9;  // more variables: transposed blocks
constexpr std::size_t kBlockTimes = 9;  // output times per transposed block
// Lines go out a few pages at a time (see csv_writer.cpp).
constexpr std::size_t kFlushBytes = 1 << 12;
// A value the driver did not pass (Row with too few values) prints as NAN.
constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

constexpr std::string_view kBanner = "$$$ csmp CSMP III INTERPRETER EXECUTION OUTPUT $$$";
constexpr std::string_view kProductLine = "csmp CSMP III INTERPRETER SIMULATION OUTPUT";

using Buffer = fmt::memory_buffer;

// One field: a separating blank, then the text right-aligned in 12 columns.
// (Padded by hand: this runs for every printed number.)
void AppendField(Buffer& b, std::string_view text) {
  constexpr std::string_view kBlanks = "             ";  // kField blanks
  static_assert(kBlanks.size() == kField);
  std::size_t pad = text.size() < kField - 1 ? kField - text.size() : 1;
  b.append(kBlanks.substr(0, pad));
  b.append(text);
}

void AppendLine(Buffer& b, std::string_view text) {
  fmt::format_to(std::back_inserter(b), " {}\n", text);
}

std::string_view TrimRight(std::string_view s) {
  std::size_t end = s.find_last_not_of(" \t\r\n");
  return end == std::string_view::npos ? std::string_view() : s.substr(0, end + 1);
}

std::string RunLine(const RunInfo& run) {
  std::string line = fmt::format("RUN {} OF {}", run.index, run.count);
  if (run.continues > 0) line += fmt::format("  CONTINUES RUN {}", run.continues);
  for (const auto& [name, value] : run.varied)
    line += fmt::format("  {} = {}", name, FormatValue(value));
  return line;
}

std::string TimerLine(const TimerValues& t, const SystemNames& n) {
  return fmt::format("{} {}  {} {}  {} {}  {} {}  {} {}  {} {}", n.delt, FormatDFormat(t.delt),
                     n.delmin, FormatDFormat(t.delmin), n.fintim, FormatValue(t.fintim), n.prdel,
                     FormatValue(t.prdel), n.outdel, FormatValue(t.outdel), n.delmax,
                     FormatValue(t.delmax));
}

std::string HaltLine(const RunEnd& end, const std::string& time_name) {
  std::string time = FormatValue(end.time);
  switch (end.reason) {
    case RunEnd::Reason::kFinTim:
      return fmt::format("$$$ SIMULATION HALTED FOR FINISH CONDITION  {}  {}", time_name, time);
    case RunEnd::Reason::kFinish:
      return fmt::format("$$$ SIMULATION HALTED FOR FINISH CONDITION  {}  {}  {}", end.detail,
                         time_name, time);
    case RunEnd::Reason::kFailed:
      break;
  }
  return fmt::format("$$$ SIMULATION HALTED FOR ERROR  {}  {}  {}", end.detail, time_name, time);
}

class TableWriter final : public Observer {
 public:
  explicit TableWriter(std::ostream& os) : os_(os) {}

  void Begin(const RunInfo& run) override {
    if (runs_begun_++ > 0) buf_.push_back('\n');  // stands for the new page ('1')
    columns_ = run.columns;
    transposed_ = columns_.size() > kMaxColumns;
    block_times_.clear();
    block_values_.clear();
    blocks_written_ = 0;
    run_ = run;
    samples_ = {};
    WriteRunHeader(run);
    if (!transposed_) WriteColumnHeader();
  }

  void Row(double time, std::span<const double> values) override {
    if (transposed_) {
      block_times_.push_back(time);
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        block_values_.push_back(i < values.size() ? values[i] : kMissing);
      }
      if (block_times_.size() == kBlockTimes) WriteBlock();
      return;
    }
    buf_.push_back(' ');
    AppendField(buf_, FormatTime(time));
    for (double v : values) AppendField(buf_, FormatValue(v));
    buf_.push_back('\n');
    if (buf_.size() > kFlushBytes) Flush();
  }

  void OutRow(double time, std::span<const double> values) override {
    samples_.times.push_back(time);
    for (std::size_t i = 0; i < run_.sampled.size(); ++i)
      samples_.values.push_back(i < values.size() ? values[i] : kMissing);
  }

  void Debug(const DebugDump& dump) override {
    std::string text = RenderDebug(dump);
    buf_.append(text.data(), text.data() + text.size());
    if (buf_.size() > kFlushBytes) Flush();
  }

  // A WRITE of the model: its record as a line, between the rows where it fell. A
  // transposed block keeps its 9 times: the records that fell inside it follow it.
  void Write(std::string_view record) override {
    if (transposed_ && !block_times_.empty()) {
      held_writes_.emplace_back(record);
      return;
    }
    AppendRecord(record);
  }

  void End(const RunEnd& end) override {
    if (transposed_ && !block_times_.empty()) WriteBlock();
    buf_.push_back('\n');
    AppendLine(buf_, HaltLine(end, run_.names.time));
    std::string plots = RenderPlots(run_, samples_);  // CSMP scaled the stored values at the end
    buf_.append(plots.data(), plots.data() + plots.size());
    Flush();
  }

  void Finish() override {
    Flush();
    os_.flush();
  }

 private:
  // Banner, RUN line, echoed cards, TIMER lines, then the table heading: the
  // TITLE if the deck has one (as in S2), else csmp's product line (S1).
  void WriteRunHeader(const RunInfo& run) {
    AppendLine(buf_, kBanner);
    if (run.count > 1 || !run.varied.empty()) AppendLine(buf_, RunLine(run));
    for (const std::string& card : run.cards) AppendLine(buf_, TrimRight(card));
    std::string method = run.method.empty() ? "" : run.method + " ";
    AppendLine(buf_, fmt::format("TIMER VARIABLES  {}INTEGRATION  START TIME {}", method,
                                 FormatTime(run.start_time)));
    AppendLine(buf_, TimerLine(run.timer, run.names));
    buf_.push_back('\n');
    AppendLine(buf_, TrimRight(run.title).empty() ? kProductLine : TrimRight(run.title));
    buf_.push_back('\n');
  }

  void WriteColumnHeader() {
    buf_.push_back(' ');
    AppendField(buf_, run_.names.time);
    for (const std::string& name : columns_) AppendField(buf_, name);
    buf_.push_back('\n');
  }

  // One transposed block: a TIME line, then one line per variable, each with
  // the label left-aligned in the first field.
  void WriteBlock() {
    if (blocks_written_++ > 0) buf_.push_back('\n');
    fmt::format_to(std::back_inserter(buf_), " {:<{}}", run_.names.time, kField);
    for (double t : block_times_) AppendField(buf_, FormatTime(t));
    buf_.push_back('\n');
    const std::size_t n = columns_.size();
    for (std::size_t c = 0; c < n; ++c) {
      fmt::format_to(std::back_inserter(buf_), " {:<{}}", columns_[c], kField);
      for (std::size_t r = 0; r < block_times_.size(); ++r) {
        AppendField(buf_, FormatValue(block_values_[r * n + c]));
      }
      buf_.push_back('\n');
    }
    block_times_.clear();
    block_values_.clear();
    for (const std::string& r : held_writes_) AppendRecord(r);
    held_writes_.clear();
    if (buf_.size() > kFlushBytes) Flush();
  }

  void AppendRecord(std::string_view record) {
    buf_.append(record.data(), record.data() + record.size());
    buf_.push_back('\n');
    if (buf_.size() > kFlushBytes) Flush();
  }

  void Flush() {
    os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  std::ostream& os_;
  Buffer buf_;
  std::vector<std::string> columns_;
  bool transposed_ = false;
  std::vector<double> block_times_;
  std::vector<double> block_values_;  // row-major, columns_.size() per time
  RunInfo run_;
  Samples samples_;  // OutRow values for the plots and RANGE
  int runs_begun_ = 0;
  int blocks_written_ = 0;
  std::vector<std::string> held_writes_;  // WRITE records inside the open transposed block
};

}  // namespace

std::unique_ptr<Observer> MakeTableWriter(std::ostream& os) {
  return std::make_unique<TableWriter>(os);
}

}  // namespace csmp::out
