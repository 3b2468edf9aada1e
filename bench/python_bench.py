#!/usr/bin/env python3
"""The Python module's costs (docs/python.md#performance).

1. sim.run() against the CLI on the same tests: `scout run` times each test's stepping loop
   itself ("s wall"); here sim.run() is timed the same way, test by test.
2. The binding's overhead per step: (a Python loop of sim.step() − sim.run()) / steps.
3. A strategy written in Python against the same strategy in C++.
4. ExplorationEnv.step throughput with the scan + belief observation.

Every figure is the minimum over REPEATS of wall time (the machine is shared: the minimum is the
run least disturbed by other processes), summed over TESTS tests of configs/example.xml, 120 s
each with stuck detection off.

Usage: PYTHONPATH=build/python python3 bench/python_bench.py [build/bin/scout] [REPEATS]
"""

import re
import subprocess
import sys
import time
from pathlib import Path

import scout

ROOT = Path(__file__).resolve().parents[1]
BINARY = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build" / "bin" / "scout")
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 7
TESTS = 5
CONFIG = ROOT / "configs" / "example.xml"
SETTINGS = {"stuckTime": 1000}  # beyond the runtime: every test runs its whole 120 s
STRATEGIES = ["wall-following", "random-avoidance", "direct-quadrants", "implied-quadrants",
              "random-walk"]


def wall(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def cli_loops(strategy):
    """The CLI's own per-test loop times, each the minimum over REPEATS processes."""
    text = CONFIG.read_text().replace("<strategy>random-walk</strategy>",
                                      f"<strategy>{strategy}</strategy>")
    text = re.sub(r"<tests>[^<]*</tests>", f"<tests>{TESTS}</tests>", text)
    path = Path("/tmp") / f"scout-bench-{strategy}" / CONFIG.name
    path.parent.mkdir(exist_ok=True)
    path.write_text(text)
    best = [float("inf")] * TESTS
    for _ in range(REPEATS):
        out = subprocess.run([BINARY, "run", str(path), "--headless", "--set", "stuckTime=1000"],
                             capture_output=True, text=True, check=True).stdout
        times = [float(t) for t in re.findall(r"([0-9.]+) s wall", out)]
        best = [min(b, t) for b, t in zip(best, times)]
    return sum(best)


def python_loops(config, strategy, body):
    best = [float("inf")] * TESTS
    for _ in range(REPEATS):
        for test in range(TESTS):
            sim = scout.Simulation(config, test=test, strategy=strategy, set=SETTINGS)
            best[test] = min(best[test], wall(lambda: body(sim)))
    return sum(best)


def run(sim):
    sim.run()


def loop(sim):
    step = sim.step
    for _ in range(sim.total_steps):
        step()


def main():
    config = scout.load_config(str(CONFIG))
    steps = TESTS * scout.Simulation(config, set=SETTINGS).total_steps
    print(f"# {CONFIG.relative_to(ROOT)}, tests 0..{TESTS - 1} × 120 s, stuck detection off; "
          f"wall seconds, per-test minimum of {REPEATS}, summed")
    print(f"{'strategy':<20}{'CLI ms':>9}{'run() ms':>10}{'vs CLI':>8}{'step() loop ms':>16}"
          f"{'overhead/step µs':>18}")
    for strategy in STRATEGIES:
        cli = cli_loops(strategy)
        whole = python_loops(config, strategy, run)
        stepped = python_loops(config, strategy, loop)
        print(f"{strategy:<20}{cli * 1e3:>9.2f}{whole * 1e3:>10.2f}"
              f"{(whole / cli - 1) * 100:>7.1f}%{stepped * 1e3:>16.2f}"
              f"{(stepped - whole) / steps * 1e6:>18.2f}")

    # A strategy in Python: the random-walk port of tests/python/random_walk_port.py against the
    # C++ random-walk on the same test seeds (the same trajectory).
    sys.path.insert(0, str(ROOT / "tests" / "python"))
    import random_walk_port
    port = random_walk_port.register()
    cpp_best, port_best = [float("inf")] * TESTS, [float("inf")] * TESTS
    for _ in range(REPEATS):
        for test in range(TESTS):
            cpp = scout.Simulation(config, test=test, strategy="random-walk", set=SETTINGS)
            cpp_best[test] = min(cpp_best[test], wall(cpp.run))
            py = scout.Simulation(config, strategy=port, set=SETTINGS, test_seed=cpp.seed)
            port_best[test] = min(port_best[test], wall(py.run))
    print(f"random-walk in Python: {sum(port_best) * 1e3:.2f} ms against {sum(cpp_best) * 1e3:.2f}"
          f" ms in C++: {(sum(port_best) - sum(cpp_best)) / steps * 1e6:.2f} µs more per decision")

    for mode, action in [("discrete", 0), ("continuous", (1.0, 0.2))]:
        env = scout.ExplorationEnv(config, action=mode, set=SETTINGS)

        def episode():
            env.reset(seed=1)
            step = env.step
            for _ in range(env.simulation.total_steps):
                step(action)

        seconds = min(wall(episode) for _ in range(REPEATS))
        n = env.simulation.total_steps
        print(f"ExplorationEnv.step ({mode}): {n / seconds:,.0f} steps/s "
              f"({seconds / n * 1e6:.2f} µs/step, reset included, {n} steps per episode)")


if __name__ == "__main__":
    main()
