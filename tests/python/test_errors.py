"""Every exception of the module, with its diagnostics, as the command line gives them."""
import numpy as np
import pytest

import csmp
from conftest import ROOT, run_cli

BAD = """TITLE TWO FAULTS
PARAM K=0.5
Y = INTGRL(1.0, -K*YY)
Z = 2.0*
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
"""


def test_deck_error_carries_every_diagnostic(tmp_path):
    path = tmp_path / "bad.csmp"
    path.write_text(BAD)
    code, _, stderr = run_cli(path, cwd=tmp_path)
    assert code == 65
    with pytest.raises(csmp.DeckError) as info:
        csmp.load(path)
    e = info.value
    assert str(e) + "\n" == stderr  # the GCC format text of `csmp run`, every message
    errors = e.errors
    assert len(errors) >= 2
    for d in errors:
        assert d.file == str(path) and d.severity == "error"
        assert d.line in (3, 4) and d.column >= 1
        assert str(d).startswith(f"{path}:{d.line}:{d.column}: error: {d.message}")
    lines = {d.line for d in errors}
    assert lines == {3, 4}
    undefined = [d for d in errors if d.line == 3][0]
    assert "YY" in undefined.message
    assert any("did you mean" in n.message for n in undefined.notes)
    assert isinstance(e, csmp.Error)


def test_deck_error_from_text_names_the_deck():
    with pytest.raises(csmp.DeckError) as info:
        csmp.loads(BAD, name="mine.csmp")
    assert str(info.value).startswith("mine.csmp:3:")
    with pytest.raises(csmp.DeckError, match="the deck has no statements"):
        csmp.loads("", name="empty.csmp")


def test_unreadable_deck_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        csmp.load(tmp_path / "none.csmp")
    with pytest.raises(IsADirectoryError):
        csmp.load(tmp_path)


@pytest.mark.parametrize("kwargs, option", [
    ({"method": "MILEN"}, ["--method", "MILEN"]),
    ({"relerr": -1}, ["--relerr", "-1"]),
    ({"relerr": 0, "abserr": 0}, ["--relerr", "0", "--abserr", "0"]),
    ({"set": {"KK": 1}}, ["--set", "KK=1"]),
    ({"set": {"K": float("nan")}}, ["--set", "K=nan"]),
    ({"set": {"FINTIM": -1}}, ["--set", "FINTIM=-1"]),
    ({"jobs": 0}, ["--jobs", "0"]),
    ({"sweep": {"K": "1:2:0"}}, ["--sweep", "K=1:2:0"]),
    ({"sweep": {"K": [1, 2]}, "set": {"K": 3}}, ["--sweep", "K=1,2", "--set", "K=3"]),
    ({"samples": 3}, ["--samples", "3"]),
    ({"seed": 1}, ["--seed", "1"]),
    ({"compat": "370"}, ["--compat", "370"]),
    ({"jacobian": "sparce"}, ["--jacobian", "sparce"]),
    ({"runs": "0"}, ["--runs", "0"]),
])
def test_bad_keywords_raise_usage_error_like_the_cli(kwargs, option, tmp_path):
    path = ROOT / "tests" / "golden" / "decay.csmp"
    code, _, stderr = run_cli(path, *option, cwd=tmp_path)
    assert code == 64
    with pytest.raises(csmp.UsageError) as info:
        csmp.load(path).run(**kwargs)
    assert str(info.value) + "\n" == stderr
    assert info.value.errors and isinstance(info.value, ValueError)


def test_did_you_mean_note():
    deck = csmp.load(ROOT / "tests" / "golden" / "decay.csmp")
    with pytest.raises(csmp.UsageError) as info:
        deck.run(method="MILEN")
    (d,) = info.value.errors
    assert d.line is None and d.file is None
    assert [n.message for n in d.notes] == ["did you mean 'MILNE'?"]


def test_wrong_types_are_type_errors():
    deck = csmp.load(ROOT / "tests" / "golden" / "decay.csmp")
    with pytest.raises(TypeError):
        deck.run(set={"K": True})
    with pytest.raises(TypeError):
        deck.run(set={"K": [1, 2]})
    with pytest.raises(TypeError):
        deck.run(relerr=object())


def test_run_error_keeps_the_rows_before_the_failure(tmp_path):
    path = ROOT / "tests" / "golden" / "fails.csmp"
    code, out, stderr = run_cli(path, "--format", "csv", cwd=tmp_path)
    assert code == 1
    with pytest.raises(csmp.RunError) as info:
        csmp.load(path).run()
    e = info.value
    assert str(e) + "\n" == stderr
    # R = SQRT(1 - TIME) is NaN past TIME 1: the step over TIME 1 fails (at 1.0177),
    # so the rows are those before it, up to 0.75.
    assert e.run == 1 and e.variable == "R" and 1.0 < e.time < 1.25
    assert e.detail == "'R' is NaN"
    run = e.result.runs[0]
    assert run.failed and e.failed == [run]
    assert np.array_equal(run.time, [0.0, 0.25, 0.5, 0.75])
    assert out.count("\n1,") == 4
    np.testing.assert_allclose(run["R"], np.sqrt(1.0 - run.time), rtol=1e-12)
    (err,) = e.errors
    assert err.line is not None and "simulation failed" in err.message
    # check=False: the same result, returned.
    result = csmp.load(path).run(check=False)
    assert result.failed and result.runs[0].time.tobytes() == run.time.tobytes()


def test_warnings_are_python_warnings():
    text = "PARAM K=0.5\nY = INTGRL(1.0, -K*Y + Q)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n"
    with pytest.warns(csmp.CsmpWarning, match="Q"):
        deck = csmp.loads(text, name="unset.csmp", allow_unset=True)
    assert [d.severity for d in deck.diagnostics] == ["warning"]
    with pytest.warns(csmp.CsmpWarning, match="reads as 0"):
        deck.run(set={"K": "1E-400"})
