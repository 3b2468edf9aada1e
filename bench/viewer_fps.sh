#!/usr/bin/env bash
# The viewer's frame rate and real-time factor with every overlay on, in the most complex bundled
# environment (configs/cluttered.xml), under a virtual X server (Mesa llvmpipe: software GL).
# Not a test: a measurement, like the Google Benchmark binaries; its output is kept in
# bench/results/viewer.txt. Usage: bench/viewer_fps.sh [BUILD_DIR] (default build, Release).
#   1×:  the frame rate the viewer sustains while keeping real time (no vsync under --at, so
#        frames are drawn as fast as they can be);
#   max: the real-time factor when it steps as fast as it can, drawing a frame every ~12 ms of
#        stepping, and the frame rate that leaves.
# Seed 4 because its random walk is not declared stuck before 400 s (seed 1's is at 87 s), so
# the late frames carry the long path, ellipses and mapped points.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/bin/scout
config=configs/cluttered.xml
echo "# bench/viewer_fps.sh on $(nproc) cores, $(date -u +%Y-%m-%d), $config, --overlays all"
for run in "1 30" "max 400"; do
  set -- $run
  xvfb-run -a -s "-screen 0 1280x1024x24" \
    "$bin" view "$config" --overlays all --speed "$1" --at "$2" --seed 4
done
