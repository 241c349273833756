#include "cli/json_listing.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace csmp::cli {

namespace {

using nlohmann::json;

// The line and column of byte `offset` of the file.
SourceLoc At(const std::string& text, uint32_t file, size_t offset) {
  SourceLoc loc{file, 1, 1, 0};
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++loc.line, loc.column = 1;
    } else {
      ++loc.column;
    }
  }
  return loc;
}

compare::Cell MakeCell(const json& v, SourceLoc loc) {
  compare::Cell c;
  c.loc = loc;
  c.value = v.is_number() ? v.get<double>() : std::nan("");  // null: NaN or an infinity
  c.digits = v.is_number() && c.value != 0 ? compare::kCsvDigits : 0;
  c.text = v.dump();
  return c;
}

bool ReadRun(const json& r, SourceLoc loc, compare::Run& run, std::string& why) {
  if (!r.is_object() || !r.contains("columns") || !r.contains("rows") || !r["columns"].is_array() ||
      !r["rows"].is_array()) {
    why = "a run without \"columns\" and \"rows\"";
    return false;
  }
  run.loc = loc;
  if (r.contains("count") && r["count"].is_number() && r["count"].get<int>() > 1)
    run.number = r.value("index", 0);
  for (size_t k = 1; k < r["columns"].size(); ++k) run.columns.push_back(r["columns"][k]);
  for (const json& row : r["rows"]) {
    if (!row.is_array() || row.size() != run.columns.size() + 1) {
      why = "a row whose count of values is not that of \"columns\"";
      return false;
    }
    compare::Row out{MakeCell(row[0], loc), {}};
    for (size_t k = 1; k < row.size(); ++k) out.values.push_back(MakeCell(row[k], loc));
    run.rows.push_back(std::move(out));
  }
  return true;
}

}  // namespace

std::optional<compare::Listing> ReadJsonListing(const std::string& text, uint32_t file,
                                                DiagnosticSink& diag) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    size_t at = e.byte > 0 ? e.byte - 1 : 0;
    diag.Error(At(text, file, at), "not csmp's JSON output: " + std::string(e.what()));
    return std::nullopt;
  }
  if (!doc.is_object() || !doc.contains("runs") || !doc["runs"].is_array()) {
    diag.Error(At(text, file, 0), "not csmp's JSON output: no \"runs\" array");
    return std::nullopt;
  }
  compare::Listing listing;
  for (const json& r : doc["runs"]) {
    compare::Run run;
    std::string why;
    try {
      if (!ReadRun(r, At(text, file, 0), run, why)) {
        diag.Error(At(text, file, 0), "not csmp's JSON output: " + why);
        return std::nullopt;
      }
    } catch (const json::exception& e) {
      diag.Error(At(text, file, 0), "not csmp's JSON output: " + std::string(e.what()));
      return std::nullopt;
    }
    listing.runs.push_back(std::move(run));
  }
  return listing;
}

}  // namespace csmp::cli
