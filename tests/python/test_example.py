"""examples/python/coverage.py runs, writes its database and its figure, and resumes."""

import os
import subprocess
import sys

import scout
from conftest import SOURCE


def test_example_writes_a_plot(tmp_path):
    script = SOURCE / "examples" / "python" / "coverage.py"
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path / "mpl"))
    done = subprocess.run([sys.executable, str(script), str(tmp_path / "out")], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    png = (tmp_path / "out" / "coverage.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    runs = scout.read_runs(str(tmp_path / "out" / "results.db"))
    assert len(runs["test"]) == 2 * 5 * 10
    again = subprocess.run([sys.executable, str(script), str(tmp_path / "out")], env=env,
                           capture_output=True, text=True, timeout=600)
    assert "0 tests run, 100 already there" in again.stdout
