#!/usr/bin/env bash
# The measurements quoted in docs/strategies.md: hybrid-plan on the shipped
# public instances, one line per (instance, strategy), as a Markdown table.
#   docs/measure-strategies.sh BUILD_DIR [MODE [TIMEOUT]]   (MODE: all or first; default all, 60 s)
set -euo pipefail
build=${1:?usage: measure-strategies.sh BUILD_DIR [MODE [TIMEOUT]]}
mode=${2:-all} timeout=${3:-60}
tool=$build/tools/hybrid-plan
examples=$(cd "$(dirname "${BASH_SOURCE[0]}")/../examples" && pwd)

runs=(
  "legged/ll-01 leg=pre,bal=int" "legged/ll-01 all=int" "legged/ll-01 all=int-la" "legged/ll-01 all=pre"
  "legged/ll-01 leg=pre,bal=filt" "legged/ll-01 leg=pre,bal=repl" "legged/ll-01 leg=pre,bal=repl-inc"
  "legged/ll-01 leg=pre,bal=repl-batch" "legged/ll-01 all=filt"
  "legged/ll-02 leg=pre,bal=int" "legged/ll-02 all=int" "legged/ll-02 leg=pre,bal=filt" "legged/ll-02 leg=pre,bal=repl-inc"
  "legged/ll-03 leg=pre,bal=int" "legged/ll-03 all=int-la" "legged/ll-03 leg=pre,bal=repl-inc"
  "manipulation/rm-01 all=pre" "manipulation/rm-01 all=int" "manipulation/rm-01 all=int-la" "manipulation/rm-01 all=filt"
  "manipulation/rm-01 all=repl" "manipulation/rm-01 all=repl-inc" "manipulation/rm-01 all=repl-batch"
  "manipulation/rm-02 all=pre" "manipulation/rm-02 all=int" "manipulation/rm-02 all=filt" "manipulation/rm-02 all=repl-inc"
)

field() { sed -n "s/^  \"$1\": \([^,]*\),\{0,1\}$/\1/p" <<<"$2" | head -1; }

echo "| instance | strategy | plans | time_first s | time_all s | ll_count | infeasible_all | feasible_pct | timed out |"
echo "|---|---|---|---|---|---|---|---|---|"
for run in "${runs[@]}"; do
  read -r instance spec <<<"$run"
  file=$examples/${instance%%/*}/instances/${instance#*/}.json
  set +e
  out=$("$tool" --instance "$file" --strategy "$spec" --mode "$mode" --timeout "$timeout" 2>&1)
  rc=$?
  set -e
  name=$(basename "$instance")
  if ((rc == 1)); then
    echo "| $name | $spec | refused: ${out#hybrid-plan: } | | | | | | |" | head -1
    continue
  fi
  echo "| $name | $spec | $(field plans "$out") | $(field time_first "$out") | $(field time_all "$out") |" \
       "$(field ll_count "$out") | $(field infeasible_all "$out") | $(field feasible_pct "$out") | $(field timed_out "$out") |"
done
