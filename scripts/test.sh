#!/usr/bin/env bash
# The test command: installs what is missing, configures, builds and runs the
# whole Catch2 suite through ctest on 2 cores. Exits non-zero on any failure.
#   scripts/test.sh            release build in build/
#   scripts/test.sh --asan     address+undefined sanitizer build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."

preset=release
[ "${1:-}" = "--asan" ] && preset=asan

scripts/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
