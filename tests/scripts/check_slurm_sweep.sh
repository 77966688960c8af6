#!/usr/bin/env bash
# A sweep on a real Slurm scheduler: starts the one-node cluster of
# scripts/slurm/local-cluster.sh, submits a 4-task array and its dependent
# merge (scripts/slurm/submit.sh), cancels task 1 with scancel while it runs
# and resubmits it while task 2 still runs and task 3 is pending (held).
# The new merge must wait for task 3 as well as for the resubmitted task 1:
# it is checked to be still pending once task 1's new attempt is done, then
# task 3 is released and the merged file must equal the same job file run on
# one machine. The binary is given through a folder with a comma in its name
# (sbatch's --export list splits at commas), and both attempts of task 1 must
# leave their own log. The cluster is stopped whatever happens. Exit 77
# (ctest: skipped) only when Slurm cannot start here, with the reason.
#   tests/scripts/check_slurm_sweep.sh BUILD/isac
set -euo pipefail
isac=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=tests/scripts/slurm_lib.sh
. "$root/tests/scripts/slurm_lib.sh"
start_cluster

# A copy, not a symbolic link: submit.sh resolves links, which would drop
# the comma.
mkdir -p "$work/build,1"
cp "$isac" "$work/build,1/isac"
# isac hands run, merge and summary to isac-results from its own directory.
cp "$(dirname "$isac")/isac-results" "$work/build,1/isac-results"
export ISAC=$work/build,1/isac

# 12000 `fixed` jobs: each of the 4 shards runs a few seconds, long
# enough to be cancelled while it runs.
cat >"$work/sweep.toml" <<'TOML'
realizations = 6000
seed = 21
algorithms = ["fixed"]
slots = 30
p_max_dbm = [25, 30]
TOML

# Held at submission, so that the test decides which tasks may start
# (whatever the number of cores): 0, 1 and 2 now, 3 at the end.
read -r array merge < <(SBATCH_OPTIONS=--hold "$root/scripts/slurm/submit.sh" "$work/sweep.toml" "$work/out" 4)
echo "submitted array $array (held), merge $merge"
scontrol release "${array}_0" "${array}_1" "${array}_2"

task1_running() { not_failed "${array}_0" "${array}_1"; is_state "${array}_1" RUNNING && [ -e "$work/out/shard_1.h5" ]; }
wait_until "task 1 to run" task1_running
sleep 0.5
scancel "${array}_1"
echo "cancelled task ${array}_1 in state $(job_state "${array}_1")"
wait_until "task 2 to run" is_state "${array}_2" RUNNING
[ "$(job_state "${array}_3")" = PENDING ] || fail "task 3 is $(job_state "${array}_3"), not pending (held)"

read -r array2 merge2 < <("$root/scripts/slurm/submit.sh" "$work/sweep.toml" "$work/out" 4 1)
echo "resubmitted task 1 as $array2 while task 2 is $(job_state "${array}_2") and task 3 $(job_state "${array}_3"); merge $merge2"

# Once task 1's new attempt (and 0 and 2) are done, the new merge must still
# wait for task 3. The scheduler starts a released job within a second or
# two; 3 s after the last of them it would have started.
others_done() {
  not_failed "${array2}_1" "${array}_0" "${array}_2"
  is_state "${array2}_1" COMPLETED && is_state "${array}_0" COMPLETED && is_state "${array}_2" COMPLETED
}
wait_until "tasks 0, 2 and the new attempt of 1" others_done
sleep 3
[ "$(job_state "$merge2")" = PENDING ] ||
  fail "the merge $merge2 is $(job_state "$merge2") before task 3 ran (it must wait for every task)"
[ ! -e "$work/out/merged.h5" ] || fail "merged.h5 was written before task 3 ran"
echo "merge $merge2 still pending with task 3 held: releasing it"
scontrol release "${array}_3"

merge_done() {
  case "$(job_state "$merge2")" in
    COMPLETED) return 0 ;;
    FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) fail "merge job $merge2 ended $(job_state "$merge2")" ;;
    *) return 1 ;;
  esac
}
wait_until "the merge job $merge2" merge_done
# The first merge never ran: submit.sh cancelled it as superseded (Slurm
# removes it too, --kill-on-invalid-dep, but only once the whole first
# array has ended).
merge_gone() { case "$(job_state "$merge")" in CANCELLED | "") return 0 ;; *) return 1 ;; esac; }
wait_until "the first merge job to be removed" merge_gone

# Each attempt of task 1 has its own log.
for a in "$array" "$array2"; do
  [ -s "$work/out/logs/shard_1.$a.out" ] || fail "no log logs/shard_1.$a.out for task 1's attempt in array $a"
done

# The same job file on one machine, and the comparison of every dataset.
"$isac" run "$work/sweep.toml" -o "$work/single.h5" --quiet
/usr/bin/python3 "$root/tests/scripts/same_results.py" "$work/single.h5" "$work/out/merged.h5" ||
  fail "the merged file differs from the single-machine run"
"$isac" summary "$work/out/merged.h5" | head -n 1
runs=$("$isac" summary "$work/out/merged.h5" | head -n 1 | sed -n 's/.*; \([0-9]*\) runs.*/\1/p')
[ "${runs:-0}" -ge 5 ] || fail "expected at least 5 runs (4 shards, one resumed) in the provenance, got '${runs:-none}'"
echo "1 passed, 0 failed"
