#!/usr/bin/env bash
# A private single-node Slurm cluster for tests: munged, slurmctld and slurmd started by hand as
# root with their own key, socket, ports, spool and logs under STATE_DIR, so they never touch a
# system Slurm or munge. Usage: cluster.sh start|stop STATE_DIR
# `start` first stops whatever a previous run left (by the pid files in STATE_DIR), writes
# STATE_DIR/slurm.conf and waits (bounded) until the node is idle. Clients use
# SLURM_CONF=STATE_DIR/slurm.conf.
set -euo pipefail

action=$1
state=$2
ctld_port=${SCOUT_SLURM_PORT:-16817}
slurmd_port=$((ctld_port + 1))

stop() {
  for name in slurmd slurmctld munged; do
    pidfile="$state/$name.pid"
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile" 2>/dev/null || true)
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$pidfile"
  done
}

if [ "$action" = stop ]; then
  [ -d "$state" ] && stop
  exit 0
fi
[ "$action" = start ] || { echo "usage: cluster.sh start|stop STATE_DIR" >&2; exit 2; }

mkdir -p "$state"
chmod 700 "$state"
stop
rm -rf "$state/spool" "$state/ctld" "$state"/*.log "$state/munge.socket"*
mkdir -p "$state/spool" "$state/ctld"

# munge: a key of our own, a socket of our own.
if [ ! -f "$state/munge.key" ]; then
  dd if=/dev/urandom of="$state/munge.key" bs=1 count=1024 status=none
fi
chmod 600 "$state/munge.key"
munged --force --key-file="$state/munge.key" --socket="$state/munge.socket" \
  --pid-file="$state/munged.pid" --log-file="$state/munged.log" --seed-file="$state/munged.seed"

host=$(hostname -s)
node=$(slurmd -C | head -1)  # NodeName=… CPUs=… RealMemory=… as this machine has them
cat > "$state/slurm.conf" <<CONF
ClusterName=scouttest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=300
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=scout Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$state/slurm.conf
slurmctld -i -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"

# Bounded wait for the node to be idle.
for _ in $(seq 300); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -qx idle; then exit 0; fi
  sleep 0.1
done
echo "cluster.sh: the node did not become idle within 30 s" >&2
sinfo -N -l >&2 || true
tail -20 "$state/slurmctld.log" "$state/slurmd.log" >&2 || true
exit 1
