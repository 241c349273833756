// CSV output: takes the runs of a deck and gives RFC 4180 records
// "run,<varied...>,TIME,<columns...>", one per output time, with every number
// in its shortest round-trip form. Runs whose header would differ start a new
// header block after a blank line (docs/output.md).
#include <fmt/format.h>

#include <iterator>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "output/observer.hpp"

namespace csmp::out {
namespace {

// The rows go out a few pages at a time: a buffer that held a small deck's whole table
// would touch (and, growing, copy) page after new page of memory, and on a virtual
// machine a first touch of a page costs about ten microseconds (docs/performance.md).
constexpr std::size_t kFlushBytes = 1 << 12;

using Buffer = fmt::memory_buffer;

// RFC 4180 §2.6-2.7: a field with a comma, quote or line break is quoted,
// with its quotes doubled.
void AppendCsvField(Buffer& b, std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    b.append(field);
    return;
  }
  b.push_back('"');
  for (char c : field) {
    if (c == '"') b.push_back('"');
    b.push_back(c);
  }
  b.push_back('"');
}

// The shortest string that reads back as the same double, as fmt's "{}" writes it
// (WriteShortest); NaN and infinities come out as nan, inf, -inf. A number is most of
// what a CSV row costs.
void AppendNumber(Buffer& b, double v) {
  char text[kShortestMax];
  b.append(text, WriteShortest(v, text));
}

class CsvWriter final : public Observer {
 public:
  explicit CsvWriter(std::ostream& os) : os_(os) {}

  void Begin(const RunInfo& run) override {
    std::vector<std::string> header{"run"};
    for (const auto& kv : run.varied) header.push_back(kv.first);
    header.push_back(run.names.time);
    header.insert(header.end(), run.columns.begin(), run.columns.end());
    if (header != header_) {
      if (!header_.empty()) buf_.push_back('\n');
      header_ = std::move(header);
      for (std::size_t i = 0; i < header_.size(); ++i) {
        if (i > 0) buf_.push_back(',');
        AppendCsvField(buf_, header_[i]);
      }
      buf_.push_back('\n');
    }
    prefix_.clear();
    fmt::format_to(fmt::appender(prefix_), "{}", run.index);
    for (const auto& kv : run.varied) {
      prefix_.push_back(',');
      AppendNumber(prefix_, kv.second);
    }
  }

  void Row(double time, std::span<const double> values) override {
    buf_.append(prefix_);
    buf_.push_back(',');
    AppendNumber(buf_, time);
    for (double v : values) {
      buf_.push_back(',');
      AppendNumber(buf_, v);
    }
    buf_.push_back('\n');
    if (buf_.size() > kFlushBytes) Flush();
  }

  void End(const RunEnd&) override { Flush(); }

  void Finish() override {
    Flush();
    os_.flush();
  }

 private:
  void Flush() {
    os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  std::ostream& os_;
  Buffer buf_;
  Buffer prefix_;                    // "run,varied..." of the current run
  std::vector<std::string> header_;  // the header now in force
};

}  // namespace

std::unique_ptr<Observer> MakeCsvWriter(std::ostream& os) {
  return std::make_unique<CsvWriter>(os);
}

}  // namespace csmp::out
