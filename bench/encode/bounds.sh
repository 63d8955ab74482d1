#!/usr/bin/env bash
# The reachability units on and off, side by side in one run (bounds_bench.cpp):
#   bench/encode/bounds.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
seeds=${2:-3}
timeout=${3:-60}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
g++ -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I"$root/bench" -I/usr/include/eigen3 \
  "$root/bench/encode/bounds_bench.cpp" -o "$out/bounds_bench"
"$out/bounds_bench" "$seeds" "$timeout" "$examples"/legged/instances/*.json "$examples"/manipulation/instances/*.json
