#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": clang, ASan + UBSan, errors
# fatal) and runs each for SECONDS on its seed corpus (fuzz/corpus/<target>)
# and its crash regressions (fuzz/crashes/<target>, inputs that once broke
# the reader and must stay fixed). Exits non-zero on the first crash, leak,
# sanitizer report, or input slower than 20 s; the input is saved under
# build-fuzz/artifacts/<target>/ to add to fuzz/crashes/ once fixed.
#   scripts/fuzz.sh 30            30 s per target (what .ci/run does)
#   scripts/fuzz.sh 600 sdpa      one target (job_file, eval_json, sdpa, results_file,
#                                 results_bytes, merge)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(job_file eval_json sdpa results_file results_bytes merge)

scripts/install-deps.sh --fuzz
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

for t in "${targets[@]}"; do
  work=build-fuzz/corpus/$t             # new inputs the fuzzer finds: never the repository's
  artifacts=build-fuzz/artifacts/$t/
  mkdir -p "$work" "$artifacts" "fuzz/crashes/$t"
  max_len=8192
  [ "$t" = results_file ] && max_len=192  # 16 edits of 12 bytes
  [ "$t" = results_bytes ] && max_len=320  # 64 byte edits of 5 bytes
  [ "$t" = merge ] && max_len=321          # the shard's byte, then 64 byte edits
  echo "fuzz: $t for ${seconds} s" >&2
  start=$(date +%s)
  # UBSan reports abort (fatal) and carry a stack; ASan's leak check stays on,
  # but for libhdf5's own leaks on damaged files (fuzz/lsan_suppressions.txt).
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan_suppressions.txt \
    "build-fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
    -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$work" "fuzz/corpus/$t" "fuzz/crashes/$t" 2>"build-fuzz/fuzz_$t.log" ||
    { tail -40 "build-fuzz/fuzz_$t.log" >&2; echo "fuzz: $t FAILED (log: build-fuzz/fuzz_$t.log)" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|cov:" "build-fuzz/fuzz_$t.log" | tail -2 >&2 || true
  echo "fuzz: $t ok in $(( $(date +%s) - start )) s" >&2
done
