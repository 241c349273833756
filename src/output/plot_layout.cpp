// Printer plots and RANGE: takes a run's RunInfo and the values sampled at every
// OUTDEL and gives the plot pages (PRTPLT, CSMP III OUTPUT against TIME or, with
// PAGE XYPLOT, against the card's first variable; PAGE CONTOUR's level digits;
// SHADE and NTAB), the OUTPUT tables (6-9 variables in columns, 10 or more in
// rows) and the RANGE table as text. The layout and the scale rule are in
// docs/output.md §2a-2b.
#include "output/plot_layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string_view>

namespace csmp::out {
namespace {

constexpr std::size_t kField = 13;
constexpr int kDivisions = 4;
constexpr int kPlotWidth = 41;  // a plot against TIME: columns 0..40, 'I' every 10th
constexpr int kXyWidth = 81;    // an XY plot: 81 x 49 is square at 10 characters
constexpr int kXyHeight = 49;   // and 6 lines to the inch
constexpr std::size_t kMaxPlotted = 5;
constexpr std::size_t kMaxColumns = 9;       // 10 or more: printed in rows
constexpr std::size_t kBlockTimes = 9;       // output times per block of rows
constexpr std::size_t kMargin = kField + 2;  // the plot starts after one field and 2 blanks
constexpr char kPlotChars[kMaxPlotted] = {'+', '*', 'X', '0', '#'};
constexpr std::string_view kPlotHeading = "csmp CSMP III INTERPRETER PRINT-PLOT OUTPUT";

// One field: at least one blank, then the text right-aligned in 12 columns.
void Field(std::string& line, std::string_view text) {
  line.append(text.size() < kField - 1 ? kField - text.size() : 1, ' ');
  line.append(text);
}

void Line(std::string& out, std::string line) {
  while (!line.empty() && line.back() == ' ') line.pop_back();
  out += ' ';
  out += line;
  out += '\n';
}

struct Extremes {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  double min_time = 0, max_time = 0;
};

// The first time each extreme occurs; NaN and infinities are skipped.
Extremes Find(const RunInfo& run, const Samples& s, std::size_t var) {
  Extremes e;
  const std::size_t n = run.sampled.size();
  for (std::size_t r = 0; r < s.times.size(); ++r) {
    double v = s.values[r * n + var];
    if (!std::isfinite(v)) continue;
    if (std::isnan(e.min) || v < e.min) e.min = v, e.min_time = s.times[r];
    if (std::isnan(e.max) || v > e.max) e.max = v, e.max_time = s.times[r];
  }
  return e;
}

double Power10(int k) { return k >= 0 ? std::pow(10.0, k) : 1.0 / std::pow(10.0, -k); }

std::string Heading(const RunInfo& run) {
  std::string out = "\n";  // the page eject
  if (!run.labels.empty()) {
    for (const std::string& l : run.labels) Line(out, l);
  } else {
    Line(out, run.title.empty() ? std::string(kPlotHeading) : run.title);
  }
  return out + '\n';
}

// The grid position of division i (0..4) on a plot of n positions.
int GridAt(int i, int n) { return static_cast<int>(std::lround(i * (n - 1) / double(kDivisions))); }

// Position of v on a plot of n positions: 0 at the lower limit, n - 1 at the
// upper. Off the scale: -1 below, n above; not finite: -2.
int Position(double v, const Scale& s, int n) {
  if (!std::isfinite(v)) return -2;
  if (v < s.lower) return -1;
  if (v > s.upper) return n;
  return static_cast<int>(std::lround((v - s.lower) / (s.upper - s.lower) * (n - 1)));
}

// One line of a plot: 'I' at the grid columns, `between` elsewhere.
std::string Grid(char between, int width) {
  std::string g(static_cast<std::size_t>(width), between);
  for (int i = 0; i <= kDivisions; ++i) g[static_cast<std::size_t>(GridAt(i, width))] = 'I';
  return g;
}

void Legend(std::string& out, char c, const std::string& name, const Scale& sc, const Extremes& e) {
  Line(out, fmt::format("'{}' = {}  SCALE {} TO {}  MINIMUM {}  MAXIMUM {}", c, name,
                        FormatValue(sc.lower), FormatValue(sc.upper), FormatValue(e.min),
                        FormatValue(e.max)));
}

// The scale value at grid division i; a zero is exact (no 1E-17 from rounding).
double Tick(const Scale& s, int i) {
  if (i == kDivisions) return s.upper;
  const double step = (s.upper - s.lower) / kDivisions;
  const double v = s.lower + i * step;
  return std::abs(v) < 1e-9 * step ? 0.0 : v;
}

Scale Joint(const std::vector<Extremes>& ext) {
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = lo;
  for (const Extremes& e : ext) {
    if (std::isnan(e.min)) continue;
    lo = std::isnan(lo) ? e.min : std::min(lo, e.min);
    hi = std::isnan(hi) ? e.max : std::max(hi, e.max);
  }
  return NiceScale(lo, hi);
}

// PAGE SHADE: '.' on the blank positions from `base` (the position of zero,
// at the edge when zero is off the scale) to `pos`, the point. `line` is one
// plot line against TIME, or one column of an XY plot.
void Shade(std::string& line, int pos, int base) {
  const int n = static_cast<int>(line.size());
  if (pos == -2) return;
  pos = std::clamp(pos, 0, n - 1);
  base = std::clamp(base, 0, n - 1);
  for (int k = std::min(pos, base); k <= std::max(pos, base); ++k)
    if (line[static_cast<std::size_t>(k)] == ' ') line[static_cast<std::size_t>(k)] = '.';
}

// Marks one value on a plot line against TIME. Off the scale it is '<' in the
// first column or '>' in the last; one plotted variable gets S2's bar, dashes
// from the left edge to the point.
void Mark(std::string& plot, int pos, char c, bool bar) {
  const int n = static_cast<int>(plot.size());
  if (pos == -2) return;
  if (pos == -1) c = '<', pos = 0;
  if (pos == n) c = '>', pos = n - 1;
  if (bar) {
    for (int k = 1; k < pos; ++k)
      if (plot[static_cast<std::size_t>(k)] == ' ') plot[static_cast<std::size_t>(k)] = '-';
  }
  plot[static_cast<std::size_t>(pos)] = c;
}

void Plot(std::string& out, const RunInfo& run, const PlotInfo& p, const Samples& s) {
  const std::size_t n = run.sampled.size();
  const int width = p.width > 0 ? p.width : kPlotWidth;
  std::vector<Scale> scales;
  std::vector<Extremes> ext;
  for (std::size_t v : p.plotted) ext.push_back(Find(run, s, v));
  if (p.group) {
    scales.assign(ext.size(), Joint(ext));
  } else {
    for (const Extremes& e : ext) scales.push_back(NiceScale(e.min, e.max));
  }
  for (Scale& sc : scales) {
    Scale fixed{p.lower.value_or(sc.lower), p.upper.value_or(sc.upper)};
    if (fixed.lower < fixed.upper) sc = fixed;  // else keep the automatic scale
  }
  out += Heading(run);
  for (std::size_t i = 0; i < p.plotted.size(); ++i)
    Legend(out, kPlotChars[i], run.sampled[p.plotted[i]], scales[i], ext[i]);
  out += '\n';
  std::string head;
  Field(head, run.names.time);
  if (!p.ntab)
    for (std::size_t v : p.plotted) Field(head, run.sampled[v]);
  head += "  " + Grid('-', width);
  for (std::size_t v : p.printed) Field(head, run.sampled[v]);
  Line(out, head);
  for (std::size_t r = 0; r < s.times.size(); ++r) {
    const double* row = &s.values[r * n];
    std::string line;
    Field(line, FormatTime(s.times[r]));
    if (!p.ntab)
      for (std::size_t v : p.plotted) Field(line, FormatValue(row[v]));
    std::string plot = Grid(' ', width);
    for (std::size_t i = 0; p.shade && i < p.plotted.size(); ++i)
      Shade(plot, Position(row[p.plotted[i]], scales[i], width), Position(0, scales[i], width));
    for (std::size_t i = 0; i < p.plotted.size(); ++i)
      Mark(plot, Position(row[p.plotted[i]], scales[i], width), kPlotChars[i],
           p.plotted.size() == 1 && !p.shade);
    line += "  " + plot;
    for (std::size_t v : p.printed) Field(line, FormatValue(row[v]));
    Line(out, line);
  }
}

void AxisLine(std::string& out, const char* axis, const std::string& name, const Scale& sc,
              const Extremes& e) {
  Line(out, fmt::format("{} AXIS = {}  SCALE {} TO {}  MINIMUM {}  MAXIMUM {}", axis, name,
                        FormatValue(sc.lower), FormatValue(sc.upper), FormatValue(e.min),
                        FormatValue(e.max)));
}

// The lines of an XY page, top line first: 'I' grid columns, '-' grid lines.
std::vector<std::string> XyGrid(int width, int height) {
  std::vector<std::string> grid(static_cast<std::size_t>(height), Grid(' ', width));
  for (int i = 0; i <= kDivisions; ++i)
    grid[static_cast<std::size_t>(GridAt(i, height))] = Grid('-', width);
  return grid;
}

// Prints an XY page: the vertical scale's value left of each grid line, then
// the X scale under the plot, each value ending under its grid column; one
// that would touch the value before it is left out.
void XyPage(std::string& out, const std::vector<std::string>& grid, const Scale& xs,
            const Scale& vs) {
  const int height = static_cast<int>(grid.size());
  const int width = static_cast<int>(grid.front().size());
  for (int r = 0; r < height; ++r) {
    std::string line;
    int division = -1;
    for (int i = 0; i <= kDivisions; ++i)
      if (GridAt(i, height) == r) division = kDivisions - i;
    if (division >= 0) {
      Field(line, FormatValue(Tick(vs, division)));
    } else {
      line.assign(kField, ' ');
    }
    Line(out, line + "  " + grid[static_cast<std::size_t>(r)]);
  }
  std::string labels(kMargin + static_cast<std::size_t>(width), ' ');
  std::size_t free_from = 0;
  for (int i = 0; i <= kDivisions; ++i) {
    std::string text = FormatValue(Tick(xs, i));
    std::size_t end = kMargin + static_cast<std::size_t>(GridAt(i, width)) + 1;
    if (text.size() > end || end - text.size() < free_from) continue;
    labels.replace(end - text.size(), text.size(), text);
    free_from = end + 1;
  }
  Line(out, labels);
}

// PAGE XYPLOT: plotted[1..] (one shared vertical scale) against plotted[0],
// a later sample drawn over an earlier one; with SHADE every point's column
// is shaded down (or up) to the zero line first.
void XyPlot(std::string& out, const RunInfo& run, const PlotInfo& p, const Samples& s) {
  const std::size_t n = run.sampled.size();
  const int width = p.width > 0 ? p.width : kXyWidth;
  const int height = p.height > 0 ? p.height : kXyHeight;
  const std::size_t x = p.plotted.front();
  const std::vector<std::size_t> ys(p.plotted.begin() + 1, p.plotted.end());
  const Extremes xe = Find(run, s, x);
  const Scale xs = NiceScale(xe.min, xe.max);
  std::vector<Extremes> ext;
  for (std::size_t v : ys) ext.push_back(Find(run, s, v));
  const Scale vs = Joint(ext);
  out += Heading(run);
  AxisLine(out, "X", run.sampled[x], xs, xe);
  for (std::size_t i = 0; i < ys.size(); ++i)
    Legend(out, kPlotChars[i], run.sampled[ys[i]], vs, ext[i]);
  out += '\n';
  std::vector<std::string> grid = XyGrid(width, height);
  const int zero = height - 1 - std::clamp(Position(0, vs, height), 0, height - 1);
  // Pass 0 shades, pass 1 marks: no '.' covers a point.
  for (int pass = p.shade ? 0 : 1; pass < 2; ++pass) {
    for (std::size_t r = 0; r < s.times.size(); ++r) {
      const double* row = &s.values[r * n];
      const int col = Position(row[x], xs, width);
      if (col < 0 || col >= width) continue;
      for (std::size_t i = 0; i < ys.size(); ++i) {
        const int up = Position(row[ys[i]], vs, height);
        if (up < 0 || up >= height) continue;
        const int line = height - 1 - up;
        if (pass == 0) {
          for (int k = std::min(line, zero); k <= std::max(line, zero); ++k) {
            char& c = grid[static_cast<std::size_t>(k)][static_cast<std::size_t>(col)];
            if (c == ' ') c = '.';
          }
        } else {
          grid[static_cast<std::size_t>(line)][static_cast<std::size_t>(col)] = kPlotChars[i];
        }
      }
    }
  }
  XyPage(out, grid, xs, vs);
}

// PAGE CONTOUR: plotted = X, Y, Z. At each sample's (X, Y) the digit of Z's
// level: Z's scale in 10 equal bands, '0' the lowest, '9' the highest (its
// upper limit included); a later sample is drawn over an earlier one.
void ContourPlot(std::string& out, const RunInfo& run, const PlotInfo& p, const Samples& s) {
  constexpr int kLevels = 10;
  const std::size_t n = run.sampled.size();
  const int width = p.width > 0 ? p.width : kXyWidth;
  const int height = p.height > 0 ? p.height : kXyHeight;
  const std::size_t x = p.plotted[0], y = p.plotted[1], z = p.plotted[2];
  const Extremes xe = Find(run, s, x), ye = Find(run, s, y), ze = Find(run, s, z);
  const Scale xs = NiceScale(xe.min, xe.max), ys = NiceScale(ye.min, ye.max);
  const Scale zs = NiceScale(ze.min, ze.max);
  out += Heading(run);
  AxisLine(out, "X", run.sampled[x], xs, xe);
  AxisLine(out, "Y", run.sampled[y], ys, ye);
  Line(out, fmt::format("'0' TO '9' = {}  SCALE {} TO {}  MINIMUM {}  MAXIMUM {}  LEVEL STEP {}",
                        run.sampled[z], FormatValue(zs.lower), FormatValue(zs.upper),
                        FormatValue(ze.min), FormatValue(ze.max),
                        FormatValue((zs.upper - zs.lower) / kLevels)));
  out += '\n';
  std::vector<std::string> grid = XyGrid(width, height);
  for (std::size_t r = 0; r < s.times.size(); ++r) {
    const double* row = &s.values[r * n];
    const int col = Position(row[x], xs, width), up = Position(row[y], ys, height);
    if (col < 0 || col >= width || up < 0 || up >= height || !std::isfinite(row[z])) continue;
    const double band = std::floor((row[z] - zs.lower) / (zs.upper - zs.lower) * kLevels);
    const int level = std::clamp(static_cast<int>(band), 0, kLevels - 1);
    grid[static_cast<std::size_t>(height - 1 - up)][static_cast<std::size_t>(col)] =
        static_cast<char>('0' + level);
  }
  XyPage(out, grid, xs, ys);
}

// One block of rows per kBlockTimes output times: a TIME line, then a line per
// variable, the name left-aligned in the first field (as the PRINT table).
void Rows(std::string& out, const RunInfo& run, const PlotInfo& p, const Samples& s) {
  const std::size_t n = run.sampled.size();
  out += Heading(run);
  for (std::size_t first = 0; first < s.times.size(); first += kBlockTimes) {
    std::size_t last = std::min(first + kBlockTimes, s.times.size());
    if (first > 0) out += '\n';
    std::string line = fmt::format("{:<{}}", run.names.time, kField);
    for (std::size_t r = first; r < last; ++r) Field(line, FormatTime(s.times[r]));
    Line(out, line);
    for (std::size_t v : p.plotted) {
      line = fmt::format("{:<{}}", run.sampled[v], kField);
      for (std::size_t r = first; r < last; ++r) Field(line, FormatValue(s.values[r * n + v]));
      Line(out, line);
    }
  }
}

// An OUTPUT card with 6 to 9 variables: printed in columns.
void Columns(std::string& out, const RunInfo& run, const PlotInfo& p, const Samples& s) {
  const std::size_t n = run.sampled.size();
  out += Heading(run);
  std::string head;
  Field(head, run.names.time);
  for (std::size_t v : p.plotted) Field(head, run.sampled[v]);
  Line(out, head);
  for (std::size_t r = 0; r < s.times.size(); ++r) {
    std::string line;
    Field(line, FormatTime(s.times[r]));
    for (std::size_t v : p.plotted) Field(line, FormatValue(s.values[r * n + v]));
    Line(out, line);
  }
}

void Range(std::string& out, const RunInfo& run, const Samples& s) {
  out += '\n';
  Line(out, "RANGE OF VARIABLES (SAMPLED EVERY " + run.names.outdel + ")");
  out += '\n';
  std::string head;
  for (const std::string& h : {std::string("VARIABLE"), std::string("MINIMUM"), run.names.time,
                               std::string("MAXIMUM"), run.names.time})
    Field(head, h);
  Line(out, head);
  for (std::size_t v : run.range) {
    Extremes e = Find(run, s, v);
    std::string line;
    Field(line, run.sampled[v]);
    Field(line, FormatValue(e.min));
    Field(line, std::isnan(e.min) ? "" : FormatTime(e.min_time));
    Field(line, FormatValue(e.max));
    Field(line, std::isnan(e.max) ? "" : FormatTime(e.max_time));
    Line(out, line);
  }
}

}  // namespace

Scale NiceScale(double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max) || min > max) return {0, 1};
  if (min == max) {
    if (min == 0) return {0, 1};
    min = std::min(min, 0.0);  // a constant: the scale reaches to zero
    max = std::max(max, 0.0);
  }
  static constexpr double kMantissas[] = {1, 1.5, 2, 2.5, 3, 4, 5, 6, 8};
  const int k0 = static_cast<int>(std::floor(std::log10((max - min) / kDivisions))) - 1;
  for (int k = k0;; ++k) {
    for (double m : kMantissas) {
      double step = m * Power10(k);
      double lower = std::floor(min / step + 1e-9) * step;
      double upper = lower + kDivisions * step;
      if (upper >= max - 1e-9 * step) return {lower, upper};
    }
  }
}

std::string RenderPlots(const RunInfo& run, const Samples& samples) {
  std::string out;
  for (const PlotInfo& p : run.plots) {
    if (p.plotted.empty()) continue;
    if (p.contour && p.plotted.size() == 3) {
      ContourPlot(out, run, p, samples);
    } else if (p.xy && p.plotted.size() >= 2 && p.plotted.size() <= kMaxPlotted + 1) {
      XyPlot(out, run, p, samples);
    } else if (p.plotted.size() <= kMaxPlotted) {
      Plot(out, run, p, samples);
    } else if (p.plotted.size() <= kMaxColumns) {
      Columns(out, run, p, samples);
    } else {
      Rows(out, run, p, samples);
    }
  }
  if (!run.range.empty()) Range(out, run, samples);
  return out;
}

}  // namespace csmp::out
