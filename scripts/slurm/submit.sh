#!/usr/bin/env bash
# Submits a sweep to Slurm in one line (docs/cluster.md):
#   scripts/slurm/submit.sh JOB.toml OUTDIR N [TASKS]
# an array of N shards (scripts/slurm/sweep.sbatch; TASKS, e.g. "2" or
# "1,3", resubmits only those) and a merge job that runs once every task has
# succeeded (--dependency=afterok) and writes OUTDIR/merged.h5. If a task
# fails or is cancelled, its merge job is removed (--kill-on-invalid-dep);
# resubmit the task with TASKS and a new merge follows it. Extra sbatch
# options (partition, time, account, --cpus-per-task) go in SBATCH_OPTIONS
# and apply to the shards. Prints "ARRAY_JOB_ID MERGE_JOB_ID".
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 JOB.toml OUTDIR N [TASKS]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
job=$(realpath "$1")
outdir=$(realpath -m "$2")
count=$3
tasks=${4:-0-$((count - 1))}
isac=$(realpath "${ISAC:-$here/../../build/isac}")
[ -x "$isac" ] || { echo "submit: $isac is not an executable isac (build it, or set ISAC)" >&2; exit 2; }
"$isac" validate "$job" --shards "$count" >/dev/null
mkdir -p "$outdir/logs"
shards=()
for ((i = 0; i < count; i++)); do shards+=("$outdir/shard_$i.h5"); done

# shellcheck disable=SC2086 # SBATCH_OPTIONS is a list of options
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="$tasks" --export="ALL,ISAC=$isac" \
  --output="$outdir/logs/shard_%a.out" "$here/sweep.sbatch" "$job" "$outdir" "$count")
array=${array%%;*}
merge=$(sbatch --parsable --job-name=isac-merge --dependency="afterok:$array" \
  --kill-on-invalid-dep=yes --output="$outdir/logs/merge_%j.out" \
  --wrap="$(printf '%q ' "$isac" merge "$outdir/merged.h5" "${shards[@]}" --force)")
echo "${merge%%;*}" >"$outdir/merge_job_id"
echo "$array ${merge%%;*}"
