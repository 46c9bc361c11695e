#!/usr/bin/env bash
# One tile of a large frame per array task: task I of N renders the band of rows I of N into
# OUTDIR/tile-I.exr.
#   sbatch --array=0-$((N-1)) scripts/slurm/tiles-array.sbatch PRESET OUTDIR [glow render options...]
# e.g. ... shot.json farm/shot --spp 1024 --resolution 3840x2160
# tiles-merge.sbatch (afterok) merges the tiles into the frame, bit for bit the whole-frame render.
#SBATCH --job-name=glow-tiles
#SBATCH --cpus-per-task=1
set -euo pipefail
preset=$1 outdir=$2
shift 2
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
threads=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}
mkdir -p "$outdir"
exec "${GLOW:-glow}" render "$preset" "$@" --tile "$index/$count" --threads "$threads" -o "$outdir/tile-$index.exr"
