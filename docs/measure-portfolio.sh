#!/usr/bin/env bash
# The portfolio figures of docs/results.md: hybrid-plan --mode first on the public
# instances, the single configuration and --portfolio N side by side (alternating,
# REPS times each), one line per (instance, strategy): median wall seconds of the
# process, median time_first, the speed-up (single / portfolio), the winners, and
# the SAT conflicts of the single search and of the winner (median): the speed-up
# that free cores would give, as the conflicts do not depend on the machine's load.
#   docs/measure-portfolio.sh BUILD_DIR [N [REPS [TIMEOUT]]]   (default 2, 3, 60 s)
set -euo pipefail
build=${1:?usage: measure-portfolio.sh BUILD_DIR [N [REPS [TIMEOUT]]]}
members=${2:-2} reps=${3:-3} timeout=${4:-60}
tool=$build/tools/hybrid-plan
examples=$(cd "$(dirname "${BASH_SOURCE[0]}")/../examples" && pwd)

runs=()
for i in 01 02 03 04 05 06; do runs+=("legged/instances/ll-$i all=int"); done
for i in 01 02 03 04 05; do runs+=("manipulation/instances/rm-$i all=int" "manipulation/instances/rm-$i all=repl"); done

field() { sed -n "s/^ *\"$1\": \([^,]*\),\{0,1\}$/\1/p" <<<"$2" | head -1; }
median() { tr ' ' '\n' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
now() { date +%s.%N; }

echo "| instance | strategy | plans | single: wall s | time_first s | portfolio $members: wall s | time_first s | speed-up | winners | conflicts: single | winner |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---|---:|---:|"
log_ratios=()
for run in "${runs[@]}"; do
  read -r instance spec <<<"$run"
  single_wall=() single_first=() port_wall=() port_first=() winners=() plans='' single_conflicts=() port_conflicts=()
  for ((k = 0; k < reps; ++k)); do
    t0=$(now)
    out=$("$tool" --instance "$examples/$instance.json" --strategy "$spec" --mode first --timeout "$timeout" 2>/dev/null || true)
    single_wall+=("$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')")
    single_first+=("$(field time_first "$out")")
    plans=$(field plans "$out")
    single_conflicts+=("$(field conflicts "$out")")
    t0=$(now)
    out=$("$tool" --instance "$examples/$instance.json" --strategy "$spec" --mode first --timeout "$timeout" \
      --portfolio "$members" 2>/dev/null || true)
    port_wall+=("$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')")
    port_first+=("$(field time_first "$out")")
    [[ $(field plans "$out") == "$plans" ]] || plans="$plans vs $(field plans "$out") (timed out: $(field timed_out "$out"))"
    winners+=("$(sed -n 's/^ *"winner": \([0-9]*\).*/\1/p' <<<"$out")")
    port_conflicts+=("$(field conflicts "$out")")
  done
  sw=$(echo "${single_wall[*]}" | median) pw=$(echo "${port_wall[*]}" | median)
  sf=$(echo "${single_first[*]}" | median) pf=$(echo "${port_first[*]}" | median)
  ratio=$(awk -v s="$sw" -v p="$pw" 'BEGIN { printf "%.2f", s / p }')
  log_ratios+=("$(awk -v r="$ratio" 'BEGIN { print log(r) }')")
  printf '| %s | %s | %s | %.3f | %s | %.3f | %s | %s | %s | %s | %s |\n' "$(basename "$instance")" "$spec" "$plans" "$sw" "$sf" \
    "$pw" "$pf" "$ratio" "$(IFS=,; echo "${winners[*]}")" "$(echo "${single_conflicts[*]}" | median)" \
    "$(echo "${port_conflicts[*]}" | median)"
done
echo
echo "geometric mean speed-up (wall): $(printf '%s\n' "${log_ratios[@]}" | awk '{ s += $1 } END { printf "%.2f", exp(s / NR) }') over ${#runs[@]} runs; load average $(cut -d' ' -f1-3 /proc/loadavg)"
