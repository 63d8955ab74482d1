#!/bin/sh
# Builds and runs the low-level check timings: bench/checks/run.sh [SHARED_DIR]
# (SHARED_DIR defaults to the reference material beside the repository).
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
shared=${1:-$root/../shared}
out=${TMPDIR:-/tmp}/hybrid-checks-bench
${CXX:-c++} -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I/usr/include/eigen3 \
    "$here/checks_bench.cpp" -o "$out"
"$out" "$shared"
