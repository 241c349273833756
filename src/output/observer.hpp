// Output writers: observers of runs. The driver calls Begin, then Row at each
// PRDEL output time, then End, for every run of the deck, then Finish once.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace csmp::out {

/// Lines of text shared by every run that echoes them: the runs of a PARAM list of a
/// thousand values echo the same block of cards, and a copy is then a reference count,
/// not a thousand strings per run.
class SharedLines {
 public:
  SharedLines() = default;
  SharedLines(std::vector<std::string> lines)  // NOLINT: implicit, as the vector it holds
      : lines_(std::make_shared<const std::vector<std::string>>(std::move(lines))) {}
  SharedLines(std::initializer_list<std::string> lines)
      : SharedLines(std::vector<std::string>(lines)) {}
  const std::vector<std::string>& get() const { return lines_ ? *lines_ : None(); }
  std::vector<std::string>::const_iterator begin() const { return get().begin(); }
  std::vector<std::string>::const_iterator end() const { return get().end(); }
  size_t size() const { return get().size(); }
  bool empty() const { return get().empty(); }

 private:
  static const std::vector<std::string>& None() {
    static const std::vector<std::string> none;
    return none;
  }
  std::shared_ptr<const std::vector<std::string>> lines_;
};

struct TimerValues {
  double delt = 0, delmin = 0, fintim = 0, prdel = 0, outdel = 0, delmax = 0;
};

/// The system variables' names as the deck calls them (after `RENAME TIME=DISP`
/// the headers print DISP where they would print TIME).
struct SystemNames {
  std::string time = "TIME", delt = "DELT", delmin = "DELMIN", fintim = "FINTIM", prdel = "PRDEL",
              outdel = "OUTDEL", delmax = "DELMAX";
};

/// One printer-plot page: PRTPLT (one variable, values printed beside it) or a
/// CSMP III OUTPUT card (1-5 variables plotted together, 6 or more printed).
struct PlotInfo {
  std::vector<std::size_t> plotted;    ///< indices into RunInfo::sampled
  std::vector<std::size_t> printed;    ///< printed right of the plot (PRTPLT)
  std::optional<double> lower, upper;  ///< a fixed scale limit (PRTPLT)
  bool group = false;                  ///< one scale for all plotted (PAGE GROUP)
  bool xy = false;       ///< PAGE XYPLOT: plotted[1..] against plotted[0] instead of TIME
  int width = 0;         ///< PAGE WIDTH: print positions of the plot (0: the default)
  int height = 0;        ///< PAGE HEIGHT: lines of an XY plot (0: the default)
  bool contour = false;  ///< PAGE CONTOUR: plotted = X, Y, Z; Z's level digit at (X, Y)
  bool shade = false;    ///< PAGE SHADE: '.' between each variable's zero and its point
  bool ntab = false;     ///< PAGE NTAB: no values printed left of a plot against TIME
};

/// CALL DEBUG: the values of the model's variables at one point of a run.
struct DebugDump {
  int number = 1;       ///< 1 .. N, counted per CALL DEBUG
  bool output = false;  ///< the point is a PRINT output time
  bool keep = false;    ///< an accepted integration step (false: the start of the run)
  double delt = 0;      ///< the step that led to this point (the start: DELT)
  double time = 0;
  std::vector<std::pair<std::string, double>> parameters;  ///< PARAM, CONST, INCON
  struct Integrator {
    std::string name;
    double value = 0, derivative = 0, initial = 0;
  };
  std::vector<Integrator> integrators;
  std::vector<std::pair<std::string, double>> outputs;  ///< computed variables
};

struct RunInfo {
  int index = 1;      ///< 1-based
  int count = 1;      ///< number of runs in the deck
  int continues = 0;  ///< the run this one continues (CONTINUE), or 0; see start_time
  std::string title;
  std::string method;  ///< "RKS", "TRAPZ", ... as CSMP prints it
  TimerValues timer;
  SystemNames names;
  double start_time = 0;
  /// Every data value of the run (PARAM/CONST/INCON), in deck order.
  std::vector<std::pair<std::string, double>> data;
  /// What makes this run differ (multi-valued PARAM, changed data after END).
  std::vector<std::pair<std::string, double>> varied;
  /// The run's data and control cards, echoed in the table header as CSMP did.
  SharedLines cards;
  std::vector<std::string> columns;  ///< PRINT variables, TIME not included
  /// The variables passed to OutRow at every OUTDEL (plots and RANGE), in order.
  std::vector<std::string> sampled;
  std::vector<PlotInfo> plots;
  std::vector<std::size_t> range;    ///< RANGE variables, indices into `sampled`
  std::vector<std::string> labels;   ///< LABEL texts: the heading of the plot pages
  std::vector<std::size_t> prepare;  ///< PREPARE variables, indices into `sampled`
};

struct RunEnd {
  enum class Reason { kFinTim, kFinish, kFailed };
  Reason reason = Reason::kFinTim;
  double time = 0;
  std::string detail;  ///< FINISH condition or failure text
  /// kFailed: the variable whose value went wrong ("Y" of "state 'Y' is NaN"), if known.
  std::string variable = {};
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void Begin(const RunInfo& run) = 0;
  virtual void Row(double time, std::span<const double> values) = 0;
  /// At every OUTDEL output time: the values of RunInfo::sampled (only when
  /// that list is not empty). The plots and RANGE are drawn at End.
  virtual void OutRow(double /*time*/, std::span<const double> /*values*/) {}
  /// CALL DEBUG: a dump into the listing, where the run has got to.
  virtual void Debug(const DebugDump& /*dump*/) {}
  /// A record of a WRITE statement of the model: one line of the printed listing, where
  /// the run has got to (its first character is FORTRAN carriage control, kept as it is).
  virtual void Write(std::string_view /*record*/) {}
  virtual void End(const RunEnd& end) = 0;
  virtual void Finish() {}
};

/// The CSMP III PRINT table (see docs/output.md for the layout).
std::unique_ptr<Observer> MakeTableWriter(std::ostream& os);
/// One CSV table for all runs: run, the varied parameters, TIME, PRINT variables.
std::unique_ptr<Observer> MakeCsvWriter(std::ostream& os);
/// One JSON document with every run (metadata, parameters, columns, rows).
std::unique_ptr<Observer> MakeJsonWriter(std::ostream& os);

/// Room WriteShortest needs: the longest text is 24 characters ("-1.2345678901234567e-308"),
/// and it moves digits in copies of a fixed size that may write past the text's end.
inline constexpr int kShortestMax = 48;
/// Writes v as fmt's "{}" writes a double: the shortest text that reads back as v, in
/// fixed notation for decimal exponents -4..15 ("0.00012", "1500", "2.5"), else as
/// d.ddde+XX ("1e-05", "1.5e+16"); "nan", "inf", "-inf", "-0". Returns one past the end.
char* WriteShortest(double v, char* out);

/// CSMP's printed number: 5 significant digits, leading zero dropped
/// (".48771", "1.9025", "10436.", "9.6464E-02").
std::string FormatValue(double v);
/// TIME as CSMP III printed it (".0", ".250000", "1.00000", "10.0000").
std::string FormatTime(double t);

/// CSMP's D format for DELT and DELMIN on the TIMER VARIABLES line:
/// 5 significant digits, one before the point ("1.5625D-02").
std::string FormatDFormat(double v);
/// v as a System/360 REAL*4 would hold it: a 24-bit hexadecimal fraction,
/// chopped toward zero. FormatValue prints this value (see docs/output.md).
double ToSystem360Single(double v);

}  // namespace csmp::out
