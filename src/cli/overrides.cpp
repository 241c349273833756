// --set values: parsed, checked and applied to the model (see overrides.hpp).
#include "cli/overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include "cli/text.hpp"
#include "sweep/sweep.hpp"

namespace csmp::cli {

namespace {

void SetData(sema::Model& m, sema::SymbolId id, double v) {
  sweep::DropListRuns(m, id);
  for (sema::RunSpec& r : m.runs) {
    for (auto* list : {&r.data, &r.varied})
      for (auto& [sym, value] : *list)
        if (sym == id) value = v;
  }
}

}  // namespace

bool ReadCardNumber(const std::string& text, double& value, std::string& why) {
  return sweep::ReadNumber(text, value, why);
}

bool ParseSetValues(const std::vector<std::string>& sets, std::vector<SetValue>& out,
                    DiagnosticSink& diag) {
  bool ok = true;
  std::map<std::string, std::string> given;  // name -> the first --set of it
  for (const std::string& s : sets) {
    size_t eq = s.find('=');
    std::string name = eq == std::string::npos ? "" : Upper(Trim(s.substr(0, eq)));
    double v = 0;
    std::string why;
    bool number = eq != std::string::npos && ReadCardNumber(s.substr(eq + 1), v, why);
    if (name.empty() || (!number && why == "not a number") || eq == std::string::npos) {
      diag.Error({}, fmt::format("--set expects NAME=VALUE with a number, got '{}'", s));
      ok = false;
    } else if (!number) {
      diag.Error({}, fmt::format("--set {}: {}", s, why));
      ok = false;
    } else if (auto [it, first] = given.emplace(name, s); !first) {
      // Which one was meant? The later one silently winning would hide a slip.
      diag.Error({}, fmt::format("--set gives {} twice ({} and {}): give it once, or sweep it "
                                 "with --sweep {}=v1,v2 for one run per value",
                                 name, it->second, s, name));
      ok = false;
    } else {
      if (!why.empty()) diag.Warning({}, fmt::format("--set {}: {}", s, why));
      out.push_back({name, v, s});
    }
  }
  return ok;
}

bool ApplySetValues(sema::Model& model, const std::vector<SetValue>& sets,
                    std::vector<driver::Override>& data, DiagnosticSink& diag) {
  bool ok = true;
  for (const SetValue& s : sets) {
    if (std::optional<sema::SystemVariable> v = sweep::TimerVariable(model, s.name)) {
      if (!(s.value > 0)) {  // the TIMER card's rule
        diag.Error({}, fmt::format("--set {}: TIMER {} must be positive", s.text, s.name));
        ok = false;
        continue;
      }
      for (sema::RunSpec& r : model.runs) {
        sweep::TimerSlot(r.timer, *v) = s.value;
        r.timer.locs[sema::SystemVariableName(*v)] = {};
      }
      continue;
    }
    sema::SymbolId id = model.Find(s.name);
    if (id >= 0 && model.symbols[id].kind == sema::SymbolKind::kData) {
      SetData(model, id, s.value);
      data.push_back({s.name, s.value});
      continue;
    }
    ok = false;
    Diagnostic& d =
        diag.Error({}, fmt::format("--set {}: {}", s.name, sweep::WhyNotSettable(model, s.name)));
    if (id < 0 && model.Find(s.name + "(1)") < 0) {
      std::string near = ClosestName(s.name, sweep::SettableNames(model));
      if (!near.empty()) DiagnosticSink::AddNote(d, {}, fmt::format("did you mean '{}'?", near));
    }
  }
  return ok;
}

}  // namespace csmp::cli
