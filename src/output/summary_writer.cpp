// Summary writers: takes the rows of each run, keeps per PRINT variable its last value
// and its extremes with their TIMEs, and gives one CSV record or JSON line per run at
// End (see summary_writer.hpp).
#include "output/summary_writer.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace csmp::out {
namespace {

using Buffer = fmt::memory_buffer;

/// A run's rows reduced to what the summary prints.
class Extremes {
 public:
  void Start(std::size_t columns) {
    rows_ = 0;
    last_.assign(columns, 0);
    min_.assign(columns, 0);
    max_.assign(columns, 0);
    tmin_.assign(columns, 0);
    tmax_.assign(columns, 0);
  }
  void Add(double time, std::span<const double> v) {
    for (std::size_t i = 0; i < v.size() && i < last_.size(); ++i) {
      last_[i] = v[i];
      // The first time an extreme is reached is its TIME.
      if (rows_ == 0 || v[i] < min_[i]) min_[i] = v[i], tmin_[i] = time;
      if (rows_ == 0 || v[i] > max_[i]) max_[i] = v[i], tmax_[i] = time;
    }
    ++rows_;
  }
  bool empty() const { return rows_ == 0; }
  /// end, min, min TIME, max, max TIME of column i.
  std::array<double, 5> Of(std::size_t i) const {
    return {last_[i], min_[i], tmin_[i], max_[i], tmax_[i]};
  }

 private:
  long rows_ = 0;
  std::vector<double> last_, min_, max_, tmin_, tmax_;
};

const char* ReasonName(RunEnd::Reason r) {
  switch (r) {
    case RunEnd::Reason::kFinTim:
      return "fintim";
    case RunEnd::Reason::kFinish:
      return "finish";
    case RunEnd::Reason::kFailed:
      break;
  }
  return "failed";
}

void AppendNumber(Buffer& b, double v, std::string_view not_finite) {
  if (std::isfinite(v)) {
    char text[kShortestMax];
    b.append(text, WriteShortest(v, text));
  } else {
    b.append(not_finite);
  }
}

void AppendField(Buffer& b, std::string_view field) {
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

class SummaryCsv final : public Observer {
 public:
  explicit SummaryCsv(std::ostream& os) : os_(os) {}
  void Begin(const RunInfo& run) override {
    run_ = run;
    ext_.Start(run.columns.size());
    const std::string& t = run.names.time;
    std::vector<std::string> header{"run"};
    for (const auto& kv : run.varied) header.push_back(kv.first);
    header.push_back("end");
    header.push_back("end_" + t);
    for (const std::string& c : run.columns) {
      for (const std::string& s :
           {c + "_end", c + "_min", c + "_min_" + t, c + "_max", c + "_max_" + t})
        header.push_back(s);
    }
    if (header != header_) {
      if (!header_.empty()) buf_.push_back('\n');
      header_ = std::move(header);
      for (std::size_t i = 0; i < header_.size(); ++i) {
        if (i > 0) buf_.push_back(',');
        AppendField(buf_, header_[i]);
      }
      buf_.push_back('\n');
    }
  }
  void Row(double time, std::span<const double> values) override { ext_.Add(time, values); }
  void End(const RunEnd& end) override {
    fmt::format_to(std::back_inserter(buf_), "{}", run_.index);
    for (const auto& kv : run_.varied) {
      buf_.push_back(',');
      AppendNumber(buf_, kv.second, "nan");
    }
    fmt::format_to(std::back_inserter(buf_), ",{},", ReasonName(end.reason));
    AppendNumber(buf_, end.time, "nan");
    for (std::size_t i = 0; i < run_.columns.size(); ++i) {
      for (double v : ext_.Of(i)) {
        buf_.push_back(',');
        if (!ext_.empty()) AppendNumber(buf_, v, std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
      }
    }
    buf_.push_back('\n');
    if (buf_.size() > (1 << 16)) Flush();
  }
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
  RunInfo run_;
  Extremes ext_;
  std::vector<std::string> header_;
};

class SummaryJson final : public Observer {
 public:
  explicit SummaryJson(std::ostream& os) : os_(os) {
    buf_.append(std::string_view("{\"summary\":["));
  }
  void Begin(const RunInfo& run) override {
    run_ = run;
    ext_.Start(run.columns.size());
  }
  void Row(double time, std::span<const double> values) override { ext_.Add(time, values); }
  void End(const RunEnd& end) override {
    using Json = nlohmann::ordered_json;
    auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    Json j;
    j["run"] = run_.index;
    Json varied = Json::object();
    for (const auto& [name, value] : run_.varied) varied[name] = number(value);
    j["varied"] = std::move(varied);
    j["end"] = {{"reason", ReasonName(end.reason)}, {"time", number(end.time)}};
    Json vars = Json::object();
    for (std::size_t i = 0; i < run_.columns.size(); ++i) {
      std::array<double, 5> v = ext_.Of(i);
      Json e = Json::object();
      const char* keys[] = {"end", "min", "min_time", "max", "max_time"};
      for (int k = 0; k < 5; ++k) e[keys[k]] = ext_.empty() ? Json(nullptr) : number(v[k]);
      vars[run_.columns[i]] = std::move(e);
    }
    j["variables"] = std::move(vars);
    buf_.append(std::string_view(runs_++ > 0 ? ",\n" : "\n"));
    buf_.append(j.dump(-1, ' ', false, Json::error_handler_t::replace));
    if (buf_.size() > (1 << 16)) Flush();
  }
  void Finish() override {
    buf_.append(std::string_view("\n]}\n"));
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
  RunInfo run_;
  Extremes ext_;
  long runs_ = 0;
};

}  // namespace

std::unique_ptr<Observer> MakeSummaryCsvWriter(std::ostream& os) {
  return std::make_unique<SummaryCsv>(os);
}
std::unique_ptr<Observer> MakeSummaryJsonWriter(std::ostream& os) {
  return std::make_unique<SummaryJson>(os);
}

}  // namespace csmp::out
