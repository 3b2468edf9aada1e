"""Bad input from Python: exceptions carrying the CLI's one-line message; nothing crashes."""

import pytest

import scout
from conftest import CONFIGS, cli_error


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_bad_configs_raise_the_clis_message(tmp_path, example):
    good = example.read_text()
    cases = {
        "missing.xml": None,
        "not-xml.xml": "this is not XML",
        "unknown-strategy.xml": good.replace("<strategy>random-walk</strategy>",
                                             "<strategy>teleport</strategy>"),
        "bad-number.xml": good.replace("<tests>1</tests>", "<tests>many</tests>"),
        "bad-noise.xml": good.replace("<noise>", "<noise>-").replace("<noise>--", "<noise>-"),
    }
    for name, text in cases.items():
        path = tmp_path / name if text is None else write(tmp_path, name, text)
        expected = cli_error("validate", path)
        with pytest.raises(scout.InputError) as error:
            scout.load_config(str(path))
        assert str(error.value) == expected, name
        assert isinstance(error.value, ValueError)


def test_unknown_strategy_by_name(tmp_path, example):
    path = write(tmp_path, "example.xml", example.read_text().replace(
        "<strategy>random-walk</strategy>", "<strategy>teleport</strategy>"))
    # The config's message after its FILE:LINE: is the message for the name given in Python.
    expected = cli_error("validate", path).split(": ", 1)[1]
    config = scout.load_config(str(example))
    with pytest.raises(scout.InputError) as error:
        scout.Simulation(config, strategy="teleport")
    assert str(error.value) == expected


@pytest.mark.parametrize("flag, kwargs", [
    (["--set", "robot.noise=-1"], {"set": {"robot.noise": -1}}),
    (["--set", "robot.nosie=1"], {"set": {"robot.nosie": 1}}),
    (["--runtime", "0"], {"runtime": 0}),
    (["--runtime", "abc"], {"runtime": "abc"}),
])
def test_bad_settings_raise_the_clis_message(example, flag, kwargs):
    expected = cli_error("run", example, "--json", *flag)
    config = scout.load_config(str(example))
    with pytest.raises(scout.InputError) as error:
        scout.Simulation(config, **kwargs)
    assert str(error.value) == expected


def test_wrong_types_raise_type_errors(example):
    config = scout.load_config(str(example))
    with pytest.raises(TypeError):
        scout.load_config(42)
    with pytest.raises(TypeError):
        scout.Simulation("configs/example.xml")
    with pytest.raises(TypeError):
        scout.Simulation(config, seed="one")
    with pytest.raises(TypeError):
        scout.Simulation(config, seed=-1)
    with pytest.raises(TypeError):
        scout.Simulation(config, set=["robot.noise", 1])
    with pytest.raises(TypeError):
        scout.Simulation(config, runtime=[1])
    with pytest.raises(scout.InputError, match="test must be an integer from 0"):
        scout.Simulation(config, test=-1)


@pytest.mark.parametrize("command, error, message", [
    (("fly", 1.0), ValueError, "unknown command kind \"fly\""),
    (("forward", -1.0), ValueError, "finite number ≥ 0"),
    (("forward", float("nan")), ValueError, "finite number ≥ 0"),
    (("forward", float("inf")), ValueError, "finite number ≥ 0"),
    (("forward", "far"), TypeError, "must be a number"),
    (("forward", True), TypeError, "must be a number"),
    (("forward",), TypeError, "(kind, amount)"),
    (("forward", 1, 2), TypeError, "(kind, amount)"),
    (42, TypeError, "scout.Command, a kind name or (kind, amount)"),
    ("jump", ValueError, "unknown command kind"),
])
def test_bad_commands_are_refused(example, command, error, message):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config)
    with pytest.raises(error) as raised:
        sim.step(command)
    assert message in str(raised.value)
    assert sim.steps == 0  # refused before anything moved
    sim.step(("forward", 0.1))
    assert sim.steps == 1


def test_stepping_a_finished_test(example):
    config = scout.load_config(str(example))
    sim = scout.Simulation(config, runtime=0.05)
    sim.run()
    assert sim.finished
    with pytest.raises(RuntimeError, match="the test is over"):
        sim.step()


def test_batch_and_read_refuse_bad_input(tmp_path, example):
    with pytest.raises(scout.InputError, match="jobs must be 1 to 1024"):
        scout.batch(str(example), str(tmp_path / "a.db"), jobs=0)
    with pytest.raises(scout.InputError, match="shard must be"):
        scout.batch(str(example), str(tmp_path / "a.db"), shard="3/2")
    missing = tmp_path / "missing.db"
    expected = cli_error("report", missing, "--out", tmp_path / "report")
    with pytest.raises(scout.InputError) as error:
        scout.read_runs(str(missing))
    assert str(error.value) == expected
    not_db = write(tmp_path, "not.db", "plain text, not SQLite")
    with pytest.raises(scout.InputError):
        scout.read_runs(str(not_db))
