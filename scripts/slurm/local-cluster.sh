#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, to try scripts/slurm/ and to test
# against a real scheduler (docs/cluster.md):
#   scripts/slurm/local-cluster.sh start    # munged + slurmctld + slurmd, then waits for the node
#   scripts/slurm/local-cluster.sh status   # prints the SLURM_CONF to export and sinfo
#   scripts/slurm/local-cluster.sh stop     # ends the jobs, stops all three, removes the state folder
# Everything lives in one state folder (ISAC_SLURM_DIR, default
# ${TMPDIR:-/tmp}/isac-slurm-$(id -u)): munge key and socket, slurm.conf, spool,
# logs. Cgroup-free (proctrack/linuxproc, task/none), no systemd, no
# accounting; the daemons talk over 127.0.0.1 only. Runs as root or as an
# ordinary user (the jobs then run as that user). Installs slurm-wlm and munge
# through scripts/install-deps.sh when they are missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
state=${ISAC_SLURM_DIR:-${TMPDIR:-/tmp}/isac-slurm-$(id -u)}
conf=$state/slurm.conf
node=isac-local
# Ports away from Slurm's defaults (6817/6818), so that a system Slurm on the
# same machine is left alone.
ctld_port=${ISAC_SLURM_CTLD_PORT:-16817}
slurmd_port=${ISAC_SLURM_SLURMD_PORT:-16818}

die() { echo "local-cluster: $*" >&2; exit 1; }

pid_alive() { [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

write_config() {
  local user cpus
  user=$(id -un)
  cpus=$(nproc)
  cat >"$conf" <<CONF
# Written by scripts/slurm/local-cluster.sh; removed by its stop.
ClusterName=isac-local
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$state/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
KillWait=5
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$node NodeHostname=$(hostname -s) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
}

start_munge() {
  mkdir -p "$state/munge"
  chmod 700 "$state/munge"
  [ -s "$state/munge/munge.key" ] ||
    dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$state/munge/munge.key"
  pid_alive "$state/munge/munged.pid" && return 0
  munged --force --socket="$state/munge/munge.socket" --key-file="$state/munge/munge.key" \
    --pid-file="$state/munge/munged.pid" --log-file="$state/munge/munged.log" \
    --seed-file="$state/munge/munged.seed" ||
    die "munged did not start; see $state/munge/munged.log"
}

wait_for_node() {
  local deadline=$((SECONDS + ${ISAC_SLURM_START_TIMEOUT:-60})) s
  while [ $SECONDS -lt $deadline ]; do
    s=$(SLURM_CONF=$conf sinfo -h -n "$node" -o %T 2>/dev/null || true)
    case "$s" in idle* | mixed* | allocated*) return 0 ;; esac
    sleep 1
  done
  die "node $node did not become idle within ${ISAC_SLURM_START_TIMEOUT:-60} s (state '${s:-none}'); logs: $state/slurmctld.log, $state/slurmd.log"
}

start() {
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
    "$root/scripts/install-deps.sh" slurm
  fi
  mkdir -p "$state/ctld" "$state/spool"
  [ -s "$conf" ] || write_config
  start_munge
  if ! pid_alive "$state/slurmctld.pid"; then
    slurmctld -f "$conf" || die "slurmctld did not start; see $state/slurmctld.log"
  fi
  if ! pid_alive "$state/slurmd.pid"; then
    SLURM_CONF=$conf slurmd -f "$conf" -N "$node" || die "slurmd did not start; see $state/slurmd.log"
  fi
  wait_for_node
  echo "local-cluster: up; export SLURM_CONF=$conf"
}

# This script and its ancestors: never taken for a job's processes, even
# where their environment would say so (a shell inside a job of the cluster).
ancestors() {
  local pid=$$ stat
  while [ "$pid" -gt 1 ] 2>/dev/null; do
    echo "$pid"
    stat=$(cat "/proc/$pid/stat" 2>/dev/null) || return 0
    stat=${stat##*) }
    read -r _ pid _ <<<"$stat"
  done
}

# The processes of this cluster's jobs: slurmstepd (it inherits slurmd's
# SLURM_CONF=$conf) and the job's processes (slurmstepd sets SLURM_CONF and
# SLURM_JOB_ID for them). Found by environment, since slurmstepd is not a
# child of slurmd and a job may outlive both. The daemons themselves have no
# SLURM_JOB_ID; a shell that exported SLURM_CONF has none either.
cluster_processes() {
  local p pid kv ours job comm
  local -A skip=()
  for pid in $(ancestors) "$BASHPID"; do skip[$pid]=1; done
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    [ -z "${skip[$pid]:-}" ] || continue
    ours=0 job=0
    while IFS= read -r -d '' kv; do
      case "$kv" in
        "SLURM_CONF=$conf") ours=1 ;;
        SLURM_JOB_ID=*) job=1 ;;
      esac
    done 2>/dev/null <"$p/environ" || continue
    [ $ours -eq 1 ] || continue
    comm=$(cat "$p/comm" 2>/dev/null) || continue
    if [ $job -eq 1 ] || [ "$comm" = slurmstepd ]; then echo "$pid"; fi
  done
}

# Ends every job before the daemons go: slurmstepd survives slurmd, so a job
# left running would go on writing its shard file and hold its lock against
# the task's next attempt. scancel lets the scheduler end them (SIGTERM, then
# SIGKILL after KillWait); whatever is left after that is killed here.
stop_jobs() {
  local ids pids deadline=$((SECONDS + ${ISAC_SLURM_STOP_TIMEOUT:-30}))
  if pid_alive "$state/slurmctld.pid"; then
    ids=$(SLURM_CONF=$conf squeue -h -o %F 2>/dev/null | sort -u || true)
    if [ -n "$ids" ]; then
      # shellcheck disable=SC2086 # one job id per word
      SLURM_CONF=$conf scancel $ids 2>/dev/null || true
      while [ $SECONDS -lt $deadline ] && [ -n "$(SLURM_CONF=$conf squeue -h -o %i 2>/dev/null || true)" ]; do
        sleep 0.5
      done
      # A step's slurmstepd ends shortly after its job.
      deadline=$((SECONDS + 5))
      while [ $SECONDS -lt $deadline ] && [ -n "$(cluster_processes)" ]; do sleep 0.2; done
    fi
  fi
  # Without a controller (or past the timeout) nothing else will end them.
  pids=$(cluster_processes)
  [ -n "$pids" ] || return 0
  echo "local-cluster: killing leftover job processes: $(tr '\n' ' ' <<<"$pids")" >&2
  # shellcheck disable=SC2086 # one pid per word
  kill -TERM $pids 2>/dev/null || true
  for _ in $(seq 30); do [ -n "$(cluster_processes)" ] || return 0; sleep 0.1; done
  pids=$(cluster_processes)
  # shellcheck disable=SC2086 # one pid per word
  [ -z "$pids" ] || kill -KILL $pids 2>/dev/null || true
  for _ in $(seq 30); do [ -n "$(cluster_processes)" ] || return 0; sleep 0.1; done
  echo "local-cluster: processes still running after SIGKILL: $(cluster_processes | tr '\n' ' ')" >&2
}

stop() {
  local f pid
  stop_jobs
  for f in "$state/slurmd.pid" "$state/slurmctld.pid" "$state/munge/munged.pid"; do
    pid_alive "$f" || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  # Only the state folder this script made: it holds slurm.conf or munge/.
  if [ -d "$state" ] && { [ -e "$conf" ] || [ -d "$state/munge" ]; }; then rm -rf "$state"; fi
  echo "local-cluster: stopped"
}

status() {
  local up=0 f
  for f in "$state/munge/munged.pid" "$state/slurmctld.pid" "$state/slurmd.pid"; do
    if pid_alive "$f"; then echo "$(basename "$f" .pid): running (pid $(cat "$f"))"; else echo "$(basename "$f" .pid): not running"; up=1; fi
  done
  [ $up -eq 0 ] || return 1
  echo "export SLURM_CONF=$conf"
  SLURM_CONF=$conf sinfo
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
