// Output plan: takes a run's OutputSpec (PRTPLT, OUTPUT, PAGE, RANGE, LABEL) and
// gives the sampled variables, the plot descriptions for the observer, and the
// output times with PRDEL and OUTDEL merged (docs/output.md §2a).
#include "driver/output_plan.hpp"

#include <algorithm>
#include <cmath>

namespace csmp::driver {

namespace {

std::size_t IndexOf(std::vector<sema::SymbolId>& sampled, sema::SymbolId id) {
  auto it = std::find(sampled.begin(), sampled.end(), id);
  if (it != sampled.end()) return static_cast<std::size_t>(it - sampled.begin());
  sampled.push_back(id);
  return sampled.size() - 1;
}

// One OUTPUT list (a card, or the names after PAGE XYPLOT) as a plot: XY when
// XYPLOT is on and it has 2 to 6 variables, a contour plot when CONTOUR is on
// and it has 3; otherwise against TIME, where TIME itself is left out.
out::PlotInfo ListPlot(const sema::OutputSpec& spec, const std::vector<sema::SymbolId>& list,
                       std::vector<sema::SymbolId>& sampled) {
  constexpr auto kTime = static_cast<sema::SymbolId>(sema::SystemVariable::kTime);
  out::PlotInfo info;
  info.contour = spec.page_contour && list.size() == 3;
  info.xy = !info.contour && spec.page_xyplot && list.size() >= 2 && list.size() <= 6;
  for (sema::SymbolId id : list)
    if (id != kTime || info.xy || info.contour) info.plotted.push_back(IndexOf(sampled, id));
  info.group = spec.page_group;
  info.width = spec.page_width;
  info.height = spec.page_height;
  info.shade = spec.page_shade;
  info.ntab = spec.page_ntab;
  return info;
}

// PAGE MERGE: b joins the plot a when both are against TIME, or both XY with
// the same variable across the page, and together they plot at most 5.
bool Merged(out::PlotInfo& a, const out::PlotInfo& b) {
  constexpr std::size_t kMaxPlotted = 5;
  if (a.contour || b.contour || a.xy != b.xy) return false;
  if (a.xy && a.plotted.front() != b.plotted.front()) return false;
  if (!a.xy && (a.plotted.size() > kMaxPlotted || b.plotted.size() > kMaxPlotted)) return false;
  std::vector<std::size_t> all = a.plotted;
  for (std::size_t k = a.xy ? 1 : 0; k < b.plotted.size(); ++k)
    if (std::find(all.begin(), all.end(), b.plotted[k]) == all.end()) all.push_back(b.plotted[k]);
  if (all.size() - (a.xy ? 1 : 0) > kMaxPlotted) return false;
  a.plotted = std::move(all);
  return true;
}

}  // namespace

OutputPlan PlanOutput(const sema::OutputSpec& spec) {
  OutputPlan plan;
  for (const sema::PrintPlot& p : spec.prtplt) {
    out::PlotInfo info;
    info.plotted.push_back(IndexOf(plan.sampled, p.variable));
    for (sema::SymbolId id : p.printed) info.printed.push_back(IndexOf(plan.sampled, id));
    info.lower = p.lower;
    info.upper = p.upper;
    info.width = spec.page_width;
    plan.plots.push_back(std::move(info));
  }
  std::vector<std::vector<sema::SymbolId>> lists = spec.output;
  // PAGE XYPLOT, C, CIN: drawn once even when an OUTPUT card lists the same.
  if (!spec.page_xy_names.empty() &&
      std::find(lists.begin(), lists.end(), spec.page_xy_names) == lists.end())
    lists.push_back(spec.page_xy_names);
  const std::size_t first = plan.plots.size();
  for (const std::vector<sema::SymbolId>& list : lists) {
    out::PlotInfo info = ListPlot(spec, list, plan.sampled);
    if (info.plotted.empty()) continue;
    if (spec.page_merge && plan.plots.size() > first && Merged(plan.plots.back(), info)) continue;
    plan.plots.push_back(std::move(info));
  }
  for (sema::SymbolId id : spec.range) plan.range.push_back(IndexOf(plan.sampled, id));
  plan.labels = spec.labels;
  for (sema::SymbolId id : spec.prepare) plan.prepare.push_back(IndexOf(plan.sampled, id));
  return plan;
}

void AddPlan(const OutputPlan& plan, const sema::Model& model, out::RunInfo& info) {
  for (sema::SymbolId id : plan.sampled) info.sampled.push_back(model.symbols[id].name);
  info.plots = plan.plots;
  info.range = plan.range;
  info.labels = plan.labels;
  info.prepare = plan.prepare;
}

OutputTimes MergeGrids(const std::vector<double>& prdel, const std::vector<double>& outdel,
                       double fintim) {
  OutputTimes m;
  m.tolerance = 1e-9 * std::abs(fintim);
  std::size_t i = 0, j = 0;
  while (i < prdel.size() || j < outdel.size()) {
    bool take_p = j == outdel.size() || (i < prdel.size() && prdel[i] <= outdel[j] + m.tolerance);
    bool take_o = i == prdel.size() || (j < outdel.size() && outdel[j] <= prdel[i] + m.tolerance);
    m.times.push_back(take_p ? prdel[i] : outdel[j]);  // a PRINT time keeps its value
    m.print.push_back(take_p);
    m.sample.push_back(take_o);
    if (take_p) ++i;
    if (take_o) ++j;
  }
  return m;
}

std::pair<bool, bool> OutputTimes::At(double t) const {
  auto it = std::lower_bound(times.begin(), times.end(), t - tolerance);
  if (it == times.end() || *it > t + tolerance) return {true, true};
  auto k = static_cast<std::size_t>(it - times.begin());
  return {print[k], sample[k]};
}

}  // namespace csmp::driver
