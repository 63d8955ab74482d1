#!/usr/bin/env bash
# The benchmark on a real Slurm: scripts/slurm/submit.sh sends a sweep of two small
# instances as a job array of three shards and a dependent merge job to a one-node
# cluster started here (local_cluster.sh); the merged runs must be those of the same
# sweep run locally in one process (same runs, same counts). Then a shard is lost:
# merging refuses, submit.sh resubmits that shard only, and the merge is whole again.
#   sweep.sh HYBRID_BENCH INSTANCE_DIR
# Exit 77 (ctest's skip) when Slurm cannot run here, with the reason.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bench=$(realpath "$1")
instances=$2
submit="$here/../../scripts/slurm/submit.sh"
[[ -f $instances/tl-01.json && -f $instances/tl-02.json ]] || skip "no instances tl-01.json, tl-02.json in $instances"
# shellcheck source=local_cluster.sh
source "$here/local_cluster.sh"

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; [[ -n ${cluster_dir:-} ]] && cluster_log_tail; exit 1; }

tmp=$(mktemp -d /tmp/hybrid-slurm-test.XXXXXX)
chmod 755 "$tmp"  # munged wants every folder above its socket searchable by all
cleanup() {
  cluster_stop
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

cluster_start "$tmp/cluster" || skip "Slurm cannot run here: $cluster_error"
echo "slurm: one-node cluster up ($(sinfo -h -o '%c CPUs, %m MB'), $SLURM_CONF)"

sweep=(--instances "$instances/tl-01.json" --instances "$instances/tl-02.json" --domain legged
       --configs FILT,PRE+INT,REPL --timeout 30 --memory-limit 2000)

# The fields of each run that do not depend on timing, one line per run.
counts() {
  grep -oE '"(run|plans|infeasible_first|infeasible_all|ll_count|horizon)":[0-9]+|"(instance|config|strategy|mode|status)":"[^"]*"' \
    "$1/runs.jsonl" | paste -sd' ' | sed 's/ "run":/\n"run":/g'
}

"$bench" "${sweep[@]}" --out "$tmp/local" 2>"$tmp/local.log" || fail "the local sweep failed: $(cat "$tmp/local.log")"
expected=$(counts "$tmp/local")
[[ $(wc -l <<<"$expected") -eq 12 ]] || fail "the local sweep has not 12 runs: $expected"

run_sweep() {  # submits (or resubmits, with no sweep arguments), waits for the merge; prints submit.sh's stderr
  local ids merge_state
  ids=$("$submit" --bench "$bench" "$@" 2>"$tmp/submit.log") || fail "submit.sh failed: $(cat "$tmp/submit.log")"
  cat "$tmp/submit.log"
  read -r array_job merge_job <<<"$ids"
  if [[ $array_job != none ]]; then
    cluster_wait_job "$array_job" 180 >/dev/null || fail "the shards did not finish in 180 s: $(squeue)"
  fi
  merge_state=$(cluster_wait_job "$merge_job" 120) || fail "the merge job did not finish in 120 s"
  echo "merge job $merge_job: $merge_state"
  [[ $merge_state == COMPLETED ]] || fail "merge job $merge_job ended $merge_state: $(cat "$tmp"/run/logs/merge.*.out)"
}

echo "--- first submission"
run_sweep --shards 3 "$tmp/run" -- "${sweep[@]}"
for i in 0 1 2; do
  [[ -f $tmp/run/shard-$i/shard.json ]] || fail "shard $i wrote no shard.json: $(cat "$tmp"/run/logs/shard-$i.*.out)"
done
[[ $(counts "$tmp/run") == "$expected" ]] || fail "the merged runs differ from the local sweep:
$(diff <(echo "$expected") <(counts "$tmp/run"))"
[[ -s $tmp/run/tables.md ]] || fail "the merge wrote no tables.md"
echo "merged runs equal the local sweep's (12 runs)"

echo "--- shard 1 lost"
rm -rf "$tmp/run/shard-1" "$tmp/run/runs.jsonl"
if "$bench" merge --out "$tmp/refused" "$tmp"/run/shard-{0,1,2} 2>"$tmp/refused.log"; then
  fail "merge accepted a folder without its shard"
fi
grep -q "shard-1: no shard.json" "$tmp/refused.log" || fail "merge's refusal does not name the folder: $(cat "$tmp/refused.log")"
if "$bench" merge --out "$tmp/refused" "$tmp"/run/shard-{0,2} 2>"$tmp/refused.log"; then
  fail "merge accepted a missing shard"
fi
grep -q "lacks shard(s) 1 of 3" "$tmp/refused.log" || fail "merge's refusal does not name the missing shard: $(cat "$tmp/refused.log")"
run_sweep "$tmp/run"
grep -q "submit.sh: shards 1 of 3 " "$tmp/submit.log" || fail "the resubmission was not shard 1 alone: $(cat "$tmp/submit.log")"
[[ $(counts "$tmp/run") == "$expected" ]] || fail "the merge after resubmission differs from the local sweep"
echo "after resubmitting shard 1 alone, merged runs equal the local sweep's"

echo "--- another sweep in the same folder is refused"
if "$submit" --bench "$bench" --shards 3 "$tmp/run" -- "${sweep[@]}" --max-plans 5 2>"$tmp/other.log"; then
  fail "submit.sh accepted another sweep in a folder that holds one"
fi
grep -q "holds another sweep" "$tmp/other.log" || fail "unexpected refusal: $(cat "$tmp/other.log")"
echo "PASS"
