"""batch and read_runs from Python against the scout binary's batch."""

import numpy as np
import pytest

import scout
from conftest import CONFIGS, cli


def test_batch_and_read_runs_equal_the_cli(tmp_path):
    suite = CONFIGS / "referenced.xml"
    ours = tmp_path / "ours.db"
    theirs = tmp_path / "theirs.db"
    summary = scout.batch(str(suite), str(ours), jobs=2, runtime=20)
    assert summary["total"] == 3 and summary["ran"] == 3 and summary["resumed"] == 0
    code, _, err = cli("batch", suite, "--db", theirs, "--jobs", 1, "--runtime", 20)
    assert code == 0, err
    a, b = scout.read_runs(str(ours)), scout.read_runs(str(theirs))
    assert list(a) == list(b)
    for column in a:
        if column != "wall_seconds":
            assert np.array_equal(a[column], b[column], equal_nan=a[column].dtype.kind == "f"), \
                column
    assert a["completeness"].dtype == np.float64
    assert a["steps"].dtype == np.uint64
    assert a["early_exit"].dtype == np.bool_
    assert a["test"].tolist() == [0, 1, 2]
    # exit_time is NULL (NaN) exactly where the test did not exit early.
    assert np.array_equal(np.isnan(a["exit_time"]), ~a["early_exit"])


def test_read_runs_equal_simulation_metrics(tmp_path):
    suite = CONFIGS / "referenced.xml"
    db = tmp_path / "r.db"
    scout.batch(str(suite), str(db), runtime=15)
    runs = scout.read_runs(str(db))
    config = scout.load_config(str(suite))
    for k in range(3):
        sim = scout.Simulation(config, test=k, runtime=15)
        sim.run()
        for key, value in sim.metrics().items():
            got = runs[key][k]
            if value is None:  # NULL: NaN, or "" in a text column
                assert got == "" if runs[key].dtype.kind == "U" else np.isnan(got), key
            else:
                assert got == value, key


def test_shards_make_the_whole(tmp_path):
    suite = CONFIGS / "referenced.xml"
    whole = tmp_path / "whole.db"
    scout.batch(str(suite), str(whole), runtime=10)
    part = tmp_path / "part.db"
    first = scout.batch(str(suite), str(part), shard="0/2", runtime=10)
    second = scout.batch(str(suite), str(part), shard="1/2", runtime=10)
    assert first["ran"] + second["ran"] == 3
    a, b = scout.read_runs(str(whole)), scout.read_runs(str(part))
    assert np.array_equal(a["seed"], b["seed"])
    assert np.array_equal(a["completeness"], b["completeness"])


def test_read_series_equals_each_tests_own_series(tmp_path):
    db = tmp_path / "r.db"
    scout.batch(str(CONFIGS / "referenced.xml"), str(db), runtime=3)
    s = scout.read_series(str(db))
    runs = scout.read_runs(str(db))
    config = scout.load_config(str(CONFIGS / "referenced.xml"))
    assert len(runs["test"]) > 0
    assert set(s["variant"]) == {""} and set(runs["variant"]) == {""}  # no sweep
    for k, test in enumerate(runs["test"]):
        mine = s["test"] == test
        sim = scout.Simulation(config, test=int(test), runtime=3)
        sim.run()
        own = sim.series()
        assert np.array_equal(s["time"][mine], own["time"])
        assert np.array_equal(s["coverage"][mine], own["coverage"])
        assert s["coverage"][mine][-1] == runs["coverage"][k]
