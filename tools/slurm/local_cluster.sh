#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# A single-node SLURM cluster on this machine, for the scheduler path's tests and benchmarks:
# munged and slurmctld + slurmd of Debian's slurm-wlm with a generated configuration, all state
# in one folder, nothing in /etc touched.
#
#   tools/slurm/local_cluster.sh start DIR   start it (prints "export SLURM_CONF=DIR/slurm.conf")
#   tools/slurm/local_cluster.sh stop DIR    stop it
#
# Commands then reach it with SLURM_CONF=DIR/slurm.conf in their environment. Exit 3 when the
# packages are missing (slurm-wlm, munge), 4 when the daemons do not come up (the reason on stderr).
set -euo pipefail
cmd="${1:-}" dir="${2:-}"
[[ -n "$cmd" && -n "$dir" ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"

stop() {
  for p in slurmd slurmctld munged; do
    if [[ -f "$dir/$p.pid" ]]; then
      kill "$(cat "$dir/$p.pid")" 2> /dev/null || true
      rm -f "$dir/$p.pid"
    fi
  done
}

if [[ "$cmd" == stop ]]; then
  stop
  exit 0
fi
[[ "$cmd" == start ]] || { echo "unknown command $cmd" >&2; exit 2; }
for exe in munged mungekey slurmctld slurmd sbatch; do
  command -v "$exe" > /dev/null || [[ -x "/usr/sbin/$exe" ]] || { echo "$exe is not installed (Debian packages slurm-wlm, munge)" >&2; exit 3; }
done
export PATH="$PATH:/usr/sbin"
stop
host="$(hostname -s)"
user="$(id -un)"
cpus="$(nproc)"
# Free ports for this cluster, so two test runs do not meet.
port=$((17000 + RANDOM % 20000))
mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
chmod 700 "$dir/munge"
[[ -f "$dir/munge/munge.key" ]] || mungekey --create --keyfile="$dir/munge/munge.key" --force 2> /dev/null ||
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --force
cat > "$dir/slurm.conf" << CONF
ClusterName=powdertwin
SlurmctldHost=$host
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:4
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF" || { echo "slurmctld did not start: $(tail -n 5 "$dir/slurmctld.log" 2> /dev/null)" >&2; exit 4; }
slurmd -f "$SLURM_CONF" || { echo "slurmd did not start: $(tail -n 5 "$dir/slurmd.log" 2> /dev/null)" >&2; exit 4; }
for _ in $(seq 1 60); do
  if sinfo -h -o %t 2> /dev/null | grep -qE '^(idle|mix|alloc)'; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.5
done
echo "the node did not come up: $(sinfo -h 2>&1 | head -n 2); $(tail -n 5 "$dir/slurmd.log" 2> /dev/null)" >&2
exit 4
