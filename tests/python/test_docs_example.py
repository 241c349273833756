"""docs/python.md's worked example, executed: the code the page shows is
docs/python_example.py (the page includes it verbatim, checked here), and running it
must draw the figure and print the sweep's table."""
import os
import re
import subprocess
import sys

from conftest import ROOT


def test_page_shows_the_script_verbatim():
    page = (ROOT / "docs" / "python.md").read_text()
    script = (ROOT / "docs" / "python_example.py").read_text()
    blocks = re.findall(r"```python\n(.*?)```", page, re.S)
    assert script in blocks


def test_example_runs_and_draws_the_figure(tmp_path):
    png = tmp_path / "turning.png"
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path))
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    p = subprocess.run([sys.executable, str(ROOT / "docs" / "python_example.py"), str(png)],
                       cwd=ROOT, capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"figure: {png}" in p.stdout
    # The sweep's table: 3 speeds x 3 rudder angles.
    rows = [l for l in p.stdout.splitlines() if re.match(r"^\s*(0\.0[456])?\s+-0\.\d+\s", l)]
    assert len(rows) == 9, p.stdout
