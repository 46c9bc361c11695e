#!/usr/bin/env bash
# After every tile (sbatch --dependency=afterok:ARRAY_JOB_ID): OUTDIR/tile-*.exr into one frame.
#   sbatch --dependency=afterok:JOB scripts/slurm/tiles-merge.sbatch OUTDIR FRAME.exr [glow merge options...]
# (--denoise denoises the whole frame, which no tile can do on its own).
#SBATCH --job-name=glow-tiles-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
outdir=$1 frame=$2
shift 2
exec "${GLOW:-glow}" merge "$outdir"/tile-*.exr -o "$frame" "$@"
