"""Simulation from Python against the scout binary: the same metrics, bit for bit."""

import math
import re
from pathlib import Path

import numpy as np
import pytest

import scout
from conftest import CONFIGS, STRATEGIES, cli, cli_json, config_with


@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("config", ["example.xml", "cluttered.xml"])
def test_metrics_equal_cli_json(tmp_path, strategy, config):
    # The CLI reads a copy of the config naming the strategy; the module is given the original
    # and the strategy by name: the same seeds and the same dict, key order included.
    path = config_with(tmp_path, CONFIGS / config, strategy=strategy, tests=3)
    loaded = scout.load_config(str(CONFIGS / config))
    for seed in (1, 12345):
        expected = cli_json(path, "--seed", seed)
        assert len(expected) == 3
        for test, line in enumerate(expected):
            sim = scout.Simulation(loaded, seed=seed, test=test, strategy=strategy)
            sim.run()
            got = sim.metrics()
            assert list(got) == list(line)
            assert got == line
            # JSON writes 120.0 as 120; booleans and null must still be booleans and None.
            for key, value in line.items():
                assert isinstance(got[key], bool) == isinstance(value, bool), key
                assert (got[key] is None) == (value is None), key


def test_step_by_step_equals_run(example):
    config = scout.load_config(str(example))
    stepped = scout.Simulation(config, seed=3)
    while not stepped.finished:
        stepped.step()
    whole = scout.Simulation(config, seed=3)
    whole.run()
    assert stepped.metrics() == whole.metrics()
    assert stepped.steps == stepped.metrics()["steps"]
    assert np.array_equal(stepped.pose, whole.pose)


def test_runtime_and_set_as_the_cli(tmp_path, example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=5, runtime=20, set={"robot.noise": 0.1})
    sim.run()
    (line,) = cli_json(example, "--seed", 5, "--runtime", 20, "--set", "robot.noise=0.1")
    assert sim.metrics() == line


def test_seed_is_the_tests_seed(example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=9, test=4)
    again = scout.Simulation(config, test_seed=sim.seed)
    sim.run()
    again.run()
    assert again.metrics() == sim.metrics()


def test_state_arrays(example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=2)
    assert sim.time == 0.0 and sim.steps == 0
    assert sim.scan.shape == (0, 3)
    start = sim.pose
    assert np.array_equal(sim.belief, start)  # the belief starts at the true pose
    assert np.array_equal(sim.variance, [0.0, 0.0])
    sim.step(("forward", 0.5))  # clamped to a step's worth
    assert sim.steps == 1 and sim.time == pytest.approx(1 / config.step_rate, abs=0, rel=1e-15)
    assert sim.scan.shape == (1, 3)
    bearing, distance, beacon = sim.scan[0]
    assert 0.0 <= bearing < 360.0 and (math.isnan(distance) or distance >= 0) and beacon in (0, 1)
    # A forward move: noise in its length only, so it moved along the heading and kept it.
    moved = sim.pose[:2] - start[:2]
    heading = math.radians(start[2])
    across = moved @ np.array([-math.sin(heading), math.cos(heading)])
    assert abs(across) < 1e-12 and np.linalg.norm(moved) > 0
    assert sim.pose[2] == start[2] or sim.collided
    assert sim.variance[0] > 0.0


def test_a_command_beyond_one_step_is_clamped(example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=2)
    big = scout.Simulation(config, seed=2)
    sim.step(("left", sim.max_turn))
    big.step(("left", 1000.0))
    assert np.array_equal(sim.pose, big.pose)
    whole = scout.Simulation(config, seed=2)
    whole.step("left")  # a kind alone: a whole step's worth
    assert np.array_equal(whole.pose, sim.pose)


def test_grid_matches_completeness(example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=1, runtime=30)
    sim.run()
    grid = sim.grid()
    p = grid["p"]
    assert p.ndim == 2 and p.size > 0
    # Completeness is the fraction of the extent's cells with p > 0 (docs/overview.md#grid).
    assert np.count_nonzero(p) / p.size == pytest.approx(sim.completeness, rel=1e-12)
    assert np.mean(p[p > 0]) == pytest.approx(sim.accuracy, rel=1e-9)
    assert grid["cell"] > 0 and grid["origin"].shape == (2,)


def test_series_per_second(example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=1, runtime=5)
    sim.run()
    series = sim.series()
    assert list(series["time"]) == [1.0, 2.0, 3.0, 4.0, 5.0] or sim.early_exit
    assert series["completeness"][-1] == sim.completeness


def read_pgm(path):
    """A binary PGM (P5, maxval 255, comments allowed) as a rows × columns uint8 array."""
    data = Path(path).read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b"P5" and fields[3] == b"255"
    columns, rows = int(fields[1]), int(fields[2])
    return np.frombuffer(data[pos + 1:pos + 1 + rows * columns], np.uint8).reshape(rows, columns)


def test_occupancy_equals_the_exported_map(tmp_path, example):
    # The occupancy map seen from Python is the one `scout run --map-out` exports as a ROS map
    # (docs/formats.md): the same classes in the exported window, unknown outside it.
    config = scout.load_config(str(example))
    plain = scout.Simulation(config, test=0, runtime=15)
    with pytest.raises(RuntimeError, match="builds no occupancy map"):
        plain.occupancy()
    sim = scout.Simulation(config, test=0, runtime=15, occupancy=True)
    sim.run()
    assert sim.metrics() == {**plain_metrics(config), "occupancy_f1": sim.metrics()["occupancy_f1"],
                             "free_f1": sim.metrics()["free_f1"]}
    code, _, err = cli("run", example, "--test", "0", "--runtime", "15", "--map-out",
                       tmp_path / "m")
    assert code == 0, err
    pgm = read_pgm(tmp_path / "m.pgm")
    yaml = (tmp_path / "m.yaml").read_text()
    resolution = float(re.search(r"resolution: (\S+)", yaml).group(1))
    x0, y0 = (float(v) for v in re.search(r"origin: \[(\S+), (\S+),", yaml).groups())
    occupancy = sim.occupancy()
    classes, cell, origin = occupancy["classes"], occupancy["cell"], occupancy["origin"]
    assert resolution == cell
    assert set(np.unique(classes)) <= {0, 1, 2}
    assert np.isnan(occupancy["log_odds"][classes == 0]).all()
    assert (occupancy["log_odds"][classes == 2] > 0).all()
    i0, j0 = round((x0 - origin[0]) / cell), round((y0 - origin[1]) / cell)
    rows, columns = pgm.shape
    window = classes[j0:j0 + rows, i0:i0 + columns]
    want = np.select([pgm[::-1] == 0, pgm[::-1] == 254], [2, 1], 0)
    assert np.array_equal(window, want)
    assert np.count_nonzero(classes) == np.count_nonzero(window) > 100


def plain_metrics(config):
    """The metrics of test 0 over 15 s without the occupancy map."""
    sim = scout.Simulation(config, test=0, runtime=15)
    sim.run()
    return sim.metrics()
