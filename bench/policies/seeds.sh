#!/usr/bin/env bash
# Specialised planners (this tree) against a baseline commit, over several seeds of the
# SAT search: compare.sh's question without its single search path. Since the search
# takes other paths from one commit to another (other clauses, other explanations), one
# seed measures the path more than the planner; the geometric mean over seeds measures
# the planner. seeds.cpp is compiled against both trees (-O3 -DNDEBUG, as Release) and
# the two run one after the other for each configuration. The figure is the process's
# CPU seconds per run, its geometric mean over the seeds that finished in both trees;
# the ratio is baseline/this (> 1: this tree is faster). Prints a Markdown table.
# "timeouts" counts the seeds at which either tree reached TIMEOUT (left out of the means).
# SAME_SEARCH=1 turns off, in this tree, the options that came after the baseline and change
# the search path (reachability units, check explanations; seeds.cpp): both trees then take
# the same path, with the same conflicts, and the ratio measures the planner alone.
#   bench/policies/seeds.sh BASE_COMMIT [SEEDS] [TIMEOUT] [INSTANCE...]
# Without INSTANCE: every public instance (ll-0*, rm-0*). LEGGED_CONFIGS and
# MANIPULATION_CONFIGS choose the configurations (seeds.cpp lists them); by default
# every one, FILT included, which on legged runs into the timeout in both trees.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
base=${1:?usage: seeds.sh BASE_COMMIT [SEEDS] [TIMEOUT] [INSTANCE...]}
seeds=${2:-5}
timeout=${3:-30}
shift $(($# < 3 ? $# : 3))
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/base" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT

git -C "$root" worktree add --detach "$work/base" "$base" >/dev/null 2>&1
compile() { # compile TREE OUT
  g++ -std=c++20 -O3 -DNDEBUG ${SAME_SEARCH:+-DSAME_SEARCH} -I"$1/include" -I"$1/examples" -isystem /usr/include/eigen3 \
    "$root/bench/policies/seeds.cpp" -o "$2"
}
compile "$work/base" "$work/seeds-base" &
compile "$root" "$work/seeds-this"
wait

instances=("$@")
if ((${#instances[@]} == 0)); then
  instances=("$root"/examples/legged/instances/ll-0*.json "$root"/examples/manipulation/instances/rm-0*.json)
fi

# summary BASE_OUT THIS_OUT: "geo_base geo_this finished timeouts mean_conflicts_base mean_conflicts_this
# mean_propagations_base mean_propagations_this" (each line of an output: seeds.cpp's six fields)
summary() {
  paste "$1" "$2" | awk '{
    if ($5 || $11) { ++timeouts; next }
    ++n; lb += log($2 + 0.005); lt += log($8 + 0.005); cb += $4; ct += $10; pb += $6; pt += $12
  } END {
    if (n) printf "%.3f %.3f %d %d %.0f %.0f %.0f %.0f\n", exp(lb / n) - 0.005, exp(lt / n) - 0.005, n, timeouts, cb / n, ct / n, pb / n, pt / n
    else printf "- - 0 %d - - - -\n", timeouts
  }'
}

echo "| instance | configuration | mode | seeds finished | timeouts | baseline CPU s | this CPU s | ratio | baseline conflicts | this conflicts | baseline propagations | this propagations |"
echo "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for inst in "${instances[@]}"; do
  name=$(basename "$inst" .json)
  if [[ $name == ll-* ]]; then
    domain=legged
    read -ra configs <<<"${LEGGED_CONFIGS:-int pre+int pre none filt repl}"
  else
    domain=manipulation
    read -ra configs <<<"${MANIPULATION_CONFIGS:-int pre none filt repl}"
  fi
  for config in "${configs[@]}"; do
    for mode in first all; do
      "$work/seeds-base" "$domain" "$inst" "$config" "$mode" "$seeds" "$timeout" >"$work/base.out"
      "$work/seeds-this" "$domain" "$inst" "$config" "$mode" "$seeds" "$timeout" >"$work/this.out"
      read -r gb gt n to cb ct pb pt <<<"$(summary "$work/base.out" "$work/this.out")"
      ratio=-
      [[ $gb == - ]] || ratio=$(awk -v b="$gb" -v t="$gt" 'BEGIN { printf "%.2f", (b + 0.005) / (t + 0.005) }')
      echo "| $name | ${config^^} | $mode | $n | $to | $gb | $gt | $ratio | $cb | $ct | $pb | $pt |"
    done
  done
done
