#!/usr/bin/env bash
# Explanations of check failures off and on, side by side in one run (explanations_bench.cpp):
#   bench/checks/explanations.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds legged/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
seeds=${2:-2}
timeout=${3:-20}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
g++ -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I"$root/bench" \
  "$root/bench/checks/explanations_bench.cpp" -o "$out/explanations_bench"
"$out/explanations_bench" "$seeds" "$timeout" "$examples"/legged/instances/ll-*.json
