// Helpers of the driver's unit tests.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.hpp"
#include "eval/program.hpp"
#include "parse/parse_deck.hpp"
#include "sema/analyze.hpp"

namespace csmp::driver {

/// A deck parsed, analysed and compiled, its first run's data, tables and memory in
/// place and INITIAL and the breakpoints executed, as the driver prepares a run.
struct CompiledDeck {
  /// Records a fatal failure (check HasFatalFailure) when the deck has errors.
  void Load(std::string_view text) {
    ast::Deck deck = parse::ParseText(sources, "deck.csmp", text, diag);
    ASSERT_FALSE(diag.has_errors()) << Diagnostics();
    model = sema::Analyze(deck, diag, {});
    ASSERT_TRUE(model.has_value()) << Diagnostics();
    ASSERT_FALSE(diag.has_errors()) << Diagnostics();
    prog = eval::Compile(*model);
    slots = prog.initial_slots;
    const sema::RunSpec& run = model->runs.at(0);
    for (auto [id, v] : run.data) slots[static_cast<size_t>(id)] = v;
    rt.tables.assign(model->tables.size(), {});
    for (size_t i = 0; i < run.tables.size() && i < rt.tables.size(); ++i) {
      rt.tables[i].x = run.tables[i].x;
      rt.tables[i].y = run.tables[i].y;
    }
    rt.memory.assign(prog.memory_count, {});
    eval::Execute(prog.initial, slots.data(), &rt);
    eval::Execute(prog.breakpoints, slots.data(), &rt);  // as the driver does before a run
  }

  std::string Diagnostics() const {
    std::string out;
    for (const Diagnostic& d : diag.diagnostics()) out += Render(d, sources);
    return out;
  }

  SourceSet sources;
  DiagnosticSink diag;
  std::optional<sema::Model> model;
  eval::Program prog;
  std::vector<double> slots;
  eval::Runtime rt;
};

}  // namespace csmp::driver
