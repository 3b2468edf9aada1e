#!/usr/bin/env bash
# The frontier strategy's decisions as a share of a whole run (docs/strategies.md, "Frontier
# against the thesis strategies": the target is at most 10 %), in instructions counted by
# callgrind, so the figure does not depend on the machine's load. Not a test: a measurement, like
# the Google Benchmark binaries; its output is kept in bench/results/frontier.txt.
# Usage: bench/frontier_share.sh [BUILD_DIR] [TESTS] (default build, 3 tests per world).
# For each seed world: configs/example.xml with that world and <strategy>frontier</strategy>,
# TESTS tests of 120 s from base seed 1, with the seed's rotating beam and with a 360°, 180-beam,
# 10 Hz lidar; the share is FrontierStrategy::decide's inclusive count over the program's total.
# The lidar runs are slow under callgrind, so the worlds run in parallel. Callgrind counts every
# repetition of a rep-prefixed copy as an instruction, so a run spending time in memmove looks
# costlier than it is; the share by time (perf samples) is in bench/results/frontier.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build}/bin/scout")
tests=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r configs/environments "$work/"
for world in seed-one seed-two seed-three; do
  python3 - configs/example.xml "$work/$world.xml" "$world" "$tests" <<'EOF'
import re, sys
source, target, world, tests = sys.argv[1:]
text = open(source, encoding="utf-8").read()
text = re.sub(r"<environment\b.*?</environment>", f'<environment file="environments/{world}.xml"/>',
              text, count=1, flags=re.S)
text = re.sub(r"<strategy>[^<]*</strategy>", "<strategy>frontier</strategy>", text, count=1)
text = re.sub(r"<tests>[^<]*</tests>", f"<tests>{tests}</tests>", text, count=1)
open(target, "w", encoding="utf-8").write(text)
EOF
done
lidar=(--set robot.lidar.beams=180 --set robot.lidar.fov=360 --set robot.lidar.rate=10)
measure() {  # measure SENSOR WORLD [ARGS...]: callgrind of one scout run into $work
  local sensor=$1 world=$2
  shift 2
  (cd "$work" && valgrind --tool=callgrind --callgrind-out-file="$world.$sensor.cg" \
    "$bin" run "$world.xml" --seed 1 --quiet --json --results /dev/null "$@" >/dev/null 2>&1)
}
for world in seed-one seed-two seed-three; do
  measure beam "$world"
  measure lidar "$world" "${lidar[@]}" &
done
wait
echo "# bench/frontier_share.sh, $(date -u +%Y-%m-%d): $tests test(s) of 120 s a world, base seed 1"
for sensor in lidar beam; do
  for world in seed-one seed-two seed-three; do
    callgrind_annotate --inclusive=yes "$work/$world.$sensor.cg" 2>/dev/null |
      awk -v s="$sensor" -v w="$world" '
        /PROGRAM TOTALS/ { gsub(",", "", $1); total = $1 }
        /FrontierStrategy::decide/ && !decide { gsub(",", "", $1); decide = $1 }
        END { printf "%-6s %-11s total %15.0f  decide %13.0f  share %5.1f %%\n",
                     s, w, total, decide, 100 * decide / total }'
  done
done
