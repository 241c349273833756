// The Python module `csmp` (docs/python.md): decks loaded and run from Python, each
// run's rows as NumPy arrays, the command line's listing, CSV and JSON as text, errors
// as exceptions carrying the diagnostics. The C++ work is session.cpp's; the Python
// part of the module (exceptions, load, to_pandas) is python_side.cpp's.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/exit_codes.hpp"
#include "cli/listing.hpp"
#include "python/python_side.hpp"
#include "python/session.hpp"

namespace py = pybind11;

namespace csmp::python {

namespace {

const char* SeverityName(Severity s) {
  return s == Severity::kError ? "error" : s == Severity::kWarning ? "warning" : "note";
}

// A csmp.Diagnostic: its place, severity, message and notes, and its text as the command
// line prints it.
py::object ToPython(const Diagnostic& d, const SourceSet& sources, const py::module_& m) {
  py::list notes;
  for (const Diagnostic& n : d.notes) notes.append(ToPython(n, sources, m));
  for (const Diagnostic& n : d.expansion_notes) notes.append(ToPython(n, sources, m));
  py::object file = py::none();
  if (d.loc.valid() && d.loc.file < sources.size()) file = py::str(sources.Get(d.loc.file).path());
  py::object line = py::none(), column = py::none();
  if (d.loc.valid()) {
    line = py::int_(d.loc.line);
    column = py::int_(d.loc.column);
  }
  return m.attr("Diagnostic")(SeverityName(d.severity), d.message, file, line, column, notes,
                              Render(d, sources));
}

py::list Diagnostics(const DiagnosticSink& diag, const SourceSet& sources, const py::module_& m) {
  py::list out;
  for (const Diagnostic& d : diag.diagnostics()) out.append(ToPython(d, sources, m));
  return out;
}

// Every warning as a csmp.CsmpWarning, as the command line prints them on stderr.
// Those in [skip_begin, skip_end) were given when the deck was loaded.
void Warn(const DiagnosticSink& diag, const SourceSet& sources, const py::module_& m,
          int stacklevel, size_t skip_begin = 0, size_t skip_end = 0) {
  for (size_t i = 0; i < diag.diagnostics().size(); ++i) {
    if (i >= skip_begin && i < skip_end) continue;
    const Diagnostic& d = diag.diagnostics()[i];
    if (d.severity != Severity::kWarning) continue;
    std::string text = Render(d, sources);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    if (PyErr_WarnEx(m.attr("CsmpWarning").ptr(), text.c_str(), stacklevel) != 0)
      throw py::error_already_set();  // the warning filter made it an error
  }
}

[[noreturn]] void Raise(const py::object& exception) {
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exception.ptr())), exception.ptr());
  throw py::error_already_set();
}

/// A NumPy array over `data`, which it keeps alive (no copy).
py::array_t<double> Array(std::vector<double>&& data, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<double>(std::move(data));
  py::capsule keep(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>(shape, owned->data(), keep);
}

// --- keyword arguments as the command line's option texts ----------------------------

std::string NumberText(const py::handle& v, const char* what) {
  if (py::isinstance<py::bool_>(v))
    throw py::type_error(std::string(what) + ": a number or a string, not bool");
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (PyFloat_Check(v.ptr()) || py::hasattr(v, "__float__")) {
    // repr: the shortest text that reads back as the same double, as a data card
    // reads it ("nan" and "inf" are refused there, as on the command line).
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(v))).cast<std::string>();
  }
  throw py::type_error(std::string(what) + ": a number or a string, not " +
                       py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>());
}

// {"DR": -0.3} -> ["DR=-0.3"]; a list of "NAME=VALUE" texts is taken as it is.
std::vector<std::string> NameValues(const py::object& given, const char* option) {
  std::vector<std::string> out;
  if (given.is_none()) return out;
  if (py::isinstance<py::str>(given)) return {given.cast<std::string>()};
  if (py::isinstance<py::dict>(given)) {
    for (auto [k, v] : given.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(std::string(option) + ": the names are strings");
      out.push_back(k.cast<std::string>() + "=" + NumberText(v, option));
    }
    return out;
  }
  for (const py::handle& item : given) {
    if (!py::isinstance<py::str>(item))
      throw py::type_error(std::string(option) +
                           ": a dict {NAME: VALUE} or a list of 'NAME=VALUE'");
    out.push_back(item.cast<std::string>());
  }
  return out;
}

// sweep/zip {"DR": [-0.2, -0.3]} or {"DR": "-0.4:-0.2:3"} -> ["DR=-0.2,-0.3"], ...
std::vector<std::string> Axes(const py::object& given, const char* option) {
  std::vector<std::string> out;
  if (given.is_none()) return out;
  if (!py::isinstance<py::dict>(given)) return NameValues(given, option);
  for (auto [k, v] : given.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k))
      throw py::type_error(std::string(option) + ": the names are strings");
    std::string text = k.cast<std::string>() + "=";
    if (py::isinstance<py::str>(v)) {
      text += v.cast<std::string>();
    } else {
      bool first = true;
      for (const py::handle& x : py::iter(v)) {
        if (!first) text += ',';
        text += NumberText(x, option);
        first = false;
      }
    }
    out.push_back(text);
  }
  return out;
}

// dist {"K": "uniform(0.1,0.3)"} -> ["K=uniform(0.1,0.3)"]
std::vector<std::string> Dists(const py::object& given) {
  std::vector<std::string> out;
  if (given.is_none()) return out;
  if (!py::isinstance<py::dict>(given)) return NameValues(given, "dist");
  for (auto [k, v] : given.cast<py::dict>())
    out.push_back(py::str(k).cast<std::string>() + "=" + py::str(v).cast<std::string>());
  return out;
}

std::string OptionalText(const py::object& v, const char* what) {
  return v.is_none() ? "" : NumberText(v, what);
}

// runs=[1, 3] or "1,3-5" -> "1,3-5"
std::string RunsText(const py::object& v) {
  if (v.is_none()) return "";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  std::string text;
  for (const py::handle& x : py::iter(v)) {
    if (!text.empty()) text += ',';
    text += NumberText(x, "runs");
  }
  return text;
}

// --- results ----------------------------------------------------------------------------

const char* ReasonName(out::RunEnd::Reason r) {
  return r == out::RunEnd::Reason::kFinTim   ? "FINTIM"
         : r == out::RunEnd::Reason::kFinish ? "FINISH"
                                             : "FAILED";
}

py::dict Pairs(const std::vector<std::pair<std::string, double>>& kv) {
  py::dict d;
  for (const auto& [k, v] : kv) d[py::str(k)] = v;
  return d;
}

py::object MakeRun(RunData& r, const py::module_& m) {
  const out::RunInfo& info = r.info;
  const auto rows = static_cast<py::ssize_t>(r.times.size());
  const auto cols = static_cast<py::ssize_t>(info.columns.size());
  py::dict timer;
  timer["DELT"] = info.timer.delt;
  timer["DELMIN"] = info.timer.delmin;
  timer["FINTIM"] = info.timer.fintim;
  timer["PRDEL"] = info.timer.prdel;
  timer["OUTDEL"] = info.timer.outdel;
  timer["DELMAX"] = info.timer.delmax;
  py::object stats = py::none();
  if (r.stats) {
    py::dict s;
    s["steps"] = r.stats->steps;
    s["rhs_evals"] = r.stats->rhs_evals;
    s["failed_steps"] = r.stats->failed_steps;
    s["restarts"] = r.stats->restarts;
    s["switching_events"] = r.stats->events;
    stats = s;
  }
  py::dict end;
  end["reason"] = r.ended ? ReasonName(r.end.reason) : "FAILED";
  end["time"] = r.end.time;
  end["detail"] = r.end.detail;
  end["variable"] = py::none();
  if (!r.end.variable.empty()) end["variable"] = r.end.variable;
  return m.attr("Run")(info.index, info.title, info.method, Pairs(info.varied), Pairs(info.data),
                       timer, info.names.time, info.columns, Array(std::move(r.times), {rows}),
                       Array(std::move(r.values), {rows, cols}), r.writes, end, info.continues,
                       stats);
}

// The texts the command line's writers make of the recorded job, on demand.
class Recording {
 public:
  explicit Recording(std::shared_ptr<driver::RunRecorder> r) : recorder_(std::move(r)) {}
  std::string Text(const std::string& format) const {
    if (!recorder_)
      throw py::value_error("summary_only=True kept no rows: no listing, CSV or JSON");
    py::gil_scoped_release release;
    return Replay(*recorder_, format);
  }

 private:
  std::shared_ptr<driver::RunRecorder> recorder_;
};

// --- the deck ---------------------------------------------------------------------------

class Deck {
 public:
  explicit Deck(std::shared_ptr<LoadedDeck> d) : d_(std::move(d)) {}
  const LoadedDeck& loaded() const { return *d_; }
  const sema::Model& model() const { return *d_->model; }

  std::vector<std::string> Names() const {
    std::vector<std::string> out;
    for (const sema::Symbol& s : model().symbols)
      if (!s.hidden) out.push_back(s.name);
    return out;
  }
  py::dict Params() const {
    py::dict d;
    for (auto [id, v] : model().runs.front().data) d[py::str(model().symbols[id].name)] = v;
    return d;
  }
  py::dict Timer() const {
    const sema::Timer& t = model().runs.front().timer;
    py::dict d;
    auto put = [&](sema::SystemVariable v, const std::optional<double>& x) {
      if (x) d[py::str(model().symbols[model().System(v)].name)] = *x;
    };
    put(sema::SystemVariable::kFintim, t.fintim);
    put(sema::SystemVariable::kDelt, t.delt);
    put(sema::SystemVariable::kPrdel, t.prdel);
    put(sema::SystemVariable::kOutdel, t.outdel);
    put(sema::SystemVariable::kDelmin, t.delmin);
    put(sema::SystemVariable::kDelmax, t.delmax);
    return d;
  }
  std::vector<std::string> States() const {
    std::vector<std::string> out;
    for (const sema::Integrator& in : model().integrators)
      if (!model().symbols[in.state].hidden) out.push_back(model().symbols[in.state].name);
    return out;
  }
  std::vector<std::string> Print() const {
    std::vector<std::string> out;
    for (sema::SymbolId id : model().runs.front().print) out.push_back(model().symbols[id].name);
    return out;
  }

 private:
  std::shared_ptr<LoadedDeck> d_;
};

py::object Load(const py::module_& m, std::string text, std::string name, bool allow_unset,
                bool free_form, int stacklevel) {
  std::shared_ptr<LoadedDeck> d;
  {
    py::gil_scoped_release release;
    d = LoadDeck(std::move(name), std::move(text), allow_unset, free_form);
  }
  if (d->rc != cli::kExitOk) {
    Raise(m.attr("DeckError")(cli::RenderDiagnostics(d->diag, d->sources),
                              Diagnostics(d->diag, d->sources, m)));
  }
  Warn(d->diag, d->sources, m, stacklevel);
  return py::cast(Deck(d));
}

struct RunKeywords {
  py::object set, method, relerr, abserr, compat, jobs, sweep, zip, samples, seed, dist, design,
      runs, shard, jacobian;
  bool stats = false, summary_only = false, check = true, native = false;
};

cli::RunArgs ToArgs(const RunKeywords& k) {
  cli::RunArgs a;
  a.format = "csv";
  a.sets = NameValues(k.set, "set");
  if (!k.method.is_none()) a.method = py::str(k.method).cast<std::string>();
  a.relerr = OptionalText(k.relerr, "relerr");
  a.abserr = OptionalText(k.abserr, "abserr");
  a.compat = OptionalText(k.compat, "compat");
  a.jacobian = OptionalText(k.jacobian, "jacobian");
  a.stats = k.stats;
  a.native = k.native;
  a.sweep.sweeps = Axes(k.sweep, "sweep");
  a.sweep.zips = Axes(k.zip, "zip");
  a.sweep.dists = Dists(k.dist);
  a.sweep.samples = OptionalText(k.samples, "samples");
  a.sweep.seed = OptionalText(k.seed, "seed");
  if (!k.design.is_none()) a.sweep.design = py::str(k.design).cast<std::string>();
  a.sweep.runs = RunsText(k.runs);
  if (!k.shard.is_none()) a.sweep.shard = py::str(k.shard).cast<std::string>();
  a.sweep.jobs = OptionalText(k.jobs, "jobs");
  // The summary is always made (Result.summary); --summary-only then keeps no rows.
  a.sweep.summary_only = k.summary_only;
  if (k.summary_only) a.sweep.summary = "summary.csv";
  // A blank value is not "not given" on the command line either.
  return a;
}

py::object RunDeckPython(const Deck& deck, const RunKeywords& k) {
  py::module_ m = py::module_::import("csmp");
  cli::RunArgs args = ToArgs(k);
  auto out = std::make_shared<JobOutput>();
  std::optional<py::error_already_set> interrupt;
  auto poll = [&]() {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() == 0) return false;
    interrupt.emplace();  // fetches the exception (KeyboardInterrupt) the handler raised
    return true;
  };
  {
    py::gil_scoped_release release;
    RunDeck(deck.loaded(), args, !k.summary_only, poll, *out);
  }
  if (interrupt) throw *interrupt;
  const std::string text = cli::RenderDiagnostics(out->diag, out->sources);
  if (out->rc == cli::kExitUsage)
    Raise(m.attr("UsageError")(text, Diagnostics(out->diag, out->sources, m)));
  if (out->rc == cli::kExitDeckError)
    Raise(m.attr("DeckError")(text, Diagnostics(out->diag, out->sources, m)));
  Warn(out->diag, out->sources, m, 1, out->load_begin, out->load_end);
  if (!out->native_note.empty()) {
    std::string note = out->native_note;
    const std::string prefix = "csmp: note: --native: ";
    if (note.rfind(prefix, 0) == 0) note = "native=True: " + note.substr(prefix.size());
    while (!note.empty() && note.back() == '\n') note.pop_back();
    py::module_::import("warnings").attr("warn")(note, py::handle(PyExc_RuntimeWarning), 2);
  }
  py::list runs;
  for (RunData& r : out->runs) runs.append(MakeRun(r, m));
  py::object result = m.attr("Result")(runs, Recording(out->recorder), out->summary_csv,
                                       Diagnostics(out->diag, out->sources, m));
  if (out->rc == cli::kExitSolverFailed && k.check) Raise(m.attr("RunError")(text, result));
  return result;
}

}  // namespace

}  // namespace csmp::python

PYBIND11_MODULE(csmp, m) {
  using namespace csmp::python;
  m.doc() = "Run IBM CSMP simulation decks from Python: results as NumPy arrays (docs/python.md).";
  m.attr("__version__") = CSMP_VERSION;
  py::class_<Recording>(m, "_Recording").def("text", &Recording::Text);
  py::class_<Deck>(m, "Deck", R"doc(A CSMP deck, read, parsed and checked (csmp.load, csmp.loads).

A Deck does not change: every run() reads its text again, so runs with different
settings do not affect each other, and one Deck may be run from several threads.)doc")
      .def_property_readonly(
          "name", [](const Deck& d) { return d.loaded().name; }, "The deck's name in messages.")
      .def_property_readonly(
          "text", [](const Deck& d) { return d.loaded().text; }, "The deck's text.")
      .def_property_readonly("names", &Deck::Names,
                             "Every variable of the model (data, states, computed, TIME ...), "
                             "in the order the deck first names them.")
      .def_property_readonly("params", &Deck::Params,
                             "The data values (PARAM, CONST, INCON) of the first run: "
                             "{name: value}.")
      .def_property_readonly("timer", &Deck::Timer,
                             "The TIMER values the deck gives for the first run "
                             "({'FINTIM': ..., 'PRDEL': ...}, as the deck names them).")
      .def_property_readonly("states", &Deck::States, "The integrators' outputs (INTGRL).")
      .def_property_readonly("print", &Deck::Print,
                             "The first run's PRINT variables (the columns of its rows).")
      .def_property_readonly(
          "translator_listing",
          [](const Deck& d) {
            return csmp::cli::TranslatorListing(d.loaded().sources.Get(0), d.model());
          },
          "The translator listing `csmp run --listing` prints before the table: the deck "
          "echoed, the OUTPUT VARIABLE SEQUENCE (the sorted order) and counts.")
      .def_property_readonly(
          "runs_count", [](const Deck& d) { return d.model().runs.size(); },
          "How many runs the deck makes (END cards, multi-valued PARAM).")
      .def_property_readonly(
          "diagnostics",
          [](const Deck& d) {
            return Diagnostics(d.loaded().diag, d.loaded().sources, py::module_::import("csmp"));
          },
          "The warnings found when the deck was loaded (csmp.Diagnostic).")
      .def(
          "run",
          [](const Deck& d, py::object set, py::object method, py::object relerr, py::object abserr,
             py::object compat, py::object jobs, py::object sweep, py::object zip,
             py::object samples, py::object seed, py::object dist, py::object design,
             py::object runs, py::object shard, py::object jacobian, bool stats, bool summary_only,
             bool check, bool native) {
            RunKeywords k{set,     method, relerr, abserr, compat, jobs,  sweep,   zip,
                          samples, seed,   dist,   design, runs,   shard, jacobian};
            k.stats = stats;
            k.summary_only = summary_only;
            k.check = check;
            k.native = native;
            return RunDeckPython(d, k);
          },
          py::kw_only(), py::arg("set") = py::none(), py::arg("method") = py::none(),
          py::arg("relerr") = py::none(), py::arg("abserr") = py::none(),
          py::arg("compat") = py::none(), py::arg("jobs") = py::none(),
          py::arg("sweep") = py::none(), py::arg("zip") = py::none(),
          py::arg("samples") = py::none(), py::arg("seed") = py::none(),
          py::arg("dist") = py::none(), py::arg("design") = py::none(),
          py::arg("runs") = py::none(), py::arg("shard") = py::none(),
          py::arg("jacobian") = py::none(), py::arg("stats") = false,
          py::arg("summary_only") = false, py::arg("check") = true, py::arg("native") = false,
          kRunDoc)
      .def("__repr__", [](const Deck& d) {
        return "<csmp.Deck '" + d.loaded().name + "': " + std::to_string(d.model().runs.size()) +
               " run" + (d.model().runs.size() == 1 ? "" : "s") + ">";
      });
  m.def(
      "_load_text",
      [](std::string text, std::string name, bool allow_unset, bool free_form, int stacklevel) {
        return Load(py::module_::import("csmp"), std::move(text), std::move(name), allow_unset,
                    free_form, stacklevel);
      },
      py::arg("text"), py::arg("name"), py::arg("allow_unset"), py::arg("free_form"),
      py::arg("stacklevel"));
  // Compiled under a file name of its own, so that tracebacks name it.
  py::module_ builtins = py::module_::import("builtins");
  py::object code = builtins.attr("compile")(kPythonSide, "<csmp: python_side.hpp>", "exec");
  builtins.attr("exec")(code, m.attr("__dict__"));
}
