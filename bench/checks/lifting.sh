#!/usr/bin/env bash
# Interleaved's nogoods in the failing state only and lifted to every state, side by
# side in one run (common/setting_bench.cpp):
#   bench/checks/lifting.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
"$root/bench/common/off_on.sh" "$root/bench/common/setting_bench.cpp" lift_nogoods "${2:-5}" "${3:-30}" \
  "$examples"/legged/instances/ll-*.json "$examples"/manipulation/instances/rm-*.json
