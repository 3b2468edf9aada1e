"""ExplorationEnv: the Gymnasium reset/step API over a Simulation."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest

import scout
from conftest import CONFIGS


def episode(env, actions, seed=None):
    """Runs one episode from reset(seed) with actions(k): observations, rewards, info."""
    obs, info = env.reset(seed=seed)
    observations, rewards = [obs], []
    k = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(actions(k))
        observations.append(obs)
        rewards.append(reward)
        k += 1
        if terminated or truncated:
            return observations, rewards, info, terminated, truncated


def cycle(k):
    return [0, 0, 0, 2, 0, 0, 3, 1][k % 8]


def test_reset_with_a_seed_is_reproducible():
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), runtime=10)
    a = episode(env, cycle, seed=11)
    b = episode(env, cycle, seed=11)
    assert a[1] == b[1]
    assert all(np.array_equal(x["scan"], y["scan"]) and np.array_equal(x["belief"], y["belief"])
               for x, y in zip(a[0], b[0]))
    c = episode(env, cycle, seed=12)
    assert c[1] != a[1]


def test_later_resets_run_the_next_tests():
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), runtime=2)
    _, first = env.reset(seed=3)
    assert first["test"] == 0
    episode(env, cycle, seed=3)
    _, second = env.reset()
    assert second["test"] == 1
    # The same as a Simulation of that test driven by the same commands.
    sim = scout.Simulation(scout.load_config(str(CONFIGS / "example.xml")), seed=3, test=1,
                           runtime=2)
    assert second["seed"] == sim.seed


def test_summed_reward_is_the_final_coverage():
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), runtime=30)
    observations, rewards, info, terminated, truncated = episode(env, cycle, seed=5)
    final = env.simulation.coverage
    assert final > 0
    # The rewards are differences of the coverage, which starts at 0: their sum telescopes to
    # the final coverage up to the rounding of each difference (len(rewards) · 2⁻⁵² relative).
    assert math.fsum(rewards) == pytest.approx(final, rel=len(rewards) * 2.0**-52, abs=0)
    assert info["coverage"] == final
    assert terminated != truncated
    assert truncated == (not env.simulation.early_exit)


def test_the_agent_drives_the_simulation():
    config = scout.load_config(str(CONFIGS / "cluttered.xml"))
    env = scout.ExplorationEnv(config, runtime=5)
    env.reset(seed=8)
    sim = scout.Simulation(config, seed=8, runtime=5)
    for k in range(100):
        obs, *_ = env.step(cycle(k))
        sim.step(scout.ACTIONS[cycle(k)])
        assert np.array_equal(obs["belief"][:3], sim.belief)
        assert np.array_equal(obs["belief"][3:], sim.variance)
        expected = sim.scan.copy()
        expected[np.isnan(expected[:, 1]), 1] = -1.0
        assert np.array_equal(obs["scan"], expected)


def test_continuous_actions():
    config = scout.load_config(str(CONFIGS / "example.xml"))
    env = scout.ExplorationEnv(config, action="continuous", runtime=5)
    env.reset(seed=2)
    sim = scout.Simulation(config, seed=2, runtime=5)
    for action, command in [((1.0, 0.0), ("forward", sim.max_move)),
                            ((-0.5, 0.25), ("backward", 0.5 * sim.max_move)),
                            ((0.1, 0.5), ("left", 0.5 * sim.max_turn)),
                            ((0.0, -1.0), ("right", sim.max_turn)),
                            ((0.0, 0.0), ("none", 0.0))]:
        obs, *_ = env.step(np.array(action))
        sim.step(command)
        assert np.array_equal(obs["belief"][:3], sim.belief), action
    assert env.action_space.shape == (2,)


@pytest.mark.parametrize("action", [4, -1, 1.5, "forward", None, True, np.array([1, 2])])
def test_bad_discrete_actions_are_refused(action):
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), runtime=5)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action must be an integer from 0 to 3"):
        env.step(action)
    assert env.simulation.steps == 0


@pytest.mark.parametrize("action", [(2.0, 0.0), (0.0, float("nan")), (1.0,), "left", 3,
                                    (0.5, 0.5, 0.5)])
def test_bad_continuous_actions_are_refused(action):
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), action="continuous", runtime=5)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"action must be 2 finite numbers \(move, turn\)"):
        env.step(action)
    assert env.simulation.steps == 0


def test_spaces_describe_the_observations():
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), runtime=3)
    obs, _ = env.reset(seed=4)
    assert env.observation_space.contains(obs)
    assert env.action_space.n == 4
    for k in range(60):
        obs, *_ = env.step(cycle(k))
        assert env.observation_space.contains(obs)
        assert env.action_space.contains(cycle(k))
    assert not env.action_space.contains(4)


def test_bad_constructor_arguments():
    with pytest.raises(ValueError, match="action must be"):
        scout.ExplorationEnv(str(CONFIGS / "example.xml"), action="joystick")
    with pytest.raises(scout.InputError):
        scout.ExplorationEnv(str(CONFIGS / "example.xml"), set={"robot.noise": -2})
    with pytest.raises(scout.InputError):
        scout.ExplorationEnv(str(CONFIGS / "missing.xml"))


FAKE_GYMNASIUM = {
    "__init__.py": '''
from . import spaces

class Env:
    """The part of gymnasium.Env that ExplorationEnv relies on."""
    def reset(self, *, seed=None, options=None):
        self.reset_seeds = getattr(self, "reset_seeds", []) + [seed]
''',
    "spaces.py": '''
class Box:
    def __init__(self, low, high, shape, dtype):
        self.low, self.high, self.shape, self.dtype = low, high, shape, dtype

class Discrete:
    def __init__(self, n):
        self.n = n

class Dict:
    def __init__(self, spaces):
        self.spaces = spaces
''',
}


def test_with_gymnasium_it_is_a_gymnasium_env(tmp_path):
    # gymnasium is not in Debian: a stand-in package with its interface, in a fresh interpreter.
    package = tmp_path / "gymnasium"
    package.mkdir()
    for name, text in FAKE_GYMNASIUM.items():
        (package / name).write_text(text)
    script = f'''
import gymnasium, scout
env = scout.ExplorationEnv({str(CONFIGS / "example.xml")!r}, runtime=1)
assert isinstance(env, gymnasium.Env)
assert isinstance(env.action_space, gymnasium.spaces.Discrete) and env.action_space.n == 4
assert isinstance(env.observation_space, gymnasium.spaces.Dict)
assert env.observation_space.spaces["scan"].shape == (1, 3)
obs, info = env.reset(seed=5)
assert env.reset_seeds == [5] and info["test"] == 0
obs, reward, terminated, truncated, info = env.step(0)
cont = scout.ExplorationEnv({str(CONFIGS / "example.xml")!r}, action="continuous")
assert isinstance(cont.action_space, gymnasium.spaces.Box) and cont.action_space.shape == (2,)
print("ok")
'''
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "ok\n"


def test_the_occupancy_patch_is_the_map_around_the_belief():
    # The patch is the occupancy map's cells centred on the believed position's cell (docs/python.md),
    # checked against the whole map as sim.occupancy() gives it, padded with unknown cells.
    n = 21
    env = scout.ExplorationEnv(str(CONFIGS / "example.xml"), seed=5, runtime=20, occupancy_patch=n)
    assert env.observation_space["occupancy"].shape == (n, n)
    obs, _ = env.reset(seed=5)
    known = 0
    for k in range(600):
        obs, _, terminated, truncated, _ = env.step(cycle(k))
        if k % 50 != 49:
            continue
        assert env.observation_space.contains(obs)
        whole = env.simulation.occupancy()
        classes, cell, origin = whole["classes"], whole["cell"], whole["origin"]
        x, y = env.simulation.belief[:2]
        i = math.floor((x - origin[0]) / cell) - n // 2
        j = math.floor((y - origin[1]) / cell) - n // 2
        padded = np.zeros((classes.shape[0] + 2 * n, classes.shape[1] + 2 * n), np.uint8)
        padded[n:n + classes.shape[0], n:n + classes.shape[1]] = classes
        want = padded[j + n:j + 2 * n, i + n:i + 2 * n]
        assert np.array_equal(obs["occupancy"], want), k
        known = max(known, int(np.count_nonzero(want)))
        if terminated or truncated:
            break
    assert known > 20  # the robot saw some of its surroundings
    again = scout.ExplorationEnv(str(CONFIGS / "example.xml"), seed=5, runtime=20, occupancy_patch=n)
    first, _ = again.reset(seed=5)
    assert first["occupancy"].shape == (n, n) and not first["occupancy"].any()
    with pytest.raises(ValueError, match="occupancy_patch must be"):
        scout.ExplorationEnv(str(CONFIGS / "example.xml"), occupancy_patch=0)
