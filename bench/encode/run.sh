#!/usr/bin/env bash
# Encoding time per public instance at its horizon, and the compile time of
# one translation unit that instantiates a planner for one domain (-O2).
#   bench/encode/run.sh [EXAMPLES_DIR] [REPS]   (EXAMPLES_DIR holds <domain>/instances/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
examples=${1:-$root/examples}
reps=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
flags=(-std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I/usr/include/eigen3)
g++ "${flags[@]}" "$root/bench/encode/encode_bench.cpp" -o "$out/encode_bench"
"$out/encode_bench" "$examples" "$reps"
echo
echo "| translation unit | compile wall s (-O2) | compile CPU s (user+sys) |"
echo "|---|---|---|"
for domain in legged manipulation; do
  if [[ $domain == legged ]]; then
    policies="hybrid::Pre<legged::leg_reach>, hybrid::Interleaved<legged::balance>"
  else
    policies="hybrid::Interleaved<manipulation::robots_check>, hybrid::Interleaved<manipulation::payload_check>"
  fi
  cat > "$out/$domain.cpp" <<CPP
#include "$domain/domain.hpp"
#include "$domain/load.hpp"
int main(int, char** argv) {
    hybrid::planner<$domain::domain, $policies> p($domain::load_instance(argv[1]));
    return static_cast<int>(p.solve().stats.plans);
}
CPP
  # CPU time stays meaningful when other jobs share the machine; wall time is what a user waits.
  TIMEFORMAT='%R %U %S'
  times=$( { time g++ "${flags[@]}" -c "$out/$domain.cpp" -o "$out/$domain.o" ; } 2>&1 )
  read -r wall user sys <<<"$times"
  printf '| one %s planner | %.1f | %.1f |\n' "$domain" "$wall" "$(echo "$user + $sys" | bc)"
done
