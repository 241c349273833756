"""Ctrl-C stops a long run promptly with KeyboardInterrupt; 1,000 load/run cycles leave
the module's memory flat. Both in a child interpreter of their own."""
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from conftest import ROOT

# Decay over 5*10^4 seconds in fixed steps of 10^-4 (5*10^8 steps: minutes), one row at
# the start and the next only after 10^4 s (10^8 steps): the interrupt must be taken
# between steps, not only at output points.
LONG = """PARAM K=1.0E-5
Y = INTGRL(1.0, -K*Y)
METHOD RKSFX
TIMER FINTIM=5.0E4, PRDEL=1.0E4, DELT=1.0E-4
PRINT Y
END
STOP
"""

CHILD = """
import signal, sys, time
import csmp
# A child started from a background job inherits SIGINT ignored, and Python then keeps
# it so: Ctrl-C's handler as in an interactive session, whoever started the tests.
signal.signal(signal.SIGINT, signal.default_int_handler)
deck = csmp.loads({long!r}, name="long.csmp")
print("ready", flush=True)
start = time.monotonic()
try:
    deck.run(jobs={jobs}, sweep={sweep})
    print("finished")
except KeyboardInterrupt:
    print("interrupted after %.2f s" % (time.monotonic() - start), flush=True)
    # The module is usable again at once.
    r = csmp.loads({long!r}.replace("5.0E4", "1.0").replace("1.0E4", "0.5")).run()
    print("again", len(r.runs[0].time), flush=True)
"""


def child_env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([p for p in sys.path if p])
    return env


@pytest.mark.parametrize("jobs, sweep", [(1, None), (2, {"K": [1e-5, 2e-5, 3e-5]})])
def test_ctrl_c_raises_keyboard_interrupt(jobs, sweep):
    code = CHILD.format(long=LONG, jobs=jobs, sweep=sweep)
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=child_env())
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.5)  # well inside the run
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    took = time.monotonic() - sent
    assert p.returncode == 0, err
    assert "interrupted after" in out, out + err
    assert "again 3" in out
    assert took < 5, f"{took:.1f} s from SIGINT to exit"


MEMORY = """
import csmp
statm = "/proc/self/statm"
def rss():
    with open(statm) as f:
        return int(f.read().split()[1]) * {page}
good = {good!r}
bad = good.replace("-K*Y", "-K*YY")
fails = {fails!r}
for i in range(1000):
    r = csmp.loads(good, name="decay.csmp").run(sweep={{"K": [0.5, 1.0]}}, jobs=2)
    assert len(r.runs[1]["Y"]) == 17
    r.listing, r.csv
    try:
        csmp.loads(bad)
    except csmp.DeckError as e:
        assert e.errors
    try:
        csmp.loads(fails).run()
    except csmp.RunError as e:
        assert e.result.runs[0].failed
    if i == 99:
        at100 = rss()
print(at100, rss())
"""


def test_memory_stays_flat_over_1000_cycles():
    from test_analytic import DECAY
    fails = (ROOT / "tests" / "golden" / "fails.csmp").read_text()
    code = MEMORY.format(page=os.sysconf("SC_PAGE_SIZE"), good=DECAY, fails=fails)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=child_env(), timeout=120)
    assert p.returncode == 0, p.stderr
    at100, at1000 = map(int, p.stdout.split())
    # 900 cycles more: a leak of even 1 kB a cycle would show as 900 kB.
    assert at1000 - at100 < 512 * 1024, f"RSS grew by {(at1000 - at100) / 1024:.0f} kB"
