#!/usr/bin/env bash
# A compiler launcher that times each compile: appends wall time, CPU time
# (user, system), peak memory and the object file to $COMPILE_TIME_LOG
# (default /tmp/compile_times.log). For a cold build without ccache:
#   CCACHE_DISABLE=1 CMAKE_CXX_COMPILER_LAUNCHER=$PWD/scripts/compile_time.sh \
#     CMAKE_C_COMPILER_LAUNCHER=$PWD/scripts/compile_time.sh scripts/test.sh --asan
#   sort -k3 -rn /tmp/compile_times.log | head
# (CMake reads the launcher variables only when it configures a new build
# directory.)
out=unknown
for ((i = 1; i <= $#; i++)); do
  if [ "${!i}" = "-o" ]; then
    j=$((i + 1))
    out=${!j}
  fi
done
exec /usr/bin/time -a -o "${COMPILE_TIME_LOG:-/tmp/compile_times.log}" \
  -f "%e s %U u %S sys %M KB $PWD/$out" "$@"
