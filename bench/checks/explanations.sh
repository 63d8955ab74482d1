#!/usr/bin/env bash
# Explanations of check failures off and on, side by side in one run (explanations_bench.cpp):
#   bench/checks/explanations.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds legged/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
"$root/bench/common/off_on.sh" "$root/bench/checks/explanations_bench.cpp" "${2:-2}" "${3:-20}" \
  "$examples"/legged/instances/ll-*.json
