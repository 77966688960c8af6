#!/usr/bin/env bash
# Submits a sweep to Slurm in one line (docs/cluster.md):
#   scripts/slurm/submit.sh JOB.toml OUTDIR N [TASKS]
# an array of N shards (scripts/slurm/sweep.sbatch; TASKS, e.g. "2" or
# "1,3", resubmits only those) and a merge job that writes OUTDIR/merged.h5
# once every task of the sweep has succeeded (--dependency=afterok). If a
# task fails or is cancelled, its merge job is removed (--kill-on-invalid-dep);
# resubmit the task with TASKS and a new merge follows: it waits for the new
# array and for every task of earlier arrays that is still pending or
# running (OUTDIR/slurm_arrays records each array of the sweep). Extra sbatch
# options (partition, time, account, --cpus-per-task) go in SBATCH_OPTIONS
# and apply to the shards. Prints "ARRAY_JOB_ID MERGE_JOB_ID"; logs, one per
# attempt: OUTDIR/logs/shard_I.ARRAY_JOB_ID.out and OUTDIR/logs/merge_ID.out.
set -euo pipefail
usage="usage: $0 JOB.toml OUTDIR N [TASKS]"
die() { echo "submit: $*" >&2; exit 2; }
note() { echo "submit: $*" >&2; }
if [ $# -lt 3 ] || [ $# -gt 4 ]; then echo "$usage" >&2; exit 2; fi
here=$(cd "$(dirname "$0")" && pwd)
# Checked before realpath: realpath of a missing file fails, and under set -e
# its raw message would be the only one.
[ -f "$1" ] || die "job file '$1' does not exist"
job=$(realpath "$1")
outdir=$(realpath -m "$2")
count=$3
[[ $count =~ ^[1-9][0-9]*$ ]] || die "N must be a positive number of shards, not '$count'"
tasks=${4:-0-$((count - 1))}
isac=${ISAC:-$here/../../build/isac}
if [ ! -f "$isac" ] || [ ! -x "$isac" ]; then
  die "'$isac' is not an executable isac (build it, or set ISAC)"
fi
isac=$(realpath "$isac")

# TASKS as sbatch --array takes it (indices, ranges, :step, %throttle),
# expanded to one index per line; every index must be a shard of N.
expand_tasks() {
  local spec=${1%\%*} item a b step i
  local -a items
  [[ $1 =~ ^[0-9,:-]+(%[1-9][0-9]*)?$ ]] || return 1
  IFS=, read -ra items <<<"$spec"
  [ ${#items[@]} -gt 0 ] || return 1
  for item in "${items[@]}"; do
    [[ $item =~ ^([0-9]+)(-([0-9]+)(:([1-9][0-9]*))?)?$ ]] || return 1
    a=$((10#${BASH_REMATCH[1]}))
    b=$((10#${BASH_REMATCH[3]:-$a}))
    step=$((10#${BASH_REMATCH[5]:-1}))
    [ "$a" -le "$b" ] || return 1
    for ((i = a; i <= b; i += step)); do echo "$i"; done
  done
}
new_tasks=$(expand_tasks "$tasks") || die "TASKS '$tasks' is not an sbatch --array list (e.g. 3 or 1,4-6)"
declare -A resubmitted=()
for i in $new_tasks; do
  [ "$i" -lt "$count" ] || die "task $i is not a shard of $count (0-$((count - 1)))"
  resubmitted[$i]=1
done

"$isac" validate "$job" --shards "$count" >/dev/null
mkdir -p "$outdir/logs"
record=$outdir/slurm_arrays
shards=()
for ((i = 0; i < count; i++)); do shards+=("$outdir/shard_$i.h5"); done

# The sweep so far: each line of OUTDIR/slurm_arrays is one array,
# "ARRAY_ID N SUBMIT_TIME TASKS", in submission order; the last array that
# holds a task is its current attempt. The submit time tells the array from
# another job that got the same id later (a restarted local cluster counts
# from 1 again).
declare -A attempt=() attempt_time=()
arrays=()
if [ -s "$record" ]; then
  while read -r id n when spec; do
    [ -n "${id:-}" ] || continue
    [ "$n" = "$count" ] ||
      die "$outdir was submitted as $n shards (array $id), not $count; use a new OUTDIR or N=$n"
    arrays+=("$id")
    for i in $(expand_tasks "$spec" || true); do
      attempt[$i]=$id
      attempt_time[$i]=$when
    done
  done <"$record"
fi

# State of every task of the recorded arrays and of the previous merge, from
# the controller (-t all: finished jobs too, for MinJobAge). An id the
# controller no longer knows is simply absent; any other error stops here,
# since a merge submitted without knowing the queue could run early.
declare -A state=() submitted=() name=()
query_queue() {
  state=() submitted=() name=()
  local ids=("${arrays[@]}") out id st when nm
  [ -n "$old_merge" ] && ids+=("$old_merge")
  [ ${#ids[@]} -gt 0 ] || return 0
  if ! out=$(IFS=,; squeue -h -r -t all -j "${ids[*]}" -o '%i|%T|%V|%j' 2>&1); then
    case "$out" in
      *"Invalid job id"*) out= ;;
      *) die "squeue failed: $out" ;;
    esac
  fi
  while IFS='|' read -r id st when nm; do
    [ -n "$id" ] || continue
    state[$id]=$st
    submitted[$id]=$when
    name[$id]=$nm
  done <<<"$out"
}

# A task's current attempt: "live" (queued or running), "done", "failed"
# (ended otherwise), or "gone" (unknown to the controller: purged after
# MinJobAge, or never submitted from here).
attempt_status() {
  local i=$1 id
  id=${attempt[$i]:-}
  if [ -z "$id" ] || [ -z "${state[${id}_$i]:-}" ]; then
    echo gone
    return
  fi
  if [ "${attempt_time[$i]}" != - ] && [ "${submitted[${id}_$i]}" != "${attempt_time[$i]}" ]; then
    echo gone
    return
  fi
  case "${state[${id}_$i]}" in
    COMPLETED) echo "done" ;;
    CANCELLED | FAILED | TIMEOUT | NODE_FAIL | PREEMPTED | BOOT_FAIL | DEADLINE | OUT_OF_MEMORY | REVOKED) echo failed ;;
    *) echo live ;;
  esac
}

# The previous merge job, "ID SUBMIT_TIME" (or the id alone, as written
# before the submit time was recorded).
old_merge=
old_merge_time=
if [ -s "$outdir/merge_job_id" ]; then read -r old_merge old_merge_time <"$outdir/merge_job_id" || true; fi
query_queue
# A resubmitted task whose previous attempt is still queued, running or
# completing would write its shard file at the same time (the second writer
# fails on the file's lock): the new array starts after it ends.
array_after=()
for i in $new_tasks; do
  if [ "$(attempt_status "$i")" = live ]; then
    array_after+=("${attempt[$i]}_$i")
    note "task $i is still queued or running as ${attempt[$i]}_$i: its new attempt starts after that ends"
  fi
done
# The previous merge: a pending one is superseded by the new merge (which
# waits for everything it waited for); a running one must not see its shards
# change under it.
if [ -n "$old_merge" ] && [ "${name[$old_merge]:-}" = isac-merge ] &&
  { [ -z "$old_merge_time" ] || [ "${submitted[$old_merge]}" = "$old_merge_time" ]; }; then
  case "${state[$old_merge]}" in
    PENDING) scancel "$old_merge" && note "cancelled the previous merge job $old_merge (superseded by the new one)" ;;
    RUNNING | COMPLETING | CONFIGURING | SUSPENDED) array_after+=("$old_merge") ;;
  esac
fi

dependency=()
if [ ${#array_after[@]} -gt 0 ]; then
  dependency=(--dependency="afterany:$(IFS=:; echo "${array_after[*]}")")
fi
# ISAC reaches the tasks through the environment (--export=ALL): an
# --export=ALL,ISAC=PATH list would cut a path at its first comma. A '%' in
# OUTDIR is doubled so that sbatch does not read it as a filename pattern.
export ISAC=$isac
logs=${outdir//%/%%}/logs
# shellcheck disable=SC2086 # SBATCH_OPTIONS is a list of options
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} "${dependency[@]}" --array="$tasks" --export=ALL \
  --open-mode=append --output="$logs/shard_%a.%A.out" \
  "$here/sweep.sbatch" "$job" "$outdir" "$count")
array=${array%%;*}
when=$(squeue -h -r -t all -j "$array" -o '%V' 2>/dev/null | head -n 1 || true)
echo "$array $count ${when:--} $tasks" >>"$record"
for i in $new_tasks; do
  attempt[$i]=$array
  attempt_time[$i]=${when:--}
done

# The merge waits (afterok) for the new array and for the current attempt
# of every other task that is not known to be done. A failed attempt not
# resubmitted makes the merge impossible: it is removed at once and the task
# named here. Tried again if the controller refuses the dependency (a job
# it listed a moment ago may have been purged since).
merge_after() {
  local i st after=("$array")
  for ((i = 0; i < count; i++)); do
    [ -z "${resubmitted[$i]:-}" ] || continue
    st=$(attempt_status "$i")
    case $st in
      live) after+=("${attempt[$i]}_$i") ;;
      failed)
        after+=("${attempt[$i]}_$i")
        note "task $i ended ${state[${attempt[$i]}_$i]} as ${attempt[$i]}_$i and is not resubmitted: the merge cannot run; resubmit it (TASKS=$i)" ;;
      gone)
        [ -e "$outdir/shard_$i.h5" ] ||
          note "task $i has no shard file and is neither queued nor resubmitted: the merge will name its jobs missing; resubmit it (TASKS=$i)" ;;
    esac
  done
  local IFS=:
  echo "afterok:${after[*]}"
}
merge=
for try in 1 2 3; do
  merge_dependency=$(merge_after)
  if merge=$(sbatch --parsable --job-name=isac-merge --dependency="$merge_dependency" \
    --kill-on-invalid-dep=yes --output="$logs/merge_%j.out" \
    --wrap="$(printf '%q ' "$isac" merge "$outdir/merged.h5" "${shards[@]}" --force)"); then
    break
  fi
  merge=
  [ "$try" -eq 3 ] || { sleep 1; query_queue; }
done
[ -n "$merge" ] || { echo "submit: array $array is queued but its merge job could not be submitted" >&2; exit 1; }
merge=${merge%%;*}
when=$(squeue -h -t all -j "$merge" -o '%V' 2>/dev/null | head -n 1 || true)
echo "$merge ${when:-}" >"$outdir/merge_job_id"
echo "$array $merge"
