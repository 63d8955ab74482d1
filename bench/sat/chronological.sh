#!/usr/bin/env bash
# The decision order, activity (off) against chronological (on), side by side in one run
# (common/setting_bench.cpp):
#   bench/sat/chronological.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT] [FILE...]
# (EXAMPLES_DIR holds <domain>/instances/; FILE... instead of its public instances, e.g.
# the generated set.)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
seeds=${2:-5}
timeout=${3:-30}
shift $(($# < 3 ? $# : 3))
files=("$@")
if ((${#files[@]} == 0)); then files=("$examples"/legged/instances/ll-*.json "$examples"/manipulation/instances/rm-*.json); fi
"$root/bench/common/off_on.sh" "$root/bench/common/setting_bench.cpp" chronological "$seeds" "$timeout" "${files[@]}"
