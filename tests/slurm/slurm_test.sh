#!/usr/bin/env bash
# End-to-end test of `scout slurm` on a real single-node Slurm cluster (tests/slurm/cluster.sh):
# submit the generated job array for a small suite, wait for it (bounded), merge the tasks'
# databases and check the merged rows equal a one-machine batch, every column but wall_seconds.
# Usage: slurm_test.sh SCOUT_BINARY SOURCE_DIR. Exits 77 (skipped) unless root with Slurm and
# munge installed (scripts/setup installs them; CI runs as root).
set -euo pipefail

scout=$1
source_dir=$2
here=$(cd "$(dirname "$0")" && pwd)

if [ "$(id -u)" -ne 0 ] || ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null \
  || ! command -v sqlite3 > /dev/null; then
  echo "slurm_test: SKIPPED (needs root, slurm-wlm, munge and sqlite3)"
  exit 77
fi

# The daemons' state lives in one fixed place, so a run that was killed leaves daemons this run
# finds (by their pid files) and stops.
state=${SCOUT_SLURM_STATE:-/tmp/scout-slurm-test}
work=$(mktemp -d)
cleanup() {
  local rc=$?
  if [ "$rc" -ne 0 ]; then
    for log in "$state"/slurmctld.log "$state"/slurmd.log "$work"/dbs/slurm-*.out; do
      [ -f "$log" ] && { echo "== $log" >&2; tail -n 20 "$log" >&2; }
    done
  fi
  "$here/cluster.sh" stop "$state" || true
  rm -rf "$work" "$state"
}
trap cleanup EXIT

"$here/cluster.sh" start "$state"
export SLURM_CONF=$state/slurm.conf

cat > "$work/suite.xml" <<SUITE
<suite name="slurm-test">
  <base file="$source_dir/configs/example.xml"/>
  <tests>5</tests>
  <runtime>15</runtime>
  <environments>
    <environment file="$source_dir/configs/environments/seed-one.xml"/>
    <environment file="$source_dir/configs/environments/seed-two.xml"/>
  </environments>
  <strategies><strategy>random-walk</strategy></strategies>
</suite>
SUITE

"$scout" slurm "$work/suite.xml" --array 3 --db-dir "$work/dbs" --tests 7 --runtime 12 \
  > "$work/job.sh"
job=$(sbatch --parsable "$work/job.sh")
job=${job%%;*}
echo "slurm_test: submitted job array $job"

# Bounded wait: the job leaves the queue, or the test fails.
deadline=$((SECONDS + 180))
while squeue -h -j "$job" -t PENDING,RUNNING,COMPLETING,CONFIGURING 2> /dev/null | grep -q .; do
  if ((SECONDS > deadline)); then
    echo "slurm_test: FAILED: job $job still queued after 180 s" >&2
    squeue >&2 || true
    exit 1
  fi
  sleep 0.2
done

states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c)
echo "slurm_test: task states: $(echo $states)"
if scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | grep -vq 'JobState=COMPLETED'; then
  echo "slurm_test: FAILED: not every task completed" >&2
  cat "$work"/dbs/slurm-*.out >&2 || true
  exit 1
fi
tasks=$(ls "$work"/dbs/task-*.db | wc -l)
[ "$tasks" -eq 3 ] || { echo "slurm_test: FAILED: $tasks task databases, expected 3" >&2; exit 1; }

"$scout" merge "$work/merged.db" "$work"/dbs/task-*.db
"$scout" batch "$work/suite.xml" --db "$work/one.db" --tests 7 --runtime 12 --jobs 2 > /dev/null 2>&1

cols="suite, environment, strategy, test, seed, runtime, sim_time, completeness, accuracy,
  early_exit, exit_time, steps, collisions, path_length"
result=$(sqlite3 "$work/merged.db" "ATTACH '$work/one.db' AS one;
  SELECT (SELECT count(*) FROM main.runs), (SELECT count(*) FROM one.runs),
    (SELECT count(*) FROM (SELECT $cols FROM main.runs EXCEPT SELECT $cols FROM one.runs)),
    (SELECT count(*) FROM (SELECT $cols FROM one.runs EXCEPT SELECT $cols FROM main.runs));")
echo "slurm_test: merged rows, one-machine rows, only merged, only one-machine: $result"
if [ "$result" != "14|14|0|0" ]; then
  echo "slurm_test: FAILED: merged Slurm results differ from a one-machine batch" >&2
  exit 1
fi
echo "slurm_test: PASSED"
