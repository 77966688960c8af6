#!/usr/bin/env bash
# A sweep on a real Slurm scheduler: starts the one-node cluster of
# scripts/slurm/local-cluster.sh, submits a 4-task array and its dependent
# merge (scripts/slurm/submit.sh), cancels one task with scancel while it
# runs, resubmits it, waits (bounded) for the new merge, and checks that the
# merged file equals the same job file run on one machine. The cluster is
# stopped whatever happens. Exit 77 (ctest: skipped) only when Slurm cannot
# start here, with the reason.
#   tests/scripts/check_slurm_sweep.sh BUILD/isac
set -euo pipefail
isac=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/isac-slurm-test.XXXXXX")
export ISAC_SLURM_DIR=$work/cluster
export ISAC=$isac
cluster=$root/scripts/slurm/local-cluster.sh
timeout_s=${ISAC_SLURM_TEST_TIMEOUT:-600}

cleanup() {
  "$cluster" stop >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

if ! "$cluster" start >"$work/start.log" 2>&1; then
  echo "SKIPPED: Slurm cannot start on this machine:"
  cat "$work/start.log"
  for f in "$ISAC_SLURM_DIR"/*.log; do [ -e "$f" ] && tail -n 5 "$f"; done
  exit 77
fi
export SLURM_CONF=$ISAC_SLURM_DIR/slurm.conf

# 20000 `fixed` jobs: each of the 4 shards runs a few seconds, long
# enough to be cancelled while it runs.
cat >"$work/sweep.toml" <<'TOML'
realizations = 10000
seed = 21
algorithms = ["fixed"]
slots = 30
p_max_dbm = [25, 30]
TOML

deadline=$((SECONDS + timeout_s))
fail() {
  echo "FAILED: $*"
  squeue -a 2>/dev/null || true
  for f in "$work"/out/logs/* "$ISAC_SLURM_DIR"/slurmctld.log; do
    [ -e "$f" ] && { echo "== $f"; tail -n 20 "$f"; }
  done
  exit 1
}
job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
wait_until() {  # wait_until DESCRIPTION COMMAND...
  local what=$1
  shift
  until "$@"; do
    [ $SECONDS -lt $deadline ] || fail "timed out after ${timeout_s} s waiting for $what"
    sleep 0.2
  done
}

read -r array merge < <("$root/scripts/slurm/submit.sh" "$work/sweep.toml" "$work/out" 4)
echo "submitted array $array, merge $merge"

# Cancel task 1 once it runs and its shard file exists.
task_running() { [ "$(job_state "${array}_1")" = RUNNING ] && [ -e "$work/out/shard_1.h5" ]; }
wait_until "task 1 to run" task_running
sleep 0.5
scancel "${array}_1"
echo "cancelled task ${array}_1 in state $(job_state "${array}_1")"

# The merge can never run now: --kill-on-invalid-dep removes it.
merge_gone() { case "$(job_state "$merge")" in CANCELLED | "") return 0 ;; *) return 1 ;; esac; }
wait_until "the first merge job to be removed" merge_gone
[ ! -e "$work/out/merged.h5" ] || fail "the merge ran although task 1 was cancelled"

read -r array2 merge2 < <("$root/scripts/slurm/submit.sh" "$work/sweep.toml" "$work/out" 4 1)
echo "resubmitted task 1 as $array2, merge $merge2"
merge_done() {
  case "$(job_state "$merge2")" in
    COMPLETED) return 0 ;;
    FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) fail "merge job $merge2 ended $(job_state "$merge2")" ;;
    *) return 1 ;;
  esac
}
wait_until "the merge job $merge2" merge_done

# The same job file on one machine, and the comparison of every dataset.
"$isac" run "$work/sweep.toml" -o "$work/single.h5" --quiet
/usr/bin/python3 "$root/tests/scripts/same_results.py" "$work/single.h5" "$work/out/merged.h5" ||
  fail "the merged file differs from the single-machine run"
"$isac" summary "$work/out/merged.h5" | head -n 1
runs=$("$isac" summary "$work/out/merged.h5" | head -n 1 | sed -n 's/.*; \([0-9]*\) runs.*/\1/p')
[ "${runs:-0}" -ge 5 ] || fail "expected at least 5 runs (4 shards, one resumed) in the provenance, got '${runs:-none}'"
echo "1 passed, 0 failed"
