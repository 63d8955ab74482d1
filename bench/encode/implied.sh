#!/usr/bin/env bash
# The encoding without and with the domain's implied clauses (the `implied` hook,
# model/domain.hpp), side by side in one run (common/setting_bench.cpp); manipulation
# only, the one benchmark domain that states some:
#   bench/encode/implied.sh [EXAMPLES_DIR] [SEEDS] [TIMEOUT]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
"$root/bench/common/off_on.sh" "$root/bench/common/setting_bench.cpp" implied_clauses "${2:-5}" "${3:-30}" \
  "$examples"/manipulation/instances/rm-*.json
