"""Strategies written in Python: registration, the view, and a port of random-walk that must
reproduce the C++ strategy's trajectory exactly."""

import numpy as np
import pytest

import random_walk_port
import scout
from conftest import CONFIGS, cli_error, cli_json, config_with

PORT = random_walk_port.register()


@pytest.mark.parametrize("config", ["example.xml", "cluttered.xml", "referenced.xml"])
@pytest.mark.parametrize("seed", [1, 2, 77])
def test_port_gives_the_cpp_trajectory(config, seed):
    loaded = scout.load_config(str(CONFIGS / config))
    cpp = scout.Simulation(loaded, seed=seed, strategy="random-walk")
    # Its own name would derive another test seed: run the port on the C++ run's seed.
    port = scout.Simulation(loaded, strategy=PORT, test_seed=cpp.seed)
    while not cpp.finished:
        cpp.step()
        port.step()
        assert np.array_equal(port.pose, cpp.pose), cpp.steps
        assert np.array_equal(port.belief, cpp.belief)
    assert port.finished
    assert port.metrics() == cpp.metrics()


def test_port_runs_in_batch_and_from_a_config(tmp_path, example):
    path = config_with(tmp_path, example, strategy=PORT, tests=2)
    db = tmp_path / "port.db"
    summary = scout.batch(str(path), str(db))
    assert summary["ran"] == 2 and summary["total"] == 2
    runs = scout.read_runs(str(db))
    assert list(runs["strategy"]) == [PORT, PORT]
    loaded = scout.load_config(str(path))
    for k in range(2):
        sim = scout.Simulation(loaded, test=k)
        sim.run()
        m = sim.metrics()
        assert runs["seed"][k] == m["seed"]
        assert runs["completeness"][k] == m["completeness"]
        assert runs["steps"][k] == m["steps"]
    again = scout.batch(str(path), str(db), jobs=2)  # resumes: nothing left to run
    assert again["ran"] == 0 and again["resumed"] == 2


def test_params_are_checked_like_cpp_ones(tmp_path, example):
    # Declared with random-walk's bounds: a value outside them gets the message the CLI gives
    # for the C++ random-walk, at the same file and line.
    scout.register_strategy("py-bounded", random_walk_port.RandomWalk,
                            params={"minTurn": {"default": 90.0, "min": 0.0, "max": 360.0},
                                    "maxTurn": (270.0, 0.0, 360.0)})
    text = example.read_text().replace(
        "<strategy>random-walk</strategy>",
        '<strategy>random-walk</strategy><param name="minTurn" value="400"/>')
    cpp = tmp_path / "cpp"
    cpp.mkdir()
    (cpp / "example.xml").write_text(text)
    path = tmp_path / "example.xml"
    path.write_text(text.replace("<strategy>random-walk</strategy>",
                                 "<strategy>py-bounded</strategy>"))
    expected = cli_error("validate", cpp / "example.xml").replace(str(cpp / "example.xml"),
                                                                   str(path))
    with pytest.raises(scout.InputError) as error:
        scout.load_config(str(path))
    assert str(error.value) == expected
    assert "parameter minTurn must be" in expected


def test_register_refuses_bad_declarations():
    with pytest.raises(ValueError, match="built in"):
        scout.register_strategy("random-walk", random_walk_port.RandomWalk)
    with pytest.raises(ValueError, match="min ≤ default ≤ max"):
        scout.register_strategy("py-bad", random_walk_port.RandomWalk, params={"a": (5, 0, 1)})
    with pytest.raises(TypeError):
        scout.register_strategy("py-bad", 42)
    with pytest.raises(TypeError):
        scout.register_strategy("py-bad", random_walk_port.RandomWalk, params={"a": "x"})


class Recorder:
    """Records what its view shows, and drives forward."""

    def __init__(self, params):
        self.seen = []
        self.views = []

    def decide(self, view):
        self.seen.append((view.step, view.bumped, view.max_move, view.max_turn,
                          tuple(view.belief), tuple(view.variance), view.completeness,
                          view.blocked(("forward", view.max_move))))
        self.views.append(view)
        return ("forward", view.max_move)


def test_view_shows_what_cpp_strategies_see(example):
    made = []
    scout.register_strategy("py-recorder", lambda p: made.append(Recorder(p)) or made[-1])
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, seed=4, strategy="py-recorder")
    beliefs = []
    for _ in range(30):
        beliefs.append(tuple(sim.belief))
        sim.step()
    seen = made[0].seen
    assert [s[0] for s in seen] == list(range(30))
    assert all(s[2] == pytest.approx(sim.max_move, rel=0, abs=0) for s in seen)
    assert all(s[3] == sim.max_turn for s in seen)
    # Each decision saw the belief as it stood after the previous step.
    assert [s[4] for s in seen] == beliefs
    # A view kept past its call refuses to be read instead of reading freed state.
    with pytest.raises(RuntimeError, match="valid only during"):
        made[0].views[0].belief


class Raising:
    def __init__(self, params):
        pass

    def decide(self, view):
        raise KeyError("deliberate")


class BadCommand:
    def __init__(self, params):
        pass

    def decide(self, view):
        return ("jump", 1.0)


def test_a_strategys_errors_reach_python(example):
    scout.register_strategy("py-raising", Raising)
    scout.register_strategy("py-bad-command", BadCommand)
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, strategy="py-raising")
    with pytest.raises(KeyError, match="deliberate"):
        sim.step()
    with pytest.raises(KeyError):
        sim.run()
    bad = scout.Simulation(config, strategy="py-bad-command")
    with pytest.raises(ValueError, match="py-bad-command: decide's result: unknown command kind"):
        bad.step()


def test_a_strategys_error_stops_a_batch(tmp_path, example):
    path = config_with(tmp_path, example, strategy="py-raising", tests=2)
    with pytest.raises(KeyError):
        scout.batch(str(path), str(tmp_path / "r.db"), jobs=2)


def test_a_check_refuses_combinations(tmp_path, example):
    scout.register_strategy(
        "py-checked", random_walk_port.RandomWalk,
        params={"minTurn": (90.0, 0.0, 360.0), "maxTurn": (270.0, 0.0, 360.0)},
        check=lambda p: "minTurn must not exceed maxTurn" if p["minTurn"] > p["maxTurn"] else None)
    text = example.read_text().replace(
        "<strategy>random-walk</strategy>",
        '<strategy>py-checked</strategy><param name="minTurn" value="300"/>'
        '<param name="maxTurn" value="100"/>')
    path = tmp_path / "example.xml"
    path.write_text(text)
    with pytest.raises(scout.InputError, match="strategy py-checked: minTurn must not exceed"):
        scout.load_config(str(path))
    # The C++ random-walk's check gives the same message for the same parameters.
    cpp = tmp_path / "cpp"
    cpp.mkdir()
    (cpp / "example.xml").write_text(text.replace("py-checked", "random-walk"))
    expected = cli_error("validate", cpp / "example.xml").replace(str(cpp / "example.xml"),
                                                                   str(path))
    with pytest.raises(scout.InputError) as error:
        scout.load_config(str(path))
    assert str(error.value) == expected.replace("random-walk", "py-checked")
