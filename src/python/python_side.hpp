// The part of the module written in Python, run in the module's namespace when it is
// imported (module.cpp): the exceptions, Diagnostic, Run, Result, load and loads.
#pragma once

namespace csmp::python {

inline constexpr const char* kRunDoc = R"doc(Runs the deck as `csmp run` does; returns a Result.

Every keyword is the command-line option of the same name, checked the same way and
with the same messages (a bad one raises UsageError before anything runs):

  set      {name: value}: --set NAME=VALUE for each (a data or TIMER value)
  method   --method: RKS RKSDP MILNE STIFF RKSFX RECT TRAPZ SIMP ADAMS
  relerr, abserr   --relerr / --abserr for every state
  compat   --compat 360 (IBM System/360 arithmetic)
  jacobian --jacobian auto|dense|sparse|dq: METHOD STIFF's Jacobian (default auto: exact)
  native   --native: DYNAMIC as machine code from the system's C compiler, cached
           (same results; a RuntimeWarning says why when it stays interpreted)
  jobs     --jobs N: runs executed at once (default: every processor it may use)
  sweep    {name: [v1, v2, ...]} or {name: "LO:HI:N[:log]"}: --sweep (every combination)
  zip      as sweep, the lists paired value by value: --zip
  samples, seed, dist, design   --samples N, --seed S, --dist {name: "uniform(A,B)"},
           --design random|lhs
  runs     [5, 7] or "5,7-9": --runs;  shard "I/N": --shard
  stats    keep the solver statistics of every run (Run.stats): --stats
  summary_only   keep only Result.summary, no rows: --summary-only
  check    raise RunError when a run fails numerically (default True)

Numbers may be given as Python numbers or as a data card's text ("2.5E-3").
The runs go on in the background; Ctrl-C stops them after their current step
and raises KeyboardInterrupt.)doc";

inline constexpr const char* kPythonSide = R"py(
import os as _os
import numpy as _np

class Diagnostic:
    """One message about a deck or a run: severity ('error', 'warning', 'note'),
    message, file, line and column (None without a place), notes (Diagnostics).
    str() is the command line's GCC-format text with the card and a caret."""
    __slots__ = ("severity", "message", "file", "line", "column", "notes", "text")

    def __init__(self, severity, message, file, line, column, notes, text):
        self.severity, self.message = severity, message
        self.file, self.line, self.column = file, line, column
        self.notes, self.text = notes, text

    def __str__(self):
        return self.text

    def __repr__(self):
        where = f"{self.file}:{self.line}:{self.column}: " if self.line else ""
        return f"<csmp.Diagnostic {where}{self.severity}: {self.message}>"


class Error(Exception):
    """Base class of csmp's errors. .diagnostics: the Diagnostics; str(): their text as
    the command line prints them (GCC format)."""

    def __init__(self, text, diagnostics):
        super().__init__(text.rstrip("\n"))
        self.diagnostics = diagnostics

    @property
    def errors(self):
        """The diagnostics of severity 'error'."""
        return [d for d in self.diagnostics if d.severity == "error"]


class DeckError(Error):
    """The deck has errors (what `csmp run` reports with exit status 65)."""


class UsageError(Error, ValueError):
    """A keyword argument of Deck.run is wrong (the command line's exit status 64)."""


class RunError(Error):
    """A run failed numerically (exit status 1). .run, .time, .variable, .detail: the first
    failed run's number, the TIME it failed at, the variable that went wrong (or None)
    and why; .failed: every failed Run; .result: the Result with every row computed,
    the failed runs' rows up to the failure included."""

    def __init__(self, text, result):
        super().__init__(text, result.diagnostics)
        self.result = result
        self.failed = [r for r in result.runs if r.failed]
        first = self.failed[0] if self.failed else None
        self.run = first.number if first else None
        self.time = first.end["time"] if first else None
        self.variable = first.end["variable"] if first else None
        self.detail = first.end["detail"] if first else None


class CsmpWarning(UserWarning):
    """A warning about the deck or a run, in the command line's words."""


class Run:
    """One run of a job. number: its number (in a sweep, in the whole sweep); varied:
    {name: value} of what makes it differ; time: the output times (1-D float64);
    values: the PRINT variables' rows (2-D float64, one column per name in .columns);
    run[name] is one column (or TIME). end: {'reason': 'FINTIM'|'FINISH'|'FAILED',
    'time', 'detail', 'variable'}. Also title, method, params (every data value), timer,
    writes (the model's WRITE records), continues, stats (with stats=True)."""

    def __init__(self, number, title, method, varied, params, timer, time_name, columns,
                 time, values, writes, end, continues, stats):
        self.number, self.title, self.method = number, title, method
        self.varied, self.params, self.timer = varied, params, timer
        self.time_name, self.columns = time_name, list(columns)
        self.time, self.values = time, values
        self.writes, self.end, self.continues, self.stats = writes, end, continues, stats
        self._index = {n: i for i, n in enumerate(self.columns)}

    @property
    def failed(self):
        """Whether the run stopped with a numerical failure."""
        return self.end["reason"] == "FAILED"

    def __getitem__(self, name):
        key = name.upper() if isinstance(name, str) else name
        if key == self.time_name or key == "TIME":
            return self.time
        try:
            return self.values[:, self._index[key]]
        except KeyError:
            import difflib
            near = difflib.get_close_matches(str(key), self.columns + [self.time_name], 1)
            hint = f"; did you mean '{near[0]}'?" if near else ""
            raise KeyError(f"'{name}' is not printed by run {self.number} "
                           f"(columns: {', '.join(self.columns)}){hint}") from None

    def __contains__(self, name):
        key = name.upper() if isinstance(name, str) else name
        return key in self._index or key in (self.time_name, "TIME")

    def keys(self):
        """TIME and the PRINT variables, in column order."""
        return [self.time_name] + self.columns

    def __repr__(self):
        varied = "".join(f", {k}={v!r}" for k, v in self.varied.items())
        return (f"<csmp.Run {self.number}{varied}: {len(self.time)} rows x "
                f"{len(self.columns)} columns, {self.end['reason']}>")


class Result:
    """What Deck.run gives: runs (Run objects, in run order), diagnostics, and the
    command line's outputs as text: listing (the CSMP-format PRINT table), csv, json,
    summary_csv (what --summary FILE.csv holds). to_pandas() and summary() are
    pandas DataFrames."""

    def __init__(self, runs, recording, summary_csv, diagnostics):
        self.runs, self._recording = runs, recording
        self.summary_csv, self.diagnostics = summary_csv, diagnostics
        self._texts = {}

    def _text(self, fmt):
        if fmt not in self._texts:
            self._texts[fmt] = self._recording.text(fmt)
        return self._texts[fmt]

    @property
    def listing(self):
        """The PRINT table as `csmp run` prints it (CSMP III layout, text)."""
        return self._text("table")

    @property
    def csv(self):
        """The table as `csmp run --format csv` writes it."""
        return self._text("csv")

    @property
    def json(self):
        """The job as `csmp run --format json` writes it."""
        return self._text("json")

    @property
    def failed(self):
        """The runs that failed numerically."""
        return [r for r in self.runs if r.failed]

    def __len__(self):
        return len(self.runs)

    def __iter__(self):
        return iter(self.runs)

    def __getitem__(self, i):
        return self.runs[i]

    def __repr__(self):
        return f"<csmp.Result: {len(self.runs)} run{'' if len(self.runs) == 1 else 's'}>"

    def to_pandas(self):
        """One DataFrame of every run's rows: columns run, the varied names, TIME and
        the PRINT variables, as in `csmp run --format csv` (a variable that a run does
        not print is NaN in its rows). Needs pandas."""
        import pandas as pd
        frames = []
        for run in self.runs:
            n = len(run.time)
            cols = {"run": _np.full(n, run.number, dtype=_np.int64)}
            for k, v in run.varied.items():
                cols[k] = _np.full(n, v, dtype=_np.float64)
            cols[run.time_name] = run.time
            for j, name in enumerate(run.columns):
                cols[name] = run.values[:, j]
            frames.append(pd.DataFrame(cols))
        if not frames:
            return pd.DataFrame({"run": _np.zeros(0, dtype=_np.int64)})
        return pd.concat(frames, ignore_index=True)

    def summary(self):
        """One row per run (the --summary table): the varied values, how the run ended,
        and per PRINT variable its end value, minimum and maximum with their TIMEs.
        A pandas DataFrame, the numbers read back exactly."""
        import io
        import pandas as pd
        blocks = [b for b in self.summary_csv.split("\n\n") if b.strip()]
        frames = [pd.read_csv(io.StringIO(b), float_precision="round_trip") for b in blocks]
        return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def loads(text, name="<string>", *, allow_unset=False, free_form=False):
    """A Deck from its text (str or bytes); name is the file name the messages give.
    allow_unset, free_form: the command line's --allow-unset and --free-form.
    Raises DeckError with every diagnostic when the deck has errors; its warnings are
    given as CsmpWarning."""
    return _loads(text, name, allow_unset, free_form, 2)


def _loads(text, name, allow_unset, free_form, stacklevel):
    # stacklevel: the caller's frame, for the warnings (as warnings.warn counts).
    if isinstance(text, str):
        text = text.encode("utf-8", "surrogateescape")
    return _load_text(bytes(text), str(name), bool(allow_unset), bool(free_form), stacklevel + 1)


def load(path, *, allow_unset=False, free_form=False):
    """A Deck from a file (a path or os.PathLike), named as given in messages. OSError
    (FileNotFoundError, IsADirectoryError, ...) when it cannot be read; DeckError when
    the deck has errors."""
    path = _os.fspath(path)
    with open(path, "rb") as f:
        text = f.read()
    return _loads(text, path, allow_unset, free_form, 2)


__all__ = ["load", "loads", "Deck", "Run", "Result", "Diagnostic", "Error", "DeckError",
           "UsageError", "RunError", "CsmpWarning"]
)py";

}  // namespace csmp::python
