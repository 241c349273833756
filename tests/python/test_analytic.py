"""Runs checked against closed-form solutions, independently of the command line."""
import math

import numpy as np
import pytest

import csmp

DECAY = """TITLE EXPONENTIAL DECAY
PARAM K=0.5
INCON Y0=2.0
Y = INTGRL(Y0, -K*Y)
TIMER FINTIM=4.0, PRDEL=0.25
PRINT Y
END
STOP
"""


@pytest.mark.parametrize("method", ["RKS", "MILNE", "STIFF"])
def test_decay_is_exponential(method):
    deck = csmp.loads(DECAY, name="decay.csmp")
    run = deck.run(method=method, relerr=1e-10, abserr=1e-12).runs[0]
    assert np.array_equal(run.time, np.arange(17) * 0.25)
    np.testing.assert_allclose(run["Y"], 2.0 * np.exp(-0.5 * run.time), rtol=1e-7, atol=1e-10)


@pytest.mark.parametrize("jacobian", ["auto", "dense", "sparse", "dq"])
def test_stiff_decay_with_every_jacobian(jacobian):
    deck = csmp.loads(DECAY, name="decay.csmp")
    run = deck.run(method="STIFF", jacobian=jacobian, relerr=1e-10, abserr=1e-12, stats=True).runs[0]
    np.testing.assert_allclose(run["Y"], 2.0 * np.exp(-0.5 * run.time), rtol=1e-7, atol=1e-10)


def test_set_changes_the_rate_and_the_timer():
    deck = csmp.loads(DECAY, name="decay.csmp")
    run = deck.run(set={"K": 2, "FINTIM": 1.0, "Y0": "3.0"}, relerr=1e-10, abserr=1e-12).runs[0]
    assert run.varied == {"K": 2.0, "Y0": 3.0}
    assert run.time[-1] == 1.0
    np.testing.assert_allclose(run["Y"], 3.0 * np.exp(-2.0 * run.time), rtol=1e-7)
    # The deck itself is unchanged by a run's --set.
    assert deck.params == {"K": 0.5, "Y0": 2.0}


def test_fixed_step_euler_is_a_geometric_sequence():
    # RECT with DELT=0.1: Y(n+1) = Y(n) * (1 - K*DELT) exactly as a hand calculation says.
    deck = csmp.loads(DECAY.replace("TIMER FINTIM=4.0, PRDEL=0.25", "TIMER FINTIM=1.0, PRDEL=0.1, DELT=0.1"))
    run = deck.run(method="RECT").runs[0]
    expected = [2.0]
    for _ in range(10):
        expected.append(expected[-1] * (1 - 0.5 * 0.1))
    np.testing.assert_allclose(run["Y"], expected, rtol=1e-13)


def test_sweep_values_and_dataframe():
    pd = pytest.importorskip("pandas")
    deck = csmp.loads(DECAY, name="decay.csmp")
    result = deck.run(sweep={"K": [0.5, 1.0], "Y0": [1.0, 2.0]}, relerr=1e-10, abserr=1e-12)
    assert [(r.varied["K"], r.varied["Y0"]) for r in result] == [
        (0.5, 1.0), (0.5, 2.0), (1.0, 1.0), (1.0, 2.0)]
    df = result.to_pandas()
    assert list(df.columns) == ["run", "K", "Y0", "TIME", "Y"]
    assert len(df) == 4 * 17
    np.testing.assert_allclose(df.Y, df.Y0 * np.exp(-df.K * df.TIME), rtol=1e-7)
    s = result.summary()
    assert list(s.run) == [1, 2, 3, 4]
    np.testing.assert_allclose(s.Y_end, s.Y0 * np.exp(-s.K * 4.0), rtol=1e-7)
    assert isinstance(df, pd.DataFrame)


def test_deck_properties():
    deck = csmp.loads(DECAY, name="decay.csmp")
    assert deck.runs_count == 1
    assert deck.timer == {"FINTIM": 4.0, "PRDEL": 0.25}
    assert deck.states == ["Y"]
    assert deck.print == ["Y"]
    assert {"K", "Y0", "Y", "TIME"} <= set(deck.names)
    assert "decay.csmp" in repr(deck)
    run = deck.run().runs[0]
    assert run.end["reason"] == "FINTIM" and run.end["time"] == 4.0
    assert run.method == "RKS" and run.title == "EXPONENTIAL DECAY"
    assert run.keys() == ["TIME", "Y"]
    assert run["y"] is not None and "Y" in run
    with pytest.raises(KeyError, match="did you mean 'Y'"):
        run["YY"]
    assert math.isclose(run.params["K"], 0.5)


def test_zip_runs_and_stats():
    deck = csmp.loads(DECAY, name="decay.csmp")
    result = deck.run(zip={"K": [0.5, 1.0, 2.0], "Y0": [1.0, 2.0, 3.0]}, runs=[1, 3], stats=True,
                      relerr=1e-10, abserr=1e-12)
    assert [r.number for r in result] == [1, 3]
    assert [r.varied for r in result] == [{"K": 0.5, "Y0": 1.0}, {"K": 2.0, "Y0": 3.0}]
    for r in result:
        np.testing.assert_allclose(r["Y"], r.varied["Y0"] * np.exp(-r.varied["K"] * r.time),
                                   rtol=1e-7)
        assert r.stats["steps"] > 0 and r.stats["rhs_evals"] >= 4 * r.stats["steps"]
    assert deck.run().runs[0].stats is None
