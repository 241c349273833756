// JSON output: takes the runs of a deck and gives one document
// {"runs":[{index, count, title, method, timer, data, varied, cards, columns,
// rows, end}, ...]}. Run metadata goes through nlohmann::json; the rows, the
// bulk of the document, are written with fmt. The document is kept in memory
// and written whole at Finish(), so a reader never sees half of one.
#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "output/observer.hpp"

namespace csmp::out {
namespace {

using Json = nlohmann::ordered_json;
using Buffer = fmt::memory_buffer;

// Shortest round-trip form; JSON has no NaN or infinity, so those are null.
void AppendNumber(Buffer& b, double v) {
  if (std::isfinite(v)) {
    char text[kShortestMax];
    b.append(text, WriteShortest(v, text));
  } else {
    b.append(std::string_view("null"));
  }
}

void AppendJson(Buffer& b, const Json& j) {
  // Invalid UTF-8 in a card or title is replaced rather than thrown.
  b.append(j.dump(-1, ' ', false, Json::error_handler_t::replace));
}

// Name/value pairs as an object; a name given twice keeps its first position
// and its last value, as the deck's later card overrides the earlier one.
Json PairsObject(const std::vector<std::pair<std::string, double>>& pairs) {
  Json obj = Json::object();
  for (const auto& [name, value] : pairs) obj[name] = value;
  return obj;
}

Json RunHead(const RunInfo& run) {
  const TimerValues& t = run.timer;
  Json head;
  head["index"] = run.index;
  head["count"] = run.count;
  head["continues"] = run.continues > 0 ? Json(run.continues) : Json(nullptr);
  head["title"] = run.title;
  head["method"] = run.method;
  head["timer"] = {
      {"delt", t.delt},     {"delmin", t.delmin}, {"fintim", t.fintim},          {"prdel", t.prdel},
      {"outdel", t.outdel}, {"delmax", t.delmax}, {"start_time", run.start_time}};
  head["data"] = PairsObject(run.data);
  head["varied"] = PairsObject(run.varied);
  head["cards"] = run.cards.get();
  Json columns = Json::array({run.names.time});
  for (const std::string& c : run.columns) columns.push_back(c);
  head["columns"] = std::move(columns);
  return head;
}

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

class JsonWriter final : public Observer {
 public:
  explicit JsonWriter(std::ostream& os) : os_(os) { doc_.append(std::string_view("{\"runs\":[")); }

  void Begin(const RunInfo& run) override {
    if (finished_) return;
    if (in_run_) CloseRun("null");  // a run the driver never ended
    if (runs_++ > 0) doc_.push_back(',');
    // The head object without its closing brace, so that rows and end follow.
    Buffer head;
    AppendJson(head, RunHead(run));
    doc_.append(head.data(), head.data() + head.size() - 1);
    doc_.append(std::string_view(",\"rows\":["));
    rows_ = 0;
    in_run_ = true;
  }

  void Row(double time, std::span<const double> values) override {
    if (!in_run_) return;
    if (rows_++ > 0) doc_.push_back(',');
    doc_.push_back('[');
    AppendNumber(doc_, time);
    for (double v : values) {
      doc_.push_back(',');
      AppendNumber(doc_, v);
    }
    doc_.push_back(']');
  }

  void End(const RunEnd& end) override {
    if (!in_run_) return;
    Buffer e;
    fmt::format_to(std::back_inserter(e), "{{\"reason\":\"{}\",\"time\":", ReasonName(end.reason));
    AppendNumber(e, end.time);
    e.append(std::string_view(",\"detail\":"));
    AppendJson(e, Json(end.detail));
    e.push_back('}');
    CloseRun(std::string_view(e.data(), e.size()));
  }

  void Finish() override {
    if (finished_) return;
    if (in_run_) CloseRun("null");
    doc_.append(std::string_view("]}\n"));
    os_.write(doc_.data(), static_cast<std::streamsize>(doc_.size()));
    os_.flush();
    doc_ = Buffer();
    finished_ = true;
  }

 private:
  void CloseRun(std::string_view end) {
    doc_.append(std::string_view("],\"end\":"));
    doc_.append(end);
    doc_.push_back('}');
    in_run_ = false;
  }

  std::ostream& os_;
  Buffer doc_;
  int runs_ = 0;
  long rows_ = 0;
  bool in_run_ = false;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<Observer> MakeJsonWriter(std::ostream& os) {
  return std::make_unique<JsonWriter>(os);
}

}  // namespace csmp::out
