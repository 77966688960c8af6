#!/usr/bin/env bash
# scripts/slurm/submit.sh without a cluster: sbatch, squeue and scancel are
# stand-ins on PATH that log their arguments and answer from a file, so the
# checks are fast and run wherever the tests run. Checked: refusals with one
# line and exit 2 (no binary, no job file, a bad N or TASKS, another N than
# the sweep's), ISAC with a comma reaching the tasks' environment whole, a
# log name per attempt, and a resubmission's dependencies (the merge waits
# for the other tasks still queued, the array for a live earlier attempt of
# its own task, the superseded merge is cancelled).
#   tests/scripts/check_submit.sh BUILD/isac
set -euo pipefail
isac=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
submit=$root/scripts/slurm/submit.sh
work=$(mktemp -d "${TMPDIR:-/tmp}/isac-submit-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAILED: $*"; failures=$((failures + 1)); }

# The stand-ins. Job ids count from 11; every job was submitted at the same
# (fake) time, which the queue file repeats.
fake=$work/fake
mkdir -p "$fake"
cat >"$fake/sbatch" <<'SH'
#!/usr/bin/env bash
n=$(cat "$FAKE/next" 2>/dev/null || echo 11)
echo $((n + 1)) >"$FAKE/next"
{ printf '%s\n' "$*"; echo "ISAC=${ISAC:-}"; } >"$FAKE/sbatch.$n"
echo "$n"
SH
cat >"$fake/squeue" <<'SH'
#!/usr/bin/env bash
case "$*" in
  *"-o %V"*) echo 2026-01-01T00:00:00 ;;
  *) cat "$FAKE/queue" 2>/dev/null || true ;;
esac
SH
cat >"$fake/scancel" <<'SH'
#!/usr/bin/env bash
echo "$*" >>"$FAKE/scancel.log"
SH
chmod +x "$fake/sbatch" "$fake/squeue" "$fake/scancel"
export FAKE=$fake PATH=$fake:$PATH
unset SBATCH_OPTIONS

# ISAC through a folder with a comma: a wrapper, since submit.sh resolves
# links.
mkdir -p "$work/bin,1"
printf '#!/bin/sh\nexec %q "$@"\n' "$isac" >"$work/bin,1/isac"
chmod +x "$work/bin,1/isac"
printf 'realizations = 4\nseed = 1\nalgorithms = ["fixed"]\n' >"$work/job.toml"

# refuses DESCRIPTION ARGS...: exit 2 and exactly one line on stderr.
refuses() {
  local what=$1 rc=0
  shift
  "$@" >"$work/out.txt" 2>"$work/err.txt" || rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <"$work/err.txt")" -ne 1 ]; then
    fail "$what: expected one line and exit 2, got exit $rc and:"
    cat "$work/err.txt"
  else
    echo "ok: $what: $(cat "$work/err.txt")"
  fi
}
refuses "no binary" env ISAC="$work/none/isac" "$submit" "$work/job.toml" "$work/o" 4
refuses "a binary that is a folder" env ISAC="$work" "$submit" "$work/job.toml" "$work/o" 4
refuses "no job file" env ISAC="$isac" "$submit" "$work/none.toml" "$work/o" 4
refuses "N not a number" env ISAC="$isac" "$submit" "$work/job.toml" "$work/o" x
refuses "N = 0" env ISAC="$isac" "$submit" "$work/job.toml" "$work/o" 0
refuses "a task past N" env ISAC="$isac" "$submit" "$work/job.toml" "$work/o" 4 4
refuses "TASKS not a list" env ISAC="$isac" "$submit" "$work/job.toml" "$work/o" 4 "1;2"
[ ! -e "$work/o" ] || fail "a refused submission created its OUTDIR"

# First submission: array 11, merge 12.
out=$(ISAC="$work/bin,1/isac" "$submit" "$work/job.toml" "$work/out" 4)
[ "$out" = "11 12" ] || fail "first submission printed '$out', not '11 12'"
grep -qxF "ISAC=$work/bin,1/isac" "$fake/sbatch.11" || fail "the array's ISAC is not the path with the comma: $(tail -n 1 "$fake/sbatch.11")"
grep -q -- '--export=ALL ' "$fake/sbatch.11" || fail "the array is not submitted with --export=ALL"
! grep -q -- '--export=ALL,' "$fake/sbatch.11" || fail "the array still passes variables in the --export list"
grep -qF -- "--output=$work/out/logs/shard_%a.%A.out" "$fake/sbatch.11" || fail "the shard log name has no attempt (array id) in it"
grep -q -- '--dependency=afterok:11 ' "$fake/sbatch.12" || fail "first merge: $(head -n 1 "$fake/sbatch.12")"
[ "$(cat "$work/out/slurm_arrays")" = "11 4 2026-01-01T00:00:00 0-3" ] || fail "slurm_arrays: $(cat "$work/out/slurm_arrays")"

# Task 1 cancelled, 2 running, 3 pending, the first merge still pending:
# resubmitting 1 makes array 13 and merge 14, which waits for 13, 11_2 and
# 11_3; merge 12 is cancelled as superseded.
T=2026-01-01T00:00:00
printf '%s\n' "11_0|COMPLETED|$T|isac-sweep" "11_1|CANCELLED|$T|isac-sweep" "11_2|RUNNING|$T|isac-sweep" \
  "11_3|PENDING|$T|isac-sweep" "12|PENDING|$T|isac-merge" >"$fake/queue"
out=$(ISAC="$isac" "$submit" "$work/job.toml" "$work/out" 4 1 2>"$work/err.txt")
[ "$out" = "13 14" ] || fail "resubmission printed '$out', not '13 14'"
grep -q -- '--dependency=afterok:13:11_2:11_3 ' "$fake/sbatch.14" || fail "resubmission's merge: $(head -n 1 "$fake/sbatch.14")"
! grep -q -- '--dependency' "$fake/sbatch.13" || fail "the resubmitted array waits for something: $(head -n 1 "$fake/sbatch.13")"
[ "$(cat "$fake/scancel.log" 2>/dev/null)" = 12 ] || fail "the superseded merge 12 was not cancelled"

# Task 2 resubmitted while its attempt 11_2 still runs: the new array waits
# for it (afterany); the merge waits for 13_1 (task 1's attempt) and 11_3.
printf '%s\n' "11_0|COMPLETED|$T|isac-sweep" "11_2|RUNNING|$T|isac-sweep" "11_3|PENDING|$T|isac-sweep" \
  "13_1|RUNNING|$T|isac-sweep" "14|PENDING|$T|isac-merge" >"$fake/queue"
out=$(ISAC="$isac" "$submit" "$work/job.toml" "$work/out" 4 2 2>"$work/err.txt")
[ "$out" = "15 16" ] || fail "second resubmission printed '$out', not '15 16'"
grep -q -- '--dependency=afterany:11_2 ' "$fake/sbatch.15" || fail "the array does not wait for the live attempt 11_2: $(head -n 1 "$fake/sbatch.15")"
grep -q -- '--dependency=afterok:15:13_1:11_3 ' "$fake/sbatch.16" || fail "second resubmission's merge: $(head -n 1 "$fake/sbatch.16")"

# A task that ended FAILED and is not resubmitted is named.
printf '%s\n' "11_0|COMPLETED|$T|isac-sweep" "11_3|FAILED|$T|isac-sweep" "13_1|COMPLETED|$T|isac-sweep" \
  "15_2|RUNNING|$T|isac-sweep" >"$fake/queue"
ISAC="$isac" "$submit" "$work/job.toml" "$work/out" 4 1 >/dev/null 2>"$work/err.txt"
grep -q "task 3 ended FAILED" "$work/err.txt" || fail "a failed task not resubmitted is not named: $(cat "$work/err.txt")"

# Another N for the same OUTDIR is refused.
refuses "another N for the sweep" env ISAC="$isac" "$submit" "$work/job.toml" "$work/out" 3 1

[ $failures -eq 0 ] || { echo "$failures failed"; exit 1; }
echo "1 passed, 0 failed"
