"""Shared helpers of the Python module's tests: the repository, the csmp program (the
command line the module must agree with) and its CSV read back."""
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(os.environ.get("CSMP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2])).resolve()
CSMP = pathlib.Path(os.environ.get("CSMP_BINARY", ROOT / "build" / "csmp")).resolve()
# The module the tests import: PYTHONPATH=build/python (ctest sets it), else the build tree.
if not any(pathlib.Path(p, "csmp.cpython-311-x86_64-linux-gnu.so").exists() or
           list(pathlib.Path(p).glob("csmp*.so")) for p in sys.path if p and pathlib.Path(p).is_dir()):
    sys.path.insert(0, str(ROOT / "build" / "python"))


def run_cli(*args, cwd):
    """`csmp run ARGS` in the folder cwd (a PREPARE file goes there): (code, stdout, stderr)."""
    p = subprocess.run([str(CSMP), "run", *map(str, args)], cwd=cwd, capture_output=True,
                       text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def read_cli_csv(text):
    """The command line's CSV as {run: (header, [row fields])}, the fields as printed."""
    runs = {}
    for block in text.strip("\n").split("\n\n"):
        lines = block.split("\n")
        header = lines[0].split(",")
        for line in lines[1:]:
            fields = line.split(",")
            runs.setdefault(int(fields[0]), (header, []))[1].append(fields)
    return runs


@pytest.fixture
def tmp_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path
