#!/usr/bin/env bash
# The action priority off and on, side by side in one run (priority_bench.cpp):
#   bench/sat/priority.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
seeds=${2:-5}
timeout=${3:-30}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
g++ -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I"$root/bench" -I/usr/include/eigen3 \
  "$root/bench/sat/priority_bench.cpp" -o "$out/priority_bench"
"$out/priority_bench" "$seeds" "$timeout" "$examples"/legged/instances/ll-*.json \
  "$examples"/manipulation/instances/rm-*.json
