#!/usr/bin/env bash
# The action priority off and on, side by side in one run (common/setting_bench.cpp):
#   bench/sat/priority.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
"$root/bench/common/off_on.sh" "$root/bench/common/setting_bench.cpp" action_priority "${2:-5}" "${3:-30}" \
  "$examples"/legged/instances/ll-*.json "$examples"/manipulation/instances/rm-*.json
