#!/usr/bin/env bash
# Specialised planners (this tree) against a baseline commit, side by side in
# one run: hybrid-plan of both trees on every public instance, FIRST and ALL,
# for the compositions of the paper's tables. Each pair of runs alternates
# baseline/this; the figure is CPU seconds (user+sys, from time_all's process)
# as the minimum over REPS, which stays meaningful when other jobs share the
# machine. Prints a Markdown table with the ratio baseline/this (> 1: faster).
#   bench/policies/compare.sh BASE_COMMIT [REPS] [TIMEOUT]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
base=${1:?usage: compare.sh BASE_COMMIT [REPS] [TIMEOUT]}
reps=${2:-3}
timeout=${3:-60}
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/base" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT

git -C "$root" worktree add --detach "$work/base" "$base" >/dev/null 2>&1
build() {  # build SOURCE BUILD_DIR
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DHYBRID_BUILD_TESTS=OFF >/dev/null
  cmake --build "$2" -j"$(nproc)" --target hybrid-plan >/dev/null
}
build "$work/base" "$work/build-base"
build "$root" "$work/build-this"

instances() {  # the public instances: shipped with the repository, or ../shared
  local d
  for d in "$root/examples/legged/instances" "$root/../shared/instances/legged"; do
    [[ -d $d ]] && { ls "$d"/ll-0*.json; break; }
  done
  for d in "$root/examples/manipulation/instances" "$root/../shared/instances/manipulation"; do
    [[ -d $d ]] && { ls "$d"/rm-0*.json; break; }
  done
}

cpu_of() {  # cpu_of TOOL ARGS... : CPU seconds of one run (or "timeout")
  local out u s
  TIMEFORMAT='%U %S'
  out=$( { time "$@" >"$work/out.json" 2>/dev/null; } 2>&1 ) || true
  read -r u s <<<"$out"
  if grep -q '"timed_out": *true' "$work/out.json"; then echo timeout; else echo "$u + $s" | bc; fi
}

echo "| instance | strategy | mode | baseline CPU s | this CPU s | ratio |"
echo "|---|---|---|---|---|---|"
for inst in $(instances); do
  name=$(basename "$inst" .json)
  if [[ $name == ll-* ]]; then specs=("all=int" "leg=pre,bal=int" "leg=pre" "all=none" "all=filt" "all=repl")
  else specs=("all=int" "all=pre" "all=none" "all=filt" "all=repl"); fi
  for spec in "${specs[@]}"; do
    for mode in first all; do
      best_b=; best_t=
      for ((r = 0; r < reps; ++r)); do
        args=(--instance "$inst" --strategy "$spec" --mode "$mode" --timeout "$timeout")
        b=$(cpu_of "$work/build-base/tools/hybrid-plan" "${args[@]}")
        t=$(cpu_of "$work/build-this/tools/hybrid-plan" "${args[@]}")
        [[ $b == timeout || -z $best_b ]] || b=$(echo "if ($b < $best_b) $b else $best_b" | bc)
        [[ $t == timeout || -z $best_t ]] || t=$(echo "if ($t < $best_t) $t else $best_t" | bc)
        best_b=$b; best_t=$t
        [[ $b == timeout ]] && break
      done
      if [[ $best_b == timeout || $best_t == timeout ]]; then ratio="—"
      else ratio=$(echo "scale=2; ($best_b + 0.005) / ($best_t + 0.005)" | bc); fi
      echo "| $name | $spec | $mode | $best_b | $best_t | $ratio |"
    done
  done
done
