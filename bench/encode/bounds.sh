#!/usr/bin/env bash
# The reachability units on and off, side by side in one run (bounds_bench.cpp):
#   bench/encode/bounds.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
"$root/bench/common/off_on.sh" "$root/bench/encode/bounds_bench.cpp" "${2:-3}" "${3:-60}" \
  "$examples"/legged/instances/*.json "$examples"/manipulation/instances/*.json
