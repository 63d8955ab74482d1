#!/usr/bin/env bash
# Submits a hybrid-bench sweep to Slurm: a job array with one task per shard
# (shard.sbatch) and a job that merges the shards once the array has ended
# (merge.sbatch, --dependency=afterany). Run it again on the same RUN_DIR to
# resubmit only the shards that are missing or failed (those without a
# shard.json of this sweep) and the merge.
#
#   scripts/slurm/submit.sh [options] RUN_DIR -- SWEEP_ARGS...   first submission
#   scripts/slurm/submit.sh [options] RUN_DIR                    resubmission
#
#   SWEEP_ARGS      hybrid-bench's arguments without --shard and --out, e.g.
#                   --instances DIR --domain legged --timeout 600 --memory-limit 4000
#   --shards N      shards (array tasks) of the sweep; required the first time
#   --bench PATH    the hybrid-bench executable (default: $HYBRID_BENCH, else
#                   build/tools/hybrid-bench of this repository); it, the instances
#                   and RUN_DIR must be on a file system the compute nodes share
#   --partial       the merge job merges the shards that are there, even if some are missing
#   --sbatch OPT    an extra sbatch option for both jobs (repeatable), e.g. --sbatch=--partition=short;
#                   sbatch's own environment variables (SBATCH_PARTITION, SBATCH_ACCOUNT) work too
#   --dry-run       print the sbatch commands instead of running them
#
# Each task's time limit is its runs' worst case: ceil(runs per shard / jobs) x
# (timeout + the kill grace of 1 s + 10 %, + 1 s to start the run), plus 2 minutes
# and 10 %; its memory, when --memory-limit is given, jobs x the limit + 256 MB.
# The sweep's arguments and working directory are kept in RUN_DIR/sweep.args.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() { echo "submit.sh: $*" >&2; exit 1; }

shards='' bench=${HYBRID_BENCH:-$here/../../build/tools/hybrid-bench} partial=() extra=() dry_run=0 run_dir=''
sweep=()
while (($#)); do
  case $1 in
    --shards) shards=${2:?--shards needs a number}; shift 2 ;;
    --shards=*) shards=${1#*=}; shift ;;
    --bench) bench=${2:?--bench needs a path}; shift 2 ;;
    --bench=*) bench=${1#*=}; shift ;;
    --partial) partial=(--partial); shift ;;
    --sbatch) extra+=("${2:?--sbatch needs an option}"); shift 2 ;;
    --sbatch=*) extra+=("${1#*=}"); shift ;;
    --dry-run) dry_run=1; shift ;;
    --) shift; sweep=("$@"); break ;;
    -*) die "unknown option $1 (see the comment at the top of this script)" ;;
    *) [[ -z $run_dir ]] || die "one RUN_DIR only (got $run_dir and $1); sweep arguments follow --"
       run_dir=$1; shift ;;
  esac
done
[[ -n $run_dir ]] || die "usage: submit.sh [--shards N] [options] RUN_DIR [-- SWEEP_ARGS...]"
[[ -x $bench ]] || die "$bench is not an executable hybrid-bench (build it, or give --bench PATH)"
bench=$(realpath "$bench")
mkdir -p "$run_dir/logs"
run_dir=$(realpath "$run_dir")

# The sweep: its arguments, shard count and working directory, one per line.
saved="$run_dir/sweep.args"
if ((${#sweep[@]})); then
  for a in "${sweep[@]}"; do
    case $a in --shard|--shard=*|--out|--out=*|--dry-run) die "SWEEP_ARGS must not hold $a: submit.sh sets it" ;; esac
    [[ $a != *$'\n'* ]] || die "a sweep argument holds a newline"
  done
  [[ $shards =~ ^[1-9][0-9]*$ ]] || die "--shards N (N >= 1) is needed with a new sweep"
  current=$(printf '%s\n' "$shards" "$PWD" "${sweep[@]}")
  if [[ -f $saved && $(cat "$saved") != "$current" ]]; then
    die "$run_dir holds another sweep (see $saved); use another RUN_DIR, or leave out the sweep arguments to resubmit that one"
  fi
  printf '%s\n' "$current" >"$saved"
else
  [[ -f $saved ]] || die "no sweep arguments and no $saved to resubmit from"
  mapfile -t lines <"$saved"
  [[ -z $shards || $shards == "${lines[0]}" ]] || die "$run_dir was submitted with --shards ${lines[0]}, not $shards"
  shards=${lines[0]}
  cd "${lines[1]}"
  sweep=("${lines[@]:2}")
fi
workdir=$PWD

# The sweep's identity and size, from hybrid-bench itself.
plan=$("$bench" "${sweep[@]}" --shard "0/$shards" --dry-run) || die "hybrid-bench refused the sweep arguments (above)"
sweep_id=$(sed -n 's/.*"sweep":"\([0-9a-f]*\)".*/\1/p' <<<"$plan")
runs=$(sed -n 's/.*"runs":\([0-9]*\).*/\1/p' <<<"$plan")
[[ -n $sweep_id && -n $runs ]] || die "unexpected answer of hybrid-bench --dry-run: $plan"

# Limits from the sweep's own: --timeout (default 60 s), --jobs (1), --memory-limit (none).
option() {  # the value of hybrid-bench option $1 in the sweep arguments, else $2
  local value=$2 i
  for ((i = 0; i < ${#sweep[@]}; ++i)); do
    [[ ${sweep[i]} == "$1" ]] && value=${sweep[i + 1]:-$value}
    [[ ${sweep[i]} == "$1="* ]] && value=${sweep[i]#*=}
  done
  echo "$value"
}
timeout=$(option --timeout 60) jobs=$(option --jobs 1) memory=$(option --memory-limit 0)
per_shard=$(((runs + shards - 1) / shards))
limits=(--cpus-per-task="$jobs")
if awk -v t="$timeout" 'BEGIN { exit !(t > 0) }'; then
  seconds=$(awk -v r="$per_shard" -v j="$jobs" -v t="$timeout" \
    'BEGIN { waves = int((r + j - 1) / j); s = (waves * (t * 1.1 + 2) + 120) * 1.1; printf "%d", s + 0.999 }')
  limits+=(--time="$(printf '%d:%02d:%02d' $((seconds / 3600)) $(((seconds / 60) % 60)) $((seconds % 60)))")
else
  echo "submit.sh: --timeout 0 (no limit per run): the tasks get the partition's default time limit" >&2
fi
((memory > 0)) && limits+=(--mem="$((jobs * memory + 256))M")

# The shards still to run: those without a shard.json of this sweep.
todo=()
for ((i = 0; i < shards; ++i)); do
  manifest="$run_dir/shard-$i/shard.json"
  if [[ ! -f $manifest ]] || ! grep -q "\"sweep\": *\"$sweep_id\"" "$manifest"; then todo+=("$i"); fi
done

submit() {  # prints the job id
  if ((dry_run)); then
    printf '%q ' sbatch "$@" >&2
    echo >&2
    echo "DRYRUN"
  else
    local out
    out=$(sbatch --parsable "$@") || die "sbatch failed"
    echo "${out%%;*}"
  fi
}

common=(--chdir="$workdir" "${extra[@]}")
dependency=()
if ((${#todo[@]})); then
  list=$(IFS=,; echo "${todo[*]}")
  array_job=$(submit --array="$list" "${common[@]}" "${limits[@]}" --job-name="hybrid-bench-$sweep_id" \
    --output="$run_dir/logs/shard-%a.%A.out" "$here/shard.sbatch" "$run_dir" "$shards" "$bench" "${sweep[@]}")
  echo "submit.sh: shards $list of $shards ($per_shard runs each at most, ${limits[*]}) as job $array_job" >&2
  dependency=(--dependency="afterany:$array_job")
else
  echo "submit.sh: all $shards shards of sweep $sweep_id are finished; submitting the merge only" >&2
fi
merge_job=$(submit "${dependency[@]}" "${common[@]}" --time=30:00 --mem=2G --job-name="hybrid-bench-merge-$sweep_id" \
  --output="$run_dir/logs/merge.%j.out" "$here/merge.sbatch" "$run_dir" "$shards" "$bench" "${partial[@]}")
echo "submit.sh: merge as job $merge_job into $run_dir (runs.jsonl, tables.md, plots)" >&2
echo "${array_job:-none} $merge_job"
