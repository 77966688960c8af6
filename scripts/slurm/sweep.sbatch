#!/usr/bin/env bash
# One shard of a sweep per array task (docs/cluster.md):
#   sbatch --array=0-$((N-1)) scripts/slurm/sweep.sbatch JOB.toml OUTDIR [N]
# Task I writes OUTDIR/shard_I.h5 with `isac run --shard I/N`, N being
# SLURM_ARRAY_TASK_COUNT unless given (give it when resubmitting a subset of
# the tasks, e.g. --array=2 for task 2 alone). A task whose shard file exists
# resumes it, so a failed, cancelled or preempted task is simply submitted
# again. Threads: SLURM_CPUS_PER_TASK (--cpus-per-task), else 1. The isac
# binary: $ISAC from the submitting environment (sbatch --export=ALL; a
# path with a comma cannot go through --export=ALL,ISAC=...), else build/isac
# under the submission directory.
#SBATCH --job-name=isac-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail

[ $# -ge 2 ] || { echo "usage: sbatch --array=0-(N-1) $0 JOB.toml OUTDIR [N]" >&2; exit 2; }
job=$1
outdir=$2
index=${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(N-1) ...}
count=${3:-${SLURM_ARRAY_TASK_COUNT:?no SLURM_ARRAY_TASK_COUNT; give N as the third argument}}
isac=${ISAC:-${SLURM_SUBMIT_DIR:-.}/build/isac}
threads=${SLURM_CPUS_PER_TASK:-1}
out=$outdir/shard_$index.h5

mkdir -p "$outdir"
resume=()
[ -e "$out" ] && resume=(--resume)
echo "isac-sweep: shard $index/$count of $job as job ${SLURM_ARRAY_JOB_ID:-?}_$index on $(hostname)" \
  "with $threads threads -> $out" \
  "${resume[*]}" >&2
exec "$isac" run "$job" -o "$out" --shard "$index/$count" --threads "$threads" --quiet "${resume[@]}"
