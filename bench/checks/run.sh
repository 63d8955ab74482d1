#!/bin/sh
# Builds and runs the low-level check timings: bench/checks/run.sh [EXAMPLES_DIR]
# (EXAMPLES_DIR holds <domain>/instances/; default: the repository's examples/).
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
examples=${1:-$root/examples}
out=${TMPDIR:-/tmp}/hybrid-checks-bench
${CXX:-c++} -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I/usr/include/eigen3 \
    "$here/checks_bench.cpp" -o "$out"
"$out" "$examples"
