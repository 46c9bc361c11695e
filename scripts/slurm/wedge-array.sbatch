#!/usr/bin/env bash
# One shard of a wedge per array task: task I of N renders points I, I+N, I+2N, ... into OUTDIR.
#   sbatch --array=0-$((N-1)) scripts/slurm/wedge-array.sbatch PRESET OUTDIR [glow wedge options...]
# e.g. ... default.json farm/alpha0 --vary /discharge/alpha0=log:1:1000:16 --spp 64
# OUTDIR is on the shared filesystem; glow-wedge-merge.sbatch (afterok) puts the shards together.
# $GLOW is the glow binary (default: glow on PATH, installed on every node).
#SBATCH --job-name=glow-wedge
#SBATCH --cpus-per-task=1
set -euo pipefail
preset=$1 outdir=$2
shift 2
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
# As many render threads as Slurm gave this task, not every core of the node.
threads=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}
exec "${GLOW:-glow}" wedge "$preset" "$@" --shard "$index/$count" --threads "$threads" -o "$outdir"
