#!/usr/bin/env bash
# Compile-time composition vs. run-time virtual dispatch of the same strategies.
#   bench/dispatch/run.sh [EXAMPLES_DIR] [REPS]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
reps=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
g++ -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I/usr/include/eigen3 \
    "$root/bench/dispatch/dispatch_bench.cpp" -o "$out/dispatch_bench"
"$out/dispatch_bench" "$examples" "$reps"
