#!/usr/bin/env bash
# One shard of a hybrid-bench sweep, as one task of a Slurm job array.
#   sbatch --array=LIST [limits] shard.sbatch RUN_DIR SHARDS HYBRID_BENCH SWEEP_ARGS...
# Task I runs `hybrid-bench SWEEP_ARGS --shard I/SHARDS --out RUN_DIR/shard-I`.
# SHARDS comes from the submitter, not SLURM_ARRAY_TASK_COUNT: an array that
# resubmits only some shards (--array=3,5) has fewer tasks than the sweep has shards.
# submit.sh passes the job name, the limits and the log files; see docs/cluster.md.
#SBATCH --job-name=hybrid-bench-shard
set -euo pipefail
run_dir=$1 shards=$2 bench=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?shard.sbatch runs as a task of a job array (sbatch --array=...)}"
out="$run_dir/shard-$SLURM_ARRAY_TASK_ID"
rm -rf "$out"  # a failed earlier attempt's leftovers; shard.json marks a finished one
echo "shard $SLURM_ARRAY_TASK_ID/$shards on $(hostname) (job ${SLURM_ARRAY_JOB_ID:-?}_$SLURM_ARRAY_TASK_ID)" >&2
exec "$bench" "$@" --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$out"
