# shellcheck shell=bash disable=SC2154 # root and isac come from the sourcing script
# Shared by the Slurm test scripts (sourced, not run): a one-node cluster of
# scripts/slurm/local-cluster.sh in a temporary folder, stopped whatever
# happens, and bounded waits on job states. Expects `root` (the source tree)
# and `isac` (the binary) to be set; sets `work`, `cluster`, SLURM_CONF.
work=$(mktemp -d "${TMPDIR:-/tmp}/isac-slurm-test.XXXXXX")
export ISAC_SLURM_DIR=$work/cluster
export ISAC=$isac
cluster=$root/scripts/slurm/local-cluster.sh
timeout_s=${ISAC_SLURM_TEST_TIMEOUT:-600}
deadline=$((SECONDS + timeout_s))

cleanup() {
  "$cluster" stop >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

# Exit 77 (ctest: skipped) only when Slurm cannot start here, with the reason.
start_cluster() {
  if ! "$cluster" start >"$work/start.log" 2>&1; then
    echo "SKIPPED: Slurm cannot start on this machine:"
    cat "$work/start.log"
    for f in "$ISAC_SLURM_DIR"/*.log; do [ -e "$f" ] && tail -n 5 "$f"; done
    exit 77
  fi
  export SLURM_CONF=$ISAC_SLURM_DIR/slurm.conf
}

fail() {
  echo "FAILED: $*"
  squeue -a -r -t all 2>/dev/null || true
  for f in "$work"/out/logs/* "$ISAC_SLURM_DIR"/slurmctld.log; do
    [ -e "$f" ] && { echo "== $f"; tail -n 20 "$f"; }
  done
  exit 1
}

# The state of a job or array task ("" once the controller forgets it).
job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }

wait_until() { # wait_until DESCRIPTION COMMAND...
  local what=$1
  shift
  until "$@"; do
    [ $SECONDS -lt $deadline ] || fail "timed out after ${timeout_s} s waiting for $what"
    sleep 0.2
  done
}

is_state() { [ "$(job_state "$1")" = "$2" ]; }

# Stops the test at once when a job it waits for has failed, rather than at
# the timeout.
not_failed() {
  local j
  for j in "$@"; do
    case "$(job_state "$j")" in
      FAILED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL) fail "job $j ended $(job_state "$j")" ;;
    esac
  done
}
