"""The module's arrays are the command line's numbers, bit for bit.

`csmp run --format csv` prints every number in its shortest round-trip form (fmt's
"{}", src/output/csv_writer.cpp), so float(text) is exactly the double the program
computed: the arrays are compared with those doubles byte for byte (-0.0 included),
not within a tolerance."""
import numpy as np
import pytest

import csmp
from conftest import ROOT, read_cli_csv, run_cli

pytestmark = pytest.mark.filterwarnings("ignore::csmp.CsmpWarning")  # the decks' COMMON card

THESIS = ["program1", "program2", "zigzag", "zigzag2", "stability"]


def as_bytes(fields):
    return np.array([float(f) for f in fields], dtype=np.float64).tobytes()


def assert_same(result, cli_csv):
    cli = read_cli_csv(cli_csv)
    assert [r.number for r in result.runs] == sorted(cli)
    for run in result.runs:
        header, rows = cli[run.number]
        nv = len(run.varied)
        assert header == ["run", *run.varied, run.time_name, *run.columns]
        assert len(rows) == len(run.time)
        assert run.values.shape == (len(rows), len(run.columns))
        assert run.values.dtype == np.float64 and run.time.dtype == np.float64
        for k, name in enumerate(run.varied):
            assert {float(r[1 + k]) for r in rows} == {run.varied[name]}
        assert run.time.tobytes() == as_bytes([r[1 + nv] for r in rows])
        for j, name in enumerate(run.columns):
            assert run[name].tobytes() == as_bytes([r[2 + nv + j] for r in rows]), name


@pytest.mark.parametrize("name", THESIS)
def test_thesis_deck_equals_cli_csv(name, tmp_cwd):
    path = ROOT / "models" / "thesis" / f"{name}.csmp"
    code, out, _ = run_cli(path, "--format", "csv", "--jobs", "1", cwd=tmp_cwd)
    assert code == 0
    result = csmp.load(path).run(jobs=1)
    assert_same(result, out)
    assert result.csv == out  # the same writer on the same numbers


def test_sweep_equals_cli_csv(tmp_cwd):
    path = ROOT / "models" / "thesis" / "program1.csmp"
    code, out, _ = run_cli(path, "--format", "csv", "--sweep", "ADOT0=0.04,0.05,0.06",
                           "--set", "FINTIM=400", "--jobs", "2", cwd=tmp_cwd)
    assert code == 0
    result = csmp.load(path).run(sweep={"ADOT0": [0.04, 0.05, 0.06]}, set={"FINTIM": 400},
                                 jobs=2)
    assert len(result.runs) == 9  # 3 speeds x the deck's 3 rudder angles
    assert [r.varied["ADOT0"] for r in result.runs[::3]] == [0.04, 0.05, 0.06]
    assert_same(result, out)


def test_samples_and_options_equal_cli(tmp_cwd):
    path = ROOT / "tests" / "golden" / "decay.csmp"
    args = ["--samples", "5", "--seed", "7", "--dist", "K=uniform(0.1,0.9)", "--design", "lhs",
            "--method", "MILNE", "--relerr", "1e-6", "--abserr", "1e-9"]
    code, out, _ = run_cli(path, "--format", "csv", *args, cwd=tmp_cwd)
    assert code == 0
    result = csmp.load(path).run(samples=5, seed=7, dist={"K": "uniform(0.1,0.9)"},
                                 design="lhs", method="MILNE", relerr=1e-6, abserr=1e-9)
    assert len(result.runs) == 5
    assert_same(result, out)


def test_listing_json_and_summary_equal_cli(tmp_cwd, tmp_path):
    path = ROOT / "tests" / "golden" / "decay.csmp"
    _, table, _ = run_cli(path, "--sweep", "K=0.5,1.5", cwd=tmp_cwd)
    _, json_text, _ = run_cli(path, "--format", "json", "--sweep", "K=0.5,1.5", cwd=tmp_cwd)
    summary = tmp_path / "summary.csv"
    run_cli(path, "--sweep", "K=0.5,1.5", "--summary", summary, "--summary-only", cwd=tmp_cwd)
    _, with_listing, _ = run_cli(path, "--listing", cwd=tmp_cwd)
    deck = csmp.load(path)
    result = deck.run(sweep={"K": [0.5, 1.5]})
    assert result.listing == table
    assert deck.translator_listing + deck.run().listing == with_listing
    assert result.json == json_text
    assert result.summary_csv == summary.read_text()
    only = csmp.load(path).run(sweep={"K": [0.5, 1.5]}, summary_only=True)
    assert only.summary_csv == summary.read_text()
    assert len(only.runs[0].time) == 0
    with pytest.raises(ValueError):
        only.listing


def test_jobs_do_not_change_the_numbers():
    deck = csmp.load(ROOT / "tests" / "golden" / "decay.csmp")
    one = deck.run(sweep={"K": "0.1:1:7"}, jobs=1)
    two = deck.run(sweep={"K": "0.1:1:7"}, jobs=2)
    assert one.csv == two.csv
    for a, b in zip(one.runs, two.runs):
        assert a.values.tobytes() == b.values.tobytes()


@pytest.mark.parametrize("name", ["program1", "zigzag"])
def test_native_code_gives_the_interpreters_arrays(name, tmp_cwd, monkeypatch):
    monkeypatch.setenv("CSMP_CACHE_DIR", str(tmp_cwd / "cache"))
    path = ROOT / "models" / "thesis" / f"{name}.csmp"
    code, out, _ = run_cli(path, "--format", "csv", "--jobs", "1", cwd=tmp_cwd)
    assert code == 0
    result = csmp.load(path).run(jobs=1, native=True)
    assert_same(result, out)
    assert list((tmp_cwd / "cache").glob("block-*.so"))  # it was compiled, not interpreted


def test_native_code_that_cannot_be_used_is_a_warning(tmp_cwd, monkeypatch):
    monkeypatch.setenv("CSMP_CACHE_DIR", str(tmp_cwd / "cache"))
    deck = csmp.load(ROOT / "tests" / "golden" / "implicit_loops.csmp")
    with pytest.warns(RuntimeWarning, match=r"^native=True: DYNAMIC is interpreted: it uses an "
                      r"implicit loop \(IMPL\) \(in 'X', line 6\)$"):
        result = deck.run(native=True)
    assert result.csv == deck.run().csv
