#!/usr/bin/env bash
# `scripts/slurm/local-cluster.sh stop` while tasks run: it must end the
# jobs before the daemons, so that no slurmstepd or isac of the cluster is
# left writing a shard file (and holding its lock). Then, on a cluster
# started again, the resubmitted tasks resume their shards. Exit 77
# (ctest: skipped) only when Slurm cannot start here.
#   tests/scripts/check_slurm_stop.sh BUILD/isac
set -euo pipefail
isac=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=tests/scripts/slurm_lib.sh
. "$root/tests/scripts/slurm_lib.sh"
start_cluster
conf=$SLURM_CONF

# A shard per core, up to 2, of about half a minute each: all running at
# once, and still running when the stop is over, had it not ended them.
n=$(($(nproc) >= 2 ? 2 : 1))
last=$((n - 1))
cat >"$work/sweep.toml" <<'TOML'
realizations = 15000
seed = 5
algorithms = ["fixed"]
slots = 30
p_max_dbm = [25, 30]
TOML

read -r array merge < <("$root/scripts/slurm/submit.sh" "$work/sweep.toml" "$work/out" "$n")
echo "submitted array $array of $n tasks, merge $merge"
all_running() { # the tasks of $array
  local i
  for ((i = 0; i < n; i++)); do
    not_failed "${array}_$i"
    is_state "${array}_$i" RUNNING && [ -e "$work/out/shard_$i.h5" ] || return 1
  done
}
wait_until "every task to run" all_running

# The processes the cluster started for its jobs (slurmstepd and what runs
# under it carry the cluster's SLURM_CONF), by pid and name.
job_processes() {
  local p comm
  for p in /proc/[0-9]*; do
    comm=$(cat "$p/comm" 2>/dev/null) || continue
    case "$comm" in slurmstepd | isac | isac-results) ;; *) continue ;; esac
    tr '\0' '\n' <"$p/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$conf" && echo "${p#/proc/} $comm"
  done
  return 0
}
before=$(job_processes)
echo "running before stop: $(tr "\n" " " <<<"$before")"
# `isac run` is isac-results once isac has handed it over.
grep -Eq ' isac(-results)?$' <<<"$before" || fail "no isac process of the cluster found while both tasks run"

start=$SECONDS
"$cluster" stop || fail "local-cluster.sh stop failed"
echo "stopped in $((SECONDS - start)) s"
while read -r pid comm; do
  [ -n "${pid:-}" ] || continue
  # A zombie not yet reaped by init has ended.
  if [ -e "/proc/$pid" ] && ! grep -q '^State:.*zombie' "/proc/$pid/status" 2>/dev/null; then
    fail "$comm (pid $pid) still runs after local-cluster.sh stop"
  fi
done <<<"$before"
left=$(job_processes)
[ -z "$left" ] || fail "processes of the stopped cluster still run: $left"
for ((i = 0; i < n; i++)); do
  flock -n "$work/out/shard_$i.h5.isac-lock" true || fail "shard_$i.h5 is still locked after the stop"
done

# A cluster started again (job ids count from 1 again): the resubmitted
# tasks resume their shards, which they could not while the old attempts
# held the locks.
start_cluster
read -r array2 merge2 < <("$root/scripts/slurm/submit.sh" "$work/sweep.toml" "$work/out" "$n" "0-$last")
echo "resubmitted as array $array2, merge $merge2"
array=$array2
wait_until "every task to run again" all_running
sleep 2
for ((i = 0; i < n; i++)); do
  not_failed "${array2}_$i"
  grep -q -- '--resume' "$work/out/logs/shard_$i.$array2.out" || fail "task $i's new attempt did not resume its shard"
done
! grep -l "being written by another" "$work"/out/logs/*.out || fail "a task found its shard still locked"
echo "1 passed, 0 failed"
