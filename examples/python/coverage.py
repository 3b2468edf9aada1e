#!/usr/bin/env python3
"""Run a small suite, read its results as NumPy arrays and plot them (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/coverage.py [OUT_DIR]

writes OUT_DIR/results.db (resumed when run again) and OUT_DIR/coverage.png: left, the final
completeness of each test per strategy; right, completeness over time of one test per strategy
in the cluttered world, from Simulation.series().
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import scout  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "configs" / "example.xml"
STRATEGIES = ["wall-following", "random-avoidance", "direct-quadrants", "implied-quadrants",
              "random-walk"]
TESTS = 10
RUNTIME = 60


def suite_file(out):
    """A suite of two bundled environments with every built-in strategy, the robot and grid of
    configs/example.xml (docs/evaluation.md#suites)."""
    environments = "".join(f'<environment file="{ROOT / "configs" / "environments" / e}"/>'
                           for e in ("open.xml", "cluttered.xml"))
    strategies = "".join(f"<strategy>{s}</strategy>" for s in STRATEGIES)
    path = out / "suite.xml"
    path.write_text(f"""<suite name="python-example">
  <base file="{CONFIG}"/>
  <tests>{TESTS}</tests>
  <runtime>{RUNTIME}</runtime>
  <environments>{environments}</environments>
  <strategies>{strategies}</strategies>
</suite>
""")
    return path


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "python-example")
    out.mkdir(parents=True, exist_ok=True)
    db = out / "results.db"
    summary = scout.batch(str(suite_file(out)), str(db), jobs=2)
    print(f"{db}: {summary['ran']} tests run, {summary['resumed']} already there")

    runs = scout.read_runs(str(db))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    names = sorted(set(runs["strategy"]))
    left.boxplot([runs["completeness"][runs["strategy"] == s] for s in names], labels=names)
    left.set_ylabel("final completeness")
    left.set_title(f"{TESTS} tests × {RUNTIME} s in each of 2 environments")
    left.tick_params(axis="x", labelrotation=20)

    config = scout.load_config(str(ROOT / "configs" / "cluttered.xml"))
    for s in names:
        sim = scout.Simulation(config, strategy=s, runtime=RUNTIME)
        sim.run()
        series = sim.series()
        right.plot(series["time"], series["completeness"], label=s)
    right.set_xlabel("simulated seconds")
    right.set_ylabel("completeness")
    right.set_title("test 0 of each strategy, cluttered world")
    right.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out / "coverage.png", dpi=100)
    for s in names:
        c = runs["completeness"][runs["strategy"] == s]
        print(f"{s:<18} completeness {np.mean(c):.3f} ± {np.std(c, ddof=1):.3f}")
    print(f"wrote {out / 'coverage.png'}")


if __name__ == "__main__":
    main()
