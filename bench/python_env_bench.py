# ExplorationEnv.step throughput with a lidar config and 180 scan rows, without and with a
# 33 x 33 occupancy patch. Run: PYTHONPATH=build/python python3 bench/python_env_bench.py CONFIG
import time, sys
import scout
cfg = sys.argv[1]
for patch in (None, 33):
    env = scout.ExplorationEnv(cfg, seed=1, runtime=60, scan_beams=180, occupancy_patch=patch)
    best = None
    for rep in range(3):
        env.reset(seed=1)
        n = 0; t0 = time.perf_counter()
        while True:
            _, _, term, trunc, _ = env.step(n % 4 if n % 8 else 0)
            n += 1
            if term or trunc: break
        dt = time.perf_counter() - t0
        best = dt / n if best is None else min(best, dt / n)
    print(f"patch={patch}: {1/best:,.0f} steps/s ({best*1e6:.2f} us/step), {n} steps")
