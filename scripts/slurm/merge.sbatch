#!/usr/bin/env bash
# Merges the shards of a sweep into RUN_DIR (runs.jsonl, runs.csv, tables.md, plots).
#   sbatch --dependency=afterany:ARRAY_JOB merge.sbatch RUN_DIR SHARDS HYBRID_BENCH [--partial]
# afterany: it runs whether or not every shard succeeded, and `hybrid-bench merge`
# then names the shards that are missing (exit 1) unless --partial is given.
#SBATCH --job-name=hybrid-bench-merge
set -euo pipefail
run_dir=$1 shards=$2 bench=$3
shift 3
dirs=()
for ((i = 0; i < shards; ++i)); do dirs+=("$run_dir/shard-$i"); done
exec "$bench" merge "$@" --out "$run_dir" "${dirs[@]}"
