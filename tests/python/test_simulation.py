"""Simulation from Python against the scout binary: the same metrics, bit for bit."""

import math

import numpy as np
import pytest

import scout
from conftest import CONFIGS, STRATEGIES, cli_json, config_with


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
