// Plotting stage ("computer program 3" of the 1973 thesis): takes the PREPARE'd
// (else PRINTed) variables of every run and gives a gnuplot data file, a gnuplot
// script and, through gnuplot, one SVG and one PNG per figure (docs/output.md §6).
//
// Each variable is drawn against TIME; with two or more PREPARE variables the
// others are also drawn against the first (as computer program 3 read its
// PREPARE records), and every --xy X,Y request draws Y against X. All runs of a
// deck share one set of axes, with a legend naming each run's varied values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/source.hpp"
#include "output/observer.hpp"

namespace csmp::plot {

/// Rows of one run: TIME first, then the variables, row-major.
struct Table {
  std::vector<std::string> columns;
  std::vector<double> values;
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  /// Index of a column, or nullopt.
  std::optional<std::size_t> Find(const std::string& name) const;
};

enum class Series { kPrepared, kPrinted };

struct RunData {
  int index = 1;
  int count = 1;
  std::vector<std::pair<std::string, double>> varied;
  Table prepared;  ///< TIME and the PREPARE variables, every OUTDEL
  Table printed;   ///< TIME and the PRINT variables, every PRDEL
  const Table& Get(Series s) const { return s == Series::kPrepared ? prepared : printed; }
};

struct PlotData {
  std::string name;  ///< the deck's name without folder and extension: the files' stem
  std::vector<RunData> runs;
};

/// Keeps what the runs give: the PREPARE samples and the PRINT rows.
class Collector final : public out::Observer {
 public:
  explicit Collector(std::string name) { data_.name = std::move(name); }
  void Begin(const out::RunInfo& run) override;
  void Row(double time, std::span<const double> values) override;
  void OutRow(double time, std::span<const double> values) override;
  void End(const out::RunEnd& /*end*/) override {}
  const PlotData& data() const { return data_; }

 private:
  PlotData data_;
  std::vector<std::size_t> prepare_;
};

/// Reads a PREPARE file (out::PrepareWriter's format) into `prepared` tables.
/// A line that does not belong is an error at its position.
std::optional<PlotData> ReadPrepareFile(const SourceSet& sources, uint32_t file,
                                        DiagnosticSink& diag);

/// One line of a figure: column `y` against column `x` of one run's series.
struct Curve {
  std::size_t run = 0;  ///< index into PlotData::runs
  Series series = Series::kPrepared;
  std::size_t x = 0, y = 0;
  std::string title;  ///< the legend: "DR=-0.2619", "YAWD DR=-0.2619", "run 2"
  int color = 1;      ///< gnuplot line type of the colour: one per run
  int dash = 1;       ///< gnuplot dash type: one per variable of the figure
};

struct Figure {
  std::string file;  ///< "program1_XH_vs_YH": the .svg and .png are named after it
  std::string title, xlabel, ylabel;
  std::vector<Curve> curves;
  /// One unit is as long on both axes (gnuplot `set size ratio -1`): a trajectory keeps
  /// its shape, a turning circle stays round.
  bool equal_scales = false;
};

/// Y against X, as asked with --xy X,Y (--xy X,Y,EQUAL: with equal scales).
struct XYRequest {
  std::string x, y;
  bool equal_scales = false;
};

/// The figures for the data; an --xy name no run has is an error. An --xy request for a
/// figure already planned adds nothing but its equal scales.
std::vector<Figure> PlanFigures(const PlotData& data, const std::vector<XYRequest>& xy,
                                DiagnosticSink& diag);

/// The legend of a run: its varied values ("DR=-0.2619 K=2"), else "run N".
std::string RunLegend(const RunData& run);

/// The gnuplot data file: one block (gnuplot index) per run and series that has rows.
struct DataFile {
  std::string text;
  /// index of (run, series) in the file, -1 when it has no block
  std::vector<std::pair<int, int>> index;
};
DataFile MakeDataFile(const PlotData& data);

/// The gnuplot script that draws every figure as `<file>.svg` and `<file>.png`
/// from `data_name`, run in the folder that holds both.
std::string MakeScript(const PlotData& data, const DataFile& file, const std::string& data_name,
                       const std::vector<Figure>& figures);

/// Whether `gnuplot` (a program name looked up on PATH, or a path) can be run, so that
/// a run can say before it starts that its plots will not be drawn.
bool GnuplotFound(const std::string& gnuplot);

struct WriteResult {
  std::vector<std::string> images;  ///< the SVG and PNG paths gnuplot made
};

/// Writes `<name>.dat` and `<name>.gp` into `dir` (created if needed), then runs
/// `gnuplot` (a program name looked up on PATH, or a path) there. Without
/// gnuplot the data and script stay, and the error says how to get it.
std::optional<WriteResult> WritePlots(const PlotData& data, const std::vector<Figure>& figures,
                                      const std::string& dir, const std::string& gnuplot,
                                      DiagnosticSink& diag);

}  // namespace csmp::plot
