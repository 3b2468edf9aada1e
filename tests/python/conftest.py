"""Shared helpers of the Python module's tests: the scout binary, configs and the CLI's output."""

import json
import os
import re
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("SCOUT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("SCOUT_BINARY", str(SOURCE / "build" / "bin" / "scout"))
CONFIGS = SOURCE / "configs"

#: Every built-in strategy, by canonical name.
STRATEGIES = ["wall-following", "random-avoidance", "direct-quadrants", "implied-quadrants",
              "random-walk"]


def cli(*args):
    """Runs the scout binary: (exit code, stdout, stderr)."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=300)
    return done.returncode, done.stdout, done.stderr


def cli_error(*args):
    """The one-line message of a failing scout command, without its 'scout: error: ' prefix."""
    code, out, err = cli(*args)
    assert code == 2, (code, out, err)
    assert err.startswith("scout: error: ") and err.endswith("\n") and err.count("\n") == 1, err
    return err[len("scout: error: "):-1]


def cli_json(config, *args):
    """The objects `scout run CONFIG --json ARGS` prints, one per test."""
    code, out, err = cli("run", config, "--json", *args)
    assert code == 0, err
    return [json.loads(line) for line in out.splitlines()]


def config_with(tmp_path, source, strategy=None, tests=None, name=None):
    """A copy of `source` (beside a link to configs/environments) with another strategy or test
    count."""
    text = Path(source).read_text()
    if strategy is not None:
        text = re.sub(r"<strategy>[^<]*</strategy>", f"<strategy>{strategy}</strategy>", text)
    if tests is not None:
        text = re.sub(r"<tests>[^<]*</tests>", f"<tests>{tests}</tests>", text)
    # The same file name: an inline environment is named after its config's stem, and the name
    # enters the test seed.
    folder = tmp_path / f"{strategy or 'same'}-{tests or 'same'}"
    folder.mkdir(exist_ok=True)
    envs = folder / "environments"
    if not envs.exists():
        envs.symlink_to(CONFIGS / "environments")
    path = folder / (name or Path(source).name)
    path.write_text(text)
    return path


@pytest.fixture
def example():
    return CONFIGS / "example.xml"


@pytest.fixture
def cluttered():
    return CONFIGS / "cluttered.xml"
