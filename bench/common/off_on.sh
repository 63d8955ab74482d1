#!/usr/bin/env bash
# Builds one off/on benchmark driver (bench/*/*_bench.cpp, with common/off_on.hpp) at -O2
# and runs it: the shared half of the scripts that run a setting off and on in one process.
#   bench/common/off_on.sh DRIVER_SOURCE SEEDS TIMEOUT FILE...
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source_file=${1:?usage: off_on.sh DRIVER_SOURCE SEEDS TIMEOUT FILE...}
shift
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
g++ -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I"$root/bench" -I/usr/include/eigen3 \
  "$source_file" -o "$out/driver"
"$out/driver" "$@"
