#!/usr/bin/env bash
# Runs hybrid-sat, MiniSat and CaDiCaL side by side on the larger files of the CNF corpus
# and prints a Markdown table: wall time of each solver, hybrid-sat's propagations per
# second, the ratios hybrid/minisat and hybrid/cadical, and the totals.
#
#   bench/sat/compare.sh [HYBRID_SAT] [CNF_DIR] [MIN_BYTES]
#
# Defaults: build/tools/hybrid-sat, the shipped corpus tests/data/reference/cnf, files of at
# least 8000 bytes. Each solver must give the same answer (exit code 10 or 20).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
hybrid="${1:-$root/build/tools/hybrid-sat}"
cnf_dir="${2:-$root/tests/data/reference/cnf}"
min_bytes="${3:-8000}"

for tool in "$hybrid" minisat cadical; do
  command -v "$tool" >/dev/null || { echo "compare.sh: '$tool' not found" >&2; exit 1; }
done

now() { date +%s.%N; }
# run NAME COMMAND...: sets elapsed (seconds) and code (exit status)
run() {
  local start end
  start=$(now)
  set +e
  "$@" >"$out" 2>/dev/null
  code=$?
  set -e
  end=$(now)
  elapsed=$(echo "$end - $start" | bc -l)
}
out="$(mktemp)"
trap 'rm -f "$out"' EXIT

printf '| file | hybrid-sat (s) | minisat (s) | cadical (s) | hybrid props/s | hybrid/minisat | hybrid/cadical |\n'
printf '|---|---:|---:|---:|---:|---:|---:|\n'
total_h=0; total_m=0; total_c=0
for f in "$cnf_dir"/*.cnf; do
  [ "$(stat -c %s "$f")" -ge "$min_bytes" ] || continue
  name="$(basename "$f")"
  run "$hybrid" "$f"; th=$elapsed; ch=$code
  props=$(awk '/^c propagations/ {print $3}' "$out")
  secs=$(awk '/^c solve seconds/ {print $4}' "$out")
  run minisat -verb=0 "$f"; tm=$elapsed; cm=$code
  run cadical -q "$f"; tc=$elapsed; cc=$code
  if [ "$ch" != "$cm" ] || [ "$ch" != "$cc" ]; then
    echo "compare.sh: $name: answers differ (hybrid $ch, minisat $cm, cadical $cc)" >&2
    exit 1
  fi
  # awk, not bc: hybrid-sat prints short solve times in scientific notation (4.6888e-05)
  mpps=$(awk -v p="$props" -v s="$secs" 'BEGIN { print p / (s + 0.000001) / 1000000 }')
  printf '| %s | %.3f | %.3f | %.3f | %.2fM | %.2f | %.2f |\n' "$name" "$th" "$tm" "$tc" \
    "$mpps" "$(echo "$th / $tm" | bc -l)" "$(echo "$th / $tc" | bc -l)"
  total_h=$(echo "$total_h + $th" | bc -l); total_m=$(echo "$total_m + $tm" | bc -l); total_c=$(echo "$total_c + $tc" | bc -l)
done
printf '| **total** | **%.3f** | **%.3f** | **%.3f** | | **%.2f** | **%.2f** |\n' "$total_h" "$total_m" "$total_c" \
  "$(echo "$total_h / $total_m" | bc -l)" "$(echo "$total_h / $total_c" | bc -l)"
